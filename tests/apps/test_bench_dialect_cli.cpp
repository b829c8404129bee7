// `terraplan bench`, run as a user runs it: --no-plots, the pictures and the table matching the
// configured planners whatever name a planner logs itself under, and OMPL.app's config form
// (ompl_benchmark's [problem] name, start.x, ..., one [planner] section of lower-case names).
#include "tests/support/CliRunner.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using terraplan::test::CliResult;
using terraplan::test::readFile;
using terraplan::test::runCli;
using terraplan::test::tempDir;
using terraplan::test::writeTextFile;

namespace
{
    const std::string DEMO_MAP = std::string(TERRAPLAN_SOURCE_DIR) + "/maps/data/demo_roads.png";
    const std::string DEMO_LEGEND = std::string(TERRAPLAN_SOURCE_DIR) + "/maps/data/demo_roads.legend";

    CliResult bench(const std::vector<std::string> &args)
    {
        std::vector<std::string> all{"bench"};
        all.insert(all.end(), args.begin(), args.end());
        return runCli(TERRAPLAN_BINARY, all);
    }

    std::string sql(const std::string &db, const std::string &query)
    {
        return terraplan::test::sqlite(db, query);
    }

    /** A fresh path for a results folder (not made). */
    std::string freshOutput(const std::string &name)
    {
        const std::string out = tempDir() + "/" + name;
        fs::remove_all(out);
        return out;
    }

    /** The fields of a CSV line ("..." may hold commas). */
    std::vector<std::string> csvFields(const std::string &line)
    {
        std::vector<std::string> out(1);
        bool quoted = false;
        for (char c : line)
            if (c == '"')
                quoted = !quoted;
            else if (c == ',' && !quoted)
                out.emplace_back();
            else
                out.back() += c;
        return out;
    }

    /** table.csv's rows: planner -> solved runs, for \e query. */
    std::map<std::string, int> solvedByPlanner(const std::string &table, const std::string &query)
    {
        std::map<std::string, int> out;
        std::istringstream in(table);
        std::string line;
        std::getline(in, line);  // header: query,start,goal,planner,type,runs,solved,...
        while (std::getline(in, line))
        {
            const auto f = csvFields(line);
            if (f.size() > 6 && f[0] == query)
                out[f[3]] = std::stoi(f[6]);
        }
        return out;
    }

    /** \e text with every \e from replaced by \e to. */
    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
            text.replace(at, from.size(), to);
        return text;
    }

    /** The planners the stdout line "picture FILE: A B C" names for \e picture. */
    std::vector<std::string> pictureLegend(const std::string &out, const std::string &picture)
    {
        const std::string head = "picture " + picture + ":";
        const auto at = out.find(head);
        if (at == std::string::npos)
            return {};
        std::istringstream names(out.substr(at + head.size(), out.find('\n', at) - at - head.size()));
        std::vector<std::string> v;
        for (std::string n; names >> n;)
            v.push_back(n);
        return v;
    }

    /** 30 x 20 map of the paper's colours: a road on row 4 and column 25, a wall on column 12. */
    std::string smallMap()
    {
        return terraplan::test::benchRoadsImage();
    }
}  // namespace

TEST(BenchDialectCli, NoPlotsKeepsTheDatabaseTableAndPicturesAndStatisticsNamesNoTemporaryPath)
{
    const std::string cfgText = "[problem]\nmap = " + smallMap() +
                                "\nlegend = paper\n[query.first]\nstart = 1,4\ngoal = 25,18\n[benchmark]\n"
                                "time_limit = 0.2\nrun_count = 2\n%PLOTS%[planner.GridDijkstra]\n[planner.GridAStar]\n";
    auto withPlots = [&](const std::string &line) { return replaced(cfgText, "%PLOTS%", line); };
    struct Case
    {
        std::string name, cfg;
        std::vector<std::string> extra;
    };
    const std::vector<Case> cases = {
        {"option", writeTextFile("noplots_option.cfg", withPlots("")), {"--no-plots"}},
        {"key", writeTextFile("noplots_key.cfg", withPlots("plots = false\n")), {}},
    };
    for (const auto &c : cases)
    {
        const std::string out = freshOutput("noplots_" + c.name);
        std::vector<std::string> args{c.cfg, "--output", out};
        args.insert(args.end(), c.extra.begin(), c.extra.end());
        const auto r = bench(args);
        ASSERT_EQ(r.code, 0) << c.name << "\n" << r.out << r.err;
        for (const char *f : {"benchmark.db", "table.csv", "first.png", "logs/first.log", "statistics.txt"})
            EXPECT_TRUE(fs::exists(out + "/" + f)) << c.name << ": " << f;
        for (const char *f : {"plots.pdf", "summary.png"})
            EXPECT_FALSE(fs::exists(out + "/" + f)) << c.name << ": " << f;
        EXPECT_EQ(sql(out + "/benchmark.db", "SELECT count(*) FROM runs"), "4") << c.name;
        // statistics.txt: what ompl_benchmark_statistics printed, naming the logs as they are in the
        // results folder, never its working name OUT.running-PID or the folder's absolute path.
        const std::string stats = readFile(out + "/statistics.txt");
        EXPECT_NE(stats.find("logs/first.log"), std::string::npos) << stats;
        EXPECT_EQ(stats.find(".running-"), std::string::npos) << stats;
        EXPECT_EQ(stats.find(tempDir()), std::string::npos) << stats;
    }
}

TEST(BenchDialectCli, EveryConfiguredPlannerThatSolvedIsDrawnAndSaved)
{
    // BIT* and ABIT* are k-nearest by default and rename themselves kBITstar, kABITstar; two
    // configurations of RRTConnect differ only by name and range.
    const std::string cfg = writeTextFile(
        "drawn.cfg", "[problem]\nmap = " + DEMO_MAP + "\nlegend = " + DEMO_LEGEND +
                         "\n[query.across]\nstart = 8,30\ngoal = 190,30\n"
                         "[benchmark]\ntime_limit = 0.3\nrun_count = 2\nsave_paths = shortest\nplots = false\n"
                         "[planner.GridAStar]\n[planner.BITstar]\n[planner.ABITstar]\n[planner.RRTConnect]\n"
                         "[planner.RRTConnect_wide]\ntype = RRTConnect\nrange = 40\n");
    const std::string out = freshOutput("drawn");
    const auto r = bench({cfg, "--output", out});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const auto solved = solvedByPlanner(readFile(out + "/table.csv"), "across");
    const std::vector<std::string> configured{"GridAStar", "BITstar", "ABITstar", "RRTConnect", "RRTConnect_wide"};
    ASSERT_EQ(solved.size(), configured.size()) << readFile(out + "/table.csv");
    const auto legend = pictureLegend(r.out, "across.png");
    for (const auto &name : configured)
    {
        ASSERT_TRUE(solved.count(name)) << name << " has no row in table.csv";
        const bool drawn = std::find(legend.begin(), legend.end(), name) != legend.end();
        EXPECT_EQ(drawn, solved.at(name) > 0) << name << " solved " << solved.at(name) << " runs; picture: " << r.out;
        // save_paths = shortest: the drawn path, as OMPL.app names it (EXPERIMENT_PLANNER_RUN.path).
        bool saved = false;
        for (const auto &e : fs::directory_iterator(out + "/paths"))
        {
            const std::string f = e.path().filename().string();
            saved = saved || f == "across_geometric_" + name + "_0.path" || f == "across_geometric_" + name + "_1.path";
        }
        EXPECT_EQ(saved, solved.at(name) > 0) << name;
    }
    EXPECT_GT(solved.at("GridAStar"), 0);  // deterministic; the sampling planners usually solve too
}

TEST(BenchDialectCli, TheTableCountsRunsOfALogThatNamesBITstarAsOMPLDoes)
{
    // A shard's log written under OMPL's own name for a k-nearest BIT* (kBITstar, as an unguarded
    // BITstar logs itself), then a second shard into the same folder: its table counts both.
    const std::string cfg =
        writeTextFile("kbitstar.cfg", "[problem]\nmap = " + DEMO_MAP + "\nlegend = " + DEMO_LEGEND +
                                          "\n[query.q]\nstart = 8,30\ngoal = 190,30\n"
                                          "[benchmark]\ntime_limit = 0.2\nrun_count = 2\nplots = false\n"
                                          "[planner.GridAStar]\n[planner.BITstar]\n");
    const std::string out = freshOutput("kbitstar");
    ASSERT_EQ(bench({cfg, "--output", out, "--shard", "1/2"}).code, 0);
    const std::string log = out + "/logs/q.shard-1-of-2.log";
    std::string text = readFile(log);
    ASSERT_NE(text.find("\ngeometric_BITstar\n"), std::string::npos);
    text = replaced(text, "\ngeometric_BITstar\n", "\ngeometric_kBITstar\n");
    std::ofstream(log, std::ios::trunc) << text;
    const auto r = bench({cfg, "--output", out, "--shard", "2/2"});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const std::string table = readFile(out + "/table.csv");
    EXPECT_NE(table.find(",BITstar,BITstar,2,"), std::string::npos) << table;
    EXPECT_NE(table.find(",GridAStar,GridAStar,2,2,"), std::string::npos) << table;
}

namespace
{
    /** An OMPL.app benchmark config (as resources/2D/Maze_planar.cfg, on our raster instead of
        meshes), and the same experiment in terraplan's form. */
    const std::string OMPLAPP_FORM =
        "[problem]\n"
        "name = Maze\n"
        "map = " +
        DEMO_MAP + "\nlegend = " + DEMO_LEGEND +
        "\n"
        "start.x = 8\n"
        "start.y = 30\n"
        "goal.x = 190\n"
        "goal.y = 30\n"
        "threshold = 1e-15\n"
        "\n"
        "[benchmark]\n"
        "time_limit=0.2\n"
        "mem_limit=1000.0\n"
        "run_count = 2\n"
        "\n"
        "[planner]\n"
        "gridastar=\n"
        "rrtconnect=\n"
        "rrtconnect.range=10\n"
        "rrtconnect=\n"
        "rrtconnect.range=40\n"
        "RRTstar.range=20\n"
        "prm=\n"
        "prm.name=uniprm\n";
    const std::string NATIVE_FORM = "[problem]\nmap = " + DEMO_MAP + "\nlegend = " + DEMO_LEGEND +
                                    "\n[query.Maze]\nstart = 8,30\ngoal = 190,30\n"
                                    "[benchmark]\ntime_limit = 0.2\nmemory_limit = 1000\nrun_count = 2\n"
                                    "[planner.GridAStar]\n"
                                    "[planner.RRTConnect]\nrange = 10\n"
                                    "[planner.RRTConnect_2]\ntype = RRTConnect\nrange = 40\n"
                                    "[planner.RRTstar]\nrange = 20\n"
                                    "[planner.uniprm]\ntype = PRM\n";
}  // namespace

TEST(BenchDialectCli, AnOMPLAppConfigRunsAsItsTerraplanEquivalent)
{
    const std::string app = freshOutput("dialect_app"), native = freshOutput("dialect_native");
    const auto ra = bench({writeTextFile("dialect_app.cfg", OMPLAPP_FORM), "--output", app, "--no-plots"});
    ASSERT_EQ(ra.code, 0) << ra.out << ra.err;
    const auto rn = bench({writeTextFile("dialect_native.cfg", NATIVE_FORM), "--output", native, "--no-plots"});
    ASSERT_EQ(rn.code, 0) << rn.out << rn.err;
    EXPECT_TRUE(fs::exists(app + "/logs/Maze.log"));
    // The same experiment, planners (names and settings, which hold the parameters) and runs.
    for (const std::string query :
         {"SELECT group_concat(name || ' ' || timelimit || ' ' || memorylimit || ' ' || runcount, ';') FROM "
          "experiments",
          "SELECT group_concat(n, ';') FROM (SELECT plannerConfigs.name || ' ' || plannerConfigs.settings || ' ' || "
          "count(*) AS n FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id GROUP BY "
          "plannerConfigs.id ORDER BY plannerConfigs.name)",
          "SELECT group_concat(path_cost, ';') FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
          "WHERE plannerConfigs.name = 'geometric_GridAStar'"})
        EXPECT_EQ(sql(app + "/benchmark.db", query), sql(native + "/benchmark.db", query)) << query;
    EXPECT_EQ(sql(app + "/benchmark.db", "SELECT count(DISTINCT plannerid) FROM runs"), "5");
    EXPECT_NE(sql(app + "/benchmark.db", "SELECT settings FROM plannerConfigs WHERE name = 'geometric_RRTConnect_2'")
                  .find("range = 40"),
              std::string::npos);
}

TEST(BenchDialectCli, OMPLAppKeysThatDoNotApplyAreRefusedNamingFileLineAndKey)
{
    struct Case
    {
        std::string name, problem, benchmark, planner;
        int line;
        std::vector<std::string> needles;
    };
    // Lines: 1 [problem], 2 map, 3 legend, 4 the case's [problem] key (or start.x), 9 [benchmark],
    // 10 run_count, 11 the case's [benchmark] key, 12 [planner], 13 on the case's planner lines.
    const std::vector<Case> cases = {
        {"world", "world = Maze_planar_env.dae\n", "", "rrtconnect=\n", 4, {"[problem] world", "map ="}},
        {"robot", "robot = car2_planar_robot.dae\n", "", "rrtconnect=\n", 4, {"[problem] robot", "map ="}},
        {"theta", "start.theta = 0.0\n", "", "rrtconnect=\n", 4, {"[problem] start.theta", "SE(2)"}},
        {"volume", "volume.min.x = -55.0\n", "", "rrtconnect=\n", 4, {"[problem] volume.min.x", "raster"}},
        {"objective", "objective = length\n", "", "rrtconnect=\n", 4, {"[problem] objective", "length"}},
        {"misspelt", "", "tim_limit = 3\n", "rrtconnect=\n", 11, {"[benchmark] tim_limit", "unknown key", "mem_limit"}},
        {"save_paths", "", "save_paths = some\n", "rrtconnect=\n", 11, {"[benchmark] save_paths", "shortest"}},
        {"unknown_planner", "", "", "rrtconect=\n", 13, {"[planner] rrtconect", "unknown planner", "RRTConnect"}},
        {"unknown_param", "", "", "rrtconnect=\nrrtconnect.rnage=3\n", 14, {"[planner", "rnage"}},
        {"per_planner_problem", "", "", "kpiece=\nproblem.sampler=obstacle_based\n", 14, {"problem.sampler"}},
    };
    for (const auto &c : cases)
    {
        const std::string text = "[problem]\nmap = " + DEMO_MAP + "\nlegend = " + DEMO_LEGEND + "\n" + c.problem +
                                 "start.x = 8\nstart.y = 30\ngoal.x = 190\ngoal.y = 30\n" +
                                 (c.problem.empty() ? "\n" : "") + "[benchmark]\nrun_count = 1\n" + c.benchmark +
                                 (c.benchmark.empty() ? "\n" : "") + "[planner]\n" + c.planner;
        const std::string cfg = writeTextFile("refused_" + c.name + ".cfg", text);
        const std::string parent = freshOutput("refused_" + c.name);
        fs::create_directories(parent);
        const auto r = bench({cfg, "--output", parent + "/results"});
        EXPECT_EQ(r.code, 2) << c.name << "\n" << r.out << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": " << r.err;
        EXPECT_EQ(r.err.rfind("terraplan: error: " + cfg, 0), 0u) << c.name << ": " << r.err;
        if (c.line > 0)
        {
            EXPECT_EQ(r.err.rfind("terraplan: error: " + cfg + ":" + std::to_string(c.line) + ": ", 0), 0u)
                << c.name << ": " << r.err;
        }
        for (const auto &n : c.needles)
            EXPECT_NE(r.err.find(n), std::string::npos) << c.name << ": '" << n << "' not in " << r.err;
        EXPECT_TRUE(fs::is_empty(parent)) << c.name << ": something was left in " << parent;
    }
}

TEST(BenchDialectCli, HelpPrintsBothFormsKeys)
{
    const auto r = bench({"--help"});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char *key : {"[problem]", "[query.NAME]", "[planner.NAME]", "[planner]", "time_limit", "memory_limit",
                            "mem_limit", "run_count", "save_paths", "plots", "--no-plots", "start.x", "goal.y",
                            "objective", "world", "rrtconnect.range"})
        EXPECT_NE(r.out.find(key), std::string::npos) << key << " not in:\n" << r.out;
}
