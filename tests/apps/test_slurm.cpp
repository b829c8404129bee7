// A real Slurm: tests/slurm/local-slurm.sh starts munged, slurmctld and slurmd (Debian's
// slurm-wlm) on this machine in a temporary folder, the test submits
// scripts/slurm/bench-array.sbatch as a 2-task array over maps/demo.cfg and
// scripts/slurm/bench-merge.sbatch as the job depending on it, as docs/bench.md says, waits for
// them, and compares the merged database with one unsharded run of the same config. Skipped,
// saying why, where Slurm cannot start (no packages, not root, daemons not coming up).
#include "tests/support/CliRunner.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using terraplan::test::CliResult;
using terraplan::test::readFile;
using terraplan::test::runCli;
using terraplan::test::runsPerPlanner;
using terraplan::test::tempDir;

namespace
{
    const std::string SOURCE = TERRAPLAN_SOURCE_DIR;
    const std::string CLUSTER = SOURCE + "/tests/slurm/local-slurm.sh";

    /** The daemons of one folder, stopped when the test ends however it ends. */
    struct LocalSlurm
    {
        std::string dir, conf;
        ~LocalSlurm() { runCli(CLUSTER, {"stop", dir}); }

        /** A Slurm command (sbatch, squeue, scontrol) against this cluster. */
        CliResult run(const std::vector<std::string> &args) const
        {
            std::vector<std::string> all{"SLURM_CONF=" + conf, std::string("TERRAPLAN=") + TERRAPLAN_BINARY};
            all.insert(all.end(), args.begin(), args.end());
            return runCli("env", all);
        }
    };

    std::string trimmed(std::string s)
    {
        while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
            s.pop_back();
        return s.substr(0, s.find(';'));  // sbatch --parsable: "id" or "id;cluster"
    }

    /** Every file in \e dir, for a failure message. */
    std::string contents(const std::string &dir)
    {
        std::string s;
        std::error_code ec;
        for (const auto &e : fs::directory_iterator(dir, ec))
            if (e.is_regular_file() && e.path().extension() == ".out")
                s += "--- " + e.path().string() + "\n" + readFile(e.path().string());
        return s;
    }
}  // namespace

TEST(Slurm, TwoTaskArrayMergesLikeOneUnshardedRun)
{
    LocalSlurm slurm;
    slurm.dir = tempDir() + "/slurm";
    slurm.conf = slurm.dir + "/slurm.conf";
    // Stopped by the guard, or by the script's watcher if this process is killed (a timeout).
    const auto started = runCli(CLUSTER, {"start", slurm.dir, std::to_string(::getpid())});
    if (started.code == 77)
        GTEST_SKIP() << "no Slurm here: " << started.err;
    ASSERT_EQ(started.code, 0) << started.out << started.err;

    // As a user submits it; ids 5-6: the shards are the tasks' places in the array.
    const std::string cfg = SOURCE + "/maps/demo.cfg", base = tempDir() + "/slurm_results", jobs = tempDir();
    const std::vector<std::string> shorter{"--runs", "3", "--time", "0.3"};
    std::vector<std::string> submit{"sbatch", "--parsable", "--chdir", jobs, "--output", jobs + "/task-%A_%a.out",
                                    // one node here: let the tasks share it (the script asks for a node each)
                                    "--exclusive=user", "--array=5-6", SOURCE + "/scripts/slurm/bench-array.sbatch",
                                    cfg, base};
    submit.insert(submit.end(), shorter.begin(), shorter.end());
    const auto array = slurm.run(submit);
    ASSERT_EQ(array.code, 0) << array.err;
    const std::string arrayJob = trimmed(array.out);
    const auto merge =
        slurm.run({"sbatch", "--parsable", "--chdir", jobs, "--output", jobs + "/merge-%j.out",
                   "--dependency=afterok:" + arrayJob, SOURCE + "/scripts/slurm/bench-merge.sbatch", cfg, base});
    ASSERT_EQ(merge.code, 0) << merge.err;
    const std::string mergeJob = trimmed(merge.out);

    // Meanwhile, the same config in one unsharded process.
    std::vector<std::string> whole{"bench", cfg, "--output", tempDir() + "/slurm_whole"};
    whole.insert(whole.end(), shorter.begin(), shorter.end());
    const auto one = runCli(TERRAPLAN_BINARY, whole);
    ASSERT_EQ(one.code, 0) << one.err;

    // Wait (at most 5 minutes) until neither job is queued or running.
    bool done = false;
    for (int i = 0; i < 600 && !done; ++i)
    {
        const auto q = slurm.run({"squeue", "-h", "-o", "%i %T", "-j", arrayJob + "," + mergeJob});
        done = q.code == 0 && trimmed(q.out).empty();
        if (!done)
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    ASSERT_TRUE(done) << "the jobs did not finish within 5 minutes\n" << contents(jobs);
    // Both array tasks and the merge job completed (exit code 0).
    for (const auto &[job, tasks] : {std::make_pair(arrayJob, 2), std::make_pair(mergeJob, 1)})
    {
        const auto show = slurm.run({"scontrol", "-o", "show", "job", job});
        ASSERT_EQ(show.code, 0) << show.err;
        int states = 0;
        for (std::size_t at = show.out.find("JobState="); at != std::string::npos;
             at = show.out.find("JobState=", at + 1), ++states)
            EXPECT_EQ(show.out.compare(at, 18, "JobState=COMPLETED"), 0) << show.out << contents(jobs);
        EXPECT_EQ(states, tasks) << show.out;
    }

    // Each task ran its own shard into its own folder; the merge holds both.
    EXPECT_TRUE(fs::exists(base + "/task-5/logs/across_river.shard-1-of-2.log")) << contents(jobs);
    EXPECT_TRUE(fs::exists(base + "/task-6/logs/across_river.shard-2-of-2.log")) << contents(jobs);
    const std::string merged = base + "/merged";
    for (const char *f : {"logs/across_river.shard-1-of-2.log", "logs/to_the_bridge.shard-2-of-2.log", "benchmark.db",
                          "table.csv", "plots.pdf", "summary.png", "across_river.shard-2-of-2.png"})
        EXPECT_TRUE(fs::exists(merged + "/" + f)) << f << "\n" << contents(jobs);
    ASSERT_TRUE(fs::exists(merged + "/benchmark.db")) << contents(jobs);

    // The same planners and run counts as the unsharded run: 2 queries x 8 planners, 3 runs each.
    const std::string expected = runsPerPlanner(tempDir() + "/slurm_whole/benchmark.db");
    EXPECT_EQ(std::count(expected.begin(), expected.end(), '\n'), 15) << expected;
    EXPECT_NE(expected.find("across_river|geometric_GridAStar|3"), std::string::npos) << expected;
    EXPECT_EQ(runsPerPlanner(merged + "/benchmark.db"), expected);
}
