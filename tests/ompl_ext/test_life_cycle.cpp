// Planner life cycle beyond the contract suite (issue 11, section 1): the README's SimpleSetup
// example, NIACO resuming its colony, the grid planners' search tree in the planner data, what
// ompl::tools::Benchmark records from it, and planners registered by user code.
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/NIACO.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/CliRunner.h"
#include "tests/support/TestRasters.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cctype>
#include <random>

// --- the README example, verbatim (README.md, "The library") ---------
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/state_spaces/RoadSpace.h>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/SimpleSetup.h>

namespace
{
    struct ReadmeResult
    {
        ompl::base::PlannerStatus first, second;
        unsigned solutions, vertices, starts, goals;
    };

    ReadmeResult readmeExample(const std::string &dir)
    {
        // README >>>
        namespace ob = ompl::base;
        namespace tp = terraplan;
        auto map = std::make_shared<tp::maps::RoadMap>(
            tp::maps::loadColourMap(dir + "/demo_roads.png", tp::maps::Legend::fromFile(dir + "/demo_roads.legend")));
        ompl::geometric::SimpleSetup ss(tp::state_spaces::makeRoadSpaceInformation(map));
        const auto si = ss.getSpaceInformation();
        ss.setOptimizationObjective(std::make_shared<tp::objectives::RoadCostObjective>(si, map));
        ob::ScopedState<> start(si), goal(si);  // pixel coordinates: cell (8, 30) is at (8.5, 30.5)
        start[0] = 8.5, start[1] = 30.5, goal[0] = 190.5, goal[1] = 30.5;
        ss.setStartAndGoalStates(start, goal);
        auto planner = std::make_shared<tp::ompl_ext::GridAStar>(si);
        planner->params().setParam("planner_data_tree", "1");  // also the search tree
        ss.setPlanner(planner);

        ob::PlannerStatus first = ss.solve(1.0);   // EXACT_SOLUTION
        ob::PlannerStatus second = ss.solve(1.0);  // again, no clear(): the same solution
        ob::PlannerData pd(si);
        ss.getPlannerData(pd);  // start, goal, solution path, closed cells with parent edges
        // pd.numVertices(), pd.numStartVertices(), pd.numGoalVertices(), pd.numEdges()
        // README <<<
        return {first,
                second,
                static_cast<unsigned>(ss.getProblemDefinition()->getSolutionCount()),
                pd.numVertices(),
                pd.numStartVertices(),
                pd.numGoalVertices()};
    }
}  // namespace
// -------------------------------------------------------------------------------------------

namespace ob = ompl::base;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;
using terraplan::test::PlanningProblem;

TEST(LifeCycle, ReadmeExampleSolvesTwiceAndReadsPlannerData)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const ReadmeResult r = readmeExample(std::string(TERRAPLAN_SOURCE_DIR) + "/maps/data");
    EXPECT_EQ(r.first, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(r.second, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(r.solutions, 1u);  // the second solve found the same path and did not add it again
    EXPECT_EQ(r.starts, 1u);
    EXPECT_EQ(r.goals, 1u);
    EXPECT_GT(r.vertices, 100u);  // the search tree: far more than the path's states
}

// The README shows the code above, between the markers, as it is here (line breaks aside).
TEST(LifeCycle, ReadmeCarriesTheTestedExample)
{
    const auto squeezed = [](const std::string &text)
    {
        std::string out;
        for (const char c : text)
            if (!std::isspace(static_cast<unsigned char>(c)))
                out += c;
        return out;
    };
    const std::string source =
        terraplan::test::readFile(std::string(TERRAPLAN_SOURCE_DIR) + "/tests/ompl_ext/test_life_cycle.cpp");
    const std::string open = "// README >>>", close = "// README <<<";
    const auto from = source.find(open), to = source.find(close);
    ASSERT_NE(from, std::string::npos);
    ASSERT_NE(to, std::string::npos);
    const std::string example = squeezed(source.substr(from + open.size(), to - from - open.size()));
    ASSERT_GT(example.size(), 500u);
    const std::string readme = squeezed(terraplan::test::readFile(std::string(TERRAPLAN_SOURCE_DIR) + "/README.md"));
    EXPECT_NE(readme.find(example), std::string::npos)
        << "README.md's \"The library\" snippet differs from the tested code in test_life_cycle.cpp";
}

namespace
{
    std::shared_ptr<PlanningProblem> randomProblem(unsigned seed, int w, int h)
    {
        std::mt19937 rng(seed);
        return std::make_shared<PlanningProblem>(terraplan::test::randomMap(rng, w, h, 0.15, true),
                                                 to::CostModel::EXACT, 0.5, 0.5, w - 0.5, h - 0.5);
    }
}  // namespace

TEST(LifeCycle, NIACOResumesItsColonyAndNeverGetsWorse)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    auto run = [](std::vector<double> &costs, std::vector<std::size_t> &counts, bool clearBetween)
    {
        auto p = randomProblem(11, 60, 40);
        te::NIACO planner(p->si);
        planner.setSeed(7);
        planner.setIterations(2);
        planner.setAnts(4);
        planner.setRefineRadius(0);  // the ants alone, so that more iterations can matter
        planner.setProblemDefinition(p->pdef);
        planner.setup();
        for (int i = 0; i < 6; ++i)
        {
            if (clearBetween)
            {
                planner.clear();
                p->pdef->clearSolutionPaths();
            }
            const auto status = planner.solve(60.0);
            if (status != ob::PlannerStatus::EXACT_SOLUTION)
                return false;
            EXPECT_EQ(planner.iterations(), 2u);
            costs.push_back(p->solutionCost());
            counts.push_back(p->pdef->getSolutionCount());
            EXPECT_NEAR(planner.bestCost(), costs.back(), 1e-9 * costs.back());
        }
        return true;
    };
    std::vector<double> costs, again, cleared;
    std::vector<std::size_t> counts, againCounts, clearedCounts;
    if (!run(costs, counts, false))
        GTEST_SKIP() << "random map has no path";

    for (std::size_t i = 1; i < costs.size(); ++i)
    {
        EXPECT_LE(costs[i], costs[i - 1]) << "solve " << i;
        // A path is added only when it is better than the last one.
        EXPECT_EQ(counts[i], counts[i - 1] + (costs[i] < costs[i - 1] ? 1u : 0u)) << "solve " << i;
    }
    // On this map (fixed seeds) the resumed colony does improve: 993 after the first solve, 763
    // after the fourth.
    EXPECT_LT(costs.back(), costs.front());
    ASSERT_TRUE(run(again, againCounts, false));
    EXPECT_EQ(again, costs);  // resuming is deterministic with a fixed seed
    // clear() forgets the colony: every solve repeats the first.
    ASSERT_TRUE(run(cleared, clearedCounts, true));
    for (double c : cleared)
        EXPECT_EQ(c, costs.front());
}

TEST(LifeCycle, GridPlannerDataTreeOnRequest)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    auto p = randomProblem(3, 40, 30);
    te::GridDijkstra planner(p->si);
    planner.setProblemDefinition(p->pdef);
    if (planner.solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION)
        GTEST_SKIP() << "random map has no path";
    const auto *path = p->pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    ob::PlannerData plain(p->si);
    planner.getPlannerData(plain);
    EXPECT_EQ(plain.numVertices(), path->getStateCount());

    ASSERT_TRUE(planner.params().setParam("planner_data_tree", "1"));
    for (int call = 0; call < 2; ++call)  // built once, the same on the second call
    {
        ob::PlannerData data(p->si);
        planner.getPlannerData(data);
        // Tree vertices (tag 1): every closed cell; each but the start has one parent edge.
        unsigned tree = 0, treeEdges = 0;
        for (unsigned v = 0; v < data.numVertices(); ++v)
        {
            if (data.getVertex(v).getTag() != 1)
                continue;
            ++tree;
            std::vector<unsigned> in;
            data.getIncomingEdges(v, in);
            EXPECT_LE(in.size(), 1u);
            for (unsigned u : in)
            {
                ++treeEdges;
                ob::Cost c;
                ASSERT_TRUE(data.getEdgeWeight(u, v, &c));
                const double d = p->si->distance(data.getVertex(u).getState(), data.getVertex(v).getState());
                EXPECT_TRUE(d == 1.0 || std::abs(d - std::sqrt(2.0)) < 1e-12) << d;  // a lattice edge
                // Its cost is the exact line integral (what the objective says of that segment).
                EXPECT_NEAR(c.value(),
                            p->opt->motionCost(data.getVertex(u).getState(), data.getVertex(v).getState()).value(),
                            1e-9);
            }
        }
        EXPECT_GE(tree, planner.expansions());
        EXPECT_LE(tree, planner.expansions() + 1);  // the cheapest goal may close without an expansion
        EXPECT_EQ(treeEdges, tree - 1);             // one start cell
        EXPECT_EQ(data.numVertices(), path->getStateCount() + tree);
        EXPECT_EQ(data.numEdges(), path->getStateCount() - 1 + treeEdges);
    }
}

TEST(LifeCycle, BenchmarkRecordsGraphStatesAndValidSegments)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    auto p = randomProblem(5, 40, 30);
    ompl::geometric::SimpleSetup ss(p->si);
    ss.setStartAndGoalStates(
        ob::ScopedState<>(p->si->getStateSpace(), p->pdef->getStartState(0)),
        ob::ScopedState<>(p->si->getStateSpace(), p->pdef->getGoal()->as<ob::GoalState>()->getState()));
    ss.setOptimizationObjective(p->opt);
    ompl::tools::Benchmark b(ss, "life");
    b.addPlanner(std::make_shared<te::GridAStar>(p->si));
    b.addPlanner(std::make_shared<te::NIACO>(p->si));
    b.benchmark(ompl::tools::Benchmark::Request(5.0, 4096.0, 2, 0.05, false, false, false));
    const auto &exp = b.getRecordedExperimentData();
    ASSERT_EQ(exp.planners.size(), 2u);
    for (const auto &pl : exp.planners)
    {
        ASSERT_EQ(pl.runs.size(), 2u) << pl.name;
        for (const auto &run : pl.runs)
        {
            if (run.at("solved BOOLEAN") != "1")
                continue;
            EXPECT_GE(std::stoul(run.at("graph states INTEGER")), 2u) << pl.name;  // was 0
            EXPECT_GE(std::stoul(run.at("graph motions INTEGER")), 1u) << pl.name;
            EXPECT_EQ(std::stod(run.at("valid segment fraction REAL")), 1.0) << pl.name;  // was 0
        }
    }
}

TEST(LifeCycle, UserCodeRegistersItsOwnPlanner)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    auto &registry = te::PlannerRegistry::instance();
    registry.add("MyConnect",
                 [](const ob::SpaceInformationPtr &si)
                 {
                     auto p = std::make_shared<ompl::geometric::RRTConnect>(si);
                     p->setRange(5.0);
                     return p;
                 });
    EXPECT_TRUE(registry.has("MyConnect"));
    const auto names = registry.names();
    EXPECT_NE(std::find(names.begin(), names.end(), "MyConnect"), names.end());
    auto p = std::make_shared<PlanningProblem>(terraplan::test::mapFromArt({"..........", "....#.....", ".........."}),
                                               to::CostModel::EXACT, 0.5, 0.5, 9.5, 2.5);
    auto planner = registry.allocate("MyConnect", p->si);
    EXPECT_EQ(planner->getName(), "MyConnect");
    EXPECT_EQ(te::applySettings(*planner, {"MyConnect.range=7"}), 1u);
    std::string range;
    ASSERT_TRUE(planner->params().getParam("range", range));
    EXPECT_EQ(std::stod(range), 7.0);
    planner->setProblemDefinition(p->pdef);
    EXPECT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    // Names that settings could not address, and empty allocators, are refused.
    EXPECT_THROW(registry.add("My.Planner", [](const ob::SpaceInformationPtr &si)
                              { return std::make_shared<ompl::geometric::RRTConnect>(si); }),
                 te::RegistryError);
    EXPECT_THROW(registry.add("", nullptr), te::RegistryError);
    EXPECT_THROW(registry.add("Empty", nullptr), te::RegistryError);
    EXPECT_TRUE(registry.remove("MyConnect"));
    EXPECT_FALSE(registry.has("MyConnect"));
    EXPECT_FALSE(registry.remove("MyConnect"));
    EXPECT_THROW(registry.allocate("MyConnect", p->si), te::RegistryError);
}

TEST(LifeCycle, NIACODoesNotResumeAcrossProblems)
{
    // Same map, start and goal, another cost model: the colony's pheromone and best cost mean
    // nothing there, so the planner starts afresh (as a new planner with the same seed does).
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::mt19937 rng(11);
    const auto map = terraplan::test::randomMap(rng, 60, 40, 0.15, true);
    PlanningProblem exact(map, to::CostModel::EXACT, 0.5, 0.5, 59.5, 39.5);
    PlanningProblem paper(map, to::CostModel::PAPER, 0.5, 0.5, 59.5, 39.5);
    auto configure = [](te::NIACO &n)
    {
        n.setSeed(3);
        n.setIterations(3);
        n.setRefineRadius(0);
    };
    te::NIACO planner(exact.si);
    configure(planner);
    planner.setProblemDefinition(exact.pdef);
    planner.setup();
    if (planner.solve(60.0) != ob::PlannerStatus::EXACT_SOLUTION)
        GTEST_SKIP() << "random map has no path";
    planner.setProblemDefinition(paper.pdef);
    planner.setup();
    ASSERT_EQ(planner.solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    te::NIACO fresh(paper.si);
    configure(fresh);
    auto again = std::make_shared<PlanningProblem>(map, to::CostModel::PAPER, 0.5, 0.5, 59.5, 39.5);
    fresh.setProblemDefinition(again->pdef);
    fresh.setup();
    ASSERT_EQ(fresh.solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(paper.solutionCost(), again->solutionCost());
    EXPECT_EQ(planner.bestCost(), fresh.bestCost());
}

TEST(LifeCycle, RegistryNIACOWithoutALatticeViewCrashesWithTheReason)
{
    // Through the registry (GuardedPlanner), NIACO's refusal of an objective without a lattice
    // view is a CRASH status naming it, not an exception out of setup() (SimpleSetup, Benchmark).
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    PlanningProblem p(terraplan::test::mapFromArt({"....", "...."}), to::CostModel::EXACT, 0.5, 0.5, 3.5, 1.5);
    p.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(p.si));
    auto planner = te::PlannerRegistry::instance().allocate("NIACO", p.si);
    planner->setProblemDefinition(p.pdef);
    EXPECT_NO_THROW(planner->setup());
    EXPECT_FALSE(planner->isSetup());
    EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::CRASH);
    const auto *reason = dynamic_cast<const te::StatusReason *>(planner.get());
    ASSERT_NE(reason, nullptr);
    EXPECT_NE(reason->statusReason().find("no lattice view"), std::string::npos) << reason->statusReason();
}
