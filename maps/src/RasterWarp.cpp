#include <terraplan/maps/RasterWarp.h>

#include <terraplan/maps/GdalMessages.h>
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/src/GdalRaster.h>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

namespace
{
    using terraplan::maps::MapError;

    std::string number(double v)
    {
        char text[64];
        std::snprintf(text, sizeof text, "%.10g", v);
        return text;
    }

    /** \e v with every digit, for GDAL's options. */
    std::string exact(double v)
    {
        char text[64];
        std::snprintf(text, sizeof text, "%.17g", v);
        return text;
    }

    /** An OGRSpatialReference from WKT with (x, y) = (east/longitude, north/latitude). */
    bool readSrs(const std::string &wkt, OGRSpatialReference &srs)
    {
        if (srs.importFromWkt(wkt.c_str()) != OGRERR_NONE)
            return false;
        srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        return true;
    }

    struct TransformDeleter
    {
        void operator()(OGRCoordinateTransformation *t) const { OGRCoordinateTransformation::DestroyCT(t); }
    };
    using Transform = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

    /** GDAL's last error as " (GDAL: why)", or "". */
    std::string lastError(const std::string &path)
    {
        const char *msg = CPLGetLastErrorMsg();
        return (msg && *msg) ? " (GDAL: " + terraplan::maps::gdalMessageText(msg, path) + ")" : "";
    }
}  // namespace

terraplan::maps::RasterFrame terraplan::maps::readRasterFrame(const std::string &path)
{
    const detail::GdalRaster raster(path);
    return {raster.width(), raster.height(), raster.geoReference()};
}

terraplan::maps::Extent terraplan::maps::gridExtent(const GeoReference &geo, int width, int height)
{
    Extent e{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (double px : {0.0, static_cast<double>(width)})
        for (double py : {0.0, static_cast<double>(height)})
        {
            const auto p = geo.toMap(px, py);
            e.xMin = std::min(e.xMin, p[0]);
            e.xMax = std::max(e.xMax, p[0]);
            e.yMin = std::min(e.yMin, p[1]);
            e.yMax = std::max(e.yMax, p[1]);
        }
    return e;
}

terraplan::maps::Extent terraplan::maps::gridExtentIn(const GeoReference &geo, int width, int height,
                                                      const std::string &toWkt, const std::string &source)
{
    const Extent own = gridExtent(geo, width, height);
    if (geo.crsWkt.empty() || toWkt.empty() || sameCrs(geo.crsWkt, toWkt))
        return own;
    OGRSpatialReference from, to;
    if (!readSrs(geo.crsWkt, from) || !readSrs(toWkt, to))
        throw MapError(source, "GDAL cannot read a CRS to compare extents");
    CPLPushErrorHandler(CPLQuietErrorHandler);
    Transform t(OGRCreateCoordinateTransformation(&from, &to));
    Extent e;
    const bool ok =
        t && t->TransformBounds(own.xMin, own.yMin, own.xMax, own.yMax, &e.xMin, &e.yMin, &e.xMax, &e.yMax, 21) == TRUE;
    CPLPopErrorHandler();
    if (!ok)
        throw MapError(source,
                       "GDAL cannot transform its extent from " + crsText(geo.crsWkt) + " to " + crsText(toWkt));
    return e;
}

std::string terraplan::maps::extentText(const Extent &e, const std::string &crsWkt)
{
    return "[" + number(e.xMin) + ", " + number(e.xMax) + "] x [" + number(e.yMin) + ", " + number(e.yMax) + "] (" +
           crsText(crsWkt) + ")";
}

std::string terraplan::maps::crsText(const std::string &crsWkt)
{
    if (crsWkt.empty())
        return "no CRS";
    OGRSpatialReference srs;
    if (srs.importFromWkt(crsWkt.c_str()) != OGRERR_NONE)
        return "unreadable CRS";
    CPLPushErrorHandler(CPLQuietErrorHandler);
    srs.AutoIdentifyEPSG();
    CPLPopErrorHandler();
    const char *key = srs.IsProjected() ? "PROJCS" : srs.IsGeographic() ? "GEOGCS" : nullptr;
    const char *authority = srs.GetAuthorityName(key);
    const char *code = srs.GetAuthorityCode(key);
    if (authority && code)
        return std::string(authority) + ":" + code;
    const char *name = srs.GetName();
    return name ? name : "unnamed CRS";
}

std::string terraplan::maps::epsgWkt(int epsg)
{
    OGRSpatialReference srs;
    if (srs.importFromEPSG(epsg) != OGRERR_NONE)
        throw MapError("", "GDAL does not know the CRS EPSG:" + std::to_string(epsg));
    char *text = nullptr;
    srs.exportToWkt(&text);
    std::string wkt = text ? text : "";
    CPLFree(text);
    return wkt;
}

bool terraplan::maps::sameCrs(const std::string &aWkt, const std::string &bWkt)
{
    if (aWkt.empty() || bWkt.empty() || aWkt == bWkt)
        return true;
    OGRSpatialReference a, b;
    if (a.importFromWkt(aWkt.c_str()) != OGRERR_NONE || b.importFromWkt(bWkt.c_str()) != OGRERR_NONE)
        return false;
    const char *options[] = {"IGNORE_DATA_AXIS_TO_SRS_AXIS_MAPPING=YES", nullptr};
    return a.IsSame(&b, options) == TRUE;
}

bool terraplan::maps::sameGrid(const RasterFrame &a, const RasterFrame &b)
{
    if (a.width != b.width || a.height != b.height || !a.geo != !b.geo)
        return false;
    if (!a.geo)
        return true;
    const auto &s = a.geo->geoTransform;
    const auto &t = b.geo->geoTransform;
    // 1e-6 of a cell along each axis, at the far corner as well as the origin.
    const double tolX = 1e-6 * std::max(std::abs(s[1]) + std::abs(s[2]), std::abs(t[1]) + std::abs(t[2]));
    const double tolY = 1e-6 * std::max(std::abs(s[4]) + std::abs(s[5]), std::abs(t[4]) + std::abs(t[5]));
    for (double px : {0.0, static_cast<double>(a.width)})
        for (double py : {0.0, static_cast<double>(a.height)})
        {
            const auto p = a.geo->toMap(px, py);
            const auto q = b.geo->toMap(px, py);
            if (!(std::abs(p[0] - q[0]) <= tolX) || !(std::abs(p[1] - q[1]) <= tolY))
                return false;
        }
    return sameCrs(a.geo->crsWkt, b.geo->crsWkt);
}

int terraplan::maps::utmEpsgOfCentre(const GeoReference &geo, int width, int height, const std::string &source)
{
    if (geo.crsWkt.empty())
        throw MapError(source, "has a geotransform but no CRS: cannot find its UTM zone");
    OGRSpatialReference from, wgs84;
    if (!readSrs(geo.crsWkt, from))
        throw MapError(source, "GDAL cannot read the raster's CRS");
    wgs84.importFromEPSG(4326);
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    auto centre = geo.toMap(0.5 * width, 0.5 * height);
    CPLPushErrorHandler(CPLQuietErrorHandler);
    Transform t(OGRCreateCoordinateTransformation(&from, &wgs84));
    const bool ok = t && t->Transform(1, &centre[0], &centre[1]);
    CPLPopErrorHandler();
    if (!ok || !std::isfinite(centre[0]) || !(std::abs(centre[1]) <= 90.0))
        throw MapError(source, "GDAL cannot find the longitude and latitude of its centre");
    const double lon = centre[0] - 360.0 * std::floor((centre[0] + 180.0) / 360.0);  // [-180, 180)
    const int zone = std::min(60, static_cast<int>(std::floor((lon + 180.0) / 6.0)) + 1);
    return (centre[1] >= 0.0 ? 32600 : 32700) + zone;
}

void terraplan::maps::warpRaster(const std::string &path, const WarpTarget &target, Resampling resampling,
                                 WarpFill fill, const std::string &outPath, std::optional<double> noData)
{
    const detail::GdalRaster probe(path);  // the same errors as loading it (missing, not a raster, ...)
    std::vector<std::string> args = {"-of", "VRT", "-r", resampling == Resampling::NEAREST ? "near" : "bilinear"};
    if (target.grid)
    {
        const RasterFrame &g = *target.grid;
        if (!g.geo || g.geo->geoTransform[2] != 0.0 || g.geo->geoTransform[4] != 0.0 || g.geo->geoTransform[5] >= 0.0)
            throw MapError(path, "cannot be warped onto a grid that is not georeferenced north-up");
        const Extent e = gridExtent(*g.geo, g.width, g.height);
        if (!g.geo->crsWkt.empty())
            args.insert(args.end(), {"-t_srs", g.geo->crsWkt});
        args.insert(args.end(), {"-te", exact(e.xMin), exact(e.yMin), exact(e.xMax), exact(e.yMax), "-ts",
                                 std::to_string(g.width), std::to_string(g.height)});
    }
    else
        args.insert(args.end(), {"-t_srs", "EPSG:" + std::to_string(target.epsg)});
    if (noData)
        args.insert(args.end(), {"-srcnodata", std::isnan(*noData) ? "nan" : exact(*noData)});
    switch (fill)
    {
        case WarpFill::ZERO:
            break;
        case WarpFill::NODATA:
            // The source's nodata (given, else its band's, which GDAL uses by itself); a raster
            // with none gets 0, which no weight can be, as its nodata.
            if (noData)
                args.insert(args.end(), {"-dstnodata", std::isnan(*noData) ? "nan" : exact(*noData)});
            else if (!probe.noData(1))
                args.insert(args.end(), {"-dstnodata", "0"});
            break;
        case WarpFill::FLOAT_NAN:
            args.insert(args.end(), {"-ot", "Float32", "-dstnodata", "nan"});
            break;
    }
    std::vector<char *> argv;
    for (auto &a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
    GDALWarpAppOptions *options = GDALWarpAppOptionsNew(argv.data(), nullptr);
    std::string why = lastError(path);
    GDALDatasetH src = GDALOpen(std::filesystem::absolute(path).string().c_str(), GA_ReadOnly);
    GDALDatasetH out = nullptr;
    if (options && src)
    {
        int usageError = 0;
        out = GDALWarp(outPath.c_str(), nullptr, 1, &src, options, &usageError);
        why = lastError(path);
    }
    if (out)
        GDALClose(out);  // writes the VRT
    if (src)
        GDALClose(src);
    if (options)
        GDALWarpAppOptionsFree(options);
    CPLPopErrorHandler();
    if (!out)
        throw MapError(path, "GDAL cannot warp it" + why);
}

void terraplan::maps::removeWarped(const std::string &outPath)
{
    VSIUnlink(outPath.c_str());
}
