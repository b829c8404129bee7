#include <terraplan/maps/ElevationMapIO.h>

#include <terraplan/maps/MapError.h>
#include <terraplan/maps/RasterWarp.h>
#include <terraplan/maps/src/GdalRaster.h>

#include <gdal_alg.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <gdalwarper.h>

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <cmath>
#include <limits>
#include <memory>

namespace
{
    using terraplan::maps::CellSize;
    using terraplan::maps::ElevationMap;
    using terraplan::maps::Extent;
    using terraplan::maps::MapError;
    using terraplan::maps::RasterFrame;

    /** A number as a person reads it back (shortest round trip, e.g. 1e+308, 0.5, nan). */
    std::string numberText(double v)
    {
        std::ostringstream s;
        s << std::setprecision(17) << v;
        std::string longest = s.str();
        for (int p = 1; p < 17; ++p)
        {
            std::ostringstream t;
            t << std::setprecision(p) << v;
            if (std::strtod(t.str().c_str(), nullptr) == v || std::isnan(v))
                return t.str();
        }
        return longest;
    }

    std::string sizeText(int w, int h)
    {
        return std::to_string(w) + " x " + std::to_string(h);
    }

    struct DatasetCloser
    {
        void operator()(GDALDataset *ds) const
        {
            if (ds)
                GDALClose(ds);
        }
    };
    using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

    /** An in-memory one-band Float32 dataset holding \e values (NaN = nodata). */
    Dataset memFloat(int w, int h, const std::vector<float> &values, const terraplan::maps::GeoReference *geo)
    {
        GDALAllRegister();
        GDALDriver *mem = GetGDALDriverManager()->GetDriverByName("MEM");
        Dataset ds(mem->Create("", w, h, 1, GDT_Float32, nullptr));
        if (!ds)
            throw MapError("", "GDAL cannot create an in-memory raster");
        ds->GetRasterBand(1)->SetNoDataValue(std::numeric_limits<double>::quiet_NaN());
        std::vector<float> copy = values;
        if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, copy.data(), w, h, GDT_Float32, 0, 0) != CE_None)
            throw MapError("", "GDAL cannot fill an in-memory raster");
        if (geo)
        {
            auto gt = geo->geoTransform;
            ds->SetGeoTransform(gt.data());
            if (!geo->crsWkt.empty())
                ds->SetProjection(geo->crsWkt.c_str());
        }
        return ds;
    }

    /** Run DEMProcessing (\e mode) on the DEM, returning band 1 as floats. */
    std::vector<float> demProcess(const ElevationMap &dem, const char *mode, std::vector<std::string> args)
    {
        // DEMProcessing works in the dataset's units: give it a metric geotransform.
        terraplan::maps::GeoReference geo;
        geo.geoTransform = {{0.0, dem.cell().dx, 0.0, 0.0, 0.0, -dem.cell().dy}};
        Dataset src = memFloat(dem.width(), dem.height(), dem.values(), &geo);
        args.insert(args.begin(), {"-of", "MEM", "-compute_edges"});
        std::vector<char *> argv;
        for (auto &a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        GDALDEMProcessingOptions *opts = GDALDEMProcessingOptionsNew(argv.data(), nullptr);
        int usageError = 0;
        Dataset out(GDALDataset::FromHandle(
            GDALDEMProcessing("", GDALDataset::ToHandle(src.get()), mode, nullptr, opts, &usageError)));
        GDALDEMProcessingOptionsFree(opts);
        if (!out)
            throw MapError(dem.source(), std::string("GDAL DEMProcessing ") + mode + " failed");
        std::vector<float> values(dem.size());
        if (out->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, dem.width(), dem.height(), values.data(), dem.width(),
                                            dem.height(), GDT_Float32, 0, 0) != CE_None)
            throw MapError(dem.source(), std::string("GDAL DEMProcessing ") + mode + " gave no data");
        int has = 0;
        const double nd = out->GetRasterBand(1)->GetNoDataValue(&has);
        if (has)
            for (float &v : values)
                if (v == static_cast<float>(nd))
                    v = std::numeric_limits<float>::quiet_NaN();
        for (std::size_t i = 0; i < values.size(); ++i)
            if (std::isnan(dem.values()[i]))
                values[i] = std::numeric_limits<float>::quiet_NaN();
        return values;
    }
}  // namespace

terraplan::maps::ElevationMap terraplan::maps::loadElevationMap(const std::string &path, const DemOptions &options)
{
    detail::GdalRaster raster(path);
    checkRasterSize(path, raster.width(), raster.height(), options.limits);
    // A negative scale is valid: depth data (bathymetry, depth below a datum) is z = -depth.
    // A zero scale would flatten every grade to 0, which is the road map without --dem.
    if (!std::isfinite(options.zScale) || options.zScale == 0.0)
        throw MapError(path, "z scale " + numberText(options.zScale) +
                                 " is not a finite, non-zero number of metres per raster unit (negative for depths)");
    if (!std::isfinite(options.zOffset))
        throw MapError(path, "z offset " + numberText(options.zOffset) + " is not a finite number of metres");
    const auto geo = raster.geoReference();
    if (!options.cellSize && !geo)
        throw MapError(path, "DEM has no georeference: give its cell size [m] (grades depend on it)");
    const CellSize cellSize = raster.cellSize(options.cellSize);
    const auto noData = options.noData ? options.noData : raster.noData(1);
    // Strip by strip (GdalRaster::readBandStrips): no whole-raster buffer of doubles.
    const std::size_t width = static_cast<std::size_t>(raster.width());
    std::vector<float> z(width * static_cast<std::size_t>(raster.height()));
    raster.readBandStrips(
        1,
        [&](int y0, int rows, const double *values)
        {
            const std::size_t first = static_cast<std::size_t>(y0) * width;
            for (std::size_t k = 0; k < static_cast<std::size_t>(rows) * width; ++k)
            {
                const std::size_t i = first + k;
                const double v = values[k];
                const bool missing = std::isnan(v) || (noData && v == *noData);
                if (missing)
                {
                    z[i] = std::numeric_limits<float>::quiet_NaN();
                    continue;
                }
                const double scaled = options.zScale * v + options.zOffset;
                if (!(std::abs(scaled) <= std::numeric_limits<float>::max()))
                    throw MapError(path, "scaled elevation overflows at cell (" + std::to_string(i % width) + ", " +
                                             std::to_string(i / width) + "): z scale " + numberText(options.zScale) +
                                             " x value " + numberText(v) + " + z offset " +
                                             numberText(options.zOffset) + " is beyond +-3.4e38 [m] (float)");
                z[i] = static_cast<float>(scaled);
            }
        });
    ElevationMap dem(raster.width(), raster.height(), std::move(z), cellSize, path);
    dem.setGeoReference(geo);
    return dem;
}

terraplan::maps::ElevationMap terraplan::maps::alignToRoads(const ElevationMap &dem, const RoadMap &roads,
                                                            std::string *note)
{
    const auto &dg = dem.geoReference();
    const auto &rg = roads.geoReference();
    if (!dg || !rg)
    {
        // Nothing says where either is: cells are matched by index, so the sizes must agree.
        if (dem.width() == roads.width() && dem.height() == roads.height())
            return dem;
        throw MapError(dem.source(), "DEM is " + sizeText(dem.width(), dem.height()) + " cells but road map " +
                                         roads.source() + " is " + sizeText(roads.width(), roads.height()) +
                                         " (resampling needs both georeferenced)");
    }
    const RasterFrame demFrame{dem.width(), dem.height(), dg};
    const RasterFrame roadFrame{roads.width(), roads.height(), rg};
    if (sameGrid(demFrame, roadFrame))
        return dem;
    // A georeference without a CRS is taken to be in the other's CRS.
    const std::string dstWkt = rg->crsWkt.empty() ? dg->crsWkt : rg->crsWkt;
    const std::string srcWkt = dg->crsWkt.empty() ? dstWkt : dg->crsWkt;
    const Extent roadExtent = gridExtent(*rg, roads.width(), roads.height());
    const Extent demExtent = gridExtentIn(*dg, dem.width(), dem.height(), dstWkt, dem.source());
    if (!demExtent.overlaps(roadExtent))
        throw MapError(dem.source(), "DEM covers " + extentText(demExtent, dstWkt) + " but road map " + roads.source() +
                                         " covers " + extentText(roadExtent, dstWkt) + ": they do not overlap");
    Dataset src = memFloat(dem.width(), dem.height(), dem.values(), &*dg);
    Dataset dst = memFloat(roads.width(), roads.height(),
                           std::vector<float>(roads.size(), std::numeric_limits<float>::quiet_NaN()), &*rg);
    const CPLErr err = GDALReprojectImage(GDALDataset::ToHandle(src.get()), srcWkt.empty() ? nullptr : srcWkt.c_str(),
                                          GDALDataset::ToHandle(dst.get()), dstWkt.empty() ? nullptr : dstWkt.c_str(),
                                          GRA_Bilinear, 0.0, 0.125, nullptr, nullptr, nullptr);
    if (err != CE_None)
        throw MapError(dem.source(), "GDAL could not resample the DEM onto road map " + roads.source());
    std::vector<float> z(roads.size());
    if (dst->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, roads.width(), roads.height(), z.data(), roads.width(),
                                        roads.height(), GDT_Float32, 0, 0) != CE_None)
        throw MapError(dem.source(), "GDAL could not read the resampled DEM");
    std::size_t missing = 0, missingRoads = 0;
    for (int y = 0; y < roads.height(); ++y)
        for (int x = 0; x < roads.width(); ++x)
            if (std::isnan(z[static_cast<std::size_t>(y) * roads.width() + x]))
            {
                ++missing;
                missingRoads += roads.isFree(x, y) ? 1 : 0;
            }
    if (missing == z.size())
        throw MapError(dem.source(), "DEM covers " + extentText(demExtent, dstWkt) + " but gives no elevation on " +
                                         "the grid of road map " + roads.source() + " (" +
                                         extentText(roadExtent, dstWkt) + "): only its nodata overlaps");
    if (note)
    {
        *note = "DEM " + dem.source() + " (" + crsText(dg->crsWkt) + ", " + sizeText(dem.width(), dem.height()) +
                " cells) warped bilinearly onto the grid of road map " + roads.source() + " (" + crsText(rg->crsWkt) +
                ", " + sizeText(roads.width(), roads.height()) + " cells)";
        if (missing > 0)
            *note += ": " + std::to_string(missing) + " of its " + std::to_string(z.size()) +
                     " cells have no elevation (outside the DEM or on its nodata), " + std::to_string(missingRoads) +
                     " of them road cells, which are blocked";
    }
    ElevationMap out(roads.width(), roads.height(), std::move(z), roads.cell(), dem.source());
    out.setGeoReference(rg);
    return out;
}

std::vector<float> terraplan::maps::slopeMap(const ElevationMap &dem)
{
    auto slope = demProcess(dem, "slope", {"-p"});  // percent rise
    for (float &v : slope)
        v = std::isnan(v) ? v : v / 100.f;
    return slope;
}

std::vector<std::uint8_t> terraplan::maps::hillshadeMap(const ElevationMap &dem)
{
    const auto shade = demProcess(dem, "hillshade", {"-az", "315", "-alt", "45"});
    std::vector<std::uint8_t> out(shade.size(), 0);
    for (std::size_t i = 0; i < shade.size(); ++i)
        out[i] = std::isnan(shade[i]) ? 0 : static_cast<std::uint8_t>(std::clamp(shade[i], 0.f, 255.f));
    return out;
}
