// Cell sizes from a georeference (maps/CellGeometry.h): the ellipsoid's radii in closed form,
// projected and geographic CRSs against GDAL's own transformation to UTM, rotated geotransforms,
// and the warning for geographic rasters too tall for one cell size.
#include <terraplan/maps/CellGeometry.h>
#include <terraplan/maps/ElevationMapIO.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/RasterWarp.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <ogr_spatialref.h>

#include <cmath>

namespace mp = terraplan::maps;
namespace tt = terraplan::test;

namespace
{
    constexpr double WGS84_A = 6378137.0;
    constexpr double WGS84_F = 1.0 / 298.257223563;
    constexpr double DEG = M_PI / 180.0;

    bool has(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    mp::GeoReference geoOf(const std::array<double, 6> &gt, int epsg)
    {
        mp::GeoReference geo;
        geo.geoTransform = gt;
        OGRSpatialReference srs;
        srs.importFromEPSG(epsg);
        char *wkt = nullptr;
        srs.exportToWkt(&wkt);
        geo.crsWkt = wkt;
        CPLFree(wkt);
        return geo;
    }

    /** Map coordinates of pixel (px, py) of \e geo in EPSG:\e epsg, by GDAL (x east, y north). */
    std::array<double, 2> inEpsg(const mp::GeoReference &geo, double px, double py, int epsg)
    {
        OGRSpatialReference from, to;
        from.importFromWkt(geo.crsWkt.c_str());
        from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        to.importFromEPSG(epsg);
        to.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        OGRCoordinateTransformation *t = OGRCreateCoordinateTransformation(&from, &to);
        auto p = geo.toMap(px, py);
        EXPECT_TRUE(t && t->Transform(1, &p[0], &p[1]));
        OGRCoordinateTransformation::DestroyCT(t);
        return p;
    }

    double distance(const std::array<double, 2> &a, const std::array<double, 2> &b)
    {
        return std::hypot(a[0] - b[0], a[1] - b[1]);
    }
}  // namespace

TEST(CellGeometry, RadiiOfCurvatureInClosedForm)
{
    const double e2 = WGS84_F * (2.0 - WGS84_F);
    // Equator: M = a (1 - e^2), N = a; pole: M = N = a / sqrt(1 - e^2) (the polar radius of curvature).
    EXPECT_NEAR(mp::meridionalRadius(WGS84_A, WGS84_F, 0.0), WGS84_A * (1.0 - e2), 1e-6);
    EXPECT_NEAR(mp::primeVerticalRadius(WGS84_A, WGS84_F, 0.0), WGS84_A, 1e-6);
    EXPECT_NEAR(mp::meridionalRadius(WGS84_A, WGS84_F, M_PI / 2), WGS84_A / std::sqrt(1.0 - e2), 1e-6);
    EXPECT_NEAR(mp::primeVerticalRadius(WGS84_A, WGS84_F, M_PI / 2), WGS84_A / std::sqrt(1.0 - e2), 1e-6);
    // A sphere: both are the radius everywhere.
    EXPECT_DOUBLE_EQ(mp::meridionalRadius(6371000.0, 0.0, 0.7), 6371000.0);
    // One arc-second of longitude at the equator is 30.9221 m, of latitude 30.7151 m (WGS 84).
    const auto c = mp::geographicCellSize(WGS84_A, WGS84_F, 0.0, DEG / 3600.0, DEG / 3600.0);
    EXPECT_NEAR(c.dx, 30.9221, 1e-4);
    EXPECT_NEAR(c.dy, 30.7151, 1e-4);
}

TEST(CellGeometry, ProjectedPixelsNeedNotBeSquare)
{
    const auto g = mp::cellGeometry(geoOf({{500000.0, 0.5, 0.0, 7600000.0, 0.0, -0.25}}, 32734), 10, 10, "utm.tif");
    EXPECT_FALSE(g.geographic);
    EXPECT_DOUBLE_EQ(g.cell.dx, 0.5);
    EXPECT_DOUBLE_EQ(g.cell.dy, 0.25);
    EXPECT_EQ(g.worstError, 0.0);
    // A CRS in US survey feet: pixel sizes times its linear unit.
    const auto ft = mp::cellGeometry(geoOf({{6000000.0, 10.0, 0.0, 2000000.0, 0.0, -5.0}}, 2227), 4, 4, "ft.tif");
    EXPECT_NEAR(ft.cell.dx, 10.0 * 1200.0 / 3937.0, 1e-9);
    EXPECT_NEAR(ft.cell.dy, 5.0 * 1200.0 / 3937.0, 1e-9);
    // No CRS: the geotransform's units, taken as metres.
    mp::GeoReference bare;
    bare.geoTransform = {{0.0, 2.0, 0.0, 0.0, 0.0, -3.0}};
    EXPECT_EQ(mp::cellGeometry(bare, 4, 4, "bare.tif").cell, mp::CellSize(2.0, 3.0));
}

TEST(CellGeometry, RotatedGeotransformIsAClearError)
{
    const auto msg = tt::mapErrorOf(
        [] {
            mp::cellGeometry(geoOf({{500000.0, 0.5, 0.1, 7600000.0, 0.1, -0.5}}, 32734), 4, 4, "rot.tif");
        });
    EXPECT_TRUE(has(msg, "rot.tif: rotated geotransform")) << msg;
    EXPECT_TRUE(has(msg, "gdalwarp or --warp utm")) << msg;
}

TEST(CellGeometry, GeographicNear21_5SouthAgreesWithGdalsUtm)
{
    // 40 x 30 pixels of 0.0000057 x 0.000005 deg (0.5906 x 0.5536 m), centred on 21 deg E (the
    // central meridian of UTM zone 34S, EPSG:32734, where its scale factor is 0.9996) and 21.5 deg S.
    const int w = 40, h = 30;
    const double sx = 0.0000057, sy = 0.000005;
    const auto geo = geoOf({{21.0 - 0.5 * w * sx, sx, 0.0, -21.5 + 0.5 * h * sy, 0.0, -sy}}, 4326);
    const auto g = mp::cellGeometry(geo, w, h, "geo.tif");
    EXPECT_TRUE(g.geographic);
    // GDAL's distances in UTM between pixel centres across the raster, per pixel.
    const double gx = distance(inEpsg(geo, 0.5, 0.5 * h, 32734), inEpsg(geo, w - 0.5, 0.5 * h, 32734)) / (w - 1);
    const double gy = distance(inEpsg(geo, 0.5 * w, 0.5, 32734), inEpsg(geo, 0.5 * w, h - 0.5, 32734)) / (h - 1);
    EXPECT_NEAR(g.cell.dx / gx, 1.0, 1e-3);
    EXPECT_NEAR(g.cell.dy / gy, 1.0, 1e-3);
    // UTM lengths are ground lengths times 0.9996 on the central meridian: then they agree to 1e-8
    // (measured: 3e-11).
    EXPECT_NEAR(g.cell.dx / (gx / 0.9996), 1.0, 1e-8);
    EXPECT_NEAR(g.cell.dy / (gy / 0.9996), 1.0, 1e-8);
    EXPECT_NEAR(g.cell.dx, 0.5906, 1e-4);
    EXPECT_NEAR(g.cell.dy, 0.5536, 1e-4);
    EXPECT_LT(g.worstError, 1e-5);
    EXPECT_EQ(mp::cellSizeWarning(g, "geo.tif"), "");
}

TEST(CellGeometry, TallGeographicRasterIsWarnedAbout)
{
    // 10 x 20 pixels of 0.1 deg around 21.5 deg S: 2 deg of latitude, so N cos(phi) changes by
    // about tan(21.5 deg) x 0.95 deg = 0.65% between the centre and the outermost rows.
    const auto geo = geoOf({{20.5, 0.1, 0.0, -20.5, 0.0, -0.1}}, 4326);
    const auto g = mp::cellGeometry(geo, 10, 20, "tall.tif");
    const double phiC = -21.5 * DEG, phiTop = -20.55 * DEG, phiBottom = -22.45 * DEG;
    auto east = [](double phi) { return mp::primeVerticalRadius(WGS84_A, WGS84_F, phi) * std::cos(phi); };
    const double expected =
        std::max(std::abs(east(phiTop) / east(phiC) - 1.0), std::abs(east(phiBottom) / east(phiC) - 1.0));
    EXPECT_NEAR(g.worstError, expected, 1e-12);
    EXPECT_GT(g.worstError, mp::CELL_SIZE_TOLERANCE);
    EXPECT_NEAR(g.latitudeTop, -20.55, 1e-9);
    EXPECT_NEAR(g.latitudeBottom, -22.45, 1e-9);
    // The top row's true east-west pixel size (GDAL, in UTM, over the scale factor at that place
    // cancelled by comparing with the centre row at the same longitude) differs as predicted.
    const double top = distance(inEpsg(geo, 4.5, 0.5, 32734), inEpsg(geo, 5.5, 0.5, 32734));
    const double mid = distance(inEpsg(geo, 4.5, 10.0, 32734), inEpsg(geo, 5.5, 10.0, 32734));
    EXPECT_NEAR(top / mid - 1.0, east(phiTop) / east(phiC) - 1.0, 2e-4);
    const std::string warning = mp::cellSizeWarning(g, "tall.tif");
    EXPECT_TRUE(has(warning, "tall.tif is in a geographic CRS and spans latitudes -20.5500 to -22.4500 deg"))
        << warning;
    EXPECT_TRUE(has(warning, "--warp utm")) << warning;
    // 0.2 deg tall is within tolerance.
    EXPECT_EQ(mp::cellSizeWarning(mp::cellGeometry(geo, 10, 2, "short.tif"), "short.tif"), "");
}

TEST(CellGeometry, LatitudesBeyondThePolesAreRefused)
{
    const auto msg = tt::mapErrorOf(
        [] {
            mp::cellGeometry(geoOf({{0.0, 1.0, 0.0, 80.0, 0.0, -1.0}}, 4326), 2, 200, "bad.tif");
        });
    EXPECT_TRUE(has(msg, "bad.tif: geographic raster reaches latitude")) << msg;
}

TEST(CellGeometry, LoadersUseIt)
{
    // A geographic weight raster loads with metres from the ellipsoid instead of being refused.
    const std::array<double, 6> gt{{21.0, 0.0000057, 0.0, -21.5, 0.0, -0.000005}};
    const auto path = tt::writeFloatTiff("geo_weights.tif", 2, 2, {1.f, 1.f, 1.f, 1.f}, std::nullopt, gt, 4326);
    const auto frame = mp::readRasterFrame(path);
    ASSERT_TRUE(frame.geo);
    const auto expected = mp::cellGeometry(*frame.geo, 2, 2, path).cell;
    EXPECT_NEAR(expected.dx, 0.5906, 1e-4);
    EXPECT_EQ(mp::loadWeightRaster(path).cell(), expected);
    EXPECT_EQ(mp::loadElevationMap(path).cell(), expected);
}

TEST(CellGeometry, AnyGeographicCrsUsesItsOwnEllipsoid)
{
    // EPSG:4202 (AGD66) is on the Australian National Spheroid: a = 6378160 m, 1/f = 298.25.
    const double sx = 0.00001, sy = 0.00002;
    const auto g = mp::cellGeometry(geoOf({{135.0, sx, 0.0, -25.0, 0.0, -sy}}, 4202), 10, 10, "agd66.tif");
    EXPECT_TRUE(g.geographic);
    const double phi = (-25.0 - 5 * sy) * DEG;
    const auto expected = mp::geographicCellSize(6378160.0, 1.0 / 298.25, phi, sx * DEG, sy * DEG);
    EXPECT_NEAR(g.cell.dx / expected.dx, 1.0, 1e-12);
    EXPECT_NEAR(g.cell.dy / expected.dy, 1.0, 1e-12);
    // ... which is not WGS 84's (by 3.6e-6 here): the CRS's own ellipsoid was used.
    const auto wgs = mp::geographicCellSize(WGS84_A, WGS84_F, phi, sx * DEG, sy * DEG);
    EXPECT_GT(std::abs(g.cell.dx / wgs.dx - 1.0), 1e-6);
}
