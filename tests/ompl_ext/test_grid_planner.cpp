// GridPlanner behaviour beyond the contract: failure statuses, the OMPL-call fallback, goal
// regions, off-centre endpoints, weighted A*, reported extras.
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include "tests/ompl_ext/BruteForce.h"
#include "tests/ompl_ext/PlanningProblem.h"
#include "tests/support/LogCapture.h"
#include "tests/support/TestRasters.h"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;
using terraplan::test::mapFromArt;
using terraplan::test::PlanningProblem;

namespace
{
    const std::vector<std::string> ISLANDS = {"...#...", "...#...", "...#..."};
}  // namespace

TEST(GridPlanner, UnreachableGoalIsAbortWithALoggedReason)
{
    terraplan::test::LogCapture capture;
    ompl::msg::useOutputHandler(&capture);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    PlanningProblem p(mapFromArt(ISLANDS), to::CostModel::EXACT, 0.5, 0.5, 6.5, 2.5);
    te::GridDijkstra planner(p.si);
    planner.setProblemDefinition(p.pdef);
    EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::ABORT);
    ompl::msg::restorePreviousOutputHandler();
    EXPECT_NE(capture.text().find("goal unreachable"), std::string::npos) << capture.text();
    EXPECT_FALSE(p.pdef->hasSolution());
    EXPECT_EQ(planner.expansions(), 9u);  // the start's island, every cell once
}

TEST(GridPlanner, OutOfMapEndpointsAreInvalid)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    PlanningProblem p(mapFromArt(ISLANDS), to::CostModel::EXACT, 0.5, 0.5, 9.5, 1.5);
    te::GridAStar planner(p.si);
    planner.setProblemDefinition(p.pdef);
    EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    PlanningProblem q(mapFromArt(ISLANDS), to::CostModel::EXACT, -0.5, 0.5, 1.5, 1.5);
    te::GridAStar planner2(q.si);
    planner2.setProblemDefinition(q.pdef);
    EXPECT_EQ(planner2.solve(1.0), ob::PlannerStatus::INVALID_START);
}

TEST(GridPlanner, FallbackThroughOmplCallsMatchesBruteForce)
{
    // Path length has no lattice view: the planner asks OMPL for every edge. On a weight-1 map
    // with 1 m cells the exact road cost is the path length, so Bellman-Ford is the reference.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto map = mapFromArt({"..........", ".####.###.", "....#.....", ".##...##.#", "....#....."});
    PlanningProblem p(map, to::CostModel::EXACT, 0.5, 0.5, 9.5, 4.5);
    p.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(p.si));
    for (int which = 0; which < 2; ++which)
    {
        p.pdef->clearSolutionPaths();
        std::shared_ptr<te::GridPlanner> planner;
        if (which == 0)
            planner = std::make_shared<te::GridDijkstra>(p.si);
        else
            planner = std::make_shared<te::GridAStar>(p.si);
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        EXPECT_FALSE(planner->usesLatticeView());
        ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        const double expected = terraplan::test::bellmanFord(*map, to::CostModel::EXACT, 0, 0, 9, 4);
        EXPECT_NEAR(p.pdef->getSolutionPath()->length(), expected, 1e-9);
    }
}

TEST(GridPlanner, GoalRegionsAndOffCentreEndpoints)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto map = mapFromArt({"..........", "..........", ".........."});
    // Off-centre start and goal: the path starts and ends exactly there.
    PlanningProblem p(map, to::CostModel::EXACT, 0.2, 0.9, 9.7, 2.1);
    te::GridAStar planner(p.si);
    planner.setProblemDefinition(p.pdef);
    ASSERT_EQ(planner.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto *path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    const auto *first = path->getState(0)->as<ob::RealVectorStateSpace::StateType>();
    const auto *last = path->getState(path->getStateCount() - 1)->as<ob::RealVectorStateSpace::StateType>();
    EXPECT_EQ(first->values[0], 0.2);
    EXPECT_EQ(last->values[1], 2.1);
    EXPECT_TRUE(path->check());

    // A goal region: any cell centre within 1.2 of (9.5, 0.5).
    class NearCorner : public ob::GoalRegion
    {
    public:
        explicit NearCorner(const ob::SpaceInformationPtr &si) : ob::GoalRegion(si) { setThreshold(1.2); }
        double distanceGoal(const ob::State *s) const override
        {
            const auto *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            return std::hypot(v[0] - 9.5, v[1] - 0.5);
        }
    };
    PlanningProblem q(map, to::CostModel::EXACT, 0.5, 0.5, 9.5, 0.5);
    q.pdef->setGoal(std::make_shared<NearCorner>(q.si));
    te::GridDijkstra dijkstra(q.si);
    dijkstra.setProblemDefinition(q.pdef);
    ASSERT_EQ(dijkstra.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    // The nearest satisfying cell is (8, 0): 8 cells of weight 1.
    EXPECT_NEAR(q.solutionCost(), 8.0, 1e-12);
}

TEST(GridPlanner, WeightedAStarIsBoundedAndExtrasAreReported)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::mt19937 rng(5);
    const auto map = terraplan::test::randomMap(rng, 40, 30, 0.2, true);
    PlanningProblem p(map, to::CostModel::EXACT, 0.5, 0.5, 39.5, 29.5);
    te::GridDijkstra dijkstra(p.si);
    dijkstra.setProblemDefinition(p.pdef);
    const auto status = dijkstra.solve(5.0);
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
        GTEST_SKIP() << "random map has no path";
    const double optimum = p.solutionCost();
    EXPECT_GT(dijkstra.expansions(), 0u);
    EXPECT_GE(dijkstra.memoryBytes(), 5u * map->size());
    EXPECT_LE(dijkstra.memoryBytes(), 6u * map->size() + 64u * 1024u);
    ob::PlannerData data(p.si);
    dijkstra.getPlannerData(data);
    EXPECT_EQ(data.properties["expansions INTEGER"], std::to_string(dijkstra.expansions()));

    te::GridAStar weighted(p.si);
    ASSERT_TRUE(weighted.params().setParam("heuristic_weight", "2"));
    p.pdef->clearSolutionPaths();
    weighted.setProblemDefinition(p.pdef);
    ASSERT_EQ(weighted.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LE(p.solutionCost(), 2.0 * optimum + 1e-9);
    EXPECT_GE(p.solutionCost(), optimum - 1e-9);
}
