// Loaders through GDAL, and every bad input the issue lists.
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/RoadMapIO.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace mp = terraplan::maps;
namespace tt = terraplan::test;

namespace
{
    /** A 4 x 3 RGBA image: row 0 green, row 1 white with one black pixel, row 2 black. */
    std::vector<std::uint8_t> paperPixels()
    {
        std::vector<std::uint8_t> px;
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 4; ++x)
            {
                std::array<std::uint8_t, 4> c{{0, 0, 0, 255}};
                if (y == 0)
                    c = {{3, 240, 5, 0}};  // alpha is ignored
                else if (y == 1 && x != 2)
                    c = {{255, 252, 251, 255}};
                px.insert(px.end(), c.begin(), c.end());
            }
        return px;
    }

    using terraplan::test::mapErrorOf;

    bool has(const std::string &s, const std::string &part)
    {
        return s.find(part) != std::string::npos;
    }
}  // namespace

TEST(RoadMapIO, ColourMapWithPaperLegendPngAndTiff)
{
    for (const char *name : {"paper.png", "paper.tif"})
    {
        const auto path = tt::writeImage(name, 4, 3, 4, paperPixels());
        const auto map = mp::loadColourMap(path, mp::Legend::paper());
        EXPECT_EQ(map.width(), 4);
        EXPECT_EQ(map.height(), 3);
        EXPECT_EQ(map.weight(0, 0), 1.f);
        EXPECT_EQ(map.weight(1, 1), 100.f);
        EXPECT_FALSE(map.isFree(2, 1));
        EXPECT_FALSE(map.isFree(3, 2));
        EXPECT_EQ(map.freeCount(), 7u);
        EXPECT_EQ(map.minWeight(), 1.f);
        EXPECT_EQ(map.cell(), terraplan::maps::CellSize(1.0));  // no georeference: 1 m
        EXPECT_FALSE(map.geoReference());
    }
}

TEST(RoadMapIO, GreyImageWithLegendFile)
{
    const auto legend = mp::Legend::fromFile(tt::writeTextFile("g.legend", "grey 0-79 1\ngrey 80-255 100\n"));
    const auto path = tt::writeImage("grey.png", 3, 1, 1, {10, 79, 80});
    const auto map = mp::loadColourMap(path, legend, 0.5);
    EXPECT_EQ(map.weight(0, 0), 1.f);
    EXPECT_EQ(map.weight(1, 0), 1.f);
    EXPECT_EQ(map.weight(2, 0), 100.f);
    EXPECT_EQ(map.cell(), terraplan::maps::CellSize(0.5));
}

TEST(RoadMapIO, UnknownColourNamesPixelColourAndCount)
{
    auto px = paperPixels();
    // pixels (1,2) and (3,2) become grey (128,128,128): no paper rule covers it
    for (int x : {1, 3})
    {
        const std::size_t i = (2 * 4 + x) * 4;
        px[i] = px[i + 1] = px[i + 2] = 128;
    }
    const auto path = tt::writeImage("unknown.png", 4, 3, 4, px);
    const auto msg = mapErrorOf([&] { mp::loadColourMap(path, mp::Legend::paper()); });
    EXPECT_TRUE(has(msg, path)) << msg;
    EXPECT_TRUE(has(msg, "(128, 128, 128)")) << msg;
    EXPECT_TRUE(has(msg, "pixel (1, 2)")) << msg;
    EXPECT_TRUE(has(msg, "2 pixels")) << msg;
}

TEST(RoadMapIO, WeightRasterWithNodataAndGeoreference)
{
    const std::array<double, 6> gt{{500000.0, 2.0, 0.0, 4000000.0, 0.0, -2.0}};
    const auto path = tt::writeFloatTiff("w.tif", 3, 2, {1.f, 2.5f, -9999.f, 4.f, 5.f, 6.f}, -9999.0, gt, 32633);
    const auto map = mp::loadWeightRaster(path);
    EXPECT_EQ(map.weight(1, 0), 2.5f);
    EXPECT_FALSE(map.isFree(2, 0));
    EXPECT_EQ(map.cell(), terraplan::maps::CellSize(2.0));
    ASSERT_TRUE(map.geoReference());
    const auto m = map.geoReference()->toMap(0.5, 0.5);
    EXPECT_DOUBLE_EQ(m[0], 500001.0);
    EXPECT_DOUBLE_EQ(m[1], 3999999.0);
    // An explicit nodata overrides the file's: -9999 is then an invalid weight.
    EXPECT_TRUE(has(mapErrorOf([&] { mp::loadWeightRaster(path, 5.0); }), "-9999"));
}

TEST(RoadMapIO, NanNodataBlocksNanCells)
{
    const auto path = tt::writeFloatTiff("nan.tif", 2, 1, {NAN, 3.f}, NAN);
    const auto map = mp::loadWeightRaster(path);
    EXPECT_FALSE(map.isFree(0, 0));
    EXPECT_EQ(map.weight(1, 0), 3.f);
}

TEST(RoadMapIO, BadWeightsAreErrors)
{
    const auto nanPath = tt::writeFloatTiff("nanw.tif", 2, 1, {NAN, 3.f});
    EXPECT_TRUE(has(mapErrorOf([&] { mp::loadWeightRaster(nanPath); }), "pixel (0, 0)"));
    const auto infPath = tt::writeFloatTiff("infw.tif", 2, 1, {1.f, INFINITY});
    EXPECT_TRUE(has(mapErrorOf([&] { mp::loadWeightRaster(infPath); }), "pixel (1, 0)"));
    const auto zeroPath = tt::writeFloatTiff("zerow.tif", 2, 1, {0.f, 3.f});
    EXPECT_TRUE(has(mapErrorOf([&] { mp::loadWeightRaster(zeroPath); }), "finite and > 0"));
    const auto negPath = tt::writeFloatTiff("negw.tif", 2, 1, {2.f, -3.f});
    EXPECT_TRUE(has(mapErrorOf([&] { mp::loadWeightRaster(negPath); }), negPath));
    // In memory too.
    EXPECT_THROW(mp::RoadMap(2, 1, {1.f, NAN}), mp::MapError);
    EXPECT_THROW(mp::RoadMap(2, 1, {1.f, 0.f}), mp::MapError);
    EXPECT_THROW(mp::RoadMap(2, 1, {1.f}), mp::MapError);
}

TEST(RoadMapIO, EmptyOrAllBlocked)
{
    const auto path = tt::writeFloatTiff("blocked.tif", 2, 2, {-1.f, -1.f, -1.f, -1.f}, -1.0);
    const auto msg = mapErrorOf([&] { mp::loadWeightRaster(path); });
    EXPECT_TRUE(has(msg, "every cell is blocked")) << msg;
    EXPECT_TRUE(has(msg, path)) << msg;
    EXPECT_THROW(mp::RoadMap(0, 0, {}), mp::MapError);
    const auto black = tt::writeImage("black.png", 2, 2, 3, std::vector<std::uint8_t>(12, 0));
    EXPECT_TRUE(has(mapErrorOf([&] { mp::loadColourMap(black, mp::Legend::paper()); }), "every cell is blocked"));
}

TEST(RoadMapIO, MissingAndUnreadableFiles)
{
    const std::string missing = tt::tempDir() + "/does-not-exist.png";
    const auto msg = mapErrorOf([&] { mp::loadColourMap(missing, mp::Legend::paper()); });
    EXPECT_TRUE(has(msg, missing)) << msg;
    EXPECT_TRUE(has(msg, "cannot open")) << msg;
    const auto text = tt::writeTextFile("not-a-raster.png", "hello, I am text\n");
    const auto msg2 = mapErrorOf([&] { mp::loadWeightRaster(text); });
    EXPECT_TRUE(has(msg2, text)) << msg2;
    EXPECT_TRUE(has(msg2, "not a readable raster")) << msg2;
}

TEST(RoadMapIO, ColourMapNeedsByteBands)
{
    const auto path = tt::writeFloatTiff("float.tif", 2, 1, {1.f, 2.f});
    EXPECT_TRUE(has(mapErrorOf([&] { mp::loadColourMap(path, mp::Legend::paper()); }), "8-bit"));
}

TEST(RoadMapIO, MaskWithUniformWeightAndWithWeightRaster)
{
    // 0/255 mask, green counts as road (paper 70934_mask), alpha ignored
    const std::vector<std::uint8_t> px{255, 255, 255, 255, 0, 0, 0, 255, 0, 255, 0, 0};
    const auto mask = tt::writeImage("mask.png", 3, 1, 4, px);
    const auto m1 = mp::loadMaskMap(mask, 3.f);
    EXPECT_EQ(m1.weight(0, 0), 3.f);
    EXPECT_FALSE(m1.isFree(1, 0));
    EXPECT_EQ(m1.weight(2, 0), 3.f);
    const auto weights = tt::writeFloatTiff("mw.tif", 3, 1, {7.f, NAN, 9.f});  // NaN off-road is fine
    const auto m2 = mp::loadMaskMap(mask, weights);
    EXPECT_EQ(m2.weight(0, 0), 7.f);
    EXPECT_FALSE(m2.isFree(1, 0));
    EXPECT_EQ(m2.weight(2, 0), 9.f);
    // 0/1 masks work too.
    const auto binary = tt::writeImage("binary.png", 3, 1, 1, {1, 0, 1});
    EXPECT_EQ(mp::loadMaskMap(binary, 1.f).freeCount(), 2u);
}

TEST(RoadMapIO, MaskAndWeightsOfDifferentSizes)
{
    const auto mask = tt::writeImage("mask2.png", 3, 1, 1, {255, 255, 255});
    const auto weights = tt::writeFloatTiff("mw2.tif", 2, 2, {1.f, 1.f, 1.f, 1.f});
    const auto msg = mapErrorOf([&] { mp::loadMaskMap(mask, weights); });
    EXPECT_TRUE(has(msg, "2 x 2")) << msg;
    EXPECT_TRUE(has(msg, "3 x 1")) << msg;
    EXPECT_TRUE(has(msg, weights)) << msg;
}

TEST(RoadMapIO, MaskOnAnotherGridThanItsWeightsIsRefused)
{
    // The same pixel count 200 m apart (EPSG:32734): the cells would be other places.
    const std::array<double, 6> here{{500000.0, 10.0, 0.0, 7620000.0, 0.0, -10.0}};
    const std::array<double, 6> east{{500200.0, 10.0, 0.0, 7620000.0, 0.0, -10.0}};
    const auto weights = tt::writeFloatTiff("grid_w.tif", 4, 3, std::vector<float>(12, 2.f), std::nullopt, here, 32734);
    const auto same = tt::writeFloatTiff("grid_m.tif", 4, 3, std::vector<float>(12, 1.f), std::nullopt, here, 32734);
    const auto moved = tt::writeFloatTiff("grid_e.tif", 4, 3, std::vector<float>(12, 1.f), std::nullopt, east, 32734);
    EXPECT_EQ(mp::loadMaskMap(same, weights).freeCount(), 12u);
    for (const auto &text : {mapErrorOf([&] { mp::loadMaskMap(moved, weights); }),
                             mapErrorOf([&] { mp::applyMask(mp::loadWeightRaster(weights), moved); })})
    {
        EXPECT_TRUE(has(text, moved + ": mask and ")) << text;
        EXPECT_TRUE(has(text,
                        "are on different grids: the mask covers [500200, 500240] x [7619970, 7620000] "
                        "(EPSG:32734) in 4 x 3 cells, the weights [500000, 500040]"))
            << text;
    }
}

TEST(RoadMapIO, GeographicCrsGivesMetresOrTheGivenCellSize)
{
    const std::array<double, 6> gt{{10.0, 0.001, 0.0, 50.0, 0.0, -0.001}};
    const auto path = tt::writeFloatTiff("geo.tif", 2, 1, {1.f, 1.f}, std::nullopt, gt, 4326);
    // 0.001 deg of longitude at 49.9995 deg N on WGS 84 (maps/CellGeometry.h; tests/maps/test_cell_geometry.cpp).
    EXPECT_NEAR(mp::loadWeightRaster(path).cell().dx, 71.696, 1e-2);
    EXPECT_EQ(mp::loadWeightRaster(path, std::nullopt, 30.0).cell(), terraplan::maps::CellSize(30.0));
}

namespace
{
    // 2001 x 2100 cells: more than one read strip (about 4 M cells of whole 16-row blocks), and
    // neither side a multiple of the 16-cell blocks.
    constexpr int ODD_W = 2001, ODD_H = 2100;

    double patternValue(int x, int y)
    {
        return static_cast<double>((x * 7 + y * 13 + (x * y) % 5) % 10);  // 0 (nodata) to 9
    }
}  // namespace

TEST(RoadMapIO, BlockWiseByteRasterOnOddSizes)
{
    std::vector<double> v(std::size_t(ODD_W) * ODD_H);
    for (int y = 0; y < ODD_H; ++y)
        for (int x = 0; x < ODD_W; ++x)
            v[std::size_t(y) * ODD_W + x] = patternValue(x, y);
    const auto path = tt::writeTiledTiff("odd_byte.tif", ODD_W, ODD_H, 1, "Byte", v, 16, 0.0);
    const auto map = mp::loadWeightRaster(path);
    ASSERT_NE(map.weightClasses(), nullptr);  // 9 weights: classes
    std::size_t free = 0;
    for (int y = 0; y < ODD_H; ++y)
        for (int x = 0; x < ODD_W; ++x)
        {
            const double e = patternValue(x, y);
            free += e != 0.0;
            ASSERT_EQ(map.weight(x, y), e == 0.0 ? mp::BLOCKED : float(e)) << x << "," << y;
        }
    EXPECT_EQ(map.freeCount(), free);
    // The same file as UInt16 (read as doubles) and as a mask with weights give the same map.
    const auto wide = mp::loadWeightRaster(tt::writeTiledTiff("odd_u16.tif", ODD_W, ODD_H, 1, "UInt16", v, 16, 0.0));
    EXPECT_EQ(wide.weightVector(), map.weightVector());
    const auto masked = mp::loadMaskMap(path, path);
    // Road where the value is above half the largest (9), with the value as weight.
    for (int y = 0; y < ODD_H; ++y)
        for (int x = 0; x < ODD_W; ++x)
            ASSERT_EQ(masked.weight(x, y), patternValue(x, y) > 4.5 ? float(patternValue(x, y)) : mp::BLOCKED)
                << x << "," << y;
}

TEST(RoadMapIO, BlockWiseFloatRasterWithManyWeightsKeepsFloats)
{
    std::vector<double> v(std::size_t(ODD_W) * ODD_H);
    for (int y = 0; y < ODD_H; ++y)
        for (int x = 0; x < ODD_W; ++x)
            v[std::size_t(y) * ODD_W + x] = (x + y) % 17 == 0 ? -1.0 : 1.0 + 0.25 * ((x * 31 + y) % 400);
    const auto map = mp::loadWeightRaster(tt::writeTiledTiff("odd_float.tif", ODD_W, ODD_H, 1, "Float32", v, 16, -1.0));
    ASSERT_NE(map.floatWeights(), nullptr);  // 400 distinct weights
    for (int y = 0; y < ODD_H; ++y)
        for (int x = 0; x < ODD_W; ++x)
        {
            const double e = v[std::size_t(y) * ODD_W + x];
            ASSERT_EQ(map.weight(x, y), e < 0 ? mp::BLOCKED : float(e)) << x << "," << y;
        }
}

TEST(RoadMapIO, BlockWiseColourMapOnOddSizes)
{
    // Paper colours (green 1, white 100, black blocked) over three pixel-interleaved bands.
    const std::size_t n = std::size_t(ODD_W) * ODD_H;
    std::vector<double> v(3 * n);
    auto kind = [](int x, int y) { return (x / 3 + y / 5 + x * y) % 3; };
    for (int y = 0; y < ODD_H; ++y)
        for (int x = 0; x < ODD_W; ++x)
        {
            const std::size_t i = std::size_t(y) * ODD_W + x;
            const int k = kind(x, y);
            v[i] = k == 1 ? 255 : 0;
            v[n + i] = k == 0 ? 0 : 255;
            v[2 * n + i] = k == 1 ? 255 : 0;
        }
    const auto map =
        mp::loadColourMap(tt::writeTiledTiff("odd_rgb.tif", ODD_W, ODD_H, 3, "Byte", v, 16), mp::Legend::paper());
    ASSERT_NE(map.weightClasses(), nullptr);
    for (int y = 0; y < ODD_H; ++y)
        for (int x = 0; x < ODD_W; ++x)
        {
            const int k = kind(x, y);
            ASSERT_EQ(map.weight(x, y), k == 0 ? mp::BLOCKED : k == 1 ? 100.f : 1.f) << x << "," << y;
        }
}
