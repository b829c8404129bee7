// DEMs from files (maps/ElevationMapIO.h): loading, nodata, scaling, georeference, alignment to
// the road grid and its errors, slope and hillshade.
#include <terraplan/maps/ElevationMapIO.h>
#include <terraplan/maps/MapError.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace mp = terraplan::maps;
namespace tt = terraplan::test;

namespace
{
    const std::array<double, 6> GT{{500000.0, 2.0, 0.0, 4000000.0, 0.0, -2.0}};

    using terraplan::test::mapErrorOf;
}  // namespace

TEST(ElevationMapIO, FloatGeoTiffWithNodata)
{
    const auto path = tt::writeFloatTiff("dem.tif", 3, 2, {10.f, 11.f, -9999.f, 12.f, NAN, 14.f}, -9999.0, GT, 32633);
    const auto dem = mp::loadElevationMap(path);
    EXPECT_EQ(dem.cell(), terraplan::maps::CellSize(2.0));
    EXPECT_EQ(dem.z(1, 0), 11.f);
    EXPECT_FALSE(dem.hasData(2, 0));  // nodata
    EXPECT_FALSE(dem.hasData(1, 1));  // NaN
    EXPECT_EQ(dem.minZ(), 10.f);
    EXPECT_EQ(dem.maxZ(), 14.f);
    ASSERT_TRUE(dem.geoReference());
}

TEST(ElevationMapIO, GreyImageWithScaleAndOffset)
{
    const auto path = tt::writeImage("grey_dem.png", 2, 1, 1, {0, 200});
    mp::DemOptions o;
    o.zScale = 0.5;
    o.zOffset = 100.0;
    o.cellSize = 1.0;
    const auto dem = mp::loadElevationMap(path, o);
    EXPECT_EQ(dem.z(0, 0), 100.f);
    EXPECT_EQ(dem.z(1, 0), 200.f);
}

TEST(ElevationMapIO, NoGeoreferenceAndNoCellSizeIsAnError)
{
    const auto path = tt::writeImage("plain_dem.png", 2, 1, 1, {0, 200});
    const auto msg = mapErrorOf([&] { mp::loadElevationMap(path); });
    EXPECT_NE(msg.find("no georeference"), std::string::npos) << msg;
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST(ElevationMapIO, PairingWithRoads)
{
    const auto demPath = tt::writeFloatTiff("dem5.tif", 5, 4, std::vector<float>(20, 1.f), std::nullopt, GT, 32633);
    const auto dem = mp::loadElevationMap(demPath);
    // Same size: unchanged. Different size without georeference: error naming both sizes.
    mp::RoadMap same(5, 4, std::vector<float>(20, 1.f), 1.0, "roads.png");
    EXPECT_EQ(mp::alignToRoads(dem, same).width(), 5);
    mp::RoadMap other(6, 4, std::vector<float>(24, 1.f), 1.0, "roads.png");
    const auto msg = mapErrorOf([&] { mp::alignToRoads(dem, other); });
    EXPECT_NE(msg.find("5 x 4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("6 x 4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("roads.png"), std::string::npos) << msg;
}

TEST(ElevationMapIO, ResamplesOntoAGeoreferencedRoadGrid)
{
    // DEM 4 x 4 of 2 m cells, z = x_map - 500000 (a plane); roads 8 x 8 of 1 m cells, same area.
    std::vector<float> z;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            z.push_back(static_cast<float>(2.0 * (x + 0.5)));
    const auto demPath = tt::writeFloatTiff("plane.tif", 4, 4, z, std::nullopt, GT, 32633);
    const auto dem = mp::loadElevationMap(demPath);
    mp::RoadMap roads(8, 8, std::vector<float>(64, 1.f), 1.0, "fine.tif");
    mp::GeoReference geo = *dem.geoReference();
    geo.geoTransform = {{500000.0, 1.0, 0.0, 4000000.0, 0.0, -1.0}};
    roads.setGeoReference(geo);
    std::string note;
    const auto fine = mp::alignToRoads(dem, roads, &note);
    EXPECT_EQ(fine.width(), 8);
    EXPECT_NE(note.find("resampled"), std::string::npos);
    // Inside the DEM's centres the bilinear plane is exact: z = x_map - 500000 at cell centres.
    EXPECT_NEAR(fine.z(3, 3), 3.5, 1e-4);
    EXPECT_NEAR(fine.z(4, 2), 4.5, 1e-4);
}

TEST(ElevationMapIO, SlopeAndHillshade)
{
    std::vector<float> z;
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x)
            z.push_back(0.25f * 2.f * x);  // grade 0.25 along x with 2 m cells
    mp::ElevationMap dem(6, 6, z, 2.0);
    const auto slope = mp::slopeMap(dem);
    EXPECT_NEAR(slope[2 * 6 + 2], 0.25, 1e-4);
    const auto shade = mp::hillshadeMap(dem);
    EXPECT_GT(shade[2 * 6 + 2], 0);
}
