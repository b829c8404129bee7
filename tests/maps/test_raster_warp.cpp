// Frames, extents, CRS names, UTM zones and warping of raster files (maps/RasterWarp.h).
#include <terraplan/maps/RasterWarp.h>
#include <terraplan/maps/CellGeometry.h>
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/RoadMapIO.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mp = terraplan::maps;
namespace tt = terraplan::test;

namespace
{
    bool has(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }
}  // namespace

TEST(RasterWarp, FrameExtentAndCrsText)
{
    const auto path = tt::writeFloatTiff("frame.tif", 4, 3, std::vector<float>(12, 1.f), std::nullopt,
                                         std::array<double, 6>{{500000.0, 2.0, 0.0, 7600000.0, 0.0, -3.0}}, 32734);
    const auto f = mp::readRasterFrame(path);
    EXPECT_EQ(f.width, 4);
    EXPECT_EQ(f.height, 3);
    ASSERT_TRUE(f.geo);
    EXPECT_EQ(mp::crsText(f.geo->crsWkt), "EPSG:32734");
    EXPECT_EQ(mp::crsText(""), "no CRS");
    const auto e = mp::gridExtent(*f.geo, f.width, f.height);
    EXPECT_EQ(mp::extentText(e, f.geo->crsWkt), "[500000, 500008] x [7599991, 7600000] (EPSG:32734)");
    EXPECT_TRUE(mp::sameGrid(f, f));
    auto moved = f;
    moved.geo->geoTransform[0] += 200.0;
    EXPECT_FALSE(mp::sameGrid(f, moved));
    EXPECT_FALSE(e.overlaps(mp::gridExtent(*moved.geo, 4, 3)));
    moved.geo->geoTransform[0] = 500000.0 + 1e-7;  // far below a cell: the same grid
    EXPECT_TRUE(mp::sameGrid(f, moved));
    EXPECT_FALSE(mp::readRasterFrame(tt::writeImage("plain.png", 2, 2, 1, {0, 0, 0, 0})).geo);
}

TEST(RasterWarp, UtmZoneOfTheCentre)
{
    const auto south = tt::writeFloatTiff("z34s.tif", 2, 2, std::vector<float>(4, 1.f), std::nullopt,
                                          std::array<double, 6>{{21.2, 0.01, 0.0, -21.4, 0.0, -0.01}}, 4326);
    const auto f = mp::readRasterFrame(south);
    EXPECT_EQ(mp::utmEpsgOfCentre(*f.geo, 2, 2, south), 32734);
    const auto north = tt::writeFloatTiff("z32n.tif", 2, 2, std::vector<float>(4, 1.f), std::nullopt,
                                          std::array<double, 6>{{10.0, 0.01, 0.0, 50.0, 0.0, -0.01}}, 4326);
    EXPECT_EQ(mp::utmEpsgOfCentre(*mp::readRasterFrame(north).geo, 2, 2, north), 32632);
    // A projected raster: its centre's longitude and latitude first (UTM 33N at 15 deg E).
    const auto utm = tt::writeFloatTiff("z33n.tif", 2, 2, std::vector<float>(4, 1.f), std::nullopt,
                                        std::array<double, 6>{{500000.0, 1.0, 0.0, 5500000.0, 0.0, -1.0}}, 32633);
    EXPECT_EQ(mp::utmEpsgOfCentre(*mp::readRasterFrame(utm).geo, 2, 2, utm), 32633);
}

TEST(RasterWarp, WarpsAWeightRasterToUtmWithNearestNeighbours)
{
    // 20 x 20 pixels of 0.0001 deg (about 10 m) near 21.5 deg S; weights 1..4 by quadrant.
    std::vector<float> w(400);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x)
            w[y * 20 + x] = static_cast<float>(1 + (x >= 10) + 2 * (y >= 10));
    const auto path = tt::writeFloatTiff("quad.tif", 20, 20, w, std::nullopt,
                                         std::array<double, 6>{{20.999, 0.0001, 0.0, -21.499, 0.0, -0.0001}}, 4326);
    const std::string out = "/vsimem/test/quad_utm.vrt";
    mp::warpRaster(path, mp::WarpTarget{32734, std::nullopt}, mp::Resampling::NEAREST, mp::WarpFill::NODATA, out);
    const auto f = mp::readRasterFrame(out);
    ASSERT_TRUE(f.geo);
    EXPECT_EQ(mp::crsText(f.geo->crsWkt), "EPSG:32734");
    const auto map = mp::loadWeightRaster(out);  // the loader reads the VRT like any raster
    EXPECT_TRUE(map.cell().isSquare());
    EXPECT_NEAR(map.cell().dx, 10.0, 1.0);
    // Nearest neighbour: only the source's weights; cells outside the source are blocked (nodata 0).
    std::size_t blocked = 0;
    for (int y = 0; y < map.height(); ++y)
        for (int x = 0; x < map.width(); ++x)
        {
            if (!map.isFree(x, y))
            {
                ++blocked;
                continue;
            }
            const float v = map.weight(x, y);
            EXPECT_TRUE(v == 1.f || v == 2.f || v == 3.f || v == 4.f) << v;
        }
    EXPECT_LT(blocked, map.size() / 4);
    EXPECT_EQ(map.weight(1, 1), 1.f);
    EXPECT_EQ(map.weight(map.width() - 2, map.height() - 2), 4.f);
    mp::removeWarped(out);
    EXPECT_TRUE(has(tt::mapErrorOf([&] { mp::readRasterFrame(out); }), out));
}

TEST(RasterWarp, WarpsOntoAGivenGrid)
{
    const auto src = tt::writeFloatTiff("src_grid.tif", 10, 10, std::vector<float>(100, 7.f), std::nullopt,
                                        std::array<double, 6>{{500000.0, 4.0, 0.0, 7600000.0, 0.0, -4.0}}, 32734);
    mp::RasterFrame grid = mp::readRasterFrame(src);
    grid.width = 30;
    grid.height = 20;
    grid.geo->geoTransform = {{500010.0, 1.0, 0.0, 7599990.0, 0.0, -1.0}};
    const std::string out = "/vsimem/test/onto.vrt";
    mp::warpRaster(src, mp::WarpTarget{0, grid}, mp::Resampling::BILINEAR, mp::WarpFill::FLOAT_NAN, out);
    const auto f = mp::readRasterFrame(out);
    EXPECT_TRUE(mp::sameGrid(f, grid));
    mp::removeWarped(out);
    // Not north-up: refused.
    grid.geo->geoTransform[5] = 1.0;
    EXPECT_TRUE(
        has(tt::mapErrorOf(
                [&] {
                    mp::warpRaster(src, mp::WarpTarget{0, grid}, mp::Resampling::NEAREST, mp::WarpFill::ZERO, out);
                }),
            "north-up"));
}

TEST(RasterWarp, EpsgWktAndSameCrs)
{
    const std::string utm = mp::epsgWkt(32734);
    EXPECT_EQ(mp::crsText(utm), "EPSG:32734");
    EXPECT_TRUE(mp::sameCrs(utm, mp::epsgWkt(32734)));
    EXPECT_FALSE(mp::sameCrs(utm, mp::epsgWkt(4326)));
    EXPECT_TRUE(mp::sameCrs(utm, ""));  // no CRS: taken as the other's
    EXPECT_TRUE(has(tt::mapErrorOf([] { mp::epsgWkt(999999); }), "EPSG:999999"));
}
