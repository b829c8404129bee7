// NIACO on small analytic maps: the only way through a maze, the cheap long road over the
// expensive short one, reproducibility across thread counts, prompt termination, an unreachable
// goal. Fixed seeds through the planner's own seed parameter; no timing assertions.
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/NIACO.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <atomic>

namespace ob = ompl::base;
namespace to = terraplan::objectives;
using terraplan::test::PlanningProblem;

namespace
{
    std::vector<std::pair<double, double>> pathPoints(const PlanningProblem &p)
    {
        std::vector<std::pair<double, double>> out;
        const auto *path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        for (std::size_t i = 0; i < path->getStateCount(); ++i)
        {
            const auto *v = path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            out.emplace_back(v[0], v[1]);
        }
        return out;
    }

    double optimum(const PlanningProblem &p)
    {
        terraplan::ompl_ext::GridDijkstra d(p.si);
        d.setProblemDefinition(p.pdef);
        d.setup();
        EXPECT_EQ(d.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        const double c = p.solutionCost();
        p.pdef->clearSolutionPaths();
        return c;
    }
}  // namespace

class NIACOTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ompl::RNG::setSeed(7);
    }
};

TEST_F(NIACOTest, FindsTheOnlyPathThroughAMaze)
{
    // A serpentine: the heuristic points right at the goal, the only way goes around every wall.
    auto map = terraplan::test::mapFromArt(
        {".#...#...#...", ".#.#.#.#.#.#.", ".#.#.#.#.#.#.", ".#.#.#.#.#.#.", ".#.#.#.#.#.#.", "...#...#...#."});
    PlanningProblem p(map, to::CostModel::EXACT, 0.5, 0.5, 12.5, 0.5);
    const double best = optimum(p);
    terraplan::ompl_ext::NIACO planner(p.si);
    planner.setSeed(3);
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    ASSERT_EQ(planner.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->check());
    // One corridor; the lattice's corner-cutting diagonals give it variants of nearly equal cost.
    EXPECT_LE(p.solutionCost(), 1.05 * best);
    EXPECT_GT(planner.iterations(), 0u);
    EXPECT_GT(planner.antsWalked(), 0u);
    EXPECT_GT(planner.memoryBytes(), 0u);
}

TEST_F(NIACOTest, PrefersTheCheapLongRoadOverTheExpensiveShortOne)
{
    // Row 1 is a short road of weight 9; the detour over rows 3-5 has weight 1.
    auto map = terraplan::test::mapFromArt({"###############", "999999999999999", "#.###########.#", "#.###########.#",
                                            "#.............#", "###############"});
    PlanningProblem p(map, to::CostModel::EXACT, 0.5, 1.5, 14.5, 1.5);
    const double best = optimum(p);
    terraplan::ompl_ext::NIACO planner(p.si);
    planner.setSeed(11);
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    ASSERT_EQ(planner.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(p.solutionCost(), best, 1e-6);
    bool usedDetour = false;
    for (const auto &pt : pathPoints(p))
        usedDetour = usedDetour || pt.second > 3.0;
    EXPECT_TRUE(usedDetour);
}

TEST_F(NIACOTest, SameSeedSamePathWithOneOrTwoThreads)
{
    // 20 % blocked, weights 1-9, the corners free.
    std::mt19937 gen(5);
    std::vector<std::string> art(40, std::string(60, '.'));
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 60; ++x)
            art[y][x] = gen() % 5 == 0 ? '#' : char('1' + gen() % 9);
    art[0][0] = art[39][59] = '1';
    auto map = terraplan::test::mapFromArt(art);
    std::vector<std::vector<std::pair<double, double>>> paths;
    std::vector<double> costs;
    for (unsigned threads : {1u, 2u, 1u, 2u})
    {
        PlanningProblem p(map, to::CostModel::EXACT, 0.5, 0.5, 59.5, 39.5);
        terraplan::ompl_ext::NIACO planner(p.si);
        planner.setSeed(1234);
        planner.setThreads(threads);
        planner.setAnts(6);
        planner.setIterations(15);
        planner.setProblemDefinition(p.pdef);
        planner.setup();
        const auto status = planner.solve(ob::plannerNonTerminatingCondition());
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        paths.push_back(pathPoints(p));
        costs.push_back(p.solutionCost());
    }
    for (std::size_t i = 1; i < paths.size(); ++i)
    {
        EXPECT_EQ(paths[i], paths[0]) << "run " << i;
        EXPECT_DOUBLE_EQ(costs[i], costs[0]);
    }
}

TEST_F(NIACOTest, TerminationAfterKPollsReturnsPromptly)
{
    std::mt19937 gen(9);
    auto map = terraplan::test::randomMap(gen, 120, 120, 0.0, true);
    PlanningProblem p(map, to::CostModel::EXACT, 0.5, 0.5, 119.5, 119.5);
    for (unsigned threads : {1u, 2u})
    {
        terraplan::ompl_ext::NIACO planner(p.si);
        planner.setSeed(5);
        planner.setThreads(threads);
        planner.setIterations(1000000);  // only the condition can end it
        planner.setProblemDefinition(p.pdef);
        planner.setup();
        std::atomic<unsigned> polls{0};
        std::atomic<unsigned> afterFiring{0};
        const unsigned k = 50;
        ob::PlannerTerminationCondition ptc(
            [&]
            {
                const unsigned n = ++polls;
                if (n > k)
                    ++afterFiring;
                return n >= k;
            });
        const auto status = planner.solve(ptc);
        // Anytime: exact with the best path so far once the first ant has arrived, else timeout.
        EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::TIMEOUT);
        EXPECT_EQ(status == ob::PlannerStatus::EXACT_SOLUTION, std::isfinite(planner.bestCost()));
        // After firing, each worker polls at most once more before stopping.
        EXPECT_LE(afterFiring.load(), threads + 1) << "threads " << threads;
        p.pdef->clearSolutionPaths();
    }
}

TEST_F(NIACOTest, UnreachableGoalAborts)
{
    auto map = terraplan::test::mapFromArt({".....#.....", ".....#.....", ".....#.....", ".....#....."});
    PlanningProblem p(map, to::CostModel::EXACT, 0.5, 0.5, 10.5, 3.5);
    terraplan::ompl_ext::NIACO planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    EXPECT_EQ(planner.solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::ABORT);
    EXPECT_FALSE(p.pdef->hasExactSolution());
}

TEST_F(NIACOTest, ObjectiveWithoutLatticeViewFailsSetup)
{
    auto map = terraplan::test::mapFromArt({"....", "...."});
    PlanningProblem p(map, to::CostModel::EXACT, 0.5, 0.5, 3.5, 1.5);
    p.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(p.si));
    terraplan::ompl_ext::NIACO planner(p.si);
    planner.setProblemDefinition(p.pdef);
    // One clear exception from setup() (it used to log twice and return "Unknown status").
    try
    {
        planner.setup();
        ADD_FAILURE() << "setup() accepted an objective without a lattice view";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("no lattice view"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("Path Length"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(planner.isSetup());
    EXPECT_THROW(planner.solve(1.0), ompl::Exception);
}
