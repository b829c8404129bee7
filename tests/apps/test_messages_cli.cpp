// Messages that say what is wrong (issue 10, section 5): the real binary on bad input prints one
// line on stderr that names the file to blame and the cause, and exits 2. Nothing else: no GDAL,
// libtiff, libpng or OpenCV lines of their own.
#include "tests/support/CliRunner.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using terraplan::test::CliResult;
using terraplan::test::readFile;
using terraplan::test::tempDir;

namespace
{
    CliResult run(const std::string &command, const std::vector<std::string> &args)
    {
        return terraplan::test::runCommand(TERRAPLAN_BINARY, command, args);
    }

    using terraplan::test::describe;

    bool has(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    /** Exit code 2 and exactly one line on stderr, ours; returns that line. */
    std::string oneErrorLine(const CliResult &r)
    {
        EXPECT_EQ(r.code, 2) << describe(r);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << describe(r);
        EXPECT_EQ(r.err.rfind("terraplan: error: ", 0), 0u) << describe(r);
        return r.err;
    }

    /** 10 x 8, every cell road (grey 255). */
    const std::string &allRoads()
    {
        static const std::string path =
            terraplan::test::writeImage("msg_roads.png", 10, 8, 1, std::vector<std::uint8_t>(80, 255));
        return path;
    }

    /** 10 x 8 DEM, flat at 1 m, no data (NaN) at cells (5, 3) and (7, 6). */
    const std::string &holeyDem()
    {
        static const std::string path = []
        {
            std::vector<float> z(80, 1.f);
            z[3 * 10 + 5] = std::numeric_limits<float>::quiet_NaN();
            z[6 * 10 + 7] = std::numeric_limits<float>::quiet_NaN();
            return terraplan::test::writeFloatTiff("msg_dem.tif", 10, 8, z);
        }();
        return path;
    }

    std::vector<std::string> terrainArgs(const std::string &start, const std::string &goal)
    {
        return {"--roads", allRoads(), "--dem", holeyDem(), "--cell-size", "1", "--start", start, "--goal", goal};
    }

    std::string fileBytes(const std::string &path)
    {
        return readFile(path);
    }

    std::string writeBytes(const std::string &name, const std::string &bytes)
    {
        const std::string path = tempDir() + "/" + name;
        std::ofstream(path, std::ios::binary) << bytes;
        return path;
    }

    /** A valid image of \e name's format (PNG, JPEG, TIFF by extension), 32 x 32 grey road. */
    std::string validImage(const std::string &name)
    {
        return terraplan::test::writeImage(name, 32, 32, 1, std::vector<std::uint8_t>(32 * 32, 255));
    }

    std::uint16_t u16(const std::string &b, std::size_t at)
    {
        return static_cast<std::uint16_t>(static_cast<unsigned char>(b.at(at)) |
                                          (static_cast<unsigned char>(b.at(at + 1)) << 8));
    }

    std::uint32_t u32(const std::string &b, std::size_t at)
    {
        return static_cast<std::uint32_t>(u16(b, at)) | (static_cast<std::uint32_t>(u16(b, at + 2)) << 16);
    }

    /** A georeferenced Float32 GeoTIFF whose first GeoKey claims 61 values where 1 is legal:
        GDAL opens it, complains (three lines of its own on stderr by default) and ignores the
        GeoTIFF tags. Little-endian classic TIFF, as GDAL writes it here. */
    std::string corruptGeoKeysTiff(const std::string &name, int width = 10)
    {
        const auto path = terraplan::test::writeFloatTiff(
            name + ".orig.tif", width, 8, std::vector<float>(static_cast<std::size_t>(width) * 8, 1.f), std::nullopt,
            std::array<double, 6>{{500000, 1, 0, 4000008, 0, -1}}, 32633);
        std::string b = fileBytes(path);
        EXPECT_EQ(b.substr(0, 4), std::string("II*\0", 4)) << "not a little-endian classic TIFF";
        const std::uint32_t ifd = u32(b, 4);
        const std::uint16_t entries = u16(b, ifd);
        for (std::uint16_t i = 0; i < entries; ++i)
        {
            const std::size_t e = ifd + 2 + 12 * static_cast<std::size_t>(i);
            if (u16(b, e) != 34735)  // GeoKeyDirectoryTag: SHORTs, header of 4, then keys of 4
                continue;
            const std::size_t keys = u32(b, e + 8);
            const std::size_t firstKey = keys + 4 * 2;
            EXPECT_EQ(u16(b, firstKey + 2), 0) << "first GeoKey is not a SHORT held in place";
            b[firstKey + 4] = 61;  // Count: 61
            b[firstKey + 5] = 0;
            return writeBytes(name, b);
        }
        ADD_FAILURE() << "no GeoKeyDirectoryTag in " << path;
        return path;
    }
}  // namespace

// --- 1. A hole in the DEM under a query blames the DEM --------------------------------------

TEST(MessagesCli, StartOnADemHoleBlamesTheDem)
{
    const auto line = oneErrorLine(run("plan", terrainArgs("5,3", "1,1")));
    EXPECT_TRUE(has(line, "start (5,3)")) << line;
    EXPECT_TRUE(has(line, holeyDem())) << line;
    EXPECT_TRUE(has(line, "no elevation")) << line;
    EXPECT_FALSE(has(line, "blocked cell")) << line;
}

TEST(MessagesCli, GoalOnADemHoleBlamesTheDem)
{
    const auto line = oneErrorLine(run("plan", terrainArgs("1,1", "7,6")));
    EXPECT_TRUE(has(line, "goal (7,6)")) << line;
    EXPECT_TRUE(has(line, holeyDem())) << line;
    EXPECT_TRUE(has(line, "no elevation")) << line;
    EXPECT_FALSE(has(line, "blocked cell")) << line;
}

TEST(MessagesCli, ABlockedRoadCellOnTerrainStillBlamesTheRoads)
{
    std::vector<std::uint8_t> px(80, 255);
    px[2 * 10 + 4] = 0;
    const auto roads = terraplan::test::writeImage("msg_roads_wall.png", 10, 8, 1, px);
    const auto line = oneErrorLine(
        run("plan", {"--roads", roads, "--dem", holeyDem(), "--cell-size", "1", "--start", "4,2", "--goal", "1,1"}));
    EXPECT_TRUE(has(line, "blocked cell of " + roads)) << line;
}

TEST(MessagesCli, BenchQueryOnADemHoleBlamesTheDem)
{
    const auto cfg = terraplan::test::writeTextFile("msg_dem_hole.cfg", "[problem]\nroads = " + allRoads() +
                                                                            "\ndem = " + holeyDem() +
                                                                            "\ncell_size = 1\n[query.hole]\n"
                                                                            "start = 1,1\ngoal = 5,3\n"
                                                                            "[planner.GridAStar]\n");
    const auto line = oneErrorLine(run("bench", {cfg, "--output", tempDir() + "/msg_dem_hole_out"}));
    EXPECT_TRUE(has(line, cfg + ": [query.hole] goal:")) << line;
    EXPECT_TRUE(has(line, holeyDem())) << line;
    EXPECT_TRUE(has(line, "no elevation")) << line;
    EXPECT_FALSE(fs::exists(tempDir() + "/msg_dem_hole_out"));
}

// --- 2. Scaled elevations that overflow, and what z scales are valid ---------------------

TEST(MessagesCli, AHugeZScaleSaysTheElevationsOverflow)
{
    auto args = terrainArgs("1,1", "2,2");
    args.insert(args.end(), {"--z-scale", "1e308"});
    const auto line = oneErrorLine(run("plan", args));
    EXPECT_TRUE(has(line, holeyDem())) << line;
    EXPECT_TRUE(has(line, "overflows")) << line;
    EXPECT_TRUE(has(line, "z scale 1e+308")) << line;
    EXPECT_TRUE(has(line, "z offset 0")) << line;
    EXPECT_FALSE(has(line, "nodata")) << line;
}

TEST(MessagesCli, AHugeZOffsetSaysTheElevationsOverflow)
{
    auto args = terrainArgs("1,1", "2,2");
    args.insert(args.end(), {"--z-offset", "-1e39"});
    const auto line = oneErrorLine(run("plan", args));
    EXPECT_TRUE(has(line, "overflows")) << line;
    EXPECT_TRUE(has(line, "z offset -1e+39")) << line;
}

TEST(MessagesCli, ZeroOrNanZScaleIsRefusedNegativeIsDepthData)
{
    for (const char *bad : {"0", "nan"})
    {
        auto args = terrainArgs("1,1", "2,2");
        args.insert(args.end(), {"--z-scale", bad});
        const auto line = oneErrorLine(run("plan", args));
        EXPECT_TRUE(has(line, holeyDem() + ": z scale " + bad)) << line;
        EXPECT_TRUE(has(line, "non-zero")) << line;
    }
    // Depths (z = -depth) are a valid DEM: a flat one plans as on the road map.
    auto args = terrainArgs("1,1", "2,2");
    args.insert(args.end(), {"--z-scale", "-1"});
    const auto r = run("plan", args);
    EXPECT_EQ(r.code, 0) << describe(r);
    EXPECT_EQ(r.err, "") << describe(r);
}

// --- 3. Corrupt rasters: our one line with GDAL's reason, nothing of GDAL's own ----------

TEST(MessagesCli, TruncatedAndCorruptRastersAreOneLineNamingTheFile)
{
    for (const std::string ext : {"png", "jpg", "tif"})
    {
        const std::string good = fileBytes(validImage("msg_valid." + ext));
        ASSERT_GT(good.size(), 64u);
        std::string corrupt = good;
        for (std::size_t i = 12; i < 40; ++i)
            corrupt[i] = static_cast<char>(corrupt[i] ^ 0x5a);
        for (const auto &bad : {writeBytes("msg_truncated." + ext, good.substr(0, good.size() / 2)),
                                writeBytes("msg_corrupt." + ext, corrupt)})
        {
            const auto line = oneErrorLine(run("plan", {"--mask", bad, "--start", "1,1", "--goal", "5,5"}));
            EXPECT_TRUE(has(line, bad + ": ")) << line;
            EXPECT_TRUE(has(line, "not a readable raster") || has(line, "cannot read band")) << line;
            EXPECT_TRUE(has(line, "(GDAL: ")) << line;
        }
    }
}

TEST(MessagesCli, ATruncatedDemIsOneLineNamingTheFile)
{
    const std::string good = fileBytes(holeyDem());
    const auto bad = writeBytes("msg_truncated_dem.tif", good.substr(0, good.size() * 2 / 3));
    const auto line = oneErrorLine(
        run("plan", {"--roads", allRoads(), "--dem", bad, "--cell-size", "1", "--start", "1,1", "--goal", "2,2"}));
    EXPECT_TRUE(has(line, bad + ": ")) << line;
    EXPECT_TRUE(has(line, "(GDAL: ")) << line;
}

TEST(MessagesCli, CorruptGeoTiffTagsAreOneNoteNotGdalsOwnLines)
{
    const auto dem = corruptGeoKeysTiff("msg_geokeys.tif");
    const auto r =
        run("plan", {"--roads", allRoads(), "--dem", dem, "--cell-size", "1", "--start", "1,1", "--goal", "2,2"});
    EXPECT_EQ(r.code, 0) << describe(r);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << describe(r);
    EXPECT_EQ(r.err.rfind("terraplan: note: GDAL: ", 0), 0u) << describe(r);
    EXPECT_TRUE(has(r.err, "GeoTIFF tags apparently corrupt")) << describe(r);
    EXPECT_FALSE(has(r.err, "ERROR 1")) << describe(r);
    EXPECT_FALSE(has(r.err, "Warning 1")) << describe(r);
}

TEST(MessagesCli, CorruptGeoTiffTagsBeforeAnErrorJoinTheErrorLine)
{
    // A DEM of another size than the (not georeferenced) roads: our error, with GDAL's first
    // complaint about the file at the end of the same line.
    const auto dem = corruptGeoKeysTiff("msg_geokeys_wide.tif", 12);
    const auto line =
        oneErrorLine(run("plan", {"--roads", allRoads(), "--dem", dem, "--start", "1,1", "--goal", "2,2"}));
    EXPECT_TRUE(has(line, dem + ": DEM is 12 x 8 cells")) << line;
    EXPECT_TRUE(has(line, "(GDAL: Key ")) << line;
}

// --- 4. Config and legend text echoed with control bytes escaped -------------------------

TEST(MessagesCli, ANulInABenchConfigIsShownEscaped)
{
    const auto cfg =
        terraplan::test::writeTextFile("msg_nul.cfg", std::string("[problem]\nmap = ") + allRoads() +
                                                          "\n[benchmark]\n" + std::string("ti\0me_limit = 3\n", 16) +
                                                          "[query.a]\nstart = 1,1\ngoal = 2,2\n[planner.GridAStar]\n");
    ASSERT_NE(readFile(cfg).find('\0'), std::string::npos);
    const auto line = oneErrorLine(run("bench", {cfg}));
    EXPECT_TRUE(has(line, cfg + ":4:")) << line;
    EXPECT_TRUE(has(line, "ti\\x00me_limit = 3")) << line;
    EXPECT_TRUE(has(line, "control byte")) << line;
}

TEST(MessagesCli, ANulInALegendIsShownEscaped)
{
    const auto legend = terraplan::test::writeTextFile("msg_nul.legend", std::string("0-9 2\0"
                                                                                     "21-255 0-9 1\n",
                                                                                     19));
    const auto line =
        oneErrorLine(run("plan", {"--map", allRoads(), "--legend", legend, "--start", "1,1", "--goal", "2,2"}));
    EXPECT_TRUE(has(line, legend + ":1:")) << line;
    EXPECT_TRUE(has(line, "'2\\x0021-255'")) << line;
}

TEST(MessagesCli, ControlBytesInAPointAreShownEscaped)
{
    const auto r = run("plan", {"--mask", allRoads(), "--start", "1\x1b[31m,1", "--goal", "2,2"});
    const auto line = oneErrorLine(r);
    EXPECT_TRUE(has(line, "start '1\\x1b[31m,1'")) << line;
    EXPECT_FALSE(has(line, "\x1b")) << line;
}

// --- 5. Number messages say exactly what is accepted -------------------------------------

TEST(MessagesCli, BenchNumbersSayWhatIsAccepted)
{
    struct Case
    {
        const char *line;
        const char *says;
    };
    for (const Case &c : {Case{"run_count = -3", "run_count: '-3' is not a whole number from 1 to 4294967295"},
                          Case{"run_count = 0", "run_count: '0' is not a whole number from 1 to 4294967295"},
                          Case{"seed = 5e9", "seed: '5e9' is not a whole number from 0 to 4294967295"},
                          Case{"seed = -1", "seed: '-1' is not a whole number from 0 to 4294967295"},
                          Case{"time_limit = -1", "time_limit: '-1' is not a number of seconds > 0"},
                          Case{"memory_limit = 0", "memory_limit: '0' is not a number of megabytes > 0"}})
    {
        const auto cfg = terraplan::test::writeTextFile(
            "msg_numbers.cfg", "[problem]\nmap = " + allRoads() + "\n[benchmark]\n" + c.line +
                                   "\n[query.a]\nstart = 1,1\ngoal = 2,2\n[planner.GridAStar]\n");
        const auto line = oneErrorLine(run("bench", {cfg}));
        EXPECT_TRUE(has(line, cfg + ":4: [benchmark] " + c.says)) << line;
    }
}

// --- 6. Hostile input: one line naming the file and the problem ---------------------------

TEST(MessagesCli, DirectoriesEmptyAndEndlessFilesAreOneLineNamingTheFile)
{
    const std::string dir = tempDir() + "/msg_a_dir";
    fs::create_directories(dir);
    const auto empty = terraplan::test::writeTextFile("msg_empty.cfg", "");
    struct Case
    {
        std::string command;
        std::vector<std::string> args;
        std::string says;
    };
    const std::vector<Case> cases{
        {"plan", {"--map", dir, "--start", "1,1", "--goal", "2,2"}, dir + ": is a directory"},
        {"plan", {"--map", ".", "--start", "1,1", "--goal", "2,2"}, ".: is a directory"},
        {"plan",
         {"--mask", allRoads(), "--dem", dir, "--cell-size", "1", "--start", "1,1", "--goal", "2,2"},
         dir + ": is a directory"},
        {"plan",
         {"--map", allRoads(), "--legend", dir, "--start", "1,1", "--goal", "2,2"},
         dir + ": is a directory, not a legend file"},
        {"plan",
         {"--map", allRoads(), "--legend", "/dev/zero", "--start", "1,1", "--goal", "2,2"},
         "/dev/zero: is over 16 MiB"},
        {"plan",
         {"--map", allRoads(), "--legend", dir + "/missing.legend", "--start", "1,1", "--goal", "2,2"},
         dir + "/missing.legend: cannot open the legend file (No such file or directory)"},
        {"plan",
         {"--map", dir + "/missing.png", "--start", "1,1", "--goal", "2,2"},
         dir + "/missing.png: cannot open: No such file or directory"},
        {"bench", {dir}, dir + ": is a directory, not a config file"},
        {"bench", {empty}, empty + ": the config file is empty"},
    };
    for (const auto &c : cases)
    {
        const auto line = oneErrorLine(run(c.command, c.args));
        EXPECT_TRUE(has(line, c.says)) << line;
    }
}

TEST(MessagesCli, AFifoAsMapIsRefusedNotWaitedOn)
{
    const std::string fifo = tempDir() + "/msg_fifo.png";
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // Under timeout: GDAL used to wait for a writer for ever.
    const auto r = terraplan::test::runCli(
        "timeout", {"20", TERRAPLAN_BINARY, "plan", "--map", fifo, "--start", "1,1", "--goal", "2,2"});
    const auto line = oneErrorLine(r);
    EXPECT_TRUE(has(line, fifo + ": is a FIFO")) << line;
}

TEST(MessagesCli, ALineBreakInAFileNameStaysOnOneLine)
{
    const auto bad = writeBytes("msg_new\nline.png", "not an image\n");
    const auto line = oneErrorLine(run("plan", {"--map", bad, "--start", "1,1", "--goal", "2,2"}));
    EXPECT_TRUE(has(line, tempDir() + "/msg_new\\nline.png: not a readable raster")) << line;
}
