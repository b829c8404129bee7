// Every kind of planner failure, through the real binary: planners that used to abort the process
// (KPIECE1 and friends: no usable projection) or throw out of solve() (LazyPRM) end with exit 0
// or 1 and a status that names what happened; a Benchmark with LazyPRM records its runs and goes
// on; an unreachable goal says so; a setting for a planner not in use is refused.
#include "tests/support/CliRunner.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using terraplan::test::CliResult;
using terraplan::test::runCli;
using terraplan::test::tempDir;

namespace
{
    /** A map in the paper's colours from ASCII art: '#' black (blocked), '.' green (1), '5'
        white (100). */
    std::string artPng(const std::string &name, const std::vector<std::string> &rows)
    {
        std::vector<std::uint8_t> px;
        for (const auto &row : rows)
            for (char c : row)
            {
                const std::array<std::uint8_t, 3> rgb = c == '#'
                                                            ? std::array<std::uint8_t, 3>{{0, 0, 0}}
                                                            : (c == '5' ? std::array<std::uint8_t, 3>{{255, 255, 255}}
                                                                        : std::array<std::uint8_t, 3>{{0, 255, 0}});
                px.insert(px.end(), rgb.begin(), rgb.end());
            }
        return terraplan::test::writeImage(name, static_cast<int>(rows.front().size()), static_cast<int>(rows.size()),
                                           3, px);
    }

    /** 40 x 12, two walls with gaps: LazyPRM's first lazy path crosses a wall, and OMPL 1.5.2's
        LazyPRM throws "Could not find solution path" once edge checks have cut it. */
    const std::string &wallsPng()
    {
        static const std::string path = artPng("walls.png", terraplan::test::twoWallsArt());
        return path;
    }

    /** 12 x 4 with a wall across: the right half cannot be reached from the left. */
    const std::string &walledOffPng()
    {
        static const std::string path =
            artPng("walled-off.png", {"......#.....", "......#.....", "......#.....", "......#....."});
        return path;
    }

    CliResult run(const std::vector<std::string> &args)
    {
        return runCli(TERRAPLAN_BINARY, args);
    }

    using terraplan::test::describe;

    /** The rest of the line after "status" in the text report ("" if none). */
    std::string statusOf(const std::string &out)
    {
        std::istringstream in(out);
        std::string line;
        while (std::getline(in, line))
            if (line.rfind("status ", 0) == 0)
                return line.substr(line.find_first_not_of(' ', 6));
        return "";
    }

    std::vector<std::string> wallsQuery(const std::string &planner)
    {
        return {"plan",  "--map",  wallsPng(), "--legend", "paper", "--start",   "1,1",  "--goal",
                "38,10", "--time", "0.3",      "--seed",   "1",     "--planner", planner};
    }

    std::string sql(const std::string &db, const std::string &query)
    {
        return terraplan::test::sqlite(db, query);
    }
}  // namespace

TEST(PlannersCli, ProjectionPlannersRunInsteadOfAborting)
{
    // Before: Eigen's "DenseBase::resize() does not actually allow one to resize" assertion,
    // exit 134, from OMPL 1.5.2's identity projection.
    for (const std::string planner : {"KPIECE1", "BKPIECE1", "LBKPIECE1", "SBL"})
    {
        const auto r = run(wallsQuery(planner));
        EXPECT_TRUE(r.code == 0 || r.code == 1) << planner << ": " << describe(r);
        EXPECT_EQ(r.err.find("Assertion"), std::string::npos) << planner << ": " << r.err;
        const std::string status = statusOf(r.out);
        EXPECT_FALSE(status.empty()) << planner << ": " << describe(r);
        EXPECT_EQ(r.code == 0, status == "Exact solution") << planner << ": " << describe(r);
    }
}

TEST(PlannersCli, AThrowingPlannerIsACrashStatus)
{
    // Before: "terraplan: error: LazyPRM: Could not find solution path", exit 2 (bad input).
    for (const std::string planner : {"LazyPRM", "LazyPRMstar"})
    {
        const auto r = run(wallsQuery(planner));
        EXPECT_TRUE(r.code == 0 || r.code == 1) << planner << ": " << describe(r);
        const std::string status = statusOf(r.out);
        if (r.code == 0)
        {
            EXPECT_EQ(status, "Exact solution") << describe(r);
        }
        else if (status.rfind("Crashed", 0) == 0)
        {
            EXPECT_EQ(status, "Crashed: Could not find solution path") << describe(r);
            EXPECT_NE(r.err.find("Could not find solution path"), std::string::npos) << r.err;  // OMPL_ERROR
        }
        EXPECT_EQ(status.find("Unknown status"), std::string::npos) << describe(r);
        const auto j = run(
            [&]
            {
                auto a = wallsQuery(planner);
                a.push_back("--json");
                return a;
            }());
        EXPECT_TRUE(j.code == 0 || j.code == 1) << planner << ": " << describe(j);
        EXPECT_NE(j.out.find("\"status\": \""), std::string::npos) << j.out;
    }
}

TEST(PlannersCli, UnreachableGoalSaysSo)
{
    // Before: "status Unknown status" (OMPL 1.5.2's name for ABORT).
    for (const std::string planner : {"GridDijkstra", "GridAStar", "NIACO"})
    {
        const std::vector<std::string> query = {"plan", "--map",  walledOffPng(), "--legend",  "paper", "--start",
                                                "1,1",  "--goal", "10,2",         "--planner", planner};
        const auto r = run(query);
        EXPECT_EQ(r.code, 1) << describe(r);
        EXPECT_EQ(statusOf(r.out), "Aborted: goal unreachable") << describe(r);
        auto json = query;
        json.push_back("--json");
        const auto j = run(json);
        EXPECT_EQ(j.code, 1) << describe(j);
        EXPECT_NE(j.out.find("\"status\": \"Aborted: goal unreachable\""), std::string::npos) << describe(j);
    }
}

TEST(PlannersCli, ASettingForAPlannerNotInUseIsRefused)
{
    // Before: silently ignored, exit 0 with GridAStar's defaults.
    for (const std::string setting : {"Foo.range=3", "RRTstar.range=3"})
    {
        const auto r = run({"plan", "--map", wallsPng(), "--legend", "paper", "--start", "1,1", "--goal", "38,10",
                            "--planner", "GridAStar", "--set", setting});
        EXPECT_EQ(r.code, 2) << describe(r);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err.rfind("terraplan: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(setting), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("the planner in use is GridAStar"), std::string::npos) << r.err;
    }
}

TEST(PlannersCli, ConnectivityOnThePaperStepModelIsRefusedBeforeSolving)
{
    // The paper's step model costs 8-connected steps only: a wider lattice is a bad option (one
    // line, exit 2), while the exact cost plans with it.
    for (const std::string planner : {"GridDijkstra", "GridAStar"})
    {
        const std::vector<std::string> common{"plan",
                                              "--map",
                                              wallsPng(),
                                              "--legend",
                                              "paper",
                                              "--start",
                                              "1,1",
                                              "--goal",
                                              "38,10",
                                              "--planner",
                                              planner,
                                              "--set",
                                              planner + ".connectivity=16"};
        auto args = common;
        args.insert(args.end(), {"--cost", "paper"});
        const auto r = run(args);
        EXPECT_EQ(r.code, 2) << describe(r);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err, "terraplan: error: " + planner +
                             ": connectivity 16 is not defined for the paper's step model (it costs 8-connected "
                             "steps only); use connectivity 8, or the exact or slope cost\n")
            << r.err;
        args = common;
        args.insert(args.end(), {"--cost", "exact"});
        const auto ok = run(args);
        EXPECT_EQ(ok.code, 0) << describe(ok);
        EXPECT_NE(ok.out.find("Exact solution"), std::string::npos) << ok.out;
    }
}

TEST(PlannersCli, BenchWithLazyPrmRecordsItsRunsAndGoesOn)
{
    // Before: "terminate called after throwing an instance of 'ompl::Exception'", exit 134, no
    // results.
    const std::string cfg =
        terraplan::test::writeTextFile("lazy.cfg", "[problem]\nmap = " + wallsPng() +
                                                       "\nlegend = paper\n[query.walls]\nstart = 1,1\ngoal = 38,10\n"
                                                       "[benchmark]\ntime_limit = 0.2\nrun_count = 2\nseed = 5\n"
                                                       "[planner.LazyPRM]\n[planner.GridAStar]\n");
    const std::string out = tempDir() + "/bench_lazy";
    fs::remove_all(out);
    const auto r = run({"bench", cfg, "--output", out});
    ASSERT_EQ(r.code, 0) << describe(r);
    const std::string db = out + "/benchmark.db";
    ASSERT_TRUE(fs::exists(db));
    const std::string runs =
        "FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id WHERE "
        "plannerConfigs.name = ";
    EXPECT_EQ(sql(db, "SELECT count(*) " + runs + "'geometric_LazyPRM'"), "2");
    // Each LazyPRM run crashed (7) or solved (6); the planner after it ran as usual.
    EXPECT_EQ(sql(db, "SELECT count(*) " + runs + "'geometric_LazyPRM' AND status NOT IN (6, 7)"), "0");
    EXPECT_EQ(sql(db, "SELECT count(*) " + runs + "'geometric_GridAStar' AND status = 6"), "2");
    // The status names of the log: ABORT is "Aborted", not a second "Unknown status".
    EXPECT_NE(terraplan::test::readFile(out + "/logs/walls.log").find("|Crash|Aborted\n"), std::string::npos);
}

TEST(PlannersCli, BenchSettingForAnotherPlannerIsRefused)
{
    const std::string cfg = terraplan::test::writeTextFile(
        "other.cfg", "[problem]\nmap = " + wallsPng() +
                         "\nlegend = paper\n[query.walls]\nstart = 1,1\ngoal = 38,10\n"
                         "[benchmark]\ntime_limit = 0.2\nrun_count = 1\n[planner.GridAStar]\nRRTstar.range = 3\n");
    const std::string out = tempDir() + "/bench_other";
    fs::remove_all(out);
    const auto r = run({"bench", cfg, "--output", out});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_NE(r.err.find("planner.GridAStar"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("RRTstar.range=3"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
}
