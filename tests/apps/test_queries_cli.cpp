// `terraplan plan --queries FILE.csv`, run as a user runs it: one JSON line or table row per query,
// the costs of separate plan runs (also where queries share a goal and one backward search answers
// them), one file per query in --path DIR and --image DIR, existing files refused without --force,
// every bad row one line FILE:LINE with exit 2 and nothing written, invalid queries reported in
// their own line while the others go on, a vehicle's query file with headings.

#include "tests/support/CliRunner.h"
#include "tests/support/JsonReader.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using terraplan::test::describe;
using terraplan::test::filesIn;
using terraplan::test::parseJsonObject;
using terraplan::test::readFile;
using terraplan::test::tempDir;

namespace
{
    constexpr int W = 40, H = 30;

    /** Whether cell (x, y) of the test map is blocked: a wall at column 20 with a gap at rows 3-5,
        and a few random blocks (fixed seed). */
    bool blocked(int x, int y)
    {
        static const std::vector<char> cells = []
        {
            std::mt19937 rng(7);
            std::vector<char> b(W * H, 0);
            for (int i = 0; i < W * H; ++i)
                b[i] = std::uniform_real_distribution<double>(0, 1)(rng) < 0.1;
            for (int row = 0; row < H; ++row)
                b[row * W + 20] = !(row >= 3 && row <= 5);
            return b;
        }();
        return cells[y * W + x];
    }

    /** W x H cells, paper colours: blocked black, else green (weight 1) or white (100) at random. */
    const std::string &mapFile()
    {
        static const std::string path = []
        {
            std::mt19937 rng(8);
            std::vector<std::uint8_t> px;
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x)
                {
                    const bool white = std::uniform_real_distribution<double>(0, 1)(rng) < 0.3;
                    if (blocked(x, y))
                        px.insert(px.end(), {0, 0, 0});
                    else if (white)
                        px.insert(px.end(), {255, 255, 255});
                    else
                        px.insert(px.end(), {0, 255, 0});
                }
            return terraplan::test::writeImage("queries_map.png", W, H, 3, px);
        }();
        return path;
    }

    terraplan::test::CliResult plan(std::vector<std::string> extra)
    {
        std::vector<std::string> args{"plan", "--map", mapFile(), "--legend", "paper"};
        args.insert(args.end(), extra.begin(), extra.end());
        return terraplan::test::runCli(TERRAPLAN_BINARY, args);
    }

    /** A fresh, empty folder for the current test. */
    std::string testDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        const std::string dir = tempDir() + "/queries_" + info->test_suite_name() + "_" + info->name();
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    std::string write(const std::string &dir, const std::string &name, const std::string &text)
    {
        const std::string path = dir + "/" + name;
        std::ofstream(path) << text;
        return path;
    }

    std::vector<std::string> lines(const std::string &text)
    {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    }

    struct Q
    {
        int sx, sy, gx, gy;
        std::string name;
    };

    /** Free cells' queries, fixed seed: the first four share the goal (30, 20); the rest are random. */
    std::vector<Q> someQueries()
    {
        std::mt19937 rng(9);
        const auto freeCell = [&]
        {
            while (true)
            {
                const int x = std::uniform_int_distribution<int>(0, W - 1)(rng);
                const int y = std::uniform_int_distribution<int>(0, H - 1)(rng);
                if (!blocked(x, y))
                    return std::pair<int, int>{x, y};
            }
        };
        std::vector<Q> qs;
        int gx = 30, gy = 20;
        while (blocked(gx, gy))
            ++gx;
        for (int i = 0; i < 4; ++i)
        {
            const auto s = freeCell();
            qs.push_back({s.first, s.second, gx, gy, "shared" + std::to_string(i)});
        }
        for (int i = 0; i < 4; ++i)
        {
            const auto s = freeCell(), g = freeCell();
            qs.push_back({s.first, s.second, g.first, g.second, "r" + std::to_string(i)});
        }
        return qs;
    }

    std::string csv(const std::vector<Q> &qs)
    {
        std::string t = "start_x,start_y,goal_x,goal_y,name\n";
        for (const auto &q : qs)
            t += std::to_string(q.sx) + "," + std::to_string(q.sy) + "," + std::to_string(q.gx) + "," +
                 std::to_string(q.gy) + "," + q.name + "\n";
        return t;
    }

    std::string point(int x, int y)
    {
        return std::to_string(x) + "," + std::to_string(y);
    }

    bool sameCost(const std::string &a, const std::string &b)
    {
        if (a == "null" || b == "null")
            return a == b;
        const double x = std::stod(a), y = std::stod(b);
        return std::abs(x - y) <= 1e-9 * std::max(1.0, std::abs(y));
    }
}  // namespace

TEST(QueriesCli, JsonLinePerQueryWithTheCostsOfSeparateRuns)
{
    const std::string dir = testDir();
    const auto qs = someQueries();
    const std::string file = write(dir, "q.csv", csv(qs));
    for (const std::string planner : {"GridAStar", "GridDijkstra"})
        for (const bool shared : {true, false})
        {
            std::vector<std::string> args{"--planner", planner, "--json", "--queries", file};
            if (!shared)
                args.push_back("--no-shared-goals");
            const auto r = plan(args);
            const auto out = lines(r.out);
            ASSERT_EQ(out.size(), qs.size()) << describe(r);
            bool allSolved = true;
            for (std::size_t i = 0; i < qs.size(); ++i)
            {
                const auto f = parseJsonObject(out[i]);
                EXPECT_EQ(f.at("index"), std::to_string(i));
                EXPECT_EQ(f.at("name"), qs[i].name);
                EXPECT_EQ(f.at("line"), std::to_string(i + 2));
                EXPECT_EQ(f.at("planner"), planner);
                EXPECT_EQ(f.at("start"), point(qs[i].sx, qs[i].sy));
                // The same query by itself: the same status and costs (shared goals too).
                const auto one = plan({"--planner", planner, "--json", "--start", point(qs[i].sx, qs[i].sy), "--goal",
                                       point(qs[i].gx, qs[i].gy)});
                const auto g = parseJsonObject(one.out);
                EXPECT_EQ(f.at("status"), g.at("status")) << qs[i].name;
                EXPECT_TRUE(sameCost(f.at("cost"), g.at("cost")))
                    << planner << (shared ? " shared " : " separate ") << qs[i].name << ": " << f.at("cost") << " vs "
                    << g.at("cost");
                EXPECT_TRUE(sameCost(f.at("paper_cost"), g.at("paper_cost"))) << qs[i].name;
                if (!shared)  // solved by the planner itself: its very path
                {
                    EXPECT_EQ(f.at("path_cells"), g.at("path_cells")) << qs[i].name;
                }
                allSolved = allSolved && g.at("status") == "Exact solution";
            }
            EXPECT_EQ(r.code, allSolved ? 0 : 1) << describe(r);
        }
}

TEST(QueriesCli, SharedGoalsUseOneBackwardSearch)
{
    const std::string dir = testDir();
    const std::string file = write(dir, "q.csv", csv(someQueries()));
    const auto r = plan({"--planner", "GridDijkstra", "--timings", "--queries", file});
    EXPECT_NE(r.err.find(" shared_searches 1 "), std::string::npos) << describe(r);
    const auto off = plan({"--planner", "GridDijkstra", "--timings", "--no-shared-goals", "--queries", file});
    EXPECT_NE(off.err.find(" shared_searches 0 "), std::string::npos) << describe(off);
    // A sampling planner never shares.
    const auto rrt = plan({"--planner", "RRTstar", "--time", "0.05", "--seed", "1", "--timings", "--queries", file});
    EXPECT_NE(rrt.err.find(" shared_searches 0 "), std::string::npos) << describe(rrt);
    EXPECT_EQ(lines(rrt.out).size(), 9u) << describe(rrt);  // the table's header and 8 rows
}

TEST(QueriesCli, TableRowPerQuery)
{
    const std::string dir = testDir();
    const auto qs = someQueries();
    const auto r = plan({"--queries", write(dir, "q.csv", csv(qs))});
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), qs.size() + 1) << describe(r);
    EXPECT_EQ(out[0].rfind("index", 0), 0u) << out[0];
    EXPECT_NE(out[0].find("status"), std::string::npos);
    for (std::size_t i = 0; i < qs.size(); ++i)
    {
        std::istringstream row(out[i + 1]);
        std::string index, name;
        row >> index >> name;
        EXPECT_EQ(index, std::to_string(i));
        EXPECT_EQ(name, qs[i].name);
    }
}

TEST(QueriesCli, InvalidQueryReportedOthersGoOn)
{
    const std::string dir = testDir();
    auto qs = someQueries();
    qs.insert(qs.begin() + 1, Q{20, 10, qs[0].gx, qs[0].gy, "onwall"});  // column 20 row 10: the wall
    qs.push_back(Q{qs[0].sx, qs[0].sy, W + 5, 1, "outside"});
    const auto r = plan({"--json", "--queries", write(dir, "q.csv", csv(qs))});
    EXPECT_EQ(r.code, 1) << describe(r);
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), qs.size()) << describe(r);
    const auto wall = parseJsonObject(out[1]);
    EXPECT_EQ(wall.at("status"), "Invalid start");
    EXPECT_NE(wall.at("error").find("blocked cell"), std::string::npos) << out[1];
    EXPECT_EQ(wall.at("cost"), "null");
    const auto outside = parseJsonObject(out.back());
    EXPECT_EQ(outside.at("status"), "Invalid goal");
    EXPECT_NE(outside.at("error").find("outside"), std::string::npos) << out.back();
    EXPECT_EQ(parseJsonObject(out[0]).at("status"), "Exact solution");
    EXPECT_EQ(parseJsonObject(out[2]).at("status"), "Exact solution");
}

TEST(QueriesCli, OneFilePerQueryInPathAndImageFolders)
{
    const std::string dir = testDir();
    auto qs = someQueries();
    qs[2].name = "";       // no name: its index
    qs[3].name = "a b/c";  // not a safe file name: a_b_c
    const std::string file = write(dir, "q.csv", csv(qs));
    const std::string paths = dir + "/paths", images = dir + "/images";
    const auto r = plan({"--no-shared-goals", "--queries", file, "--path", paths, "--image", images});
    ASSERT_EQ(r.code, 0) << describe(r);
    std::vector<std::string> want;
    for (std::size_t i = 0; i < qs.size(); ++i)
        want.push_back((i == 2 ? std::string("q3") : i == 3 ? std::string("a_b_c") : qs[i].name) + ".csv");
    std::sort(want.begin(), want.end());
    EXPECT_EQ(filesIn(paths), want);
    EXPECT_EQ(filesIn(images).size(), qs.size());
    EXPECT_FALSE(readFile(images + "/r0.png").empty());
    // Each path file is the one plan --path writes for that query by itself.
    for (std::size_t i : {0u, 5u})
    {
        const std::string single = dir + "/single.csv";
        const auto one =
            plan({"--start", point(qs[i].sx, qs[i].sy), "--goal", point(qs[i].gx, qs[i].gy), "--path", single});
        ASSERT_EQ(one.code, 0) << describe(one);
        EXPECT_EQ(readFile(paths + "/" + qs[i].name + ".csv"), readFile(single)) << qs[i].name;
    }
    // Another format by --path-format.
    const auto gj = plan({"--queries", file, "--path", dir + "/gj", "--path-format", "geojson"});
    ASSERT_EQ(gj.code, 0) << describe(gj);
    EXPECT_NE(readFile(dir + "/gj/r0.geojson").find("LineString"), std::string::npos);
}

TEST(QueriesCli, ExistingFilesRefusedWithoutForce)
{
    const std::string dir = testDir();
    const auto qs = someQueries();
    const std::string file = write(dir, "q.csv", csv(qs));
    const std::string paths = dir + "/paths";
    fs::create_directories(paths);
    write(paths, "r1.csv", "mine\n");
    write(paths, "notes.txt", "mine too\n");
    const auto r = plan({"--queries", file, "--path", paths});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_NE(r.err.find(paths + "/r1.csv exists"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_EQ(filesIn(paths), (std::vector<std::string>{"notes.txt", "r1.csv"}));
    EXPECT_EQ(readFile(paths + "/r1.csv"), "mine\n");
    const auto forced = plan({"--queries", file, "--path", paths, "--force"});
    EXPECT_EQ(forced.code, 0) << describe(forced);
    EXPECT_NE(readFile(paths + "/r1.csv"), "mine\n");
    EXPECT_EQ(readFile(paths + "/notes.txt"), "mine too\n");
    EXPECT_EQ(filesIn(paths).size(), qs.size() + 1);
    // A file where the folder should be.
    const auto onFile = plan({"--queries", file, "--image", file});
    EXPECT_EQ(onFile.code, 2) << describe(onFile);
    EXPECT_NE(onFile.err.find("give a folder"), std::string::npos) << onFile.err;
}

TEST(QueriesCli, EveryBadRowIsOneLineExitTwoNothingWritten)
{
    const std::string dir = testDir();
    const std::string h = "start_x,start_y,goal_x,goal_y,name\n";
    const struct
    {
        std::string name, text, message;
    } cases[] = {
        {"nocolumn.csv", "start_x,start_y,goal_x,name\n1,1,2,a\n", "nocolumn.csv:1: the header has no column goal_y"},
        {"unknown.csv", "start_x,start_y,goal_x,goal_y,speed\n", "unknown.csv:1: unknown column 'speed'"},
        {"twice.csv", "start_x,start_y,goal_x,goal_y,start_x\n", "twice.csv:1: column start_x appears twice"},
        {"fields.csv", h + "1,1,2,2,a\n1,1,2\n", "fields.csv:3: 3 fields; the header has 5"},
        {"number.csv", h + "1,1,2,2,a\n\n1,x,2,2,b\n", "number.csv:4: start '1,x' is not X,Y"},
        {"huge.csv", h + "1,1,2,1e300,a\n", "huge.csv:2: goal 2,1e300: number too large"},
        {"headings.csv", "start_x,start_y,start_heading,goal_x,goal_y,goal_heading\n1,1,0,2,2,0\n",
         "headings.csv:1: headings (start_heading, goal_heading) are for a vehicle"},
        {"names.csv", h + "1,1,2,2,a b\n1,1,3,3,a_b\n",
         "names.csv:3: query name 'a_b' gives the output name a_b of line 2"},
        {"quoted.csv", h + "1,1,2,2,\"a\"\n", "quoted.csv:2: quoted fields are not supported"},
        {"empty.csv", "", "empty.csv: no header row"},
        {"header.csv", "# comment\n" + h, "header.csv:2: no queries after the header"},
    };
    for (const auto &c : cases)
    {
        const std::string out = dir + "/out_" + c.name;
        const auto r = plan({"--json", "--queries", write(dir, c.name, c.text), "--path", out, "--image", out});
        EXPECT_EQ(r.code, 2) << c.name << ": " << describe(r);
        EXPECT_EQ(lines(r.err).size(), 1u) << c.name << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << c.name;
        EXPECT_FALSE(fs::exists(out)) << c.name;
    }
    // One query or many, not both.
    const auto both = plan({"--queries", dir + "/fields.csv", "--start", "1,1"});
    EXPECT_EQ(both.code, 2);
    EXPECT_NE(both.err.find("--start is for one query"), std::string::npos) << both.err;
    const auto none = plan({"--force"});
    EXPECT_EQ(none.code, 2);
    EXPECT_NE(none.err.find("'--start' is required"), std::string::npos) << none.err;
}

TEST(QueriesCli, VehicleQueryFileWithHeadings)
{
    const std::string dir = testDir();
    std::vector<std::uint8_t> px;
    for (int i = 0; i < 80 * 40; ++i)
        px.insert(px.end(), {0, 255, 0});
    const std::string open = terraplan::test::writeImage("queries_open.png", 80, 40, 3, px);
    const std::string file = write(dir, "v.csv",
                                   "name,start_x,start_y,start_heading,goal_x,goal_y,goal_heading\n"
                                   "east,10,20,0,70,20,0\n"
                                   "north,40,32,90,40,15,90\n");
    const std::vector<std::string> base{"plan", "--map",     open,  "--legend",  "paper",   "--cell-size",
                                        "0.5",  "--vehicle", "car", "--planner", "RRTstar", "--time",
                                        "0.5",  "--seed",    "3",   "--json"};
    auto args = base;
    args.insert(args.end(), {"--queries", file, "--path", dir + "/paths"});
    const auto r = terraplan::test::runCli(TERRAPLAN_BINARY, args);
    ASSERT_EQ(r.code, 0) << describe(r);
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 2u) << describe(r);
    EXPECT_NE(out[0].find("\"name\": \"east\""), std::string::npos) << out[0];
    EXPECT_NE(out[0].find("\"start\": \"10,20,0\""), std::string::npos) << out[0];
    EXPECT_NE(out[1].find("\"goal\": \"40,15,90\""), std::string::npos) << out[1];
    EXPECT_NE(out[1].find("\"vehicle\": {\"name\": \"car\""), std::string::npos) << out[1];
    EXPECT_NE(readFile(dir + "/paths/north.csv").find("heading_deg"), std::string::npos);
    // The car's file needs the heading columns.
    auto missing = base;
    missing.insert(missing.end(), {"--queries", write(dir, "p.csv", "start_x,start_y,goal_x,goal_y\n10,20,70,20\n")});
    const auto m = terraplan::test::runCli(TERRAPLAN_BINARY, missing);
    EXPECT_EQ(m.code, 2) << describe(m);
    EXPECT_NE(m.err.find("p.csv:1: the header has no column start_heading"), std::string::npos) << m.err;
}

TEST(QueriesCli, InterruptedRunWritesNothing)
{
    // Shell lines that wait (up to 10 s) until process $p catches SIGINT (test_plan_cli's way).
    const std::string waitUntilCatching =
        "for i in $(seq 1 200); do grep -qE '^SigCgt:[[:space:]]*[0-9a-f]*[2367abef]$' /proc/$p/status && break; "
        "sleep 0.05; done; ";
    const std::string dir = testDir();
    const std::string file = write(dir, "q.csv", csv(someQueries()));
    const std::string paths = dir + "/paths";
    // RRT* 0.4 s per query: the signal comes while the second or a later query is solved, after
    // the first one's path was queued for writing.
    const auto r = terraplan::test::runCli(
        "sh", {"-c", terraplan::test::shellQuoted(TERRAPLAN_BINARY) + " plan --map " +
                         terraplan::test::shellQuoted(mapFile()) + " --legend paper --planner RRTstar --time 0.4 " +
                         "--json --queries " + terraplan::test::shellQuoted(file) + " --path " +
                         terraplan::test::shellQuoted(paths) + " & p=$!; " + waitUntilCatching +
                         "sleep 1.5; kill -INT $p; wait $p; echo rc=$?"});
    EXPECT_NE(r.out.find("rc=130"), std::string::npos) << describe(r);
    EXPECT_NE(r.err.find(" of 8 queries; nothing written"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("\"index\": 0"), std::string::npos) << r.out;  // the answered queries' lines
    EXPECT_FALSE(fs::exists(paths)) << "the folder it made is removed again";
}

TEST(QueriesCli, SharedGoalsOnThePaperStepModelCostWhatSeparateSolvesCost)
{
    // The paper's step model charges the cell entered (not symmetric): the field runs over the
    // reversed edges and must still give each start the forward optimum.
    const std::string dir = testDir();
    const auto qs = someQueries();
    const std::string file = write(dir, "q.csv", csv(qs));
    const auto shared = plan({"--cost", "paper", "--json", "--timings", "--queries", file});
    const auto separate = plan({"--cost", "paper", "--json", "--no-shared-goals", "--queries", file});
    EXPECT_NE(shared.err.find(" shared_searches 1 "), std::string::npos) << describe(shared);
    const auto a = lines(shared.out), b = lines(separate.out);
    ASSERT_EQ(a.size(), qs.size()) << describe(shared);
    ASSERT_EQ(b.size(), qs.size()) << describe(separate);
    int solved = 0;
    for (std::size_t i = 0; i < qs.size(); ++i)
    {
        const auto f = parseJsonObject(a[i]), g = parseJsonObject(b[i]);
        EXPECT_EQ(f.at("status"), g.at("status")) << qs[i].name;
        // paper_cost is the model optimised here (cost, the line integral of the path, may differ
        // between paths of equal paper cost).
        EXPECT_TRUE(sameCost(f.at("paper_cost"), g.at("paper_cost")))
            << qs[i].name << ": " << f.at("paper_cost") << " vs " << g.at("paper_cost");
        solved += f.at("status") == "Exact solution";
    }
    EXPECT_GE(solved, 4);
}
