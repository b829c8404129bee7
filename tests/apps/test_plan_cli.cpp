// `terraplan plan`, run as a user runs it: the real binary on small rasters written with GDAL,
// checking stdout, stderr, the exit code and the files it leaves behind.

#include "tests/support/CliRunner.h"
#include "tests/support/JsonReader.h"
#include "tests/support/TestRasters.h"

#include <gdal.h>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using terraplan::test::tempDir;

namespace
{
    using Result = terraplan::test::CliResult;
    using terraplan::test::parseJsonObject;
    using terraplan::test::readFile;

    /** Run `terraplan plan <args>`, capturing stdout, stderr and the exit code. */
    Result plan(const std::vector<std::string> &args)
    {
        std::vector<std::string> all{"plan"};
        all.insert(all.end(), args.begin(), args.end());
        return terraplan::test::runCli(TERRAPLAN_BINARY, all);
    }

    using terraplan::test::describe;

    /** A fresh, empty output folder for the current test. */
    std::string outDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string(info->test_suite_name()) + "_" + info->name();
        std::replace(name.begin(), name.end(), '/', '_');
        const std::string dir = tempDir() + "/out_" + name;
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    using terraplan::test::filesIn;

    std::vector<std::string> lines(const std::string &text)
    {
        std::vector<std::string> out;
        std::istringstream in(text);
        std::string line;
        while (std::getline(in, line))
            out.push_back(line);
        return out;
    }

    /** The text report: first word of each line -> the word after it. */
    std::map<std::string, std::string> report(const std::string &out)
    {
        std::map<std::string, std::string> fields;
        for (const auto &line : lines(out))
        {
            std::istringstream in(line);
            std::string key, value;
            in >> key;
            std::getline(in >> std::ws, value);
            if (key == "status")  // "Exact solution": the whole rest of the line
                fields[key] = value;
            else
                fields[key] = value.substr(0, value.find(' '));
        }
        return fields;
    }

    /** A number printed by the binary; NaN if it is not one. */
    double number(const std::string &s)
    {
        std::size_t used = 0;
        try
        {
            const double v = std::stod(s, &used);
            return used == s.size() ? v : std::nan("");
        }
        catch (const std::exception &)
        {
            return std::nan("");
        }
    }

    /** Rows of a CSV of numbers; the header separately. */
    std::vector<std::vector<double>> readCsv(const std::string &path, std::string &header)
    {
        auto rows = lines(readFile(path));
        std::vector<std::vector<double>> out;
        header = rows.empty() ? "" : rows.front();
        for (std::size_t r = 1; r < rows.size(); ++r)
        {
            std::vector<double> row;
            std::istringstream in(rows[r]);
            std::string cell;
            while (std::getline(in, cell, ','))
                row.push_back(number(cell));
            out.push_back(row);
        }
        return out;
    }

    // The paper's legend colours.
    constexpr std::array<std::uint8_t, 3> BLACK{{0, 0, 0}};
    constexpr std::array<std::uint8_t, 3> GREEN{{0, 255, 0}};
    constexpr std::array<std::uint8_t, 3> WHITE{{255, 255, 255}};
    constexpr std::array<std::uint8_t, 3> RED{{255, 0, 0}};

    constexpr int W = 40;
    constexpr int H = 30;

    /** A W x H RGB image filled with one colour. */
    struct Rgb
    {
        std::vector<std::uint8_t> px;
        explicit Rgb(const std::array<std::uint8_t, 3> &fill)
        {
            for (int i = 0; i < W * H; ++i)
                px.insert(px.end(), fill.begin(), fill.end());
        }
        void set(int x, int y, const std::array<std::uint8_t, 3> &c)
        {
            std::copy(c.begin(), c.end(), px.begin() + 3 * (y * W + x));
        }
        void rect(int x0, int y0, int x1, int y1, const std::array<std::uint8_t, 3> &c)
        {
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x)
                    set(x, y, c);
        }
    };

    /** White (weight 100) ground, a green road (weight 1) along row 5 from column 1 to 38, and a
        black wall in column 20 from row 10 down. From 2,5 to 37,5 the best path follows the road:
        35 cells of weight 1, exact cost 35, paper cost 35, 36 cells. */
    Rgb roadImage()
    {
        Rgb img(WHITE);
        img.rect(1, 5, 38, 5, GREEN);
        img.rect(20, 10, 20, H - 1, BLACK);
        return img;
    }

    const std::string &roadPng()
    {
        static const std::string path = terraplan::test::writeImage("road.png", W, H, 3, roadImage().px);
        return path;
    }

    /** The road map with three red pixels at (7, 3), (8, 3), (9, 3): no paper legend rule. */
    const std::string &redPng()
    {
        static const std::string path = []
        {
            Rgb img = roadImage();
            img.rect(7, 3, 9, 3, RED);
            return terraplan::test::writeImage("red.png", W, H, 3, img.px);
        }();
        return path;
    }

    /** Black everywhere but two green islands: 2..10 x 2..10 and 25..35 x 15..25. */
    const std::string &islandsPng()
    {
        static const std::string path = []
        {
            Rgb img(BLACK);
            img.rect(2, 2, 10, 10, GREEN);
            img.rect(25, 15, 35, 25, GREEN);
            return terraplan::test::writeImage("islands.png", W, H, 3, img.px);
        }();
        return path;
    }

    // The GeoTIFF: UTM 33N, 10 m pixels, origin (500000, 5000000), north up.
    constexpr std::array<double, 6> GEO{{500000.0, 10.0, 0.0, 5000000.0, 0.0, -10.0}};
    constexpr double NODATA = -9999.0;

    /** Float32 weights 1 everywhere but a nodata (blocked) block at columns >= 35, rows >= 25,
        away from the query 1,1 -> 30,20: the best lattice path has 19 diagonal and 10 straight
        steps, exact cost 10 m x (10 + 19 sqrt 2), paper cost 10 + 19 x 1.4, 30 cells. */
    const std::string &weightTif()
    {
        static const std::string path = []
        {
            std::vector<float> v(W * H, 1.f);
            for (int y = 25; y < H; ++y)
                for (int x = 35; x < W; ++x)
                    v[y * W + x] = static_cast<float>(NODATA);
            return terraplan::test::writeFloatTiff("weights.tif", W, H, v, NODATA, GEO, 32633);
        }();
        return path;
    }

    const double TIF_EXACT = 10.0 * (10.0 + 19.0 * std::sqrt(2.0));
    const double TIF_PAPER = 10.0 + 19.0 * 1.4;

    std::vector<std::string> roadQuery()
    {
        return {"--map", roadPng(), "--legend", "paper", "--start", "2,5", "--goal", "37,5"};
    }

    std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string> &b)
    {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    }

    /** Bad input: exit code 2, one line on stderr "terraplan: error: ..." containing every
        \e needle, nothing on stdout, and \e dir left empty. */
    void expectUsageError(const Result &r, const std::vector<std::string> &needles, const std::string &dir)
    {
        EXPECT_EQ(r.code, 2) << describe(r);
        const auto errLines = lines(r.err);
        ASSERT_EQ(errLines.size(), 1u) << describe(r);
        EXPECT_EQ(r.err.back(), '\n') << describe(r);
        EXPECT_EQ(errLines[0].rfind("terraplan: error: ", 0), 0u) << describe(r);
        for (const auto &n : needles)
            EXPECT_NE(errLines[0].find(n), std::string::npos) << "message lacks '" << n << "': " << errLines[0];
        EXPECT_EQ(r.out, "") << describe(r);
        EXPECT_TRUE(filesIn(dir).empty()) << "left behind in " << dir << ": " << ::testing::PrintToString(filesIn(dir));
    }

    /** Output options writing into \e dir. */
    std::vector<std::string> outputs(const std::string &dir)
    {
        return {"--path", dir + "/path.csv", "--image", dir + "/path.png"};
    }
}  // namespace

// ---------------------------------------------------------------------------------------------
// Successful runs

TEST(PlanCli, TextReportOnPaperLegendMap)
{
    const Result r = plan(roadQuery());
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_EQ(r.err, "");
    const auto f = report(r.out);
    for (const char *key :
         {"planner", "status", "cost", "paper_cost", "time_s", "memory_bytes", "expansions", "path_cells"})
        EXPECT_EQ(f.count(key), 1u) << "no " << key << " line in\n" << r.out;
    EXPECT_EQ(f.size(), 8u) << r.out;
    EXPECT_EQ(f.at("planner"), "GridAStar");
    EXPECT_EQ(f.at("status"), "Exact solution");
    EXPECT_NEAR(number(f.at("cost")), 35.0, 1e-9);
    EXPECT_NEAR(number(f.at("paper_cost")), 35.0, 1e-9);
    EXPECT_EQ(f.at("path_cells"), "36");
    EXPECT_GE(number(f.at("time_s")), 0.0);
    EXPECT_GT(number(f.at("memory_bytes")), 0.0);
    // A* on a straight road expands at least the 36 road cells and far fewer than the 1200 cells.
    const double expansions = number(f.at("expansions"));
    EXPECT_GE(expansions, 36.0);
    EXPECT_LT(expansions, 1200.0);
}

TEST(PlanCli, JsonReportHasExactlyTheDocumentedKeys)
{
    const Result r = plan(roadQuery() + std::vector<std::string>{"--json"});
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_EQ(r.err, "");
    ASSERT_EQ(lines(r.out).size(), 1u) << "one JSON object on one line expected:\n" << r.out;
    const auto f = parseJsonObject(r.out);
    std::set<std::string> keys;
    for (const auto &kv : f)
        keys.insert(kv.first);
    EXPECT_EQ(keys, (std::set<std::string>{"planner", "status", "cost", "paper_cost", "time_s", "memory_bytes",
                                           "expansions", "path_cells"}));
    if (keys.size() != 8)
        return;
    EXPECT_EQ(f.at("planner"), "GridAStar");
    EXPECT_EQ(f.at("status"), "Exact solution");
    EXPECT_NEAR(number(f.at("cost")), 35.0, 1e-9);
    EXPECT_NEAR(number(f.at("paper_cost")), 35.0, 1e-9);
    EXPECT_EQ(f.at("path_cells"), "36");
    EXPECT_FALSE(std::isnan(number(f.at("time_s"))));
    EXPECT_GT(number(f.at("memory_bytes")), 0.0);
    EXPECT_GE(number(f.at("expansions")), 36.0);
}

TEST(PlanCli, PathCsvRunsFromStartCentreToGoalCentre)
{
    const std::string dir = outDir();
    const Result r = plan(roadQuery() + std::vector<std::string>{"--path", dir + "/path.csv"});
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"path.csv"});
    std::string header;
    const auto rows = readCsv(dir + "/path.csv", header);
    EXPECT_EQ(header, "x,y");
    ASSERT_GE(rows.size(), 2u);
    EXPECT_EQ(rows.front(), (std::vector<double>{2.5, 5.5}));
    EXPECT_EQ(rows.back(), (std::vector<double>{37.5, 5.5}));
    for (const auto &row : rows)
    {
        ASSERT_EQ(row.size(), 2u);
        EXPECT_EQ(row[1], 5.5) << "the cheapest path stays on the road row";
    }

    // Decimal coordinates are points, not cells: the path starts and ends exactly there.
    const Result d = plan({"--map", roadPng(), "--legend", "paper", "--start", "2.25,5.75", "--goal", "37.5,5.125",
                           "--path", dir + "/decimal.csv"});
    ASSERT_EQ(d.code, 0) << describe(d);
    const auto drows = readCsv(dir + "/decimal.csv", header);
    ASSERT_GE(drows.size(), 2u);
    EXPECT_EQ(drows.front(), (std::vector<double>{2.25, 5.75}));
    EXPECT_EQ(drows.back(), (std::vector<double>{37.5, 5.125}));
}

TEST(PlanCli, GeoreferencedPathCsvHasMapCoordinates)
{
    const std::string dir = outDir();
    const Result r = plan({"--map", weightTif(), "--start", "1,1", "--goal", "30,20", "--path", dir + "/path.csv"});
    ASSERT_EQ(r.code, 0) << describe(r);
    auto f = report(r.out);
    // 10 m cells from the geotransform.
    EXPECT_NEAR(number(f["cost"]), TIF_EXACT, 1e-6) << r.out;
    EXPECT_NEAR(number(f["paper_cost"]), TIF_PAPER, 1e-6) << r.out;
    EXPECT_EQ(f["path_cells"], "30");
    std::string header;
    const auto rows = readCsv(dir + "/path.csv", header);
    EXPECT_EQ(header, "x,y,map_x,map_y");
    ASSERT_GE(rows.size(), 2u);
    EXPECT_EQ(rows.front(), (std::vector<double>{1.5, 1.5, 500015.0, 4999985.0}));
    EXPECT_EQ(rows.back(), (std::vector<double>{30.5, 20.5, 500305.0, 4999795.0}));
    for (const auto &row : rows)
    {
        ASSERT_EQ(row.size(), 4u);
        EXPECT_NEAR(row[2], GEO[0] + row[0] * GEO[1] + row[1] * GEO[2], 1e-6);
        EXPECT_NEAR(row[3], GEO[3] + row[0] * GEO[4] + row[1] * GEO[5], 1e-6);
    }
}

TEST(PlanCli, ImageIsAPngGdalCanOpen)
{
    const std::string dir = outDir();
    const std::string png = dir + "/path.png";
    const Result r = plan(roadQuery() + std::vector<std::string>{"--image", png});
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"path.png"});
    GDALAllRegister();
    GDALDatasetH ds = GDALOpen(png.c_str(), GA_ReadOnly);
    ASSERT_NE(ds, nullptr) << "GDAL cannot open " << png;
    EXPECT_STREQ(GDALGetDriverShortName(GDALGetDatasetDriver(ds)), "PNG");
    // Scaled up to about 800 pixels on the long side, whole cells: 20 x (40 x 30).
    EXPECT_EQ(GDALGetRasterXSize(ds), 800);
    EXPECT_EQ(GDALGetRasterYSize(ds), 600);
    EXPECT_EQ(GDALGetRasterCount(ds), 3);
    GDALClose(ds);
}

TEST(PlanCli, ImageLegendHidesNeitherPathNorEndpoints)
{
    // A road round three sides of the map, from the top middle (20, 2) left, down, right and up
    // to (37, 15): only the top-right corner is clear of it. (The corner farthest from start and
    // goal, the bottom left, is on the path.)
    Rgb img(BLACK);
    img.rect(2, 2, 20, 2, GREEN);
    img.rect(2, 2, 2, 27, GREEN);
    img.rect(2, 27, 37, 27, GREEN);
    img.rect(37, 15, 37, 27, GREEN);
    const std::string map = terraplan::test::writeImage("ring-road.png", W, H, 3, img.px);
    const std::string dir = outDir();
    const std::string png = dir + "/path.png";
    const Result r = plan({"--map", map, "--legend", "paper", "--start", "20,2", "--goal", "37,15", "--image", png});
    ASSERT_EQ(r.code, 0) << describe(r);
    GDALAllRegister();
    GDALDatasetH ds = GDALOpen(png.c_str(), GA_ReadOnly);
    ASSERT_NE(ds, nullptr) << "GDAL cannot open " << png;
    const int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds);
    ASSERT_EQ(w, 800);  // 20 pixels per cell
    std::vector<std::uint8_t> rgb(3 * std::size_t(w) * h);
    int bands[3] = {1, 2, 3};
    ASSERT_EQ(GDALDatasetRasterIO(ds, GF_Read, 0, 0, w, h, rgb.data(), w, h, GDT_Byte, 3, bands, 3, 3 * w, 1), CE_None);
    GDALClose(ds);
    auto pixel = [&](int x, int y)
    {
        const std::size_t i = 3 * (std::size_t(y) * w + x);
        return std::array<int, 3>{{rgb[i], rgb[i + 1], rgb[i + 2]}};
    };
    const std::array<int, 3> white{{255, 255, 255}};
    // The legend box: the top-right corner, 4 pixels in from the edges.
    EXPECT_EQ(pixel(w - 6, 6), white);
    EXPECT_EQ(pixel(w - 200, 60), white);
    // The other corners show the map and the path (drawn red over the cells of row 27).
    for (const auto &xy : {std::array<int, 2>{{6, 6}}, {{6, h - 6}}, {{w - 6, h - 6}}})
        EXPECT_NE(pixel(xy[0], xy[1]), white) << xy[0] << "," << xy[1];
    const auto onPath = pixel(5 * 20 + 10, 27 * 20 + 10);
    EXPECT_GT(onPath[0], 150) << "no path drawn at cell 5,27";
    EXPECT_LT(onPath[1], 60);
}

TEST(PlanCli, BothOutputsTogether)
{
    const std::string dir = outDir();
    const Result r = plan(roadQuery() + outputs(dir));
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"path.csv", "path.png"}));
}

TEST(PlanCli, PaperAndExactCostModelsBothRun)
{
    for (const std::string model : {"exact", "paper"})
    {
        SCOPED_TRACE("--cost " + model);
        const Result road = plan(roadQuery() + std::vector<std::string>{"--cost", model, "--json"});
        ASSERT_EQ(road.code, 0) << describe(road);
        auto f = parseJsonObject(road.out);
        EXPECT_EQ(f["status"], "Exact solution");
        EXPECT_NEAR(number(f["cost"]), 35.0, 1e-9);
        EXPECT_NEAR(number(f["paper_cost"]), 35.0, 1e-9);

        // Uniform weights: every shortest lattice path scores the same in both models.
        const Result tif = plan({"--map", weightTif(), "--start", "1,1", "--goal", "30,20", "--cost", model, "--json"});
        ASSERT_EQ(tif.code, 0) << describe(tif);
        f = parseJsonObject(tif.out);
        EXPECT_NEAR(number(f["cost"]), TIF_EXACT, 1e-6);
        EXPECT_NEAR(number(f["paper_cost"]), TIF_PAPER, 1e-6);
        EXPECT_EQ(f["path_cells"], "30");
    }
}

TEST(PlanCli, GridDijkstraMatchesGridAStar)
{
    const Result r = plan(roadQuery() + std::vector<std::string>{"--planner", "GridDijkstra", "--json"});
    ASSERT_EQ(r.code, 0) << describe(r);
    auto f = parseJsonObject(r.out);
    EXPECT_EQ(f["planner"], "GridDijkstra");
    EXPECT_NEAR(number(f["cost"]), 35.0, 1e-9);
}

namespace
{
    /** Plan on the road map with a sampling planner and a seed; checks the run and returns the
        path CSV. */
    std::string samplingRun(const std::string &planner, const std::string &seed, const std::string &csv)
    {
        const Result r = plan(roadQuery() + std::vector<std::string>{"--planner", planner, "--seed", seed, "--time",
                                                                     "0.5", "--path", csv, "--json"});
        EXPECT_EQ(r.code, 0) << describe(r);
        const auto f = parseJsonObject(r.out);
        EXPECT_EQ(f.count("planner") ? f.at("planner") : "", planner);
        EXPECT_EQ(f.count("status") ? f.at("status") : "", "Exact solution");
        EXPECT_EQ(f.count("expansions") ? f.at("expansions") : "", "null") << "only grid planners count expansions";
        // No path beats the road; a sampling planner may be worse, never better.
        EXPECT_GE(number(f.count("cost") ? f.at("cost") : ""), 35.0 - 1e-9) << r.out;
        std::string header;
        const auto rows = readCsv(csv, header);
        EXPECT_EQ(header, "x,y");
        EXPECT_GE(rows.size(), 2u);
        if (rows.size() >= 2)
        {
            EXPECT_EQ(rows.front(), (std::vector<double>{2.5, 5.5}));
            EXPECT_EQ(rows.back(), (std::vector<double>{37.5, 5.5}));
        }
        return readFile(csv);
    }
}  // namespace

TEST(PlanCli, SamplingPlannerRRTstarRuns)
{
    const std::string dir = outDir();
    samplingRun("RRTstar", "1", dir + "/a.csv");
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"a.csv"});
}

// RRTstar with --iterations is reproducible with a seed: tests/apps/test_reproducible_cli.cpp.

// RRTConnect stops at its first solution, so with a fixed seed its path depends on nothing else.
TEST(PlanCli, SamplingPlannerIsReproducibleWithASeed)
{
    const std::string dir = outDir();
    const std::string a = samplingRun("RRTConnect", "1", dir + "/a.csv");
    const std::string b = samplingRun("RRTConnect", "1", dir + "/b.csv");
    EXPECT_EQ(a, b) << "RRTConnect with --seed 1 gave two different paths";
    // The seed is used: other seeds give other paths.
    const std::string c = samplingRun("RRTConnect", "2", dir + "/c.csv");
    const std::string d = samplingRun("RRTConnect", "3", dir + "/d.csv");
    EXPECT_FALSE(a == c && a == d) << "seeds 1, 2 and 3 gave the same path";
}

TEST(PlanCli, PlannerSettingIsAccepted)
{
    const Result r = plan(roadQuery() + std::vector<std::string>{"--set", "GridAStar.heuristic_weight=2", "--json"});
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_EQ(r.err, "");
    const auto f = parseJsonObject(r.out);
    EXPECT_EQ(f.at("status"), "Exact solution");
    // Weighted A* is at most twice the optimum.
    EXPECT_LE(number(f.at("cost")), 2.0 * 35.0 + 1e-9);

    // A setting for another planner is an error (it would leave GridAStar at its defaults).
    const Result other = plan(roadQuery() + std::vector<std::string>{"--set", "RRTstar.range=5"});
    EXPECT_EQ(other.code, 2) << describe(other);
}

// ---------------------------------------------------------------------------------------------
// Bad input: exit code 2, one error line, no output files

TEST(PlanCli, UnknownPlannerSettingIsRejected)
{
    const std::string dir = outDir();
    const Result r = plan(roadQuery() + outputs(dir) + std::vector<std::string>{"--set", "GridAStar.nonsense=1"});
    expectUsageError(r, {"nonsense", "GridAStar", "heuristic_weight"}, dir);
}

TEST(PlanCli, BadPlannerSettingValueIsRejected)
{
    const std::string dir = outDir();
    const Result r =
        plan(roadQuery() + outputs(dir) + std::vector<std::string>{"--set", "GridAStar.heuristic_weight=abc"});
    expectUsageError(r, {"heuristic_weight", "abc"}, dir);
}

TEST(PlanCli, MissingMapFile)
{
    const std::string dir = outDir();
    const std::string missing = tempDir() + "/no-such-map.png";
    const Result r =
        plan(std::vector<std::string>{"--map", missing, "--legend", "paper", "--start", "2,5", "--goal", "37,5"} +
             outputs(dir));
    expectUsageError(r, {missing, "cannot open"}, dir);
}

TEST(PlanCli, FileThatIsNotARaster)
{
    const std::string dir = outDir();
    const std::string text = terraplan::test::writeTextFile("not-a-raster.png", "this is not an image\n");
    const Result r =
        plan(std::vector<std::string>{"--map", text, "--legend", "paper", "--start", "2,5", "--goal", "37,5"} +
             outputs(dir));
    expectUsageError(r, {text, "raster"}, dir);
}

TEST(PlanCli, ColourNoLegendRuleCovers)
{
    const std::string dir = outDir();
    const Result r =
        plan(std::vector<std::string>{"--map", redPng(), "--legend", "paper", "--start", "2,5", "--goal", "37,5"} +
             outputs(dir));
    expectUsageError(r, {redPng(), "(255, 0, 0)", "pixel (7, 3)", "3 pixels", "paper"}, dir);
}

TEST(PlanCli, StartOutsideTheMap)
{
    const std::string dir = outDir();
    const Result r =
        plan(std::vector<std::string>{"--map", roadPng(), "--legend", "paper", "--start", "40,5", "--goal", "37,5"} +
             outputs(dir));
    expectUsageError(r, {"start", "40,5", "outside", "40 x 30", roadPng()}, dir);
}

TEST(PlanCli, GoalOnABlockedCell)
{
    const std::string dir = outDir();
    const Result r =
        plan(std::vector<std::string>{"--map", roadPng(), "--legend", "paper", "--start", "2,5", "--goal", "20,20"} +
             outputs(dir));
    expectUsageError(r, {"goal", "20,20", "blocked", roadPng()}, dir);
}

TEST(PlanCli, GoalOnNodataOfAWeightRaster)
{
    const std::string dir = outDir();
    const Result r =
        plan(std::vector<std::string>{"--map", weightTif(), "--start", "1,1", "--goal", "36,26"} + outputs(dir));
    expectUsageError(r, {"goal", "36,26", "blocked", weightTif()}, dir);
}

TEST(PlanCli, UnknownPlannerListsValidNames)
{
    const std::string dir = outDir();
    const Result r = plan(roadQuery() + outputs(dir) + std::vector<std::string>{"--planner", "NoSuchPlanner"});
    expectUsageError(r, {"NoSuchPlanner", "GridAStar", "GridDijkstra", "RRTstar", "RRTConnect"}, dir);
}

TEST(PlanCli, MalformedStart)
{
    for (const std::string start : {"3", "3;4", "3,", ",4", "a,b", "1,2,3", "3,4x", "nan,4", "inf,4"})
    {
        SCOPED_TRACE("--start '" + start + "'");
        const std::string dir = outDir();
        const Result r =
            plan(std::vector<std::string>{"--map", roadPng(), "--legend", "paper", "--start", start, "--goal", "37,5"} +
                 outputs(dir));
        expectUsageError(r, {"start", "'" + start + "'"}, dir);
    }
}

TEST(PlanCli, OutputDirectoryThatDoesNotExist)
{
    const std::string dir = outDir();
    const std::string missing = tempDir() + "/no-such-dir";
    // The missing folder for either output: the other, writable one stays empty.
    Result r = plan(roadQuery() + std::vector<std::string>{"--path", missing + "/path.csv", "--image", dir + "/p.png"});
    expectUsageError(r, {missing + "/path.csv", "--path"}, dir);
    r = plan(roadQuery() + std::vector<std::string>{"--path", dir + "/path.csv", "--image", missing + "/p.png"});
    expectUsageError(r, {missing + "/p.png", "--image"}, dir);
    EXPECT_FALSE(fs::exists(missing));
}

TEST(PlanCli, UnknownOption)
{
    const std::string dir = outDir();
    const Result r = plan(roadQuery() + outputs(dir) + std::vector<std::string>{"--bogus-option", "1"});
    expectUsageError(r, {"--bogus-option"}, dir);
}

TEST(PlanCli, OtherBadArguments)
{
    struct Case
    {
        std::vector<std::string> extra;
        std::string needle;
    };
    const std::vector<Case> cases = {
        {{"--cost", "cheap"}, "cheap"},
        {{"--time", "0"}, "--time"},
        {{"--time", "-1"}, "--time"},
        {{"--seed", "abc"}, "seed"},
    };
    for (const auto &c : cases)
    {
        SCOPED_TRACE(c.extra[0] + " " + c.extra[1]);
        const std::string dir = outDir();
        expectUsageError(plan(roadQuery() + outputs(dir) + c.extra), {c.needle}, dir);
    }
    const std::string dir = outDir();
    expectUsageError(
        plan(std::vector<std::string>{"--map", roadPng(), "--legend", "paper", "--goal", "37,5"} + outputs(dir)),
        {"start"}, dir);
}

TEST(PlanCli, ImageFormatWithoutWriter)
{
    const std::string dir = outDir();
    const Result r = plan(roadQuery() +
                          std::vector<std::string>{"--path", dir + "/path.csv", "--image", dir + "/path.nosuchformat"});
    expectUsageError(r, {"--image", dir + "/path.nosuchformat"}, dir);
    EXPECT_EQ(r.err.find(".tmp"), std::string::npos) << "the message names a temporary file: " << r.err;
}

TEST(PlanCli, FailureWhileCommittingOutputsLeavesNothing)
{
    // The image's final name is taken by a folder: both outputs are written under temporary
    // names, the CSV is renamed into place, the image cannot be. Neither output nor any
    // temporary file may remain.
    const std::string dir = outDir();
    fs::create_directory(dir + "/taken.png");
    const Result r =
        plan(roadQuery() + std::vector<std::string>{"--path", dir + "/path.csv", "--image", dir + "/taken.png"});
    EXPECT_EQ(r.code, 2) << describe(r);
    const auto errLines = lines(r.err);
    ASSERT_EQ(errLines.size(), 1u) << describe(r);
    EXPECT_EQ(errLines[0].rfind("terraplan: error: ", 0), 0u) << describe(r);
    EXPECT_NE(errLines[0].find(dir + "/taken.png"), std::string::npos) << describe(r);
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"taken.png"});
    EXPECT_TRUE(fs::is_empty(dir + "/taken.png"));

    // The other way round: the CSV's name is taken, nothing is renamed.
    const std::string dir2 = outDir();
    fs::create_directory(dir2 + "/taken.csv");
    const Result r2 =
        plan(roadQuery() + std::vector<std::string>{"--path", dir2 + "/taken.csv", "--image", dir2 + "/path.png"});
    EXPECT_EQ(r2.code, 2) << describe(r2);
    EXPECT_EQ(lines(r2.err).size(), 1u) << describe(r2);
    EXPECT_EQ(filesIn(dir2), std::vector<std::string>{"taken.csv"});
}

// ---------------------------------------------------------------------------------------------
// No path

TEST(PlanCli, UnreachableGoalExitsOneWithoutOutputs)
{
    const std::string dir = outDir();
    const std::vector<std::string> query = {"--map",   islandsPng(), "--legend", "paper",
                                            "--start", "5,5",        "--goal",   "30,20"};
    const Result r = plan(query + outputs(dir));
    EXPECT_EQ(r.code, 1) << describe(r);
    const auto f = report(r.out);
    ASSERT_EQ(f.count("status"), 1u) << r.out;
    EXPECT_NE(f.at("status"), "Exact solution");
    EXPECT_FALSE(f.at("status").empty());
    EXPECT_EQ(f.at("cost"), "null");
    EXPECT_EQ(f.at("path_cells"), "-");
    EXPECT_TRUE(filesIn(dir).empty()) << ::testing::PrintToString(filesIn(dir));

    const Result j = plan(query + outputs(dir) + std::vector<std::string>{"--json"});
    EXPECT_EQ(j.code, 1) << describe(j);
    const auto jf = parseJsonObject(j.out);
    EXPECT_EQ(jf.size(), 8u) << j.out;
    EXPECT_NE(jf.count("status") ? jf.at("status") : "", "Exact solution");
    EXPECT_EQ(jf.count("cost") ? jf.at("cost") : "", "null");
    EXPECT_EQ(jf.count("path_cells") ? jf.at("path_cells") : "", "null");
    EXPECT_TRUE(filesIn(dir).empty()) << ::testing::PrintToString(filesIn(dir));
}

// ---------------------------------------------------------------------------------------------
// Nothing of the user's is lost

using terraplan::test::runCli;
using terraplan::test::shellQuoted;

namespace
{
    /** Shell lines that wait (up to 10 s) until process $p catches SIGINT: a signal sent before
        would meet the shell's SIG_IGN for background jobs. */
    const char *const WAIT_UNTIL_CATCHING =
        "for i in $(seq 1 200); do grep -qE '^SigCgt:[[:space:]]*[0-9a-f]*[2367abef]$' /proc/$p/status && break; "
        "sleep 0.05; done; ";
}  // namespace

TEST(PlanCli, ExistingOutputSurvivesARefusedRun)
{
    // mkdir k k/dir.png; echo OLD > k/p.csv; plan --path k/p.csv --image k/dir.png
    const std::string dir = outDir();
    fs::create_directory(dir + "/dir.png");
    {
        std::ofstream(dir + "/p.csv") << "OLD\n";
    }
    const Result r =
        plan(roadQuery() + std::vector<std::string>{"--path", dir + "/p.csv", "--image", dir + "/dir.png"});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_EQ(lines(r.err).size(), 1u) << describe(r);
    EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
    EXPECT_EQ(readFile(dir + "/p.csv"), "OLD\n");
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"dir.png", "p.csv"}));
}

TEST(PlanCli, OneFileForTwoOutputsIsRefused)
{
    const std::string dir = outDir();
    {
        std::ofstream(dir + "/x.png") << "MINE";
    }
    fs::create_symlink(dir + "/x.png", dir + "/link.png");
    for (const auto &image : {dir + "/x.png", dir + "/link.png"})
    {
        SCOPED_TRACE(image);
        const Result r = plan(roadQuery() + std::vector<std::string>{"--path", dir + "/x.png", "--image", image});
        EXPECT_EQ(r.code, 2) << describe(r);
        EXPECT_EQ(lines(r.err).size(), 1u) << describe(r);
        EXPECT_NE(r.err.find("the same file"), std::string::npos) << r.err;
        EXPECT_EQ(readFile(dir + "/x.png"), "MINE");
    }
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"link.png", "x.png"}));
}

TEST(PlanCli, AnOutputNamingAnInputIsRefused)
{
    const std::string map = terraplan::test::writeTextFile("input_copy.png", readFile(roadPng()));
    const std::string before = readFile(map);
    const Result r = plan(
        std::vector<std::string>{"--map", map, "--legend", "paper", "--start", "2,5", "--goal", "37,5", "--path", map});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_NE(r.err.find("input --map"), std::string::npos) << r.err;
    EXPECT_EQ(readFile(map), before);
}

TEST(PlanCli, ASuccessfulRunReplacesItsOwnOutputs)
{
    const std::string dir = outDir();
    {
        std::ofstream(dir + "/path.csv") << "OLD\n";
    }
    const Result r = plan(roadQuery() + outputs(dir));
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_EQ(readFile(dir + "/path.csv").rfind("x,y", 0), 0u);
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"path.csv", "path.png"}));
}

TEST(PlanCli, AFullDiskIsReportedWithTheFinalName)
{
    // A 64 KiB tmpfs in a private mount namespace, filled to 56 kB.
    const std::string dir = outDir();
    const std::string mnt = dir + "/small";
    fs::create_directory(mnt);
    const std::string probe =
        "unshare -rm sh -c " + shellQuoted("mount -t tmpfs -o size=64k tmpfs " + shellQuoted(mnt) + " && echo ok");
    if (runCli("sh", {"-c", probe}).out != "ok\n")
        GTEST_SKIP() << "cannot mount a small tmpfs here (unshare -rm): the full-disk case is not run";
    std::string args;
    for (const auto &a : roadQuery())
        args += " " + shellQuoted(a);
    const std::string inside =
        "mount -t tmpfs -o size=64k tmpfs " + shellQuoted(mnt) + " && echo OLD > " + shellQuoted(mnt + "/p.png") +
        " && head -c 56000 /dev/zero > " + shellQuoted(mnt + "/fill") + " && " + shellQuoted(TERRAPLAN_BINARY) +
        " plan" + args + " --path " + shellQuoted(mnt + "/p.csv") + " --image " + shellQuoted(mnt + "/p.png") +
        " >/dev/null; echo rc=$?; cat " + shellQuoted(mnt + "/p.png") + "; ls -A " + shellQuoted(mnt);
    // The disk is nearly full: the CSV may fit, the picture does not.
    const auto r = runCli("sh", {"-c", "unshare -rm sh -c " + shellQuoted(inside)});
    EXPECT_NE(r.out.find("rc=2"), std::string::npos) << r.out << r.err;
    EXPECT_NE(r.err.find(mnt + "/p.png: cannot write (no space left on device)"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(".tmp"), std::string::npos) << r.err;
    // The old file is still there and nothing else is.
    EXPECT_NE(r.out.find("OLD\nfill\np.png\n"), std::string::npos) << r.out;
}

TEST(PlanCli, InterruptedPlanWritesNothing)
{
    const std::string dir = outDir();
    std::string args;
    for (const auto &a : roadQuery())
        args += " " + shellQuoted(a);
    for (const auto &[signal, code] : {std::make_pair("INT", 130), std::make_pair("TERM", 143)})
    {
        SCOPED_TRACE(signal);
        // RRT* with a long limit runs until the signal.
        const auto r = runCli(
            "sh", {"-c", shellQuoted(TERRAPLAN_BINARY) + " plan" + args + " --planner RRTstar --time 60 --path " +
                             shellQuoted(dir + "/p.csv") + " --image " + shellQuoted(dir + "/p.png") + " & p=$!; " +
                             WAIT_UNTIL_CATCHING + "sleep 0.3; kill -" + signal + " $p; wait $p; echo rc=$?"});
        EXPECT_NE(r.out.find("rc=" + std::to_string(code)), std::string::npos) << r.out << r.err;
        EXPECT_NE(r.err.find("interrupted by SIG" + std::string(signal) + "; nothing written"), std::string::npos)
            << r.err;
        EXPECT_TRUE(filesIn(dir).empty()) << ::testing::PrintToString(filesIn(dir));
    }
}

TEST(PlanCli, TimingsLineNamesEveryPhase)
{
    auto args = roadQuery();
    args.push_back("--timings");
    const Result r = plan(args);
    ASSERT_EQ(r.code, 0) << describe(r);
    const std::string prefix = "terraplan: timings: ";
    ASSERT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    std::istringstream words(r.err.substr(prefix.size()));
    std::map<std::string, double> phase;
    for (std::string key; words >> key;)
        words >> phase[key];
    for (const char *key : {"load_s", "prepare_s", "search_s", "write_s", "total_s"})
    {
        ASSERT_EQ(phase.count(key), 1u) << "no " << key << " in " << r.err;
        EXPECT_GE(phase[key], 0.0) << key;
    }
    EXPECT_EQ(phase.size(), 5u) << r.err;
    EXPECT_GE(phase["total_s"], phase["load_s"] + phase["prepare_s"] + phase["search_s"] - 1e-5);
}
