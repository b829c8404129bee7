// DEMs: loading, nodata, scaling, georeference and alignment errors, slope and hillshade.
#include <terraplan/maps/ElevationMapIO.h>
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/TerrainPieces.h>
#include <terraplan/maps/TerrainRoads.h>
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

TEST(ElevationMap, FloatGeoTiffWithNodata)
{
    const auto path = tt::writeFloatTiff("dem.tif", 3, 2, {10.f, 11.f, -9999.f, 12.f, NAN, 14.f}, -9999.0, GT, 32633);
    const auto dem = mp::loadElevationMap(path);
    EXPECT_EQ(dem.cellSize(), 2.0);
    EXPECT_EQ(dem.z(1, 0), 11.f);
    EXPECT_FALSE(dem.hasData(2, 0));  // nodata
    EXPECT_FALSE(dem.hasData(1, 1));  // NaN
    EXPECT_EQ(dem.minZ(), 10.f);
    EXPECT_EQ(dem.maxZ(), 14.f);
    ASSERT_TRUE(dem.geoReference());
}

TEST(ElevationMap, GreyImageWithScaleAndOffset)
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

TEST(ElevationMap, NoGeoreferenceAndNoCellSizeIsAnError)
{
    const auto path = tt::writeImage("plain_dem.png", 2, 1, 1, {0, 200});
    const auto msg = mapErrorOf([&] { mp::loadElevationMap(path); });
    EXPECT_NE(msg.find("no georeference"), std::string::npos) << msg;
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST(ElevationMap, BilinearExactAtCentres)
{
    mp::ElevationMap dem(2, 2, {0.f, 10.f, 20.f, 30.f}, 1.0);
    EXPECT_DOUBLE_EQ(dem.at(0.5, 0.5), 0.0);
    EXPECT_DOUBLE_EQ(dem.at(1.5, 1.5), 30.0);
    EXPECT_DOUBLE_EQ(dem.at(1.0, 0.5), 5.0);
    EXPECT_DOUBLE_EQ(dem.at(1.0, 1.0), 15.0);
    EXPECT_DOUBLE_EQ(dem.at(0.1, 0.5), 0.0);  // clamped at the edge
    mp::ElevationMap holes(2, 1, {5.f, NAN}, 1.0);
    EXPECT_DOUBLE_EQ(holes.at(0.5, 0.5), 5.0);  // a NaN neighbour with zero weight does not leak in
    EXPECT_TRUE(std::isnan(holes.at(1.0, 0.5)));
    EXPECT_THROW(mp::ElevationMap(1, 1, {NAN}, 1.0), mp::MapError);
}

TEST(ElevationMap, PiecesSpanAtMostOneCell)
{
    // Plane z = 3 x [m], 2 m cells: grade 1.5 everywhere along x.
    std::vector<float> z;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x)
            z.push_back(3.f * (x + 0.5f));
    mp::ElevationMap dem(8, 4, z, 2.0);
    int pieces = 0;
    mp::forEachTerrainPiece(dem, 0.5, 0.5, 6.5, 2.5,
                            [&](double xa, double, double xb, double, double g)
                            {
                                ++pieces;
                                EXPECT_LE(std::abs(xb - xa), 1.0 + 1e-12);
                                // run per piece = hypot(6, 2) / 6 x 2 m; rise = 3 x 1 = 3 m per piece
                                EXPECT_NEAR(g, 3.0 / (std::hypot(6.0, 2.0) / 6 * 2.0), 1e-12);
                                return true;
                            });
    EXPECT_EQ(pieces, 6);
    // A diagonal lattice edge is one piece.
    pieces = 0;
    mp::forEachTerrainPiece(dem, 0.5, 0.5, 1.5, 1.5, [&](double, double, double, double, double) { return ++pieces; });
    EXPECT_EQ(pieces, 1);
}

TEST(ElevationMap, PairingWithRoads)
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
    EXPECT_THROW(mp::roadsWithElevation(other, dem), mp::MapError);
}

TEST(ElevationMap, ResamplesOntoAGeoreferencedRoadGrid)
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

TEST(ElevationMap, SlopeAndHillshade)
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
