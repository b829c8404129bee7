// `terraplan bench`, run as a user runs it: logs that OMPL's ompl_benchmark_statistics reads,
// the database's experiments, planners, runs and our columns (queried with sqlite3), shards
// that merge like one run, and bad configs that fail before any run and leave nothing behind.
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
using terraplan::test::shellQuoted;
using terraplan::test::tempDir;

namespace
{
    const std::string &benchMap()
    {
        return terraplan::test::benchRoadsImage();
    }

    std::string config(const std::string &name, const std::string &extra = "", unsigned runs = 2,
                       const std::string &planners =
                           "[planner.GridDijkstra]\n[planner.GridAStar]\n"
                           "[planner.RRTConnect]\n[planner.RRTstar_short]\ntype = RRTstar\n"
                           "range = 4\n")
    {
        return terraplan::test::writeTextFile(name, "[problem]\nmap = " + benchMap() +
                                                        "\nlegend = paper\ncost = paper\n" + extra +
                                                        "\n[query.first]\nstart = 1,4\ngoal = 25,18\n"
                                                        "[query.second]\nstart = 2,15\ngoal = 28,1\n"
                                                        "[benchmark]\ntime_limit = 0.2\nrun_count = " +
                                                        std::to_string(runs) + "\nseed = 3\n" + planners);
    }

    std::string sql(const std::string &db, const std::string &query)
    {
        return terraplan::test::sqlite(db, query);
    }

    CliResult bench(const std::vector<std::string> &args)
    {
        std::vector<std::string> all{"bench"};
        all.insert(all.end(), args.begin(), args.end());
        return runCli(TERRAPLAN_BINARY, all);
    }
}  // namespace

TEST(BenchCli, LogsParseAndTheDatabaseHasOurColumns)
{
    const std::string out = tempDir() + "/bench_main";
    const auto r = bench({config("main.cfg"), "--output", out});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    for (const char *f : {"logs/first.log", "logs/second.log", "benchmark.db", "plots.pdf", "table.csv", "first.png",
                          "second.png", "summary.png"})
        EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
    EXPECT_NE(readFile(out + "/logs/first.log").find("OMPL version 1.5.2\n"), std::string::npos);
    EXPECT_NE(r.err.find("runs 16/16"), std::string::npos) << r.err;  // progress line

    // The logs parse with Debian's ompl_benchmark_statistics into a fresh database.
    const std::string db = tempDir() + "/bench_main_check.db";
    fs::remove(db);
    const auto stats =
        runCli("sh", {"-c", "/usr/bin/ompl_benchmark_statistics " + shellQuoted(out + "/logs/first.log") + " " +
                                shellQuoted(out + "/logs/second.log") + " -d " + shellQuoted(db)});
    ASSERT_EQ(stats.code, 0) << stats.out << stats.err;
    EXPECT_EQ(sql(db, "SELECT group_concat(name, ',') FROM (SELECT name FROM experiments ORDER BY name)"),
              "first,second");
    EXPECT_EQ(sql(db, "SELECT group_concat(name, ',') FROM (SELECT DISTINCT name FROM plannerConfigs ORDER BY name)"),
              "geometric_GridAStar,geometric_GridDijkstra,geometric_RRTConnect,geometric_RRTstar_short");
    EXPECT_EQ(sql(db, "SELECT count(*) FROM runs"), "16");  // 2 queries x 4 planners x 2 runs
    for (const char *column : {"path_cost", "paper_cost", "planner_memory_bytes", "expansions"})
        EXPECT_EQ(sql(db, std::string("SELECT count(*) FROM pragma_table_info('runs') WHERE name = '") + column + "'"),
                  "1")
            << column;
    // Experiment properties: map, query, cost model.
    EXPECT_EQ(sql(db,
                  "SELECT count(*) FROM pragma_table_info('experiments') WHERE name IN ('map', 'query', "
                  "'cost_model')"),
              "3");
    // The grid planners are exact: every run solved, the same paper cost, expansions recorded.
    EXPECT_EQ(sql(db,
                  "SELECT count(DISTINCT runs.paper_cost) FROM runs JOIN plannerConfigs ON "
                  "runs.plannerid = plannerConfigs.id JOIN experiments ON runs.experimentid = experiments.id "
                  "WHERE experiments.name = 'first' AND plannerConfigs.name LIKE '%Grid%'"),
              "1");
    EXPECT_EQ(sql(db, "SELECT count(*) FROM runs WHERE expansions > 0"), "8");
    // The table: one row per query and planner, with the cost ratio to the best.
    const auto table = readFile(out + "/table.csv");
    EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 1 + 8);
    EXPECT_NE(table.find("first,\"1,4\",\"25,18\",GridDijkstra,GridDijkstra,2,2,"), std::string::npos) << table;
}

TEST(BenchCli, TwoShardsMergeLikeOneRun)
{
    const std::string cfg =
        config("shards.cfg", "", 3, "[planner.GridDijkstra]\n[planner.GridAStar]\n[planner.RRTConnect]\n");
    const std::string whole = tempDir() + "/bench_whole", a = tempDir() + "/bench_a", b = tempDir() + "/bench_b";
    ASSERT_EQ(bench({cfg, "--output", whole}).code, 0);
    const auto ra = bench({cfg, "--output", a, "--shard", "1/2"});
    const auto rb = bench({cfg, "--output", b, "--shard", "2/2"});
    ASSERT_EQ(ra.code, 0) << ra.err;
    ASSERT_EQ(rb.code, 0) << rb.err;
    const std::string merged = tempDir() + "/bench_merged.db";
    fs::remove(merged);
    std::string cmd = "/usr/bin/ompl_benchmark_statistics -d " + shellQuoted(merged);
    for (const auto &dir : {a, b})
        for (const auto &e : fs::directory_iterator(dir + "/logs"))
            cmd += " " + shellQuoted(e.path().string());
    ASSERT_EQ(runCli("sh", {"-c", cmd + " -a"}).code, 0);
    const std::string one = whole + "/benchmark.db";
    const std::string perPlanner =
        "SELECT group_concat(n, ',') FROM (SELECT plannerConfigs.name || ':' || count(*) AS n "
        "FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
        "GROUP BY plannerConfigs.name ORDER BY plannerConfigs.name)";
    EXPECT_EQ(sql(merged, perPlanner), sql(one, perPlanner));
    EXPECT_EQ(sql(merged, "SELECT count(*) FROM runs"), "18");  // 2 queries x 3 planners x 3 runs
    EXPECT_TRUE(fs::exists(a + "/logs/first.shard-1-of-2.log"));
}

TEST(BenchCli, BadConfigsFailBeforeAnyRunAndLeaveNothing)
{
    struct Case
    {
        std::string name, text;
        std::vector<std::string> needles;
    };
    const std::string map = benchMap();
    auto body =
        [&](const std::string &problem, const std::string &query, const std::string &bench, const std::string &planners)
    { return "[problem]\n" + problem + "\n[query.q]\n" + query + "\n[benchmark]\n" + bench + "\n" + planners; };
    const std::string okProblem = "map = " + map + "\nlegend = paper";
    const std::string okQuery = "start = 1,4\ngoal = 25,18";
    const std::vector<Case> cases = {
        {"unknown_planner.cfg",
         body(okProblem, okQuery, "", "[planner.RRTstarr]"),
         {"[planner.RRTstarr]", "type", "RRTstarr", "valid planners"}},
        {"unknown_param.cfg",
         body(okProblem, okQuery, "", "[planner.RRTstar]\nrnage = 4"),
         {"[planner.RRTstar]", "rnage"}},
        {"bad_value.cfg",
         body(okProblem, okQuery, "", "[planner.RRTstar]\nrange = fast"),
         {"[planner.RRTstar]", "range"}},
        {"missing_map.cfg",
         body("map = /nonexistent/map.png\nlegend = paper", okQuery, "", "[planner.GridAStar]"),
         {"[problem]", "/nonexistent/map.png"}},
        {"no_map.cfg", body("legend = paper", okQuery, "", "[planner.GridAStar]"), {"[problem]", "map", "missing"}},
        {"outside.cfg",
         body(okProblem, "start = 1,4\ngoal = 99,3", "", "[planner.GridAStar]"),
         {"[query.q]", "goal", "outside"}},
        {"blocked.cfg",
         body(okProblem, "start = 12,15\ngoal = 25,18", "", "[planner.GridAStar]"),
         {"[query.q]", "start", "blocked"}},
        {"malformed.cfg",
         body(okProblem, okQuery, "run_count = ten", "[planner.GridAStar]"),
         {"[benchmark]", "run_count", "ten"}},
        {"bad_point.cfg",
         body(okProblem, "start = 1;4\ngoal = 25,18", "", "[planner.GridAStar]"),
         {"[query.q]", "start"}},
        {"unknown_key.cfg",
         body(okProblem, okQuery, "time_limt = 3", "[planner.GridAStar]"),
         {"[benchmark]", "time_limt"}},
    };
    for (const auto &c : cases)
    {
        const std::string cfg = terraplan::test::writeTextFile(c.name, c.text);
        const std::string outParent = tempDir() + "/bad_" + c.name;
        fs::remove_all(outParent);
        fs::create_directories(outParent);
        const auto r = bench({cfg, "--output", outParent + "/results"});
        EXPECT_EQ(r.code, 2) << c.name << "\n" << r.out << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": " << r.err;
        EXPECT_EQ(r.err.rfind("terraplan: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(cfg), std::string::npos) << c.name << ": " << r.err;
        for (const auto &n : c.needles)
            EXPECT_NE(r.err.find(n), std::string::npos) << c.name << ": '" << n << "' not in " << r.err;
        EXPECT_TRUE(fs::is_empty(outParent)) << c.name << ": something was left in " << outParent;
    }
}

TEST(SynthCli, SameSeedSameBytes)
{
    const std::string a = tempDir() + "/synth_a", b = tempDir() + "/synth_b", c = tempDir() + "/synth_c";
    for (const auto &d : {a, b, c})
        fs::create_directories(d);
    ASSERT_EQ(runCli(TERRAPLAN_BINARY, {"synth", "--seed", "5", "--out", a}).code, 0);
    ASSERT_EQ(runCli(TERRAPLAN_BINARY, {"synth", "--seed", "5", "--out", b}).code, 0);
    ASSERT_EQ(runCli(TERRAPLAN_BINARY, {"synth", "--seed", "6", "--out", c}).code, 0);
    for (const char *f :
         {"demo_roads.png", "demo_roads.legend", "demo_dem.tif", "demo_terrain_roads.png", "demo_vehicle.tif"})
    {
        const auto x = readFile(a + "/" + f);
        ASSERT_FALSE(x.empty()) << f;
        EXPECT_EQ(x, readFile(b + "/" + f)) << f << " differs for the same seed";
    }
    EXPECT_NE(readFile(a + "/demo_roads.png"), readFile(c + "/demo_roads.png"));
    EXPECT_NE(readFile(a + "/demo_dem.tif"), readFile(c + "/demo_dem.tif"));
    // The bundled maps are what seed 1 makes.
    const std::string d = tempDir() + "/synth_d";
    fs::create_directories(d);
    ASSERT_EQ(runCli(TERRAPLAN_BINARY, {"synth", "--seed", "1", "--out", d}).code, 0);
    for (const char *f :
         {"demo_roads.png", "demo_roads.legend", "demo_dem.tif", "demo_terrain_roads.png", "demo_vehicle.tif"})
        EXPECT_EQ(readFile(d + "/" + f), readFile(std::string(TERRAPLAN_SOURCE_DIR) + "/maps/data/" + f)) << f;
}

TEST(SynthCli, TheDemoConfigsRun)
{
    for (const char *cfg : {"/maps/demo.cfg", "/maps/demo_terrain.cfg", "/maps/demo_vehicle.cfg"})
    {
        const std::string out = tempDir() + "/demo_" + std::to_string(std::hash<std::string>()(cfg));
        const auto r =
            bench({std::string(TERRAPLAN_SOURCE_DIR) + cfg, "--output", out, "--runs", "1", "--time", "0.2"});
        EXPECT_EQ(r.code, 0) << cfg << "\n" << r.out << r.err;
        EXPECT_TRUE(fs::exists(out + "/benchmark.db")) << cfg;
    }
}

// ---------------------------------------------------------------------------------------------
// Nothing of the user's is lost: the results folder

namespace
{
    /** A folder with a file of the user's in it, made fresh. */
    std::string userFolder(const std::string &name)
    {
        const std::string dir = tempDir() + "/" + name;
        fs::remove_all(dir);
        fs::create_directories(dir + "/sub");
        std::ofstream(dir + "/mine.txt") << "MINE";
        return dir;
    }

    CliResult benchIn(const std::string &dir, const std::vector<std::string> &args)
    {
        std::string cmd = "cd " + shellQuoted(dir) + " && " + shellQuoted(TERRAPLAN_BINARY) + " bench";
        for (const auto &a : args)
            cmd += " " + shellQuoted(a);
        return runCli("sh", {"-c", cmd});
    }

    using terraplan::test::filesIn;

    /** Shell lines that wait (up to 10 s) until process $p catches SIGINT: a signal sent before
        would meet the shell's SIG_IGN for background jobs. */
    const char *const WAIT_UNTIL_CATCHING =
        "for i in $(seq 1 200); do grep -qE '^SigCgt:[[:space:]]*[0-9a-f]*[2367abef]$' /proc/$p/status && break; "
        "sleep 0.05; done; ";

    const std::string QUICK_PLANNERS = "[planner.GridDijkstra]\n[planner.RRTConnect]\n";
}  // namespace

TEST(BenchCli, TheCurrentFolderItsParentsAndFilesAreNeverReplaced)
{
    const std::string cfg = config("safe.cfg", "", 1, QUICK_PLANNERS);
    const std::string dir = userFolder("bench_user");
    for (const std::string out : {".", "..", "./", "sub/..", "/", "mine.txt", "sub"})
    {
        SCOPED_TRACE(out);
        const auto r = benchIn(dir, {cfg, "--output", out, "--overwrite"});
        EXPECT_EQ(r.code, 2) << r.out << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(r.err.rfind("terraplan: error: results folder ", 0), 0u) << r.err;
    }
    EXPECT_EQ(readFile(dir + "/mine.txt"), "MINE");
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"mine.txt", "sub"}));
    // `output = .` in the config.
    std::string text = readFile(cfg);
    text.replace(text.find("[benchmark]\n"), 12, "[benchmark]\noutput = .\n");
    const std::string cfgDot = terraplan::test::writeTextFile("dot.cfg", text);
    const auto r = benchIn(dir, {cfgDot});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("is the current folder"), std::string::npos) << r.err;
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"mine.txt", "sub"}));
}

TEST(BenchCli, AnExistingResultsFolderIsReplacedOnlyWithOverwriteAndOnlyIfAllOurs)
{
    const std::string cfg = config("again.cfg", "", 1, QUICK_PLANNERS);
    const std::string out = tempDir() + "/bench_again";
    fs::remove_all(out);
    ASSERT_EQ(bench({cfg, "--output", out}).code, 0);
    EXPECT_TRUE(fs::exists(out + "/.terraplan-bench"));
    const std::string firstLog = readFile(out + "/logs/first.log");

    auto r = bench({cfg, "--output", out});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << r.err;
    EXPECT_EQ(readFile(out + "/logs/first.log"), firstLog);

    r = bench({cfg, "--output", out, "--overwrite"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(readFile(out + "/logs/first.log"), firstLog);  // a new run (its start time differs)

    // A file of the user's in the results folder: never removed, not even with --overwrite.
    std::ofstream(out + "/logs/notes.txt") << "MINE";
    r = bench({cfg, "--output", out, "--overwrite"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("logs/notes.txt"), std::string::npos) << r.err;
    EXPECT_EQ(readFile(out + "/logs/notes.txt"), "MINE");

    // A folder terraplan did not write.
    const std::string user = userFolder("bench_not_ours");
    r = bench({cfg, "--output", user, "--overwrite"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("no .terraplan-bench marker"), std::string::npos) << r.err;
    EXPECT_EQ(filesIn(user), (std::vector<std::string>{"mine.txt", "sub"}));
    for (const auto &e : filesIn(tempDir()))
        EXPECT_EQ(e.find("bench_again.running-"), std::string::npos) << e << " left behind";
}

TEST(BenchCli, ASecondRunIntoALockedFolderIsRefused)
{
    const std::string cfg = config("locked.cfg", "", 1, QUICK_PLANNERS);
    const std::string out = tempDir() + "/bench_locked";  // no quote or space in it: used in 'sh -c'
    fs::remove_all(out);
    fs::remove(out + ".held");
    // Another process holds the folder's lock (flock, as terraplan takes it) for two seconds.
    const auto r = runCli("sh", {"-c", "flock " + shellQuoted(out + ".lock") + " sh -c 'touch " + out + ".held" +
                                           "; sleep 3' & while [ ! -e " + shellQuoted(out + ".held") +
                                           " ]; do sleep 0.05; done; " + shellQuoted(TERRAPLAN_BINARY) + " bench " +
                                           shellQuoted(cfg) + " --output " + shellQuoted(out) + "; echo rc=$?; wait"});
    EXPECT_NE(r.out.find("rc=2"), std::string::npos) << r.out << r.err;
    EXPECT_NE(r.err.find("is being written by another terraplan bench"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    // Once the lock is free, the run goes ahead.
    EXPECT_EQ(bench({cfg, "--output", out}).code, 0);
    EXPECT_EQ(sql(out + "/benchmark.db", "SELECT count(*) FROM runs"), "4");
}

TEST(BenchCli, ShardsIntoOneFolderAddTheirLogsOneAfterTheOtherOrSideBySide)
{
    const std::string cfg = config("oneshards.cfg", "", 3, QUICK_PLANNERS);
    const std::string whole = tempDir() + "/bench_one_whole", seq = tempDir() + "/bench_one_seq",
                      par = tempDir() + "/bench_one_par";
    for (const auto &d : {whole, seq, par})
        fs::remove_all(d);
    ASSERT_EQ(bench({cfg, "--output", whole}).code, 0);
    ASSERT_EQ(bench({cfg, "--output", seq, "--shard", "1/2"}).code, 0);
    const auto r2 = bench({cfg, "--output", seq, "--shard", "2/2"});
    ASSERT_EQ(r2.code, 0) << r2.err;
    const auto r = runCli(
        "sh", {"-c", shellQuoted(TERRAPLAN_BINARY) + " bench " + shellQuoted(cfg) + " --output " + shellQuoted(par) +
                         " --shard 1/2 >/dev/null & " + shellQuoted(TERRAPLAN_BINARY) + " bench " + shellQuoted(cfg) +
                         " --output " + shellQuoted(par) + " --shard 2/2 >/dev/null; echo rc=$?; wait $!; echo rc=$?"});
    EXPECT_EQ(r.out, "rc=0\nrc=0\n") << r.err;
    const std::string perPlanner =
        "SELECT group_concat(n, ',') FROM (SELECT plannerConfigs.name || ':' || count(*) AS n "
        "FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
        "GROUP BY plannerConfigs.name ORDER BY plannerConfigs.name)";
    for (const auto &d : {seq, par})
    {
        SCOPED_TRACE(d);
        EXPECT_EQ(sql(d + "/benchmark.db", "SELECT count(*) FROM runs"), "12");  // 2 queries x 2 planners x 3
        EXPECT_EQ(sql(d + "/benchmark.db", perPlanner), sql(whole + "/benchmark.db", perPlanner));
        for (const char *f : {"logs/first.shard-1-of-2.log", "logs/first.shard-2-of-2.log", "first.shard-1-of-2.png",
                              "first.shard-2-of-2.png", "table.csv", "plots.pdf", "summary.png"})
            EXPECT_TRUE(fs::exists(d + "/" + f)) << f;
        // The table counts the runs of both shards.
        EXPECT_NE(readFile(d + "/table.csv").find(",GridDijkstra,GridDijkstra,3,3,"), std::string::npos)
            << readFile(d + "/table.csv");
    }
    // A shard of another experiment, or with another N, does not add to the folder.
    const std::string other = config("othershards.cfg", "", 4, QUICK_PLANNERS);
    EXPECT_EQ(bench({other, "--output", seq, "--shard", "1/2"}).code, 2);
    EXPECT_EQ(bench({cfg, "--output", seq, "--shard", "1/3"}).code, 2);
    EXPECT_EQ(sql(seq + "/benchmark.db", "SELECT count(*) FROM runs"), "12");
}

TEST(BenchCli, AnInterruptedRunKeepsTheFinishedRunsInAPartialFolder)
{
    const std::string cfg = config("interrupt.cfg", "", 20, "[planner.GridDijkstra]\n[planner.RRTstar]\n");
    for (const auto &[signal, code] : {std::make_pair("INT", 130), std::make_pair("TERM", 143)})
    {
        SCOPED_TRACE(signal);
        const std::string out = tempDir() + "/bench_interrupted_" + signal;
        fs::remove_all(out);
        const auto r = runCli("sh", {"-c", shellQuoted(TERRAPLAN_BINARY) + " bench " + shellQuoted(cfg) + " --output " +
                                               shellQuoted(out) + " --time 0.5 & p=$!; " + WAIT_UNTIL_CATCHING +
                                               "sleep 1.5; kill -" + signal + " $p; wait $p; echo rc=$?"});
        EXPECT_NE(r.out.find("rc=" + std::to_string(code)), std::string::npos) << r.out << r.err;
        EXPECT_FALSE(fs::exists(out));
        std::string partial;
        for (const auto &e : fs::directory_iterator(tempDir()))
            if (e.path().filename().string().rfind("bench_interrupted_" + std::string(signal) + ".partial-", 0) == 0)
                partial = e.path().string();
        ASSERT_FALSE(partial.empty()) << r.err;
        EXPECT_NE(r.err.find("interrupted by SIG" + std::string(signal)), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(partial + "/logs/"), std::string::npos) << r.err;
        // The finished runs' log reads with OMPL's tool.
        const std::string db = partial + "/check.db";
        ASSERT_EQ(runCli("sh", {"-c", "ompl_benchmark_statistics " + shellQuoted(partial + "/logs/first.log") + " -d " +
                                          shellQuoted(db)})
                      .code,
                  0);
        EXPECT_GT(std::stoi(sql(db, "SELECT count(*) FROM runs")), 0);
        EXPECT_LT(std::stoi(sql(db, "SELECT count(*) FROM runs")), 40);
    }
}

TEST(BenchCli, AKilledRunsFolderIsReportedAndRemovedOnRequest)
{
    const std::string cfg = config("killed.cfg", "", 20, "[planner.RRTstar]\n");
    const std::string out = tempDir() + "/bench_killed";
    fs::remove_all(out);
    const auto killed =
        runCli("sh", {"-c", shellQuoted(TERRAPLAN_BINARY) + " bench " + shellQuoted(cfg) + " --output " +
                                shellQuoted(out) + " --time 0.5 & p=$!; " + WAIT_UNTIL_CATCHING +
                                // and until its running folder exists (signals are caught before the
                                // config is read: a kill at once could come before the folder is made)
                                "for i in $(seq 1 200); do [ -d " + shellQuoted(out) +
                                ".running-$p ] && break; sleep 0.05; done; kill -KILL $p; wait $p; echo $p"});
    const std::string pid = killed.out.substr(0, killed.out.find('\n'));
    const std::string stale = out + ".running-" + pid;
    ASSERT_TRUE(fs::exists(stale)) << killed.out;
    const std::string quick = config("killed_quick.cfg", "", 1, QUICK_PLANNERS);
    auto r = bench({quick, "--output", out});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("terraplan: note: " + stale + " was left by a bench run that was killed"), std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::exists(stale));
    r = bench({quick, "--output", out, "--overwrite", "--remove-stale"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(fs::exists(stale));
}

// Each run of an OMPL planner is a child process of its own ([benchmark] isolate = ompl, the default): a run whose
// process is killed (as by the out-of-memory killer, or a planner's segmentation fault) is one
// run with status Crash, and the bench finishes.
TEST(BenchCli, ARunWhoseProcessDiesIsOneCrashedRun)
{
    const std::string cfg = config("crashing.cfg", "", 2, "[planner.RRTstar]\n[planner.GridDijkstra]\n");
    const std::string out = tempDir() + "/bench_crashing";
    fs::remove_all(out);
    // The first run (RRT*, 1 s) runs in the bench's first child: kill it once it is there.
    const auto r = runCli(
        "sh", {"-c", shellQuoted(TERRAPLAN_BINARY) + " bench " + shellQuoted(cfg) + " --output " + shellQuoted(out) +
                         " --time 1 & p=$!; k=; for i in $(seq 1 400); do for c in $(cat /proc/$p/task/*/children "
                         "2>/dev/null); do [ \"$(cat /proc/$c/comm 2>/dev/null)\" = terraplan ] && k=$c; done; "
                         // a forked run is a terraplan; lscpu (OMPL's machine description) is not
                         "[ -n \"$k\" ] && break; sleep 0.01; done; sleep 0.3; kill -KILL $k; wait $p; echo rc=$?"});
    EXPECT_NE(r.out.find("rc=0"), std::string::npos) << r.out << r.err;
    EXPECT_NE(r.err.find("terraplan: warning: run 1 of RRTstar on query first ended the process running it, "
                         "signal 9 (Killed): recorded as status Crash"),
              std::string::npos)
        << r.err;
    const std::string db = out + "/benchmark.db";
    EXPECT_EQ(sql(db, "SELECT count(*) FROM runs"), "8");  // 2 queries x 2 planners x 2 runs
    const std::string byPlanner = " FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id ";
    EXPECT_EQ(sql(db, "SELECT count(*)" + byPlanner + "WHERE runs.status = 7 AND plannerConfigs.name LIKE '%RRTstar'"),
              "1");  // PlannerStatus::CRASH
    EXPECT_EQ(sql(db, "SELECT count(*) FROM runs WHERE status = 7"), "1");
    EXPECT_EQ(sql(db, "SELECT count(*) FROM runs WHERE crash_signal = 9"), "1");
    EXPECT_EQ(sql(db, "SELECT count(*)" + byPlanner + "WHERE plannerConfigs.name LIKE '%GridDijkstra' AND solved = 1"),
              "4");
    // RRT*'s progress rows still line up with its runs: the crashed run has none.
    EXPECT_EQ(sql(db, "SELECT count(DISTINCT runid) FROM progress"), "3");
}

namespace
{
    /** config()'s problem and queries, with \e benchmark lines of [benchmark] and \e planners. */
    std::string benchmarkConfig(const std::string &name, const std::string &benchmark, const std::string &planners)
    {
        return terraplan::test::writeTextFile(name, "[problem]\nmap = " + benchMap() +
                                                        "\nlegend = paper\ncost = paper\n"
                                                        "[query.first]\nstart = 1,4\ngoal = 25,18\n"
                                                        "[query.second]\nstart = 2,15\ngoal = 28,1\n"
                                                        "[benchmark]\nseed = 3\n" +
                                                        benchmark + planners);
    }
}  // namespace

TEST(BenchCli, RunsInChildProcessesRecordWhatRunsInOneProcessRecord)
{
    std::vector<std::string> costs, columns;
    for (const std::string isolate : {"true", "false"})
    {
        const std::string cfg = benchmarkConfig("isolate_" + isolate + ".cfg",
                                                "time_limit = 0.2\nrun_count = 2\nisolate = " + isolate + "\n",
                                                "[planner.GridDijkstra]\n[planner.GridAStar]\n[planner.RRTstar]\n"
                                                "[planner.NIACO]\niterations = 5\n");
        const std::string out = tempDir() + "/bench_isolate_" + isolate;
        const auto r = bench({cfg, "--output", out, "--overwrite"});
        ASSERT_EQ(r.code, 0) << r.err;
        const std::string db = out + "/benchmark.db";
        costs.push_back(sql(db,
                            "SELECT group_concat(c, ' ') FROM (SELECT plannerConfigs.name || '=' || "
                            "runs.path_cost || '/' || ifnull(runs.expansions, '-') || '/' || ifnull(runs.iterations, "
                            "'-') AS c FROM runs "
                            "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id WHERE plannerConfigs.name "
                            "NOT LIKE '%RRTstar' ORDER BY runs.id)"));
        columns.push_back(sql(db,
                              "SELECT group_concat(name, ' ') FROM (SELECT name FROM pragma_table_info('runs') "
                              "ORDER BY name)"));
        EXPECT_EQ(sql(db, "SELECT count(*) FROM runs WHERE status = 6"), "16") << isolate;  // exact solutions
        EXPECT_NE(sql(db, "SELECT count(*) FROM progress"), "0") << isolate;                // RRT*'s best cost
    }
    EXPECT_NE(costs[0].find("NIACO="), std::string::npos) << costs[0];
    EXPECT_EQ(costs[0], costs[1]);
    EXPECT_EQ(columns[0], columns[1]);
}

TEST(BenchCli, EachChildProcessRunsWithRandomNumbersOfItsOwn)
{
    // Every run is forked from the same bench: were the random-number generators the child's
    // copy of one state, every RRT* run would be the same run.
    const std::string cfg = benchmarkConfig(
        "isolated_seeds.cfg", "time_limit = inf\nrun_count = 4\niterations = 2000\n", "[planner.RRTstar]\n");
    const std::string out = tempDir() + "/bench_isolated_seeds";
    const auto r = bench({cfg, "--output", out, "--overwrite"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string db = out + "/benchmark.db";
    EXPECT_EQ(sql(db, "SELECT count(*) FROM runs WHERE status = 6"), "8");
    EXPECT_EQ(sql(db, "SELECT count(DISTINCT path_cost) FROM runs"), "8");
}
