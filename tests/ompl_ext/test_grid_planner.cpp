// GridPlanner behaviour beyond the contract: failure statuses, the OMPL-call fallback, goal
// regions, off-centre endpoints, weighted A*, reported extras.
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include "tests/support/BruteForce.h"
#include "tests/support/PlanningProblem.h"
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

namespace
{
    /** A disc goal region: states within \e radius of (cx, cy) [pixels]. */
    class Disc : public ob::GoalRegion
    {
    public:
        Disc(const ob::SpaceInformationPtr &si, double cx, double cy, double radius)
            : ob::GoalRegion(si), cx_(cx), cy_(cy)
        {
            setThreshold(radius);
        }
        double distanceGoal(const ob::State *s) const override
        {
            const auto *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            return std::hypot(v[0] - cx_, v[1] - cy_);
        }

    private:
        double cx_, cy_;
    };
}  // namespace

TEST(GridPlanner, AStarOnGoalRegionsHasDijkstrasCost)
{
    // Region goals of many cells (beyond MAX_HEURISTIC_GOALS): A* is guided by w_min x the
    // Euclidean distance to the region, admissible for the lattice cost, so the cost is
    // Dijkstra's exactly, in both cost models (random weights: the guidance is weak here).
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    int compared = 0;
    for (unsigned seed = 1; seed <= 6; ++seed)
        for (const auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
        {
            std::mt19937 rng(seed);
            const auto map = terraplan::test::randomMap(rng, 120, 40, 0.15, seed % 2 == 0);
            PlanningProblem p(map, model, 2.5, 20.5, 110.5, 20.5);
            const double radius = 3.0 + seed;  // 29 to 149 goal cells
            double cost[2];
            std::uint64_t expansions[2];
            bool solved = true;
            for (int which = 0; which < 2 && solved; ++which)
            {
                p.pdef->clearSolutionPaths();
                p.pdef->setGoal(std::make_shared<Disc>(p.si, 110.5, 20.5, radius));
                std::shared_ptr<te::GridPlanner> planner;
                if (which == 0)
                    planner = std::make_shared<te::GridDijkstra>(p.si);
                else
                    planner = std::make_shared<te::GridAStar>(p.si);
                planner->setProblemDefinition(p.pdef);
                solved = planner->solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION;
                cost[which] = p.pdef->getSolutionPath() ? p.solutionCost() : 0.0;
                if (model == to::CostModel::PAPER && solved)
                    cost[which] = p.pdef->getSolutions().front().cost_.value();  // the lattice cost searched
                expansions[which] = planner->expansions();
            }
            if (!solved)
                continue;
            ++compared;
            EXPECT_DOUBLE_EQ(cost[1], cost[0]) << "seed " << seed;
            EXPECT_LE(expansions[1], expansions[0]) << "seed " << seed;
        }
    EXPECT_GE(compared, 6);
}

TEST(GridPlanner, AStarExpandsFewerCellsOnAFarGoalRegion)
{
    // A 200 x 60 map of weight 1 with a short wall across the straight line, the start at the
    // left, a disc region at the far right: Dijkstra floods the map, A* heads for the region.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::vector<std::string> art(60, std::string(200, '.'));
    for (int y = 24; y < 37; ++y)
        art[y][100] = '#';
    PlanningProblem p(mapFromArt(art), to::CostModel::EXACT, 5.5, 30.5, 190.5, 30.5);
    double cost[2];
    std::uint64_t expansions[2];
    for (int which = 0; which < 2; ++which)
    {
        p.pdef->clearSolutionPaths();
        p.pdef->setGoal(std::make_shared<Disc>(p.si, 190.5, 30.5, 6.0));  // over 100 goal cells
        std::shared_ptr<te::GridPlanner> planner;
        if (which == 0)
            planner = std::make_shared<te::GridDijkstra>(p.si);
        else
            planner = std::make_shared<te::GridAStar>(p.si);
        planner->setProblemDefinition(p.pdef);
        ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        cost[which] = p.solutionCost();
        expansions[which] = planner->expansions();
    }
    EXPECT_DOUBLE_EQ(cost[1], cost[0]);
    EXPECT_LT(2 * expansions[1], expansions[0]) << "A* " << expansions[1] << ", Dijkstra " << expansions[0];
    std::printf("goal region 200 x 60: Dijkstra %llu expansions, A* %llu\n",
                static_cast<unsigned long long>(expansions[0]), static_cast<unsigned long long>(expansions[1]));
}

TEST(GridPlanner, GoalRegionWithoutACellCentreSaysSo)
{
    terraplan::test::LogCapture capture;
    ompl::msg::useOutputHandler(&capture);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    PlanningProblem p(mapFromArt({"......", "......"}), to::CostModel::EXACT, 0.5, 0.5, 5.5, 1.5);
    p.pdef->setGoal(std::make_shared<Disc>(p.si, 3.0, 1.0, 0.3));  // around a cell corner
    te::GridAStar planner(p.si);
    planner.setProblemDefinition(p.pdef);
    EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    ompl::msg::restorePreviousOutputHandler();
    EXPECT_NE(capture.text().find("no free cell's centre lies in the goal region"), std::string::npos)
        << capture.text();
    EXPECT_EQ(capture.text().find("goal states"), std::string::npos) << capture.text();
}
