// `terraplan plan` prints the planner's figures as plannerFigures() reads them: for NIACO its own
// working memory (NIACO::memoryBytes()), not the heap growth during solve() that plan printed
// before, checked against the same NIACO run in this process.

#include "tests/support/PlanningProblem.h"
#include "tests/support/CliRunner.h"
#include "tests/support/TestRasters.h"

#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/ompl_ext/GridPlanner.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/NIACO.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace
{
    /** A 60 x 40 road mask: all road but a wall across the middle with a gap at the bottom. */
    const std::string &maskImage()
    {
        static const std::string path = []
        {
            const int w = 60, h = 40;
            std::vector<std::uint8_t> px(w * h, 255);
            for (int y = 0; y < h - 4; ++y)
                px[y * w + 30] = 0;
            return terraplan::test::writeImage("figures_mask.png", w, h, 1, px);
        }();
        return path;
    }

    /** The number after "key": in a one-line JSON object ("" if absent). */
    std::string jsonField(const std::string &json, const std::string &key)
    {
        const std::string tag = "\"" + key + "\": ";
        const auto at = json.find(tag);
        if (at == std::string::npos)
            return "";
        const auto from = at + tag.size();
        return json.substr(from, json.find_first_of(",}", from) - from);
    }

    /** NIACO's settings in both runs: a fixed seed and iteration count make the run the same. */
    const std::vector<std::string> NIACO_SETTINGS{"seed=7", "iterations=5"};

    /** The query plan runs below (--start 2,2 --goal 57,3), solved in this process by the
        registry's \e type with \e settings; the problem definition is kept alive with it. */
    struct InProcess
    {
        terraplan::test::PlanningProblem problem;
        ompl::base::PlannerPtr planner;
    };

    InProcess solveInProcess(const std::string &type, const std::vector<std::string> &settings)
    {
        auto map = std::make_shared<terraplan::maps::RoadMap>(terraplan::maps::loadMaskMap(maskImage(), 2.0f));
        InProcess run{{map, terraplan::objectives::CostModel::EXACT, 2.5, 2.5, 57.5, 3.5}, nullptr};
        run.planner = terraplan::ompl_ext::PlannerRegistry::instance().allocate(type, run.problem.si);
        terraplan::ompl_ext::applySettings(*run.planner, settings);
        run.planner->setProblemDefinition(run.problem.pdef);
        run.planner->setup();
        run.planner->solve(ompl::base::timedPlannerTerminationCondition(600.0));
        EXPECT_TRUE(run.problem.pdef->hasExactSolution());
        return run;
    }

    /** `terraplan plan` on that query with \e planner and \e settings, --json. */
    terraplan::test::CliResult planCli(const std::string &planner, const std::vector<std::string> &settings)
    {
        std::vector<std::string> args{"plan",   "--mask", maskImage(), "--weight", "2",      "--start", "2,2",
                                      "--goal", "57,3",   "--planner", planner,    "--time", "inf",     "--json"};
        for (const auto &s : settings)
            args.insert(args.end(), {"--set", s});
        return terraplan::test::runCli(TERRAPLAN_BINARY, args);
    }
}  // namespace

TEST(PlanFiguresCli, NiacoReportsItsOwnWorkingMemory)
{
    const auto r = planCli("NIACO", NIACO_SETTINGS);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_EQ(jsonField(r.out, "status"), "\"Exact solution\"") << r.out;
    EXPECT_EQ(jsonField(r.out, "expansions"), "null") << r.out;  // NIACO expands no cells
    const auto run = solveInProcess("NIACO", NIACO_SETTINGS);
    const auto *niaco = terraplan::ompl_ext::plannerAs<terraplan::ompl_ext::NIACO>(*run.planner);
    ASSERT_NE(niaco, nullptr);
    ASSERT_GT(niaco->memoryBytes(), 0u);
    EXPECT_EQ(jsonField(r.out, "memory_bytes"), std::to_string(niaco->memoryBytes())) << r.out;
}

TEST(PlanFiguresCli, GridPlannerReportsItsOwnMemoryAndExpansions)
{
    const auto r = planCli("GridDijkstra", {});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const auto run = solveInProcess("GridDijkstra", {});
    const auto *grid = terraplan::ompl_ext::plannerAs<terraplan::ompl_ext::GridPlanner>(*run.planner);
    ASSERT_NE(grid, nullptr);
    EXPECT_EQ(jsonField(r.out, "memory_bytes"), std::to_string(grid->memoryBytes())) << r.out;
    EXPECT_EQ(jsonField(r.out, "expansions"), std::to_string(grid->expansions())) << r.out;
}
