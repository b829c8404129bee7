// Reproducible runs and cost-safe simplification, run as a user runs them: `plan --iterations`,
// `plan --simplify` and the bench keys `iterations` and `simplify`, on the bundled demo map.
// Reproducibility is checked while another process keeps a core busy (a load that made RRT*
// runs ended by time differ); nothing here asserts a duration.
#include "tests/support/CliRunner.h"
#include "tests/support/JsonReader.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <vector>

extern char **environ;

namespace fs = std::filesystem;
using terraplan::test::CliResult;
using terraplan::test::parseJsonObject;
using terraplan::test::readFile;
using terraplan::test::runCli;
using terraplan::test::tempDir;

namespace
{
    const std::string DEMO_MAP = std::string(TERRAPLAN_SOURCE_DIR) + "/maps/data/demo_roads.png";
    const std::string DEMO_LEGEND = std::string(TERRAPLAN_SOURCE_DIR) + "/maps/data/demo_roads.legend";

    /** A busy loop in a child shell for the lifetime of the object: one core kept busy. */
    class CpuHog
    {
    public:
        CpuHog()
        {
            const char *argv[] = {"sh", "-c", "while :; do :; done", nullptr};
            if (posix_spawn(&pid_, "/bin/sh", nullptr, nullptr, const_cast<char *const *>(argv), environ) != 0)
                pid_ = 0;
            EXPECT_NE(pid_, 0) << "could not start the busy loop";
        }
        ~CpuHog()
        {
            if (pid_ > 0)
            {
                kill(pid_, SIGKILL);
                int status = 0;
                waitpid(pid_, &status, 0);
            }
        }
        CpuHog(const CpuHog &) = delete;
        CpuHog &operator=(const CpuHog &) = delete;

    private:
        pid_t pid_{0};
    };

    CliResult runTerraplan(const std::vector<std::string> &args)
    {
        return runCli(TERRAPLAN_BINARY, args);
    }

    /** `plan` on the demo map from \e start to \e goal with \e extra options. */
    CliResult planDemo(const std::string &start, const std::string &goal, const std::vector<std::string> &extra)
    {
        std::vector<std::string> args{"plan",    "--map", DEMO_MAP, "--legend", DEMO_LEGEND,
                                      "--start", start,   "--goal", goal};
        args.insert(args.end(), extra.begin(), extra.end());
        return runTerraplan(args);
    }

    using terraplan::test::describe;

    /** A bench config on the demo map: across_river and to_the_bridge, GridAStar and RRT*
        (range 20, as maps/demo.cfg), with \e benchmark keys added to [benchmark]. */
    std::string demoConfig(const std::string &name, const std::string &benchmark)
    {
        return terraplan::test::writeTextFile(name, "[problem]\nmap = " + DEMO_MAP + "\nlegend = " + DEMO_LEGEND +
                                                        "\n[query.across_river]\nstart = 8,30\ngoal = 190,30\n"
                                                        "[query.to_the_bridge]\nstart = 20,10\ngoal = 150,118\n"
                                                        "[benchmark]\nseed = 5\n" +
                                                        benchmark +
                                                        "\n[planner.GridAStar]\n[planner.RRTstar]\nrange = 20\n");
    }

    std::string sql(const std::string &db, const std::string &query)
    {
        return terraplan::test::sqlite(db, query);
    }

    const char *const RUNS_BY_PLANNER = " FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id ";
}  // namespace

// ---------------------------------------------------------------------------------------------
// plan --iterations

// RRT* is anytime: ended by --time, how far it refines (and the path it prints) depends on how
// busy the machine is, even with a fixed seed (with --seed 1 --time 0.5 and one core kept busy,
// 6 of 8 runs gave another path). Ended by --iterations, the seed alone decides the path.
TEST(ReproducibleCli, SamplingPlannerRRTstarIsReproducibleWithASeed)
{
    const std::string dir = tempDir() + "/rrtstar_iterations";
    fs::create_directories(dir);
    const CpuHog hog;
    std::vector<std::string> paths;
    for (const char *run : {"a", "b"})
    {
        const std::string csv = dir + "/" + run + ".csv";
        const auto r = planDemo("20,10", "150,118",
                                {"--planner", "RRTstar", "--set", "RRTstar.range=20", "--seed", "7", "--iterations",
                                 "2000", "--path", csv, "--json"});
        ASSERT_EQ(r.code, 0) << describe(r);
        EXPECT_EQ(r.err, "") << "no warning: the time limit played no part";
        EXPECT_EQ(parseJsonObject(r.out)["status"], "Exact solution");
        paths.push_back(readFile(csv));
    }
    ASSERT_FALSE(paths[0].empty());
    EXPECT_EQ(paths[0], paths[1]) << "RRTstar with --seed 7 --iterations 2000 gave two different paths";
    // The seed is used: another seed gives another path.
    const std::string other = dir + "/c.csv";
    const auto c = planDemo(
        "20,10", "150,118",
        {"--planner", "RRTstar", "--set", "RRTstar.range=20", "--seed", "11", "--iterations", "2000", "--path", other});
    ASSERT_EQ(c.code, 0) << describe(c);
    EXPECT_NE(readFile(other), paths[0]);
}

// A grid planner checks its condition once per check_interval expansions: that is its iteration.
TEST(ReproducibleCli, IterationsBoundTheGridPlanners)
{
    for (const char *planner : {"GridDijkstra", "GridAStar"})
    {
        const std::string interval = std::string("--set=") + planner + ".check_interval=64";
        const auto whole = planDemo("8,30", "190,30", {"--planner", planner, interval, "--json"});
        ASSERT_EQ(whole.code, 0) << describe(whole);
        EXPECT_GT(std::stod(parseJsonObject(whole.out)["expansions"]), 3 * 64.0) << whole.out;

        const auto cut = planDemo("8,30", "190,30", {"--planner", planner, interval, "--iterations", "2", "--json"});
        EXPECT_EQ(cut.code, 1) << describe(cut);
        auto f = parseJsonObject(cut.out);
        EXPECT_EQ(f["status"], "Timeout") << cut.out;
        EXPECT_LE(std::stod(f["expansions"]), 3 * 64.0) << cut.out;
    }
}

// NIACO polls its condition every 256 ant steps: one iteration ends it before the first ant is
// home; enough iterations let its colony finish.
TEST(ReproducibleCli, IterationsBoundNIACO)
{
    const auto cut = planDemo("8,30", "190,30", {"--planner", "NIACO", "--iterations", "1", "--json"});
    EXPECT_EQ(cut.code, 1) << describe(cut);
    EXPECT_NE(parseJsonObject(cut.out)["status"], "Exact solution") << cut.out;
    const auto whole = planDemo("8,30", "190,30", {"--planner", "NIACO", "--iterations", "1000000", "--json"});
    EXPECT_EQ(whole.code, 0) << describe(whole);
}

TEST(ReproducibleCli, ATimeLimitThatEndsTheSearchFirstIsReported)
{
    const auto r = planDemo("20,10", "150,118",
                            {"--planner", "RRTstar", "--seed", "7", "--iterations", "4000000000", "--time", "0.05"});
    EXPECT_NE(r.err.find("terraplan: warning: the time limit ended the search before 4000000000 iterations"),
              std::string::npos)
        << describe(r);
}

TEST(ReproducibleCli, BadIterationsAreRefused)
{
    const std::string csv = tempDir() + "/bad_iterations.csv";
    for (const char *bad : {"0", "-1", "abc", "1.5", "1e3", "4294967296", ""})
    {
        const auto r = planDemo("8,30", "190,30", {"--iterations", bad, "--path", csv});
        EXPECT_EQ(r.code, 2) << bad << ": " << describe(r);
        EXPECT_EQ(r.err, "terraplan: error: --iterations must be a whole number from 1 to 4294967295, got '" +
                             std::string(bad) + "'\n");
        EXPECT_FALSE(fs::exists(csv)) << bad;
    }
}

// ---------------------------------------------------------------------------------------------
// plan --simplify

TEST(ReproducibleCli, PlanSimplifyNeverRaisesTheCost)
{
    for (const char *planner : {"GridAStar", "RRTstar"})
        for (const auto &q : std::vector<std::pair<std::string, std::string>>{{"8,30", "190,30"}, {"20,10", "150,118"}})
        {
            std::vector<std::string> args{"--planner",    planner, "--seed",     "1",
                                          "--iterations", "5000",  "--simplify", "--json"};
            if (std::string(planner) == "RRTstar")
                args.push_back("--set=RRTstar.range=20");
            const auto r = planDemo(q.first, q.second, args);
            ASSERT_EQ(r.code, 0) << describe(r);
            const auto f = parseJsonObject(r.out);
            ASSERT_TRUE(f.count("unsimplified_cost")) << r.out;
            EXPECT_LE(std::stod(f.at("cost")), std::stod(f.at("unsimplified_cost"))) << planner << " " << r.out;
        }
}

// ---------------------------------------------------------------------------------------------
// bench: iterations and simplify

TEST(ReproducibleCli, BenchWithIterationsGivesTheSameCostsPerSeed)
{
    const std::string cfg = demoConfig("iterations.cfg", "time_limit = inf\nrun_count = 2\niterations = 3000");
    std::vector<std::string> costs;
    const CpuHog hog;
    for (const char *out : {"/bench_iterations_a", "/bench_iterations_b"})
    {
        const auto r = runTerraplan({"bench", cfg, "--output", tempDir() + out});
        ASSERT_EQ(r.code, 0) << describe(r);
        const std::string db = tempDir() + out + "/benchmark.db";
        // Every RRT* run ended on its iteration budget.
        EXPECT_EQ(sql(db, std::string("SELECT count(*)") + RUNS_BY_PLANNER +
                              "WHERE plannerConfigs.name LIKE '%RRTstar' AND runs.iteration_limit_reached = 1"),
                  "4");  // 2 queries x 2 runs
        costs.push_back(sql(db, std::string("SELECT group_concat(ifnull(path_cost, 'none'), ' ') FROM (SELECT "
                                            "runs.path_cost") +
                                    RUNS_BY_PLANNER + "ORDER BY runs.experimentid, plannerConfigs.name, runs.id)"));
    }
    EXPECT_NE(costs[0].find(' '), std::string::npos) << costs[0];
    EXPECT_EQ(costs[0], costs[1]) << "the same seed gave other costs";
}

// With simplification on (the default, as OMPL's Benchmark), each solved run records the
// simplified path's cost, which is never above the planner's.
TEST(ReproducibleCli, BenchSimplifiedCostIsNeverHigher)
{
    const std::string cfg = demoConfig("simplify.cfg", "time_limit = inf\nrun_count = 4\niterations = 5000");
    const std::string out = tempDir() + "/bench_simplify";
    const auto r = runTerraplan({"bench", cfg, "--output", out});
    ASSERT_EQ(r.code, 0) << describe(r);
    const std::string db = out + "/benchmark.db";
    const std::string solved = sql(db, "SELECT count(*) FROM runs WHERE path_cost IS NOT NULL");
    EXPECT_GE(std::stoi(solved), 12) << "of 16 runs";
    EXPECT_EQ(sql(db, "SELECT count(*) FROM runs WHERE simplified_path_cost IS NOT NULL"), solved);
    EXPECT_EQ(sql(db, "SELECT count(*) FROM runs WHERE simplified_solution_length IS NOT NULL"), solved);
    EXPECT_EQ(sql(db, "SELECT count(*) FROM runs WHERE simplified_path_cost > path_cost"), "0")
        << sql(db, "SELECT group_concat(path_cost || ' -> ' || simplified_path_cost, ', ') FROM runs");
    for (const char *planner : {"GridAStar", "RRTstar"})
        EXPECT_GE(
            std::stoi(sql(db, std::string("SELECT count(*)") + RUNS_BY_PLANNER + "WHERE plannerConfigs.name LIKE '%" +
                                  planner + "' AND simplified_path_cost IS NOT NULL")),
            6)
            << planner;
    // It simplifies: some RRT* path got cheaper.
    EXPECT_NE(sql(db, "SELECT count(*) FROM runs WHERE simplified_path_cost < path_cost"), "0");
}

TEST(ReproducibleCli, BenchSimplifyFalseRecordsNoSimplification)
{
    const std::string cfg = demoConfig("nosimplify.cfg", "time_limit = 1\nrun_count = 1\nsimplify = false");
    const std::string out = tempDir() + "/bench_nosimplify";
    const auto r = runTerraplan({"bench", cfg, "--output", out});
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_EQ(sql(out + "/benchmark.db",
                  "SELECT count(*) FROM pragma_table_info('runs') WHERE name LIKE 'simplif%' OR name LIKE "
                  "'iteration_limit%'"),
              "0");
}

TEST(ReproducibleCli, BenchRejectsBadIterationsAndSimplify)
{
    const std::vector<std::pair<std::string, std::string>> cases{
        {"iterations = 0", "iterations: '0' is not a whole number from 1 to 4294967295"},
        {"iterations = -3", "iterations: '-3' is not a whole number from 1 to 4294967295"},
        {"iterations = many", "iterations: 'many' is not a whole number from 1 to 4294967295"},
        {"simplify = maybe", "simplify: 'maybe' is not true or false"},
        {"isolate = some", "isolate: 'some' is not ompl, all or none"},
        {"isolate = OMPL", "isolate: 'OMPL' is not ompl, all or none"},
        {"isolate =", "isolate: '' is not ompl, all or none"}};
    for (const auto &c : cases)
    {
        const std::string cfg = demoConfig("bad.cfg", c.first);
        const std::string out = tempDir() + "/bench_bad";
        const auto r = runTerraplan({"bench", cfg, "--output", out});
        EXPECT_EQ(r.code, 2) << c.first << ": " << describe(r);
        // "CFG:LINE: [benchmark] KEY: ...": the line of the key in the config.
        const std::string head = "terraplan: error: " + cfg + ":", tail = ": [benchmark] " + c.second + "\n";
        EXPECT_EQ(r.err.rfind(head, 0), 0u) << r.err;
        ASSERT_GE(r.err.size(), tail.size()) << r.err;
        EXPECT_EQ(r.err.substr(r.err.size() - tail.size()), tail) << c.first;
        EXPECT_NE(r.err.find_first_of("0123456789", head.size()), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out)) << c.first;
    }
}
