#include <terraplan/maps/src/GdalRaster.h>

#include <terraplan/maps/CellGeometry.h>
#include <terraplan/maps/GdalMessages.h>
#include <terraplan/maps/LoadProgress.h>
#include <terraplan/maps/MapError.h>

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>
#include <filesystem>
#include <mutex>

namespace
{
    void registerDrivers()
    {
        static std::once_flag once;
        std::call_once(once, [] { GDALAllRegister(); });
    }

    /** GDAL's last error about \e path as " (GDAL: why)", or "" if it gave none. */
    std::string lastGdalError(const std::string &path)
    {
        const char *msg = CPLGetLastErrorMsg();
        return (msg && *msg) ? " (GDAL: " + terraplan::maps::gdalMessageText(msg, path) + ")" : "";
    }
}  // namespace

terraplan::maps::detail::GdalRaster::GdalRaster(const std::string &path) : path_(path)
{
    registerDrivers();
    {
        // GDAL would wait for ever on a FIFO (it reads the header, then seeks): refuse it.
        std::error_code ec;
        const auto type = std::filesystem::status(path, ec).type();
        if (type == std::filesystem::file_type::fifo || type == std::filesystem::file_type::socket)
            throw MapError(path, "is a FIFO or socket, not a raster file (rasters are read with seeks)");
    }
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
    ds_ = static_cast<GDALDataset *>(GDALOpen(path.c_str(), GA_ReadOnly));
    const std::string why = lastGdalError(path);
    CPLPopErrorHandler();
    if (!ds_)
    {
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec))
            throw MapError(path, "is a directory, not a raster file");
        std::FILE *f = std::fopen(path.c_str(), "rb");
        if (!f)
            throw MapError(path, std::string("cannot open: ") + std::strerror(errno));
        std::fclose(f);
        throw MapError(path, "not a readable raster" + why);
    }
    width_ = ds_->GetRasterXSize();
    height_ = ds_->GetRasterYSize();
    bands_ = ds_->GetRasterCount();
    if (bands_ < 1)
    {
        GDALClose(ds_);
        ds_ = nullptr;
        throw MapError(path, "raster has no bands");
    }
    // Reading one band reads whole blocks; in a pixel-interleaved file a block holds every
    // band. A header can claim blocks far beyond any memory (a 267-byte TIFF of 30000 bands
    // made GDAL allocate 7.3 GB, found by fuzz_dem): refuse blocks over MAX_BLOCK_BYTES.
    int bx = 0, by = 0;
    GDALRasterBand *first = ds_->GetRasterBand(1);
    first->GetBlockSize(&bx, &by);
    const char *interleave = ds_->GetMetadataItem("INTERLEAVE", "IMAGE_STRUCTURE");
    const double perBlock = static_cast<double>(bx) * by * GDALGetDataTypeSizeBytes(first->GetRasterDataType()) *
                            (interleave && std::string(interleave) == "PIXEL" ? bands_ : 1);
    if (perBlock > MAX_BLOCK_BYTES)
    {
        GDALClose(ds_);
        ds_ = nullptr;
        std::ostringstream what;
        what << "one block of its pixels (" << bx << " x " << by << " cells x " << bands_
             << " interleaved bands) would need " << perBlock / 1e9 << " GB; rasters with blocks over "
             << MAX_BLOCK_BYTES / 1e9 << " GB are refused (re-tile it, e.g. gdal_translate -co TILED=YES)";
        throw MapError(path, what.str());
    }
}

terraplan::maps::detail::GdalRaster::~GdalRaster()
{
    if (ds_)
        GDALClose(ds_);
}

bool terraplan::maps::detail::GdalRaster::isByte(int b) const
{
    return ds_->GetRasterBand(b)->GetRasterDataType() == GDT_Byte;
}

bool terraplan::maps::detail::GdalRaster::hasPalette(int b) const
{
    return ds_->GetRasterBand(b)->GetColorTable() != nullptr;
}

bool terraplan::maps::detail::GdalRaster::isAlpha(int b) const
{
    return ds_->GetRasterBand(b)->GetColorInterpretation() == GCI_AlphaBand;
}

std::optional<double> terraplan::maps::detail::GdalRaster::noData(int b) const
{
    int has = 0;
    const double v = ds_->GetRasterBand(b)->GetNoDataValue(&has);
    if (!has)
        return std::nullopt;
    return v;
}

namespace
{
    /** Rows per strip: whole blocks, about 4 M cells or more. */
    int stripRows(GDALRasterBand *band, int width, int height)
    {
        int bx = 0, by = 0;
        band->GetBlockSize(&bx, &by);
        by = std::max(1, by);
        const int wanted = std::max(1, static_cast<int>((std::size_t(4) << 20) / std::max(1, width)));
        const int rows = ((wanted + by - 1) / by) * by;
        return std::min(rows, height);
    }
}  // namespace

/** Reads strips of the listed bands as \e type into per-band planes, calling fn(y0, rows, planes). */
template <class T, class Fn>
static void readStripsOf(GDALDataset *ds, const std::string &path, const std::vector<int> &bands, GDALDataType type,
                         int width, int height, Fn fn)
{
    const int rows = stripRows(ds->GetRasterBand(bands.front()), width, height);
    std::vector<std::vector<T>> planes(bands.size(), std::vector<T>(static_cast<std::size_t>(width) * rows));
    std::vector<const T *> ptr(bands.size());
    const std::size_t cells = static_cast<std::size_t>(width) * height;
    for (int y0 = 0; y0 < height; y0 += rows)
    {
        const int n = std::min(rows, height - y0);
        CPLPushErrorHandler(CPLQuietErrorHandler);
        CPLErrorReset();
        for (std::size_t k = 0; k < bands.size(); ++k)
        {
            const CPLErr err =
                ds->GetRasterBand(bands[k])->RasterIO(GF_Read, 0, y0, width, n, planes[k].data(), width, n, type, 0, 0);
            if (err != CE_None)
            {
                const std::string why = lastGdalError(path);
                CPLPopErrorHandler();
                throw terraplan::maps::MapError(path, "cannot read band " + std::to_string(bands[k]) + why);
            }
            ptr[k] = planes[k].data();
        }
        CPLPopErrorHandler();
        // Nothing read stays in GDAL's block cache (by default 5% of the RAM: a whole tile).
        for (int b : bands)
            ds->GetRasterBand(b)->FlushCache();
        fn(y0, n, ptr);
        terraplan::maps::reportLoadProgress(path, cells, double(y0 + n) / height);
    }
}

void terraplan::maps::detail::GdalRaster::readBandStrips(int b, const DoubleStrip &fn) const
{
    readStripsOf<double>(ds_, path_, {b}, GDT_Float64, width_, height_,
                         [&](int y0, int rows, const std::vector<const double *> &p) { fn(y0, rows, p[0]); });
}

void terraplan::maps::detail::GdalRaster::readBandsStrips(
    const std::vector<int> &bands,
    const std::function<void(int y0, int rows, const std::vector<const double *> &planes)> &fn) const
{
    readStripsOf<double>(ds_, path_, bands, GDT_Float64, width_, height_, fn);
}

void terraplan::maps::detail::GdalRaster::readByteStrips(
    int b, const std::function<void(int y0, int rows, const std::uint8_t *v)> &fn) const
{
    readStripsOf<std::uint8_t>(ds_, path_, {b}, GDT_Byte, width_, height_,
                               [&](int y0, int rows, const std::vector<const std::uint8_t *> &p)
                               { fn(y0, rows, p[0]); });
}

void terraplan::maps::detail::GdalRaster::readRgbStrips(
    const std::function<void(int y0, int rows, const std::uint8_t *r, const std::uint8_t *g, const std::uint8_t *b)>
        &fn) const
{
    // Colour bands: all but alpha, at most three.
    std::vector<int> colour;
    for (int i = 1; i <= bands_ && colour.size() < 3; ++i)
        if (!isAlpha(i))
            colour.push_back(i);
    if (colour.empty())
        throw MapError(path_, "raster has only an alpha band");
    for (int i : colour)
        if (!isByte(i))
            throw MapError(path_, "colour-coded maps need 8-bit bands; band " + std::to_string(i) + " is " +
                                      GDALGetDataTypeName(ds_->GetRasterBand(i)->GetRasterDataType()) +
                                      " (load it as a weight raster instead)");
    if (colour.size() == 1 && hasPalette(colour[0]))
    {
        const GDALColorTable *table = ds_->GetRasterBand(colour[0])->GetColorTable();
        std::vector<std::uint8_t> r, g, b;
        readStripsOf<std::uint8_t>(
            ds_, path_, {colour[0]}, GDT_Byte, width_, height_,
            [&](int y0, int rows, const std::vector<const std::uint8_t *> &p)
            {
                const std::size_t n = static_cast<std::size_t>(rows) * width_;
                r.resize(n);
                g.resize(n);
                b.resize(n);
                for (std::size_t i = 0; i < n; ++i)
                {
                    const GDALColorEntry *e = table->GetColorEntry(p[0][i]);
                    if (!e)
                        throw MapError(path_, "palette index " + std::to_string(p[0][i]) + " has no colour");
                    r[i] = static_cast<std::uint8_t>(e->c1);
                    g[i] = static_cast<std::uint8_t>(e->c2);
                    b[i] = static_cast<std::uint8_t>(e->c3);
                }
                fn(y0, rows, r.data(), g.data(), b.data());
            });
        return;
    }
    if (colour.size() == 3)
        readStripsOf<std::uint8_t>(ds_, path_, colour, GDT_Byte, width_, height_,
                                   [&](int y0, int rows, const std::vector<const std::uint8_t *> &p)
                                   { fn(y0, rows, p[0], p[1], p[2]); });
    else  // grey (or grey + something): the same value in all three channels
        readStripsOf<std::uint8_t>(ds_, path_, {colour[0]}, GDT_Byte, width_, height_,
                                   [&](int y0, int rows, const std::vector<const std::uint8_t *> &p)
                                   { fn(y0, rows, p[0], p[0], p[0]); });
}

std::optional<terraplan::maps::GeoReference> terraplan::maps::detail::GdalRaster::geoReference() const
{
    GeoReference geo;
    if (ds_->GetGeoTransform(geo.geoTransform.data()) != CE_None)
        return std::nullopt;
    const auto &t = geo.geoTransform;
    if (t[0] == 0.0 && t[1] == 1.0 && t[2] == 0.0 && t[3] == 0.0 && t[4] == 0.0 && t[5] == 1.0)
        return std::nullopt;  // GDAL's default transform: not a georeference
    if (const char *wkt = ds_->GetProjectionRef())
        geo.crsWkt = wkt;
    return geo;
}

terraplan::maps::CellSize terraplan::maps::detail::GdalRaster::cellSize(std::optional<CellSize> given) const
{
    if (given)
    {
        if (!given->isValid())
            throw MapError(path_, "cell size must be finite and > 0 [m]");
        return *given;
    }
    const auto geo = geoReference();
    if (!geo)
        return 1.0;                                          // documented default for rasters without a georeference
    return cellGeometry(*geo, width_, height_, path_).cell;  // maps/CellGeometry.h
}
