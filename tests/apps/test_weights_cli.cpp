// `terraplan weights` run as a user runs it: synthetic scenes of known surfaces (EPSG:4326 and
// UTM, rectangular cells), the legend, the GeoTIFF's grid, the same bytes twice, `plan --map`
// on the result, and bad input refused with one line, exit 2 and nothing written.

#include <terraplan/maps/RasterWarp.h>
#include <terraplan/maps/RoadMapIO.h>

#include "tests/imagery/SyntheticSurfaces.h"
#include "tests/support/CliRunner.h"
#include "tests/support/JsonReader.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace tt = terraplan::test;
namespace mp = terraplan::maps;

namespace
{
    bool has(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    tt::CliResult weights(std::vector<std::string> args)
    {
        args.insert(args.begin(), "weights");
        return tt::runCli(TERRAPLAN_BINARY, args);
    }

    /** A fresh folder for one test's outputs. */
    std::string outDir(const std::string &name)
    {
        const std::string dir = tt::tempDir() + "/" + name;
        std::filesystem::create_directories(dir);
        return dir;
    }

    /** The share of the scene's road pixels whose weight is the one of their surface (paved 1,
        gravel 5, vegetated 20). */
    double rightWeightShare(const tt::SurfaceScene &s, const std::string &tif)
    {
        const mp::RoadMap map = mp::loadWeightRaster(tif);
        const float expected[3] = {1.f, 5.f, 20.f};
        std::size_t road = 0, right = 0;
        for (int y = 0; y < map.height(); ++y)
            for (int x = 0; x < map.width(); ++x)
            {
                const int t = s.truth[static_cast<std::size_t>(y) * map.width() + x];
                if (t < 0)
                {
                    EXPECT_FALSE(map.isFree(x, y)) << x << "," << y;
                    continue;
                }
                ++road;
                right += map.isFree(x, y) && map.weight(x, y) == expected[t];
            }
        return road ? static_cast<double>(right) / road : 0.0;
    }

    /** One line on stderr, exit 2, and the folder \e dir still empty. */
    void expectRefused(const tt::CliResult &r, const std::string &dir, const std::string &part)
    {
        EXPECT_EQ(r.code, 2) << tt::describe(r);
        EXPECT_TRUE(has(r.err, part)) << tt::describe(r);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << tt::describe(r);
        EXPECT_TRUE(tt::filesIn(dir).empty()) << tt::describe(r);
    }
}  // namespace

TEST(WeightsCli, KMeansAndRulesGiveTheRightWeightsAndTheGridIsTheMasks)
{
    for (const bool nir : {false, true})
        for (const auto &grid : {tt::utmGrid(), tt::geographicGrid()})
        {
            const std::string tag = std::string(nir ? "nir" : "rgb") + std::to_string(grid.epsg);
            const auto scene = tt::writeSurfaceScene("cli_" + tag, grid, nir);
            const std::string dir = outDir("ok_" + tag);
            const std::string rules = tt::writeTextFile("cli_" + tag + ".rules", tt::sceneRules(nir));
            std::vector<std::string> common{"--mask", scene.mask, "--image", scene.image};
            if (nir)
                common.insert(common.end(), {"--nir", "4"});
            // K-means, K = 3 (the default), with a preview.
            auto args = common;
            args.insert(args.end(), {"--classes", "3", "--out", dir + "/km.tif", "--preview", dir + "/km.png"});
            const auto km = weights(args);
            ASSERT_EQ(km.code, 0) << tt::describe(km);
            EXPECT_TRUE(has(km.out, "surface1")) << km.out;
            EXPECT_TRUE(has(km.out, nir ? " on ndvi brightness texture" : " on exg brightness texture")) << km.out;
            EXPECT_GE(rightWeightShare(scene, dir + "/km.tif"), 0.99) << tag;
            // The rules file.
            args = common;
            args.insert(args.end(), {"--rules", rules, "--out", dir + "/rules.tif", "--json"});
            const auto ru = weights(args);
            ASSERT_EQ(ru.code, 0) << tt::describe(ru);
            EXPECT_TRUE(has(ru.out, "\"name\":\"gravel\",\"weight\":5,\"pixels\":1350")) << ru.out;
            EXPECT_GE(rightWeightShare(scene, dir + "/rules.tif"), 0.99) << tag;
            // The mask's grid: size, geotransform, CRS.
            const auto mask = mp::readRasterFrame(scene.mask), out = mp::readRasterFrame(dir + "/rules.tif");
            EXPECT_EQ(out.width, mask.width);
            EXPECT_EQ(out.height, mask.height);
            ASSERT_TRUE(out.geo && mask.geo);
            EXPECT_EQ(out.geo->geoTransform, mask.geo->geoTransform);
            EXPECT_EQ(mp::crsText(out.geo->crsWkt), "EPSG:" + std::to_string(grid.epsg));
            EXPECT_EQ(tt::filesIn(dir), (std::vector<std::string>{"km.png", "km.tif", "rules.tif"}));
        }
}

TEST(WeightsCli, SameInputSameBytesAndTheResultPlans)
{
    const auto scene = tt::writeSurfaceScene("cli_repeat", tt::utmGrid(), false);
    const std::string dir = outDir("repeat");
    for (const char *run : {"a", "b"})
    {
        const auto r = weights({"--mask", scene.mask, "--image", scene.image, "--classes", "4", "--out",
                                dir + "/" + run + ".tif", "--preview", dir + "/" + run + ".png"});
        ASSERT_EQ(r.code, 0) << tt::describe(r);
    }
    EXPECT_EQ(tt::readFile(dir + "/a.tif"), tt::readFile(dir + "/b.tif"));
    EXPECT_EQ(tt::readFile(dir + "/a.png"), tt::readFile(dir + "/b.png"));
    EXPECT_FALSE(tt::readFile(dir + "/a.tif").empty());
    // Along the paved road (row 12) from column 5 to 140: 135 cells of 2 m at weight 1.
    const auto plan = tt::runCli(TERRAPLAN_BINARY, {"plan", "--map", dir + "/a.tif", "--start", "5,12", "--goal",
                                                    "140,12", "--planner", "GridDijkstra", "--json"});
    ASSERT_EQ(plan.code, 0) << tt::describe(plan);
    EXPECT_TRUE(has(plan.out, "\"cost\": 270")) << plan.out;
    // Across the roads: blocked off the road (nodata), passable with --offroad.
    const auto across = tt::runCli(TERRAPLAN_BINARY, {"plan", "--map", dir + "/a.tif", "--start", "5,12", "--goal",
                                                      "5,44", "--planner", "GridDijkstra"});
    EXPECT_NE(across.code, 0) << tt::describe(across);
    const auto off =
        weights({"--mask", scene.mask, "--image", scene.image, "--offroad", "50", "--out", dir + "/off.tif"});
    ASSERT_EQ(off.code, 0) << tt::describe(off);
    const auto through = tt::runCli(TERRAPLAN_BINARY, {"plan", "--map", dir + "/off.tif", "--start", "5,12", "--goal",
                                                       "5,44", "--planner", "GridDijkstra"});
    EXPECT_EQ(through.code, 0) << tt::describe(through);
}

TEST(WeightsCli, BadInputOneLineExitTwoNothingWritten)
{
    const auto scene = tt::writeSurfaceScene("cli_bad", tt::utmGrid(), false);
    const std::string dir = outDir("bad");
    const std::string out = dir + "/w.tif";
    const std::vector<std::string> base{"--mask", scene.mask, "--image", scene.image};
    auto with = [&](std::vector<std::string> extra)
    {
        auto a = base;
        a.insert(a.end(), extra.begin(), extra.end());
        return weights(a);
    };
    // Mask and image on different grids: size, extent, CRS.
    auto g = tt::utmGrid();
    g.height = 90;
    const auto small = tt::writeSurfaceScene("cli_bad_size", g, false);
    expectRefused(weights({"--mask", scene.mask, "--image", small.image, "--out", out}), dir, "not on the mask's grid");
    g = tt::utmGrid();
    g.geoTransform[3] += 30.0;
    const auto shifted = tt::writeSurfaceScene("cli_bad_extent", g, false);
    expectRefused(weights({"--mask", scene.mask, "--image", shifted.image, "--out", out}), dir, shifted.image);
    const auto geographic = tt::writeSurfaceScene("cli_bad_crs", tt::geographicGrid(), false);
    expectRefused(weights({"--mask", scene.mask, "--image", geographic.image, "--out", out}), dir, "EPSG:4326");
    // A band out of range; K out of range.
    expectRefused(with({"--nir", "4", "--out", out}), dir, "no band 4");
    expectRefused(with({"--red", "0", "--out", out}), dir, "--red must be a whole number");
    expectRefused(with({"--classes", "0", "--out", out}), dir, "--classes must be a whole number from 1 to 16");
    expectRefused(with({"--classes", "100000", "--out", out}), dir, "--classes");
    expectRefused(with({"--window", "4", "--out", out}), dir, "--window must be odd");
    expectRefused(with({"--offroad", "-1", "--out", out}), dir, "--offroad");
    // Rules with a gap, an overlap, a feature the image lacks; --rules and --classes together.
    const std::string gap = tt::writeTextFile("gap.rules", "a 1 0,200,0 exg=-inf..0.1\nb 5 255,255,255 exg=0.2..inf\n");
    expectRefused(with({"--rules", gap, "--out", out}), dir, gap + ":2: no rule covers exg in [0.1, 0.2)");
    const std::string overlap =
        tt::writeTextFile("overlap.rules", "a 1 0,200,0 exg=-inf..0.3\nb 5 255,255,255 exg=0.2..inf\n");
    expectRefused(with({"--rules", overlap, "--out", out}), dir, overlap + ":2: rule 'b' overlaps rule 'a' (line 1)");
    expectRefused(with({"--rules", tt::writeTextFile("ndvi.rules", tt::sceneRules(true)), "--out", out}), dir,
                  "--nir BAND");
    expectRefused(with({"--rules", gap, "--classes", "3", "--out", out}), dir, "not both");
    // Missing files, a bad output.
    expectRefused(weights({"--mask", dir + "/none.tif", "--image", scene.image, "--out", out}), dir, dir + "/none.tif");
    expectRefused(weights({"--mask", scene.mask, "--image", dir + "/none.tif", "--out", out}), dir, dir + "/none.tif");
    expectRefused(with({"--rules", dir + "/none.rules", "--out", out}), dir, dir + "/none.rules");
    expectRefused(with({"--out", "."}), dir, "--out .: is a folder");
    expectRefused(with({"--out", dir + "/w.png"}), dir, "name it .tif");
    expectRefused(with({"--out", out, "--preview", dir + "/p.jpg"}), dir, "name it .png");
    expectRefused(with({"--out", scene.image}), dir, "does not write over its inputs");
    expectRefused(with({"--out", dir + "/no/such/w.tif"}), dir, "does not exist");
    expectRefused(with({"--dem", scene.mask, "--out", out}), dir, "--dem gives the rules' slope");
}

TEST(WeightsCli, ExistingOutputNeedsForce)
{
    const auto scene = tt::writeSurfaceScene("cli_force", tt::utmGrid(), false);
    const std::string dir = outDir("force");
    const std::string out = dir + "/w.tif";
    tt::writeTextFile("force/w.tif", "mine");
    const auto r = weights({"--mask", scene.mask, "--image", scene.image, "--out", out});
    EXPECT_EQ(r.code, 2) << tt::describe(r);
    EXPECT_TRUE(has(r.err, "exists; give --force")) << tt::describe(r);
    EXPECT_EQ(tt::readFile(out), "mine");
    EXPECT_EQ(tt::filesIn(dir), (std::vector<std::string>{"w.tif"}));
    const auto f = weights({"--mask", scene.mask, "--image", scene.image, "--out", out, "--force"});
    EXPECT_EQ(f.code, 0) << tt::describe(f);
    EXPECT_EQ(mp::readRasterFrame(out).width, 150);
}

TEST(WeightsCli, PaperTile70933VisibleBandIndex)
{
    const std::string paper = tt::paperDir();
    if (paper.empty())
        GTEST_SKIP() << "../shared/paper is absent";
    const std::string dir = outDir("paper");
    const auto r = weights({"--mask", paper + "/maps/70933_mask.png", "--image", paper + "/maps/70933_sat.jpg", "--out",
                            dir + "/w.tif", "--json"});
    ASSERT_EQ(r.code, 0) << tt::describe(r);
    EXPECT_TRUE(has(r.out, "\"road_pixels\":104004")) << r.out;  // the mask as `plan --mask` reads it
    const mp::RoadMap mask = mp::loadMaskMap(paper + "/maps/70933_mask.png", 1.f);
    const mp::RoadMap w = mp::loadWeightRaster(dir + "/w.tif");
    ASSERT_EQ(w.width(), mask.width());
    for (mp::CellIndex i = 0; i < w.size(); ++i)
        ASSERT_EQ(w.isFreeAt(i), mask.isFreeAt(i)) << i;
}
