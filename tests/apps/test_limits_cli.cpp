// Limits instead of exhaustion, run as a user runs the binary: rasters whose header claims more
// cells than fit are refused before any pixel is read (one line naming the file and the sizes),
// huge and infinite time limits mean no limit instead of an overflowed one that expires at once,
// counts and seeds are whole numbers (not "-1" wrapped to 2^32 - 1), a point too large for any
// map is refused as such, and synth refuses a relief beyond the DEM's floats.
//
// The tests with oversized headers run the binary under `ulimit -v`, so that a regression fails
// with an allocation error instead of eating the machine's memory.

#include "tests/support/CliRunner.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using terraplan::test::CliResult;
using terraplan::test::readFile;
using terraplan::test::runCli;
using terraplan::test::shellQuoted;
using terraplan::test::tempDir;

namespace
{
    /** The address-space limit the oversized-header runs get [kB]: far above what the binary
        needs for the small maps here, far below what the claimed sizes would allocate. */
    const std::string ULIMIT_KB = "2000000";

    using terraplan::test::describe;

    using Args = std::vector<std::string>;

    Args operator+(Args a, const Args &b)
    {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    }

    /** `terraplan <args> <more>` as is. */
    CliResult run(const Args &args, const Args &more = {})
    {
        return runCli(TERRAPLAN_BINARY, args + more);
    }

#if defined(__SANITIZE_ADDRESS__)
    /** AddressSanitizer reserves terabytes of address space at start: no `ulimit -v` for it. */
    constexpr bool ADDRESS_SANITIZER = true;
#else
    constexpr bool ADDRESS_SANITIZER = false;
#endif

    /** `terraplan <args>` under `ulimit -v <kilobytes>` (as is in an AddressSanitizer build,
        where the size checks alone must refuse, MemAvailable being the binding limit). */
    CliResult runLimited(const Args &args, const Args &more = {}, const std::string &kilobytes = ULIMIT_KB)
    {
        if (ADDRESS_SANITIZER)
            return run(args, more);
        const Args shell{"-c", "ulimit -v " + kilobytes + " && exec " + shellQuoted(TERRAPLAN_BINARY) + " \"$@\"",
                         "sh"};
        return runCli("/bin/sh", shell + args + more);
    }

    /** Bad input: exit code 2, one line on stderr "terraplan: error: ..." with every needle,
        nothing on stdout. */
    void expectOneLineError(const CliResult &r, const std::vector<std::string> &needles)
    {
        EXPECT_EQ(r.code, 2) << describe(r);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << describe(r);
        EXPECT_EQ(r.err.rfind("terraplan: error: ", 0), 0u) << describe(r);
        for (const auto &n : needles)
            EXPECT_NE(r.err.find(n), std::string::npos) << "message lacks '" << n << "': " << r.err;
        EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
        EXPECT_EQ(r.out, "") << describe(r);
    }

    /** CRC-32 (ISO-HDLC, as PNG chunks use it). */
    std::uint32_t crc32(const std::string &bytes)
    {
        std::uint32_t crc = 0xffffffffu;
        for (unsigned char c : bytes)
        {
            crc ^= c;
            for (int k = 0; k < 8; ++k)
                crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
        }
        return crc ^ 0xffffffffu;
    }

    void putBigEndian(std::string &bytes, std::size_t at, std::uint32_t v)
    {
        for (int i = 0; i < 4; ++i)
            bytes[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xffu);
    }

    /** A valid 1 x 1 PNG (\e bands 1 or 3) whose IHDR then claims \e width x \e height pixels,
        with the chunk's CRC recomputed: a file of a few dozen bytes that GDAL opens as a raster
        of that size (its pixel data ends after the first row). */
    std::string claimingPng(const std::string &name, std::uint32_t width, std::uint32_t height, int bands)
    {
        const std::string small = terraplan::test::writeImage(
            "small_" + name, 1, 1, bands, std::vector<std::uint8_t>(static_cast<std::size_t>(bands), 255));
        std::string png = readFile(small);
        EXPECT_EQ(png.substr(12, 4), "IHDR");
        putBigEndian(png, 16, width);
        putBigEndian(png, 20, height);
        putBigEndian(png, 29, crc32(png.substr(12, 17)));  // over the chunk type and its 13 data bytes
        const std::string path = tempDir() + "/" + name;
        std::ofstream(path, std::ios::binary) << png;
        return path;
    }

    /** The 100000 x 100000 header of the issue: 10^10 cells, more than any map can index. */
    const std::string &hugePng()
    {
        static const std::string path = claimingPng("huge.png", 100000, 100000, 3);
        return path;
    }

    /** 60000 x 60000 = 3.6e9 cells: indexable, but about 144 GB to load and plan on. */
    const std::string &bigRgbPng()
    {
        static const std::string path = claimingPng("big_rgb.png", 60000, 60000, 3);
        return path;
    }

    const std::string &bigGreyPng()
    {
        static const std::string path = claimingPng("big_grey.png", 60000, 60000, 1);
        return path;
    }

    constexpr int W = 40;
    constexpr int H = 30;

    /** W x H, paper colours: white (100) ground with a green (1) road along row 5 and column 30. */
    const std::string &smallMap()
    {
        static const std::string path = []
        {
            std::vector<std::uint8_t> px;
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x)
                {
                    const std::uint8_t rb = (y == 5 || x == 30) ? 0 : 255;
                    px.insert(px.end(), {rb, 255, rb});
                }
            return terraplan::test::writeImage("limits_map.png", W, H, 3, px);
        }();
        return path;
    }

    /** 600 x 600, paper colours: white ground, green roads on every tenth row and column. A
        GridDijkstra run on it takes milliseconds, long enough for OMPL's Benchmark, which checks
        the termination condition from another thread every 0.1 s, to see a limit that expired at
        once. */
    const std::string &largeMap()
    {
        static const std::string path = []
        {
            const int n = 600;
            std::vector<std::uint8_t> px;
            px.reserve(3 * n * n);
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x)
                {
                    const std::uint8_t rb = (y % 10 == 0 || x % 10 == 0) ? 0 : 255;
                    px.insert(px.end(), {rb, 255, rb});
                }
            return terraplan::test::writeImage("limits_large.png", n, n, 3, px);
        }();
        return path;
    }

    /** W x H, all road (white on black would block nothing). */
    const std::string &smallMask()
    {
        static const std::string path =
            terraplan::test::writeImage("limits_mask.png", W, H, 1, std::vector<std::uint8_t>(W * H, 255));
        return path;
    }

    /** A fresh, empty folder for the current test. */
    std::string freshDir(const std::string &tag)
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        const std::string dir = tempDir() + "/limits_" + info->name() + "_" + tag;
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    std::vector<std::string> query()
    {
        return {"--start", "1,5", "--goal", "30,25"};
    }

    /** A bench config on the small (or large) map: GridDijkstra checking its termination
        condition at every expansion (so that a limit that expired at once would show), \e extra
        in [problem] and \e benchmark in [benchmark]. */
    std::string benchConfig(const std::string &name, const std::string &benchmark, const std::string &extra = "",
                            bool large = false)
    {
        const std::string map = large ? largeMap() : smallMap();
        const std::string goal = large ? "599,599" : "30,25";
        return terraplan::test::writeTextFile(name, "[problem]\nmap = " + map + "\nlegend = paper\n" + extra +
                                                        "\n[query.q]\nstart = 1,5\ngoal = " + goal +
                                                        "\n"
                                                        "[benchmark]\nrun_count = 2\nseed = 3\n" +
                                                        benchmark + "\n[planner.GridDijkstra]\ncheck_interval = 1\n");
    }

    /** Column \e column of table.csv's rows. */
    std::vector<std::string> tableColumn(const std::string &csvPath, const std::string &column)
    {
        std::istringstream in(readFile(csvPath));
        std::string line;
        std::getline(in, line);
        std::vector<std::string> header;
        {
            std::istringstream h(line);
            std::string cell;
            while (std::getline(h, cell, ','))
                header.push_back(cell);
        }
        const auto at = std::find(header.begin(), header.end(), column) - header.begin();
        std::vector<std::string> values;
        while (std::getline(in, line))
        {
            // Quoted cells ("x,y") hold commas: split outside quotes only.
            std::vector<std::string> cells{""};
            bool quoted = false;
            for (char c : line)
            {
                if (c == '"')
                    quoted = !quoted;
                else if (c == ',' && !quoted)
                    cells.emplace_back();
                else
                    cells.back() += c;
            }
            values.push_back(at < static_cast<long>(cells.size()) ? cells[at] : "");
        }
        return values;
    }
}  // namespace

// ---------------------------------------------------------------------------------------------
// 1. Sizes a header claims are checked before any pixel is read.

TEST(LimitsCli, HeaderClaimingTenBillionCellsIsRefusedNamingFileAndSizes)
{
    const auto r = runLimited({"plan", "--map", hugePng(), "--legend", "paper"}, query());
    expectOneLineError(r, {hugePng(), "100000 x 100000", "10000000000 cells", "400.0 GB", "4294967295"});
}

TEST(LimitsCli, HeaderClaimingMoreThanMemoryIsRefusedWithTheOverride)
{
    const auto r = runLimited({"plan", "--map", bigRgbPng(), "--legend", "paper"}, query());
    expectOneLineError(r, {bigRgbPng(), "60000 x 60000", "3600000000 cells", "144.0 GB", "40 bytes per cell",
                           "available", ADDRESS_SANITIZER ? "MemAvailable" : "ulimit -v", "--max-cells N"});
}

TEST(LimitsCli, EveryRasterOfPlanIsChecked)
{
    const std::string big = bigGreyPng();
    const std::vector<std::vector<std::string>> inputs = {
        {"--map", big},                                              // weight raster
        {"--mask", big},                                             // mask, uniform weight
        {"--mask", smallMask(), "--weights", big},                   // weight raster on a mask
        {"--mask", big, "--weights", smallMask()},                   // the mask itself
        {"--map", smallMap(), "--legend", "paper", "--mask", big},   // mask over a map
        {"--roads", smallMask(), "--dem", big, "--cell-size", "1"},  // DEM
    };
    for (const auto &in : inputs)
    {
        const auto r = runLimited(std::vector<std::string>{"plan"} + in + query());
        SCOPED_TRACE(::testing::PrintToString(in));
        expectOneLineError(r, {big, "60000 x 60000", "--max-cells N"});
    }
}

TEST(LimitsCli, MaxCellsLowersAndRaisesTheLimit)
{
    const auto low = run({"plan", "--map", smallMap(), "--legend", "paper", "--max-cells", "1000"}, query());
    expectOneLineError(low, {smallMap(), "40 x 30 = 1200 cells", "limit of 1000 cells"});
    const auto enough = run({"plan", "--map", smallMap(), "--legend", "paper", "--max-cells", "1200"}, query());
    EXPECT_EQ(enough.code, 0) << describe(enough);
    for (const std::string bad : {"0", "-1", "1.5", "lots"})
        expectOneLineError(run({"plan", "--map", smallMap(), "--legend", "paper", "--max-cells", bad}, query()),
                           {"--max-cells must be a whole number", "'" + bad + "'"});
}

TEST(LimitsCli, AnAllocationThatStillFailsNamesWhatWasLoading)
{
    // The override says the raster fits; under the address-space limit it does not: the
    // allocation fails and the one line says where.
    if (ADDRESS_SANITIZER)
        GTEST_SKIP() << "needs an address-space limit, which AddressSanitizer cannot run under";
    const auto r =
        runLimited({"plan", "--map", bigRgbPng(), "--legend", "paper", "--max-cells", "4000000000"}, query());
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << describe(r);
    EXPECT_NE(r.err.find("out of memory while loading the road map " + bigRgbPng()), std::string::npos) << describe(r);
}

TEST(LimitsCli, BenchChecksRasterSizesWithMaxCellsInTheConfigOrOnTheCommandLine)
{
    const std::string cfg = benchConfig("limits_max_cells.cfg", "time_limit = 1", "max_cells = 1000");
    const std::string out = freshDir("out");
    const auto r = run({"bench", cfg, "--output", out + "/results"});
    expectOneLineError(r, {cfg, "[problem]", smallMap(), "1200 cells", "limit of 1000 cells", "max_cells"});
    EXPECT_TRUE(fs::is_empty(out));

    const std::string ok = benchConfig("limits_no_max_cells.cfg", "time_limit = 1");
    const auto flag = run({"bench", ok, "--output", out + "/results", "--max-cells", "1000"});
    expectOneLineError(flag, {ok, smallMap(), "limit of 1000 cells"});
    EXPECT_TRUE(fs::is_empty(out));

    const std::string huge = terraplan::test::writeTextFile(
        "limits_huge.cfg", "[problem]\nmap = " + bigRgbPng() +
                               "\nlegend = paper\n[query.q]\nstart = 1,5\ngoal = 30,25\n[planner.GridAStar]\n");
    const auto big = runLimited({"bench", huge, "--output", out + "/results"});
    expectOneLineError(big, {huge, bigRgbPng(), "60000 x 60000", "max_cells"});
    EXPECT_TRUE(fs::is_empty(out));
}

// ---------------------------------------------------------------------------------------------
// 2. Huge and infinite time limits mean no limit.

TEST(LimitsCli, PlanWithHugeOrInfiniteTimeFindsTheSolution)
{
    // check_interval = 1: the termination condition is asked at the first expansion, so a limit
    // that overflowed into the past (OMPL 1.5.2 with 1e10 s) ends the search as a timeout.
    for (const std::string t : {"1e10", "9e9", "1e308", "inf", "1e400"})
    {
        const auto r = run({"plan", "--map", smallMap(), "--legend", "paper", "--planner", "GridDijkstra", "--set",
                            "check_interval=1", "--time", t, "--json"},
                           query());
        EXPECT_EQ(r.code, 0) << "--time " << t << "\n" << describe(r);
        EXPECT_NE(r.out.find("\"status\": \"Exact solution\""), std::string::npos) << "--time " << t << "\n"
                                                                                   << describe(r);
    }
}

TEST(LimitsCli, PlanRefusesTimeLimitsThatAreNotPositive)
{
    for (const std::string t : {"0", "-1", "nan", "-inf", "soon", "1e-400"})
        expectOneLineError(run({"plan", "--map", smallMap(), "--legend", "paper", "--time", t}, query()),
                           {"--time must be a number of seconds > 0", "'" + t + "'"});
}

TEST(LimitsCli, BenchWithHugeOrInfiniteTimeSolvesEveryRun)
{
    struct Case
    {
        std::string name, benchmark;
        std::vector<std::string> args;
    };
    const std::vector<Case> cases = {{"flag", "time_limit = 1", {"--time", "1e10"}},
                                     {"config_inf", "time_limit = inf", {}}};
    for (const auto &c : cases)
    {
        const std::string cfg = benchConfig("limits_time_" + c.name + ".cfg", c.benchmark, "", true);
        const std::string out = freshDir(c.name) + "/results";
        const auto r = run({"bench", cfg, "--output", out}, c.args);
        ASSERT_EQ(r.code, 0) << c.name << "\n" << describe(r);
        const auto runs = tableColumn(out + "/table.csv", "runs");
        const auto solved = tableColumn(out + "/table.csv", "solved");
        ASSERT_EQ(runs.size(), 1u) << readFile(out + "/table.csv");
        EXPECT_EQ(runs[0], "2") << c.name;
        EXPECT_EQ(solved[0], "2") << c.name << ": " << readFile(out + "/table.csv");
    }
}

TEST(LimitsCli, BenchRefusesTimeLimitsThatAreNotPositive)
{
    const std::string out = freshDir("out");
    const std::string cfg = benchConfig("limits_time_zero.cfg", "time_limit = -inf");
    expectOneLineError(run({"bench", cfg, "--output", out + "/results"}), {cfg, "[benchmark]", "time_limit"});
    const std::string ok = benchConfig("limits_time_ok.cfg", "time_limit = 1");
    expectOneLineError(run({"bench", ok, "--output", out + "/results", "--time", "0"}),
                       {"--time must be a number of seconds > 0", "'0'"});
    EXPECT_TRUE(fs::is_empty(out));
}

// ---------------------------------------------------------------------------------------------
// 3. Counts, shards and seeds are whole numbers; points too large for any map are refused.

TEST(LimitsCli, BenchRefusesNegativeAndMalformedCountsAndShards)
{
    // The map does not exist: a count that passed would end in an error about the map instead
    // (and never start 4294967295 runs).
    const std::string cfg = terraplan::test::writeTextFile(
        "limits_counts.cfg",
        "[problem]\nmap = /nonexistent/map.png\nlegend = paper\n[query.q]\nstart = 1,5\ngoal = 30,25\n"
        "[planner.GridAStar]\n");
    const std::string out = freshDir("out");
    for (const std::string runs : {"-1", "0", "1.5", "4294967296", "many"})
        expectOneLineError(run({"bench", cfg, "--output", out + "/results", "--runs", runs}),
                           {"--runs must be a whole number from 1 to 4294967295", "'" + runs + "'"});
    for (const std::string shard : {"1/-2", "-1/2", "0/2", "3/2", "1/2/3", "1", "1/4294967296"})
        expectOneLineError(run({"bench", cfg, "--output", out + "/results", "--shard", shard}),
                           {"--shard must be I/N with whole numbers 1 <= I <= N", "'" + shard + "'"});
    EXPECT_TRUE(fs::is_empty(out));
}

TEST(LimitsCli, PlanRefusesNegativeSeeds)
{
    for (const std::string seed : {"-1", "4294967296", "1e3"})
        expectOneLineError(run({"plan", "--map", smallMap(), "--legend", "paper", "--seed", seed}, query()),
                           {"--seed must be a whole number from 0 to 4294967295", "'" + seed + "'"});
    EXPECT_EQ(run({"plan", "--map", smallMap(), "--legend", "paper", "--seed", "4294967295"}, query()).code, 0);
}

TEST(LimitsCli, APointTooLargeForAnyMapIsSaidToBeSo)
{
    const auto r =
        run({"plan", "--map", smallMap(), "--legend", "paper", "--start", "99999999999999999999,5", "--goal", "30,25"});
    expectOneLineError(r, {"start 99999999999999999999,5: number too large"});
    EXPECT_EQ(r.err.find("-9223372036854775808"), std::string::npos) << r.err;
    // The largest coordinate is still a point, outside this map.
    expectOneLineError(
        run({"plan", "--map", smallMap(), "--legend", "paper", "--start", "2147483647,5", "--goal", "30,25"}),
        {"start (2147483647,5) is outside"});
}

// ---------------------------------------------------------------------------------------------
// 4. synth: whole seeds, finite reliefs and cell sizes, sizes that fit.

TEST(LimitsCli, SynthRefusesNegativeSeedsAndNonFiniteTerrain)
{
    const std::string out = freshDir("out");
    const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
        {{"--seed", "-1"}, {"--seed must be a whole number from 0 to 18446744073709551615", "'-1'"}},
        {{"--seed", "18446744073709551616"}, {"--seed must be a whole number"}},
        {{"--relief", "1e308"}, {"--relief 1e+308", "beyond the range"}},
        {{"--relief", "inf"}, {"--relief finite"}},
        {{"--cell-size", "inf"}, {"--cell-size must be finite"}},
    };
    for (const auto &c : cases)
    {
        SCOPED_TRACE(::testing::PrintToString(c.first));
        expectOneLineError(run({"synth", "--out", out}, c.first), c.second);
        EXPECT_TRUE(fs::is_empty(out));
    }
}

TEST(LimitsCli, SynthChecksItsSizeAgainstMemory)
{
    const std::string out = freshDir("out");
    // 8192 x 8192 needs about 1.4 GB; an address-space limit of 1 GB leaves less.
    if (ADDRESS_SANITIZER)
        GTEST_SKIP() << "needs an address-space limit, which AddressSanitizer cannot run under";
    const auto r = runLimited({"synth", "--out", out, "--width", "8192", "--height", "8192"}, {}, "1000000");
    expectOneLineError(r, {"--width 8192 --height 8192", "8192 x 8192", "available"});
    EXPECT_TRUE(fs::is_empty(out));
}
