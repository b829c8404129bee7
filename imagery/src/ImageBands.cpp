#include <terraplan/imagery/ImageBands.h>

#include <terraplan/maps/GdalMessages.h>
#include <terraplan/maps/MapError.h>

#include <cpl_error.h>
#include <gdal_priv.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>

namespace
{
    using terraplan::maps::MapError;

    std::string sizeText(int w, int h)
    {
        return std::to_string(w) + " x " + std::to_string(h) + " cells";
    }

    std::string gridText(const terraplan::maps::RasterFrame &f)
    {
        if (!f.geo)
            return sizeText(f.width, f.height) + " (no georeference)";
        return terraplan::maps::extentText(terraplan::maps::gridExtent(*f.geo, f.width, f.height), f.geo->crsWkt) +
               " in " + sizeText(f.width, f.height);
    }

    /** What a band's values are divided by to give reflectance-like numbers. */
    double scaleOf(GDALDataType type)
    {
        switch (type)
        {
            case GDT_Byte:
                return 255.0;
            case GDT_UInt16:
                return 65535.0;
            case GDT_Int16:
                return 32767.0;
            case GDT_UInt32:
                return 4294967295.0;
            case GDT_Int32:
                return 2147483647.0;
            default:
                return 1.0;  // floating point: taken as reflectance
        }
    }

    struct DatasetCloser
    {
        void operator()(GDALDataset *ds) const { GDALClose(ds); }
    };
    using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

    Dataset openImage(const std::string &path)
    {
        static std::once_flag once;
        std::call_once(once, [] { GDALAllRegister(); });
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec))
            throw MapError(path, "is a directory, not a raster file");
        if (!std::filesystem::exists(path, ec))
            throw MapError(path, std::string("cannot open: ") + std::strerror(ENOENT));
        CPLPushErrorHandler(CPLQuietErrorHandler);
        CPLErrorReset();
        Dataset ds(static_cast<GDALDataset *>(GDALOpen(path.c_str(), GA_ReadOnly)));
        const char *msg = CPLGetLastErrorMsg();
        const std::string why = (msg && *msg) ? " (GDAL: " + terraplan::maps::gdalMessageText(msg, path) + ")" : "";
        CPLPopErrorHandler();
        if (!ds)
            throw MapError(path, "not a readable raster" + why);
        if (ds->GetRasterCount() < 1)
            throw MapError(path, "raster has no bands");
        return ds;
    }

    std::vector<float> readBand(GDALDataset &ds, int band, const std::string &path)
    {
        GDALRasterBand *b = ds.GetRasterBand(band);
        const int w = ds.GetRasterXSize(), h = ds.GetRasterYSize();
        std::vector<float> v(static_cast<std::size_t>(w) * h);
        CPLPushErrorHandler(CPLQuietErrorHandler);
        CPLErrorReset();
        const CPLErr err = b->RasterIO(GF_Read, 0, 0, w, h, v.data(), w, h, GDT_Float32, 0, 0);
        const char *msg = CPLGetLastErrorMsg();
        const std::string why = (msg && *msg) ? " (GDAL: " + terraplan::maps::gdalMessageText(msg, path) + ")" : "";
        CPLPopErrorHandler();
        if (err != CE_None)
            throw MapError(path, "cannot read band " + std::to_string(band) + why);
        b->FlushCache();
        const float scale = static_cast<float>(1.0 / scaleOf(b->GetRasterDataType()));
        int has = 0;
        const double noData = b->GetNoDataValue(&has);
        // Nodata and non-finite values become NaN: off the road they do not matter, on it
        // computeFeatures refuses them.
        for (float &x : v)
            x = (has && x == static_cast<float>(noData)) || !std::isfinite(x) ? std::nanf("") : x * scale;
        return v;
    }
}  // namespace

void terraplan::imagery::checkSameGrid(const std::string &imagePath, const maps::RasterFrame &image,
                                       const std::string &maskPath, const maps::RasterFrame &mask)
{
    const bool sameSize = image.width == mask.width && image.height == mask.height;
    if (sameSize && (!image.geo || !mask.geo || maps::sameGrid(image, mask)))
        return;
    throw MapError(imagePath, "is not on the mask's grid: the image covers " + gridText(image) + ", the mask " +
                                  maskPath + " " + gridText(mask) +
                                  "; warp the image onto the mask first (e.g. gdalwarp -te ... -ts ...)");
}

terraplan::imagery::ImageBands terraplan::imagery::readImageBands(const std::string &path, const BandChoice &choice,
                                                                  const maps::RasterFrame &maskGrid,
                                                                  const std::string &maskPath,
                                                                  const maps::RasterLimits &limits)
{
    Dataset ds = openImage(path);
    const maps::RasterFrame frame = maps::readRasterFrame(path);
    checkSameGrid(path, frame, maskPath, maskGrid);
    maps::checkRasterSize(path, frame.width, frame.height, limits);
    const int count = ds->GetRasterCount();
    // Defaults: the first three bands that are not alpha.
    std::vector<int> colour;
    for (int b = 1; b <= count && colour.size() < 3; ++b)
        if (ds->GetRasterBand(b)->GetColorInterpretation() != GCI_AlphaBand)
            colour.push_back(b);
    BandChoice bands = choice;
    const char *names[4] = {"red", "green", "blue", "near-infrared"};
    int *slots[4] = {&bands.red, &bands.green, &bands.blue, &bands.nir};
    for (int k = 0; k < 4; ++k)
    {
        int &b = *slots[k];
        if (b == 0 && k < 3)
        {
            if (colour.size() < 3)
                throw MapError(path, "has " + std::to_string(colour.size()) +
                                         " colour band(s); the surface features need red, green and blue: give "
                                         "--red, --green and --blue band numbers");
            b = colour[static_cast<std::size_t>(k)];
        }
        if (b != 0 && (b < 1 || b > count))
            throw MapError(path, std::string("has no band ") + std::to_string(b) + " (the " + names[k] +
                                     " band asked for); it has " + std::to_string(count) + " band" +
                                     (count == 1 ? "" : "s"));
    }
    ImageBands out;
    out.width = frame.width;
    out.height = frame.height;
    out.source = path;
    out.bands = bands;
    out.red = readBand(*ds, bands.red, path);
    out.green = readBand(*ds, bands.green, path);
    out.blue = readBand(*ds, bands.blue, path);
    if (bands.nir)
        out.nir = readBand(*ds, bands.nir, path);
    return out;
}
