#include <terraplan/maps/CellGeometry.h>

#include <terraplan/maps/MapError.h>
#include <terraplan/maps/TextEscape.h>

#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
    /** 1 - e^2 sin^2(phi), e^2 = f (2 - f). */
    double wSquared(double f, double phi)
    {
        const double e2 = f * (2.0 - f);
        const double s = std::sin(phi);
        return 1.0 - e2 * s * s;
    }

    std::string fixed(double v, int digits)
    {
        char text[64];
        std::snprintf(text, sizeof text, "%.*f", digits, v);
        return text;
    }
}  // namespace

double terraplan::maps::meridionalRadius(double a, double f, double phi)
{
    const double e2 = f * (2.0 - f);
    return a * (1.0 - e2) / std::pow(wSquared(f, phi), 1.5);
}

double terraplan::maps::primeVerticalRadius(double a, double f, double phi)
{
    return a / std::sqrt(wSquared(f, phi));
}

terraplan::maps::CellSize terraplan::maps::geographicCellSize(double a, double f, double phi, double dLon, double dLat)
{
    return {std::abs(dLon) * primeVerticalRadius(a, f, phi) * std::cos(phi),
            std::abs(dLat) * meridionalRadius(a, f, phi)};
}

terraplan::maps::CellGeometry terraplan::maps::cellGeometry(const GeoReference &geo, int width, int height,
                                                            const std::string &source)
{
    static_cast<void>(width);  // on a north-up grid the cell size depends on the row alone
    const auto &t = geo.geoTransform;
    if (t[2] != 0.0 || t[4] != 0.0)
        throw MapError(source, "rotated geotransform (row/column terms " + std::to_string(t[2]) + ", " +
                                   std::to_string(t[4]) +
                                   "); warp it with gdalwarp or --warp utm, or give the cell size [m]");
    if (!(std::abs(t[1]) > 0.0) || !(std::abs(t[5]) > 0.0) || !std::isfinite(t[1]) || !std::isfinite(t[5]))
        throw MapError(source, "geotransform has a zero or non-finite pixel size");
    CellGeometry g;
    if (geo.crsWkt.empty())
    {
        g.cell = {std::abs(t[1]), std::abs(t[5])};  // no CRS: assume metres, as GIS tools do
        return g;
    }
    OGRSpatialReference srs;
    if (srs.importFromWkt(geo.crsWkt.c_str()) != OGRERR_NONE)
        throw MapError(source, "GDAL cannot read the raster's CRS; give the cell size [m]");
    if (const char *name = srs.GetName())
        g.crsName = name;
    if (!srs.IsGeographic())
    {
        const double toMetres = srs.GetLinearUnits();
        g.cell = {std::abs(t[1]) * toMetres, std::abs(t[5]) * toMetres};
        return g;
    }
    // A raster's geotransform is always (longitude, latitude) in GDAL, whatever the CRS's axis
    // order says (GDAL's "traditional GIS order" for datasets).
    g.geographic = true;
    const double toRad = srs.GetAngularUnits();  // radians per unit
    OGRErr err = OGRERR_NONE;
    const double a = srs.GetSemiMajor(&err);
    const double invF = srs.GetInvFlattening(&err);
    const double f = invF == 0.0 ? 0.0 : 1.0 / invF;
    auto latitudeOf = [&](double row) { return (t[3] + row * t[5]) * toRad; };
    const double phiC = latitudeOf(0.5 * height);
    const double phiTop = latitudeOf(0.5), phiBottom = latitudeOf(height - 0.5);
    const double halfPi = 0.5 * M_PI;
    for (double phi : {latitudeOf(0.0), latitudeOf(height)})
        if (!(std::abs(phi) <= halfPi + 1e-12))
            throw MapError(source, "geographic raster reaches latitude " + fixed(phi * 180.0 / M_PI, 6) +
                                       ", beyond the poles; its geotransform is wrong");
    if (std::abs(phiC) > halfPi - 1e-9)
        throw MapError(source, "geographic raster is centred on a pole; warp it to a polar projection");
    g.cell = geographicCellSize(a, f, phiC, t[1] * toRad, t[5] * toRad);
    g.latitudeTop = phiTop * 180.0 / M_PI;
    g.latitudeBottom = phiBottom * 180.0 / M_PI;
    const double eastC = primeVerticalRadius(a, f, phiC) * std::cos(phiC);
    const double northC = meridionalRadius(a, f, phiC);
    for (double phi : {phiTop, phiBottom})
    {
        const double east = primeVerticalRadius(a, f, phi) * std::cos(phi) / eastC - 1.0;
        const double north = meridionalRadius(a, f, phi) / northC - 1.0;
        g.worstError = std::max({g.worstError, std::abs(east), std::abs(north)});
    }
    return g;
}

std::string terraplan::maps::cellSizeWarning(const CellGeometry &g, const std::string &source)
{
    if (!g.geographic || g.worstError <= CELL_SIZE_TOLERANCE)
        return "";
    return escapeText(source) + " is in a geographic CRS and spans latitudes " + fixed(g.latitudeTop, 4) + " to " +
           fixed(g.latitudeBottom, 4) + " deg: its cell size from the centre (" + fixed(g.cell.dx, 4) + " x " +
           fixed(g.cell.dy, 4) + " m) is off by up to " + fixed(100.0 * g.worstError, 2) +
           "% at its top or bottom row; --warp utm plans on it warped to UTM instead";
}
