// Rasters from different sources and --warp utm (apps/WarpInput.cpp), run as a user runs
// `terraplan plan`: a DEM in EPSG:4326 with roads in UTM, a geographic road map warped to UTM,
// the warning on a tall geographic raster, a mask on another grid than its weights.

#include <terraplan/maps/RasterWarp.h>
#include "tests/support/CliRunner.h"
#include "tests/support/JsonReader.h"
#include "tests/support/TestRasters.h"

#include <ogr_spatialref.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace mp = terraplan::maps;
namespace tt = terraplan::test;

namespace
{
    // 0.0000057 x 0.000005 deg pixels near 21.5 deg S (the DEM), starting on 21 deg E,
    // the central meridian of UTM zone 34S (EPSG:32734).
    constexpr int W = 120, H = 40;
    constexpr double SX = 0.0000057, SY = 0.000005, LON0 = 21.0, LAT0 = -21.5;
    constexpr double GRADE = 0.1;  // rise/run eastwards
    // The pixel size east-west at the raster's centre [m] (maps/CellGeometry.h; checked against
    // GDAL in tests/maps/test_cell_geometry.cpp).
    const double DX = []
    {
        const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
        const double phi = (LAT0 - 0.5 * H * SY) * M_PI / 180.0;
        return SX * M_PI / 180.0 * a / std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi)) * std::cos(phi);
    }();
    const std::array<double, 6> GEO{{LON0, SX, 0.0, LAT0, 0.0, -SY}};

    bool has(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    using terraplan::test::describe;

    tt::CliResult plan(std::vector<std::string> args)
    {
        args.insert(args.begin(), "plan");
        return tt::runCli(TERRAPLAN_BINARY, args);
    }

    /** The EPSG:4326 DEM: a plane rising GRADE per metre eastwards, z = GRADE x DX x column [m]. */
    const std::string &geographicDem()
    {
        static const std::string path = []
        {
            std::vector<float> z;
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x)
                    z.push_back(static_cast<float>(GRADE * DX * (x + 0.5)));
            return tt::writeFloatTiff("geo_dem.tif", W, H, z, std::nullopt, GEO, 4326);
        }();
        return path;
    }

    /** Uniform weight-1 roads on the DEM's grid, in EPSG:4326. */
    const std::string &geographicRoads()
    {
        static const std::string path =
            tt::writeFloatTiff("geo_roads.tif", W, H, std::vector<float>(W * H, 1.f), std::nullopt, GEO, 4326);
        return path;
    }

    /** (x, y) of \e p from EPSG:\e from to EPSG:\e to (x east or longitude, y north or latitude). */
    std::array<double, 2> transform(std::array<double, 2> p, int from, int to)
    {
        OGRSpatialReference a, b;
        a.importFromEPSG(from);
        b.importFromEPSG(to);
        a.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        b.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        OGRCoordinateTransformation *t = OGRCreateCoordinateTransformation(&a, &b);
        EXPECT_TRUE(t && t->Transform(1, &p[0], &p[1]));
        OGRCoordinateTransformation::DestroyCT(t);
        return p;
    }

    /** The cell of \e frame holding map point \e p. */
    std::array<int, 2> cellOf(const mp::RasterFrame &frame, const std::array<double, 2> &p)
    {
        const auto &g = frame.geo->geoTransform;
        return {
            {static_cast<int>(std::floor((p[0] - g[0]) / g[1])), static_cast<int>(std::floor((p[1] - g[3]) / g[5]))}};
    }

    std::string cellText(const std::array<int, 2> &c)
    {
        return std::to_string(c[0]) + "," + std::to_string(c[1]);
    }

    /** The cost of the weighted-slope model per metre of a straight path along the plane's
        gradient, uphill, with k_up = 1: (1 + GRADE) sqrt(1 + GRADE^2). */
    const double UPHILL = (1.0 + GRADE) * std::sqrt(1.0 + GRADE * GRADE);
}  // namespace

TEST(WarpInputCli, GeographicDemOnGeographicRoadsHasTheClosedFormCostInMetres)
{
    // Along row 20 from column 5 to 114: 109 cells of DX metres, uphill at GRADE.
    const auto r = plan({"--map", geographicRoads(), "--dem", geographicDem(), "--start", "5,20", "--goal", "114,20",
                         "--planner", "GridDijkstra", "--json"});
    ASSERT_EQ(r.code, 0) << describe(r);
    const auto j = tt::parseJsonObject(r.out);
    EXPECT_NEAR(std::stod(j.at("cost")) / (109.0 * DX * UPHILL), 1.0, 1e-5) << r.out;
    EXPECT_EQ(r.err, "");  // same grid: used as is, no note
}

TEST(WarpInputCli, GeographicDemRisingAlongAColumnHasTheClosedFormCostInMetres)
{
    // The same pixels, the plane rising GRADE per metre southwards (down the rows): a path along a
    // column measures its run with dy, the meridional arc of SY degrees at the centre (about 0.55 m,
    // not the 0.59 m of dx), so a cost in metres proves the cells are not taken as square.
    constexpr int w = 40, h = 120;
    const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
    const double phi = (LAT0 - 0.5 * h * SY) * M_PI / 180.0;
    const double s2 = std::sin(phi) * std::sin(phi);
    const double dy = SY * M_PI / 180.0 * a * (1.0 - e2) / std::pow(1.0 - e2 * s2, 1.5);
    std::vector<float> z;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            z.push_back(static_cast<float>(GRADE * dy * (y + 0.5)));
    const auto dem = tt::writeFloatTiff("geo_dem_ns.tif", w, h, z, std::nullopt, GEO, 4326);
    const auto roads =
        tt::writeFloatTiff("geo_roads_ns.tif", w, h, std::vector<float>(w * h, 1.f), std::nullopt, GEO, 4326);
    const auto r = plan(
        {"--map", roads, "--dem", dem, "--start", "20,5", "--goal", "20,114", "--planner", "GridDijkstra", "--json"});
    ASSERT_EQ(r.code, 0) << describe(r);
    const auto j = tt::parseJsonObject(r.out);
    EXPECT_NEAR(std::stod(j.at("cost")) / (109.0 * dy * UPHILL), 1.0, 1e-5) << r.out;
    EXPECT_GT(std::abs(dy / DX - 1.0), 0.05);  // the two sides differ by far more than the tolerance
}

TEST(WarpInputCli, WarpUtmGivesTheSameCostWithinPointTwoPercent)
{
    // --warp utm warps roads and DEM to EPSG:32734. Its grid is GDAL's suggestion: find it as
    // terraplan does, and the cells of the same two places on it.
    const std::string probe = "/vsimem/test_warp_cli/roads.vrt";
    mp::warpRaster(geographicRoads(), mp::WarpTarget{32734, std::nullopt}, mp::Resampling::NEAREST,
                   mp::WarpFill::NODATA, probe);
    const mp::RasterFrame utm = mp::readRasterFrame(probe);
    mp::removeWarped(probe);
    ASSERT_TRUE(utm.geo);
    const auto startUtm = transform({{LON0 + 5.5 * SX, LAT0 - 20.5 * SY}}, 4326, 32734);
    const auto goalUtm = transform({{LON0 + 114.5 * SX, LAT0 - 20.5 * SY}}, 4326, 32734);
    const auto s = cellOf(utm, startUtm), g = cellOf(utm, goalUtm);
    const auto r = plan({"--map", geographicRoads(), "--dem", geographicDem(), "--warp", "utm", "--start", cellText(s),
                         "--goal", cellText(g), "--planner", "GridDijkstra", "--json"});
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_TRUE(has(r.err, "terraplan: note: --warp utm: warped to EPSG:32734 (UTM zone of the centre of --map): " +
                               geographicRoads() + " (EPSG:4326, nearest) now " + std::to_string(utm.width) + " x " +
                               std::to_string(utm.height) + " cells"))
        << r.err;
    EXPECT_TRUE(has(r.err, geographicDem() + " (EPSG:4326, bilinear) now")) << r.err;
    EXPECT_TRUE(has(r.err, "start and goal are pixels of the warped --map grid")) << r.err;
    // The straight distance between the two cell centres [m of UTM grid]; the lattice path is
    // straight when both are on one row, else one diagonal step longer by a hair.
    const double cell = std::abs(utm.geo->geoTransform[1]);
    const double length = std::hypot((g[0] - s[0]) * cell, (g[1] - s[1]) * std::abs(utm.geo->geoTransform[5]));
    const auto j = tt::parseJsonObject(r.out);
    EXPECT_NEAR(std::stod(j.at("cost")) / (length * UPHILL), 1.0, 2e-3) << r.out << " length " << length;
}

TEST(WarpInputCli, GeographicDemWithUtmRoadsPlansInOneCommand)
{
    // The road raster in EPSG:32734, 0.5 m cells inside the DEM; the DEM is warped onto it.
    const auto sw = transform({{LON0 + 10 * SX, LAT0 - 30 * SY}}, 4326, 32734);
    const int n = 100, m = 20;  // 50 m x 10 m
    const std::array<double, 6> gt{{std::ceil(sw[0]), 0.5, 0.0, std::floor(sw[1]) + m * 0.5, 0.0, -0.5}};
    const auto roads =
        tt::writeFloatTiff("utm_roads.tif", n, m, std::vector<float>(n * m, 1.f), std::nullopt, gt, 32734);
    const auto r = plan({"--map", roads, "--dem", geographicDem(), "--start", "2,10", "--goal", "97,10", "--planner",
                         "GridDijkstra", "--json"});
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_TRUE(has(r.err, "terraplan: note: DEM " + geographicDem() +
                               " (EPSG:4326, 120 x 40 cells) warped bilinearly onto the grid of road map " + roads +
                               " (EPSG:32734, 100 x 20 cells)"))
        << r.err;
    // 95 cells of 0.5 m eastwards on the central meridian; UTM metres are 0.9996 ground metres
    // there, so the DEM's grade per UTM metre is GRADE / 0.9996.
    const double g = GRADE / 0.9996;
    const auto j = tt::parseJsonObject(r.out);
    EXPECT_NEAR(std::stod(j.at("cost")) / (95 * 0.5 * (1.0 + g) * std::sqrt(1.0 + g * g)), 1.0, 1e-3) << r.out;
}

TEST(WarpInputCli, TallGeographicRasterIsWarnedAbout)
{
    // 10 x 20 pixels of 0.1 deg around 21.5 deg S: the cell size errs by 0.65% at its top row.
    const auto path = tt::writeFloatTiff("tall_roads.tif", 10, 20, std::vector<float>(200, 1.f), std::nullopt,
                                         std::array<double, 6>{{20.5, 0.1, 0.0, -20.5, 0.0, -0.1}}, 4326);
    const auto r = plan({"--map", path, "--start", "1,1", "--goal", "8,18"});
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_TRUE(has(r.err, "terraplan: note: " + path +
                               " is in a geographic CRS and spans latitudes -20.5500 to -22.4500 deg: its cell size "
                               "from the centre ("))
        << r.err;
    EXPECT_TRUE(has(r.err, "at its top or bottom row; --warp utm plans on it warped to UTM instead")) << r.err;
    // With --warp utm: no warning, a warp note.
    const auto w = plan({"--map", path, "--warp", "utm", "--start", "3,3", "--goal", "6,15"});
    ASSERT_EQ(w.code, 0) << describe(w);
    EXPECT_FALSE(has(w.err, "is in a geographic CRS")) << w.err;
    EXPECT_TRUE(has(w.err, "--warp utm: warped to EPSG:32734")) << w.err;
}

TEST(WarpInputCli, BadWarpValuesAndCombinationsAreRefused)
{
    const auto bad = plan({"--map", geographicRoads(), "--warp", "mercator", "--start", "1,1", "--goal", "2,2"});
    EXPECT_EQ(bad.code, 2) << describe(bad);
    EXPECT_TRUE(has(bad.err, "--warp: 'mercator' is not utm or none")) << bad.err;
    const auto both =
        plan({"--map", geographicRoads(), "--warp", "utm", "--cell-size", "1", "--start", "1,1", "--goal", "2,2"});
    EXPECT_EQ(both.code, 2) << describe(both);
    EXPECT_TRUE(has(both.err, "leave out --cell-size")) << both.err;
    const auto plain = tt::writeImage("plain_roads.png", 4, 4, 1, std::vector<std::uint8_t>(16, 255));
    const auto none = plan({"--mask", plain, "--warp", "utm", "--start", "1,1", "--goal", "2,2"});
    EXPECT_EQ(none.code, 2) << describe(none);
    EXPECT_TRUE(has(none.err, plain + ": has no georeference: --warp utm cannot warp it")) << none.err;
}

TEST(WarpInputCli, MaskOnAnotherGridIsWarpedOntoTheWeights)
{
    // Weights 10 x 10 cells of 2 m; the mask 20 x 20 cells of 1 m over the same area, road on
    // its left half only.
    const std::array<double, 6> wgt{{500000.0, 2.0, 0.0, 7600020.0, 0.0, -2.0}};
    const auto weights =
        tt::writeFloatTiff("mw_weights.tif", 10, 10, std::vector<float>(100, 2.f), std::nullopt, wgt, 32734);
    std::vector<float> road(400);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x)
            road[y * 20 + x] = x < 10 ? 1.f : 0.f;
    const std::array<double, 6> mgt{{500000.0, 1.0, 0.0, 7600020.0, 0.0, -1.0}};
    const auto mask = tt::writeFloatTiff("mw_mask.tif", 20, 20, road, std::nullopt, mgt, 32734);
    // Columns 0-4 of the weights grid are road (nearest: mask columns 1, 3, ..., 9), 5-9 not.
    const auto ok = plan({"--mask", mask, "--weights", weights, "--start", "1,1", "--goal", "4,8", "--json"});
    ASSERT_EQ(ok.code, 0) << describe(ok);
    EXPECT_TRUE(has(ok.err, "terraplan: note: mask " + mask +
                                " (EPSG:32734, 20 x 20 cells) warped (nearest) onto the grid of " + weights +
                                " (EPSG:32734, 10 x 10 cells)"))
        << ok.err;
    const auto off = plan({"--mask", mask, "--weights", weights, "--start", "1,1", "--goal", "7,8"});
    EXPECT_NE(off.code, 0) << describe(off);
    EXPECT_TRUE(has(off.err, "goal")) << off.err;
    // 400 km away: refused naming both extents.
    const std::array<double, 6> far{{900000.0, 1.0, 0.0, 7600020.0, 0.0, -1.0}};
    const auto farMask = tt::writeFloatTiff("mw_far.tif", 20, 20, road, std::nullopt, far, 32734);
    const auto r = plan({"--mask", farMask, "--weights", weights, "--start", "1,1", "--goal", "4,8"});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_TRUE(has(r.err, farMask + ": mask covers [900000, 900020] x [7600000, 7600020] (EPSG:32734) but " + weights +
                               " covers [500000, 500020] x [7600000, 7600020] (EPSG:32734)"))
        << r.err;
}

TEST(WarpInputCli, RotatedRasterIsRefusedAndWarpUtmTurnsItNorthUp)
{
    // 20 x 20 cells of 1 m in UTM 34S, rotated by 30 degrees.
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    const std::array<double, 6> gt{{500000.0, c, s, 7600000.0, s, -c}};
    const auto path = tt::writeFloatTiff("rotated.tif", 20, 20, std::vector<float>(400, 1.f), std::nullopt, gt, 32734);
    const auto r = plan({"--map", path, "--start", "10,10", "--goal", "12,12"});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_TRUE(has(r.err, path + ": rotated geotransform")) << r.err;
    EXPECT_TRUE(has(r.err, "warp it with gdalwarp or --warp utm")) << r.err;
    const auto w = plan({"--map", path, "--warp", "utm", "--start", "12,12", "--goal", "14,14", "--json"});
    ASSERT_EQ(w.code, 0) << describe(w);
    EXPECT_TRUE(has(w.err, path + " (EPSG:32734, nearest) now ")) << w.err;
}
