// GuardedPlanner, which the registry puts round every planner: an exception out of solve() is a
// CRASH status with its message, and otherwise the guard is the planner it guards (name,
// parameters, progress properties, specs, the concrete type through plannerAs).
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include <terraplan/ompl_ext/StatusReason.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/LogCapture.h"
#include "tests/support/TestRasters.h"

#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <gtest/gtest.h>

#include <new>

namespace ob = ompl::base;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;
using terraplan::test::mapFromArt;
using terraplan::test::PlanningProblem;

namespace
{

    /** A planner whose solve() throws what it is told to: the failure the guard exists for. */
    class Thrower : public ob::Planner
    {
    public:
        Thrower(const ob::SpaceInformationPtr &si, int what) : ob::Planner(si, "Thrower"), what_(what) {}
        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &) override
        {
            if (what_ == 0)
                throw std::bad_alloc();
            if (what_ == 1)
                throw ompl::Exception(getName(), "Could not find solution path");
            throw 42;
        }

    private:
        int what_;
    };

    PlanningProblem problem()
    {
        return PlanningProblem(mapFromArt({"........", "........"}), to::CostModel::EXACT, 0.5, 0.5, 7.5, 1.5);
    }
}  // namespace

TEST(GuardedPlanner, ExceptionsBecomeCrashWithTheirMessage)
{
    const auto p = problem();
    const std::vector<std::pair<int, std::string>> cases = {
        {0, "out of memory"}, {1, "Could not find solution path"}, {2, "unknown exception"}};
    for (const auto &c : cases)
    {
        te::GuardedPlanner guard(std::make_shared<Thrower>(p.si, c.first));
        guard.setProblemDefinition(p.pdef);
        terraplan::test::LogCapture capture;
        const auto level = ompl::msg::getLogLevel();  // other tests of this process may have silenced OMPL
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ompl::msg::useOutputHandler(&capture);
        ob::PlannerStatus status;
        EXPECT_NO_THROW(status = guard.solve(1.0));
        ompl::msg::restorePreviousOutputHandler();
        ompl::msg::setLogLevel(level);
        EXPECT_EQ(status, ob::PlannerStatus::CRASH);
        EXPECT_EQ(guard.statusReason(), c.second);
        EXPECT_EQ(te::statusText(guard, status), "Crashed: " + c.second);
        EXPECT_NE(capture.text().find("Thrower: crashed: " + c.second), std::string::npos) << capture.text();
        guard.clear();
        EXPECT_EQ(guard.statusReason(), "");
    }
}

TEST(GuardedPlanner, IsThePlannerItGuards)
{
    const auto p = problem();
    auto rrt = te::PlannerRegistry::instance().allocate("RRTstar", p.si);
    EXPECT_EQ(rrt->getName(), "RRTstar");
    ASSERT_NE(dynamic_cast<te::GuardedPlanner *>(rrt.get()), nullptr);
    const auto *inner = te::plannerAs<ompl::geometric::RRTstar>(*rrt);
    ASSERT_NE(inner, nullptr);
    // Parameters: the inner planner's, set through the guard's ParamSet.
    std::vector<std::string> names, innerNames;
    rrt->params().getParamNames(names);
    inner->params().getParamNames(innerNames);
    EXPECT_EQ(names, innerNames);
    EXPECT_EQ(te::applySettings(*rrt, {"RRTstar.range=3.5", "goal_bias=0.25"}), 2u);
    EXPECT_EQ(inner->getRange(), 3.5);
    EXPECT_EQ(inner->getGoalBias(), 0.25);
    // Progress properties and specs.
    EXPECT_EQ(rrt->getPlannerProgressProperties().size(), inner->getPlannerProgressProperties().size());
    EXPECT_TRUE(rrt->getPlannerProgressProperties().count("best cost REAL"));
    EXPECT_EQ(rrt->getSpecs().optimizingPaths, inner->getSpecs().optimizingPaths);
    EXPECT_EQ(rrt->getSpecs().approximateSolutions, inner->getSpecs().approximateSolutions);
    // A renamed guard (bench configs name planners) names the inner planner from setup() on.
    rrt->setName("RRTstar_fine");
    rrt->setProblemDefinition(p.pdef);
    rrt->setup();
    EXPECT_EQ(inner->getName(), "RRTstar_fine");
    EXPECT_TRUE(rrt->isSetup());
    EXPECT_EQ(rrt->solve(0.05), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(p.si);
    rrt->getPlannerData(data);
    EXPECT_GT(data.numVertices(), 2u);

    // Our planners: the concrete type and its figures through the guard.
    auto astar = te::PlannerRegistry::instance().allocate("GridAStar", p.si);
    EXPECT_EQ(dynamic_cast<te::GridPlanner *>(astar.get()), nullptr);
    const auto *grid = te::plannerAs<te::GridPlanner>(*astar);
    ASSERT_NE(grid, nullptr);
    const auto q = problem();
    astar->setProblemDefinition(q.pdef);
    EXPECT_EQ(astar->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(grid->expansions(), 0u);
    EXPECT_EQ(te::statusText(*astar, ob::PlannerStatus::EXACT_SOLUTION), "Exact solution");
}

TEST(GuardedPlanner, ABenchmarkRecordsACrashedRunAndGoesOn)
{
    const auto p = problem();
    ompl::geometric::SimpleSetup ss(p.si);
    ob::ScopedState<> start(p.si), goal(p.si);
    start[0] = 0.5;
    start[1] = 0.5;
    goal[0] = 7.5;
    goal[1] = 1.5;
    ss.setStartAndGoalStates(start, goal);
    ss.setOptimizationObjective(p.opt);
    ompl::tools::Benchmark bench(ss, "guarded");
    bench.addPlanner(std::make_shared<te::GuardedPlanner>(std::make_shared<Thrower>(p.si, 1)));
    bench.addPlanner(te::PlannerRegistry::instance().allocate("GridAStar", p.si));
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    bench.benchmark(ompl::tools::Benchmark::Request(1.0, 1024.0, 2, 0.05, false, false, false));
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto &data = bench.getRecordedExperimentData();
    ASSERT_EQ(data.planners.size(), 2u);
    ASSERT_EQ(data.planners[0].runs.size(), 2u);
    for (const auto &run : data.planners[0].runs)
        EXPECT_EQ(run.at("status ENUM"), std::to_string(int(ob::PlannerStatus::CRASH)));
    ASSERT_EQ(data.planners[1].runs.size(), 2u);
    for (const auto &run : data.planners[1].runs)
        EXPECT_EQ(run.at("status ENUM"), std::to_string(int(ob::PlannerStatus::EXACT_SOLUTION)));
}

TEST(GuardedPlanner, SettingsForAnotherPlannerAreRefused)
{
    const auto p = problem();
    auto astar = te::PlannerRegistry::instance().allocate("GridAStar", p.si);
    for (const std::string s : {"RRTstar.range=3", "Foo.range=3"})
    {
        try
        {
            te::applySettings(*astar, {s});
            ADD_FAILURE() << s << " accepted";
        }
        catch (const te::RegistryError &e)
        {
            const std::string m = e.what();
            EXPECT_NE(m.find(s.substr(0, s.find('.'))), std::string::npos) << m;
            EXPECT_NE(m.find("GridAStar"), std::string::npos) << m;  // the planner in use
        }
    }
    // Its own prefix, or none, is applied.
    EXPECT_EQ(te::applySettings(*astar, {"GridAStar.heuristic_weight=2", "check_interval=7"}), 2u);
    EXPECT_EQ(te::plannerAs<te::GridPlanner>(*astar)->getCheckInterval(), 7u);
}
