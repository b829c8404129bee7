// DEMs from files (maps/ElevationMapIO.h): loading, nodata, scaling, georeference, alignment to
// the road grid and its errors, slope and hillshade.
#include <terraplan/maps/ElevationMapIO.h>
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/CellGeometry.h>
#include <terraplan/maps/RasterWarp.h>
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
    EXPECT_NE(note.find("warped bilinearly onto the grid of road map fine.tif"), std::string::npos) << note;
    // Inside the DEM's centres the bilinear plane is exact: z = x_map - 500000 at cell centres.
    EXPECT_NEAR(fine.z(3, 3), 3.5, 1e-4);
    EXPECT_NEAR(fine.z(4, 2), 4.5, 1e-4);
}

namespace
{
    /** A DEM \e n x \e n of \e cell m cells in EPSG:32734 with its top left corner at (x0, y0),
        z = (x_map - 500000) / 100 (a plane; bilinear interpolation reproduces it exactly). */
    mp::ElevationMap utmPlane(const std::string &name, int n, double cell, double x0, double y0)
    {
        std::vector<float> z;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                z.push_back(static_cast<float>((x0 + (x + 0.5) * cell - 500000.0) / 100.0));
        return mp::loadElevationMap(tt::writeFloatTiff(name, n, n, z, std::nullopt,
                                                       std::array<double, 6>{{x0, cell, 0.0, y0, 0.0, -cell}}, 32734));
    }

    /** Road map \e n x \e n of \e cell m cells, all weight 1, with \e dem's CRS and corner (x0, y0). */
    mp::RoadMap utmRoads(const mp::ElevationMap &dem, int n, double cell, double x0, double y0)
    {
        mp::RoadMap roads(n, n, std::vector<float>(static_cast<std::size_t>(n) * n, 1.f), cell, "roads.tif");
        mp::GeoReference geo = *dem.geoReference();
        geo.geoTransform = {{x0, cell, 0.0, y0, 0.0, -cell}};
        roads.setGeoReference(geo);
        return roads;
    }

    bool has(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }
}  // namespace

TEST(ElevationMapIO, SameGeoreferenceIsUsedAsIs)
{
    const auto dem = utmPlane("same.tif", 20, 20.0, 500000.0, 7620000.0);
    const auto roads = utmRoads(dem, 20, 20.0, 500000.0, 7620000.0);
    std::string note;
    const auto aligned = mp::alignToRoads(dem, roads, &note);
    EXPECT_EQ(aligned.values(), dem.values());
    EXPECT_EQ(note, "");
}

TEST(ElevationMapIO, SamePixelCount200mApartIsWarpedAndThePartialOverlapBlocked)
{
    // Both 20 x 20 cells of 20 m (400 m square); the DEM starts 200 m east of the roads: the
    // roads' columns 10-19 have elevation, columns 0-9 (200 cells) none.
    const auto dem = utmPlane("east200.tif", 20, 20.0, 500200.0, 7620000.0);
    const auto roads = utmRoads(dem, 20, 20.0, 500000.0, 7620000.0);
    std::string note;
    const auto aligned = mp::alignToRoads(dem, roads, &note);
    EXPECT_TRUE(has(note, "DEM " + dem.source() +
                              " (EPSG:32734, 20 x 20 cells) warped bilinearly onto the grid of "
                              "road map roads.tif (EPSG:32734, 20 x 20 cells)"))
        << note;
    EXPECT_TRUE(has(note,
                    "200 of its 400 cells have no elevation (outside the DEM or on its nodata), 200 of them "
                    "road cells, which are blocked"))
        << note;
    std::size_t missing = 0;
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x)
        {
            if (x < 10)
            {
                missing += aligned.hasData(x, y) ? 0 : 1;
                continue;
            }
            // Brute force: the plane at the road cell's centre.
            ASSERT_TRUE(aligned.hasData(x, y)) << x << "," << y;
            EXPECT_NEAR(aligned.z(x, y), ((x + 0.5) * 20.0) / 100.0, 1e-4) << x << "," << y;
        }
    EXPECT_EQ(missing, 200u);
    // roadsWithElevation blocks exactly those.
    EXPECT_EQ(mp::roadsWithElevation(roads, aligned).freeCount(), 200u);
}

TEST(ElevationMapIO, NoOverlapIsAnErrorNamingBothExtents)
{
    // The same pixel count, 400 km apart.
    const auto dem = utmPlane("far.tif", 20, 20.0, 900000.0, 7620000.0);
    const auto roads = utmRoads(dem, 20, 20.0, 500000.0, 7620000.0);
    const auto msg = mapErrorOf([&] { mp::alignToRoads(dem, roads); });
    EXPECT_TRUE(has(msg, dem.source() + ": DEM covers [900000, 900400] x [7619600, 7620000] (EPSG:32734) but road "
                                        "map roads.tif covers [500000, 500400] x [7619600, 7620000] (EPSG:32734): "
                                        "they do not overlap"))
        << msg;
}

TEST(ElevationMapIO, GeographicDemIsWarpedOntoUtmRoads)
{
    // The DEM in EPSG:4326 (0.0000057 x 0.000005 deg pixels, about 0.59 x 0.55 m), z = 1e5 x
    // (lon - 21) [m]; the roads 30 x 30 cells of 0.5 m in EPSG:32734 inside it.
    const int w = 200, h = 200;
    const double sx = 0.0000057, sy = 0.000005, lon0 = 20.99995, lat0 = -21.49995;
    std::vector<float> z;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            z.push_back(static_cast<float>(1e5 * (lon0 + (x + 0.5) * sx - 21.0)));
    const auto dem = mp::loadElevationMap(tt::writeFloatTiff(
        "lonplane.tif", w, h, z, std::nullopt, std::array<double, 6>{{lon0, sx, 0.0, lat0, 0.0, -sy}}, 4326));
    const auto utmRef = utmPlane("ref34s.tif", 2, 1.0, 500000.0, 7600000.0);
    // The DEM spans northings 7622420-7622531 and eastings 499995-500113 in UTM 34S (gdaltransform).
    const double x0 = 500000.0, y0 = 7622500.0;
    const auto roads = utmRoads(utmRef, 30, 0.5, x0, y0);
    std::string note;
    const auto aligned = mp::alignToRoads(dem, roads, &note);
    EXPECT_EQ(note, "DEM " + dem.source() +
                        " (EPSG:4326, 200 x 200 cells) warped bilinearly onto the grid of road "
                        "map roads.tif (EPSG:32734, 30 x 30 cells)");
    EXPECT_EQ(aligned.cell(), roads.cell());
    // Brute force: each road cell centre's longitude in the plane.
    for (int y = 0; y < 30; y += 7)
        for (int x = 0; x < 30; x += 7)
        {
            const double e = x0 + (x + 0.5) * 0.5;
            // Near the central meridian, 1 m east is 1 / (0.9996 N cos(phi)) rad of longitude.
            const auto cell = mp::geographicCellSize(6378137.0, 1.0 / 298.257223563, -21.5 * M_PI / 180.0, M_PI / 180.0,
                                                     M_PI / 180.0);
            const double lon = 21.0 + (e - 500000.0) / (0.9996 * cell.dx);
            ASSERT_TRUE(aligned.hasData(x, y));
            EXPECT_NEAR(aligned.z(x, y), 1e5 * (lon - 21.0), 2e-3) << x << "," << y;
        }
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
