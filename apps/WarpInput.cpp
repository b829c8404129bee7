#include "apps/WarpInput.h"

#include "apps/IniFile.h"

#include <terraplan/maps/CellGeometry.h>
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/RasterWarp.h>

#include <cstdio>
#include <optional>
#include <stdexcept>

namespace
{
    using terraplan::maps::RasterFrame;

    std::string fixed(double v, int digits)
    {
        char text[64];
        std::snprintf(text, sizeof text, "%.*f", digits, v);
        return text;
    }

    /** A name in GDAL's in-memory file system that says what the file is. */
    std::string virtualName(const std::string &path, const std::string &what)
    {
        static int count = 0;
        std::string p = path;
        while (!p.empty() && p.front() == '/')
            p.erase(p.begin());
        return "/vsimem/terraplan/" + std::to_string(++count) + "/" + p + " (" + what + ").vrt";
    }

    /** The frame of \e path, or nothing if it cannot be read (loading it then says why, after
        the checks of the options that come first). */
    std::optional<RasterFrame> frameIfReadable(const std::string &path)
    {
        try
        {
            return terraplan::maps::readRasterFrame(path);
        }
        catch (const terraplan::maps::MapError &)
        {
            return std::nullopt;
        }
    }

    /** "W x H cells of DX x DY m" for the warped raster at \e path. */
    std::string gridText(const std::string &path)
    {
        const RasterFrame f = terraplan::maps::readRasterFrame(path);
        std::string text = std::to_string(f.width) + " x " + std::to_string(f.height) + " cells";
        if (f.geo)
        {
            const auto c = terraplan::maps::cellGeometry(*f.geo, f.width, f.height, path).cell;
            text += " of " + fixed(c.dx, 4) + " x " + fixed(c.dy, 4) + " m, top left corner (" +
                    fixed(f.geo->geoTransform[0], 3) + ", " + fixed(f.geo->geoTransform[3], 3) + ")";
        }
        return text;
    }
}  // namespace

bool terraplan::apps::isWarpValue(const std::string &value)
{
    return value.empty() || value == "none" || value == "utm";
}

void terraplan::apps::PreparedInputs::add(const std::string &text)
{
    if (!text.empty())
        note_ += (note_.empty() ? "" : "; ") + text;
}

terraplan::apps::PreparedInputs::PreparedInputs(ProblemSpec &spec)
{
    using namespace terraplan::maps;
    if (!isWarpValue(spec.warp))
        throw std::invalid_argument("--warp: " + echoedText(spec.warp) + " is not utm or none");
    MapInput &m = spec.map;
    const bool weightRaster = m.legend.empty();  // --map without --legend: weights
    // (file, what it is, resampling, fill, nodata) of every raster the problem names.
    struct Input
    {
        std::string *path;
        const char *what;
        Resampling resampling;
        WarpFill fill;
        std::optional<double> noData;
    };
    std::vector<Input> inputs;
    if (!m.map.empty())
        inputs.push_back({&m.map, "--map", Resampling::NEAREST, weightRaster ? WarpFill::NODATA : WarpFill::ZERO,
                          weightRaster ? m.noData : std::nullopt});
    if (!m.mask.empty())
        inputs.push_back({&m.mask, "--mask", Resampling::NEAREST, WarpFill::ZERO, std::nullopt});
    if (!m.weights.empty())
        inputs.push_back({&m.weights, "--weights", Resampling::NEAREST, WarpFill::NODATA, m.noData});
    if (!spec.dem.empty())
        inputs.push_back({&spec.dem, "--dem", Resampling::BILINEAR, WarpFill::FLOAT_NAN, spec.demOptions.noData});
    if (inputs.empty())
        return;  // loadMap says what is missing

    try
    {
        if (spec.warp == "utm")
        {
            if (m.cellSize)
                throw std::invalid_argument("--warp utm gives the cells their size in metres: leave out --cell-size");
            const Input &ref = inputs.front();
            const RasterFrame refFrame = readRasterFrame(*ref.path);
            if (!refFrame.geo)
                throw MapError(*ref.path, "has no georeference: --warp utm cannot warp it");
            const int epsg = utmEpsgOfCentre(*refFrame.geo, refFrame.width, refFrame.height, *ref.path);
            const std::string target = "EPSG:" + std::to_string(epsg);
            std::string done;
            bool gridChanged = false;  // whether the reference raster (the pixels of start and goal) was warped
            for (const Input &in : inputs)
            {
                const RasterFrame f = readRasterFrame(*in.path);
                if (!f.geo || f.geo->crsWkt.empty())
                    throw MapError(*in.path,
                                   std::string(f.geo ? "has a geotransform but no CRS" : "has no georeference") +
                                       ": --warp utm cannot warp it");
                const bool rotated = f.geo->geoTransform[2] != 0.0 || f.geo->geoTransform[4] != 0.0;
                if (!rotated && sameCrs(f.geo->crsWkt, epsgWkt(epsg)))
                {
                    done += (done.empty() ? "" : ", ") + *in.path + " (already in " + target + ")";
                    continue;
                }
                const std::string original = *in.path;
                const std::string name = virtualName(original, "warped to " + target);
                warpRaster(original, WarpTarget{epsg, std::nullopt}, in.resampling, in.fill, name, in.noData);
                warped_.push_back(name);
                gridChanged = gridChanged || &in == &ref;
                *in.path = name;
                done += (done.empty() ? "" : ", ") + original + " (" + crsText(f.geo->crsWkt) + ", " +
                        (in.resampling == Resampling::NEAREST ? "nearest" : "bilinear") + ") now " + gridText(name);
            }
            add("--warp utm: warped to " + target + " (UTM zone of the centre of " + ref.what + "): " + done +
                (gridChanged ? std::string("; start and goal are pixels of the warped ") + ref.what + " grid" : ""));
        }
        else if (!m.cellSize)
        {
            for (const Input &in : inputs)
            {
                const auto f = frameIfReadable(*in.path);
                if (!f || !f->geo)
                    continue;
                try
                {
                    add(cellSizeWarning(cellGeometry(*f->geo, f->width, f->height, *in.path), *in.path));
                }
                catch (const MapError &)
                {
                    // Loading the raster says what is wrong with its georeference.
                }
            }
        }

        // A mask over a --map or --weights raster with another grid: nearest-neighbour warp onto it.
        std::string *weights = !m.weights.empty() ? &m.weights : !m.map.empty() ? &m.map : nullptr;
        if (weights && !m.mask.empty())
        {
            const auto w = frameIfReadable(*weights);
            const auto k = frameIfReadable(m.mask);
            if (w && k && w->geo && k->geo && !sameGrid(*w, *k))
            {
                const RasterFrame &wf = *w, &mf = *k;
                const std::string wkt = wf.geo->crsWkt.empty() ? mf.geo->crsWkt : wf.geo->crsWkt;
                const Extent we = gridExtent(*wf.geo, wf.width, wf.height);
                const Extent me = gridExtentIn(*mf.geo, mf.width, mf.height, wkt, m.mask);
                if (!me.overlaps(we))
                    throw MapError(m.mask, "mask covers " + extentText(me, wkt) + " but " + *weights + " covers " +
                                               extentText(we, wkt) + ": they do not overlap");
                const std::string name = virtualName(m.mask, "on the grid of " + *weights);
                warpRaster(m.mask, WarpTarget{0, wf}, Resampling::NEAREST, WarpFill::ZERO, name);
                warped_.push_back(name);
                add("mask " + m.mask + " (" + crsText(mf.geo->crsWkt) + ", " + std::to_string(mf.width) + " x " +
                    std::to_string(mf.height) + " cells) warped (nearest) onto the grid of " + *weights + " (" +
                    crsText(wf.geo->crsWkt) + ", " + std::to_string(wf.width) + " x " + std::to_string(wf.height) +
                    " cells); cells outside the mask are not road");
                m.mask = name;
            }
        }
    }
    catch (...)
    {
        for (const auto &name : warped_)
            removeWarped(name);
        throw;
    }
}

terraplan::apps::PreparedInputs::~PreparedInputs()
{
    for (const auto &name : warped_)
        maps::removeWarped(name);
}
