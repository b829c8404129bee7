// Scale-out, run as a user runs it: `bench --shard auto` takes its shard from the Slurm array
// task's environment (set here by hand, as Slurm sets it), and `terraplan merge` turns the
// results folders of an experiment's shards into one results folder equal to one whole run
// (planners and run counts in the database), refusing what is not one complete experiment.
#include "tests/support/CliRunner.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using terraplan::test::CliResult;
using terraplan::test::readFile;
using terraplan::test::runCli;
using terraplan::test::runsPerPlanner;
using terraplan::test::tempDir;

namespace
{
    /** 24 x 16, paper colours: white (100) ground, a green (1) road on row 3 and column 20. */
    const std::string &shardMap()
    {
        static const std::string path = []
        {
            std::vector<std::uint8_t> px;
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 24; ++x)
                {
                    const bool road = y == 3 || x == 20;
                    px.insert(px.end(), {static_cast<std::uint8_t>(road ? 0 : 255), 255,
                                         static_cast<std::uint8_t>(road ? 0 : 255)});
                }
            return terraplan::test::writeImage("shards.png", 24, 16, 3, px);
        }();
        return path;
    }

    /** Two queries, the grid planners (quick) and RRTConnect, \e runs runs. */
    std::string config(const std::string &name, unsigned runs, const std::string &extraPlanner = "")
    {
        return terraplan::test::writeTextFile(
            name, "[problem]\nmap = " + shardMap() +
                      "\nlegend = paper\n[query.east]\nstart = 1,3\ngoal = 20,14\n[query.north]\nstart = 2,12\n"
                      "goal = 22,1\n[benchmark]\ntime_limit = 0.2\nrun_count = " +
                      std::to_string(runs) +
                      "\nseed = 5\n[planner.GridDijkstra]\n[planner.GridAStar]\n[planner.RRTConnect]\n" + extraPlanner);
    }

    CliResult cli(const std::vector<std::string> &args)
    {
        return runCli(TERRAPLAN_BINARY, args);
    }

    /** `terraplan ARGS` with exactly the Slurm array variables \e vars ("NAME=value") set. */
    CliResult inArrayTask(const std::vector<std::string> &vars, const std::vector<std::string> &args)
    {
        std::vector<std::string> all{"-u", "SLURM_JOB_ID"};
        for (const char *v : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_MAX",
                              "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_STEP"})
            all.insert(all.end(), {"-u", v});
        all.insert(all.end(), vars.begin(), vars.end());
        all.push_back(TERRAPLAN_BINARY);
        all.insert(all.end(), args.begin(), args.end());
        return runCli("env", all);
    }

    std::size_t lines(const std::string &s)
    {
        return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
    }
}  // namespace

TEST(ShardAuto, OutsideAnArrayJobIsOneClearLine)
{
    const std::string cfg = config("auto_outside.cfg", 2), out = tempDir() + "/auto_outside";
    auto r = inArrayTask({}, {"bench", cfg, "--shard", "auto", "--output", out});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("error: --shard auto takes the shard from a Slurm array job, but SLURM_ARRAY_TASK_ID is not "
                         "set (not in a Slurm job)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    // In a Slurm job that is no array job, it says so.
    r = inArrayTask({"SLURM_JOB_ID=77"}, {"bench", cfg, "--shard", "auto", "--output", out});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("Slurm job 77 is not an array job"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST(ShardAuto, RefusesWhatIsNoShardOfAnArray)
{
    const std::string cfg = config("auto_bad.cfg", 2), out = tempDir() + "/auto_bad";
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        // a list (--array=1,3,8): Slurm gives step 1 and MAX 8 for 3 tasks
        {{"SLURM_ARRAY_TASK_ID=3", "SLURM_ARRAY_TASK_MIN=1", "SLURM_ARRAY_TASK_MAX=8", "SLURM_ARRAY_TASK_COUNT=3",
          "SLURM_ARRAY_TASK_STEP=1"},
         "the array's task ids are not evenly spaced"},
        {{"SLURM_ARRAY_TASK_ID=6", "SLURM_ARRAY_TASK_MIN=5", "SLURM_ARRAY_TASK_MAX=9", "SLURM_ARRAY_TASK_COUNT=3",
          "SLURM_ARRAY_TASK_STEP=2"},
         "SLURM_ARRAY_TASK_ID 6 is not one of the array's ids"},
        {{"SLURM_ARRAY_TASK_ID=4", "SLURM_ARRAY_TASK_MIN=5", "SLURM_ARRAY_TASK_MAX=6", "SLURM_ARRAY_TASK_COUNT=2"},
         "SLURM_ARRAY_TASK_ID 4 lies outside the array's ids"},
        {{"SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_TASK_MIN=1", "SLURM_ARRAY_TASK_MAX=2"},
         "SLURM_ARRAY_TASK_COUNT is not set although SLURM_ARRAY_TASK_ID is"},
        {{"SLURM_ARRAY_TASK_ID=-1", "SLURM_ARRAY_TASK_MIN=1", "SLURM_ARRAY_TASK_MAX=2", "SLURM_ARRAY_TASK_COUNT=2"},
         "SLURM_ARRAY_TASK_ID must be a whole number from 0 to 4294967293, got '-1'"},
        {{"SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_TASK_MIN=1", "SLURM_ARRAY_TASK_MAX=1", "SLURM_ARRAY_TASK_COUNT=0"},
         "SLURM_ARRAY_TASK_COUNT must be a whole number from 1"},
        {{"SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_TASK_MIN=1", "SLURM_ARRAY_TASK_MAX=3", "SLURM_ARRAY_TASK_COUNT=2",
          "SLURM_ARRAY_TASK_STEP=0"},
         "SLURM_ARRAY_TASK_STEP must be a whole number from 1"},
    };
    for (const auto &[vars, message] : cases)
    {
        const auto r = inArrayTask(vars, {"bench", cfg, "--shard", "auto", "--output", out});
        EXPECT_EQ(r.code, 2) << message;
        EXPECT_NE(r.err.find("terraplan: error: --shard auto: " + message), std::string::npos) << r.err;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
    }
    EXPECT_FALSE(fs::exists(out));
}

TEST(ShardAuto, TheShardIsTheTasksPlaceInTheArray)
{
    const std::string cfg = config("auto_place.cfg", 4);
    struct Case
    {
        std::vector<std::string> vars;
        std::string shard;  // in the logs' names
    };
    const std::vector<Case> cases = {
        // --array=5-6, task 6: shard 2 of 2
        {{"SLURM_ARRAY_TASK_ID=6", "SLURM_ARRAY_TASK_MIN=5", "SLURM_ARRAY_TASK_MAX=6", "SLURM_ARRAY_TASK_COUNT=2"},
         "shard-2-of-2"},
        // --array=1-7:2, task 5: shard 3 of 4
        {{"SLURM_ARRAY_TASK_ID=5", "SLURM_ARRAY_TASK_MIN=1", "SLURM_ARRAY_TASK_MAX=7", "SLURM_ARRAY_TASK_COUNT=4",
          "SLURM_ARRAY_TASK_STEP=2"},
         "shard-3-of-4"},
        // --array=0-1, task 0: shard 1 of 2
        {{"SLURM_ARRAY_TASK_ID=0", "SLURM_ARRAY_TASK_MIN=0", "SLURM_ARRAY_TASK_MAX=1", "SLURM_ARRAY_TASK_COUNT=2",
          "SLURM_ARRAY_TASK_STEP=1"},
         "shard-1-of-2"},
    };
    int k = 0;
    for (const auto &c : cases)
    {
        const std::string out = tempDir() + "/auto_place" + std::to_string(++k);
        const auto r = inArrayTask(c.vars, {"bench", cfg, "--shard", "auto", "--output", out});
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_TRUE(fs::exists(out + "/logs/east." + c.shard + ".log")) << c.shard << "\n" << r.err;
        EXPECT_TRUE(fs::exists(out + "/logs/north." + c.shard + ".log")) << c.shard;
        EXPECT_NE(r.err.find("runs " + c.shard.substr(6, 1) + "/"), std::string::npos) << r.err;
    }
}

TEST(Merge, ShardFoldersMergeIntoOneRunsResults)
{
    const std::string cfg = config("merge_ok.cfg", 3), base = tempDir() + "/merge_ok";
    const std::string whole = base + "/whole", merged = base + "/merged";
    ASSERT_EQ(cli({"bench", cfg, "--output", whole}).code, 0);
    for (const char *shard : {"1", "2"})
    {
        const auto r = cli({"bench", cfg, "--shard", std::string(shard) + "/2", "--output", base + "/task-" + shard});
        ASSERT_EQ(r.code, 0) << r.err;
    }
    const auto r = cli({"merge", "--output", merged, base + "/task-2", base + "/task-1"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("merged 2 shards of " + cfg + " from 2 folders into " + merged + "/"), std::string::npos)
        << r.out;
    for (const char *f : {"logs/east.shard-1-of-2.log", "logs/east.shard-2-of-2.log", "logs/north.shard-1-of-2.log",
                          "logs/north.shard-2-of-2.log", "east.shard-1-of-2.png", "north.shard-2-of-2.png",
                          "benchmark.db", "plots.pdf", "table.csv", "summary.png", ".terraplan-bench"})
        EXPECT_TRUE(fs::exists(merged + "/" + f)) << f;
    // The same planners with the same run counts as one whole run: 3 runs each (2 + 1).
    const std::string expected = runsPerPlanner(whole + "/benchmark.db");
    EXPECT_EQ(lines(expected + "\n"), 6u) << expected;
    EXPECT_NE(expected.find("east|geometric_GridAStar|3"), std::string::npos) << expected;
    EXPECT_EQ(runsPerPlanner(merged + "/benchmark.db"), expected);
    // The table counts all runs too.
    EXPECT_NE(readFile(merged + "/table.csv").find(",3,3,"), std::string::npos) << readFile(merged + "/table.csv");
    // The shards' folders are left as they were.
    EXPECT_TRUE(fs::exists(base + "/task-1/logs/east.shard-1-of-2.log"));
    EXPECT_FALSE(fs::exists(base + "/task-1/logs/east.shard-2-of-2.log"));
    // A merged folder is a results folder of ours: replaced only with --overwrite... or added to,
    // as any folder of the same sharded experiment; a folder of the user's is never touched.
    fs::create_directories(base + "/mine");
    const auto mine = cli({"merge", "--output", base + "/mine", base + "/task-1", base + "/task-2"});
    EXPECT_EQ(mine.code, 2);
    EXPECT_NE(mine.err.find("holds no terraplan results"), std::string::npos) << mine.err;
    EXPECT_TRUE(fs::is_empty(base + "/mine"));
}

TEST(Merge, RefusesWhatIsNotOneCompleteExperiment)
{
    const std::string cfg = config("merge_bad.cfg", 3), base = tempDir() + "/merge_bad";
    auto shard = [&](const std::string &name, const std::string &which, std::vector<std::string> extra = {})
    {
        std::vector<std::string> args{"bench", cfg, "--shard", which, "--output", base + "/" + name};
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = cli(args);
        EXPECT_EQ(r.code, 0) << r.err;
        return base + "/" + name;
    };
    const std::string a = shard("a", "1/2"), b = shard("b", "2/2"), again = shard("again", "1/2");
    const std::string runs = shard("runs", "2/2", {"--runs", "6"}), time = shard("time", "2/2", {"--time", "0.3"});
    const std::string three = shard("three", "2/3");
    const std::string other = terraplan::test::writeTextFile("other.cfg", readFile(cfg) + "\n# changed\n");
    const auto otherShard = cli({"bench", other, "--shard", "2/2", "--output", base + "/other"});
    ASSERT_EQ(otherShard.code, 0) << otherShard.err;
    // An interrupted shard's folder (as bench leaves it: OUT.partial-PID, marked partial).
    const std::string partial = base + "/b.partial-1";
    fs::copy(b, partial, fs::copy_options::recursive);
    std::string marker = readFile(partial + "/.terraplan-bench");
    marker.replace(marker.find("state complete"), 14, "state partial");
    std::ofstream(partial + "/.terraplan-bench") << marker;
    const std::string out = base + "/merged";

    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{a}, "shard 2/2 of " + cfg + " is missing from the folders given"},
        {{a, three}, "are not of one experiment (2 and 3 shards)"},
        {{a, base + "/other"}, "are not of one experiment (configs " + cfg + " and " + other + " differ)"},
        {{a, again, b}, "shard 1/2 of query east is in two folders with different runs"},
        {{a, runs}, "the shards of query east ran different run counts (1/2 2, 2/2 3 runs per planner)"},
        {{a, time}, "ran with a time limit of 0.300000 s, but"},
        {{a, partial},
         "shard folder " + partial +
             " holds no complete results (state partial: the shard was "
             "interrupted; run it again)"},
        {{a, base + "/none"}, "shard folder " + base + "/none does not exist"},
        {{a, tempDir()}, "shard folder " + tempDir() + " holds no terraplan results"},
        {{a, b, "--config", other}, other + " is not the config the shards in " + a + " ran"},
    };
    for (const auto &[folders, message] : cases)
    {
        std::vector<std::string> args{"merge", "--output", out};
        args.insert(args.end(), folders.begin(), folders.end());
        const auto r = cli(args);
        EXPECT_EQ(r.code, 2) << message;
        EXPECT_NE(r.err.find(message), std::string::npos) << message << "\n" << r.err;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_FALSE(fs::exists(out)) << message;
    }
    // The same shard's folder given twice is one shard.
    const auto r = cli({"merge", "--output", out, a, b, a});
    EXPECT_EQ(r.code, 0) << r.err;
}
