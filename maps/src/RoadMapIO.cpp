#include <terraplan/maps/RoadMapIO.h>

#include <terraplan/maps/MapError.h>
#include <terraplan/maps/src/GdalRaster.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace
{
    using terraplan::maps::BLOCKED;
    using terraplan::maps::MapError;
    using terraplan::maps::detail::GdalRaster;

    /** Refuses a raster larger than \e limits allow, before its pixels are read. */
    void checkSize(const GdalRaster &raster, const terraplan::maps::RasterLimits &limits)
    {
        terraplan::maps::checkRasterSize(raster.path(), raster.width(), raster.height(), limits);
    }

    std::string sizeText(int w, int h)
    {
        return std::to_string(w) + " x " + std::to_string(h);
    }

    /** Weight of a raster value: BLOCKED for nodata, else the value, with any non-finite value
        turned into NaN so that the caller reports it (+inf must not pass for BLOCKED). */
    float weightOf(double v, const std::optional<double> &noData)
    {
        if (noData && (v == *noData || (std::isnan(*noData) && std::isnan(v))))
            return BLOCKED;
        const float w = static_cast<float>(v);
        return std::isfinite(w) ? w : std::numeric_limits<float>::quiet_NaN();
    }

    terraplan::maps::RoadMap finish(const GdalRaster &raster, int w, int h, std::vector<float> weights,
                                    std::optional<terraplan::maps::CellSize> cellSize)
    {
        terraplan::maps::RoadMap map(w, h, std::move(weights), raster.cellSize(cellSize), raster.path());
        map.setGeoReference(raster.geoReference());
        return map;
    }

    std::optional<double> effectiveNoData(const GdalRaster &raster, std::optional<double> given)
    {
        return given ? given : raster.noData(1);
    }

    /** Weights of a one-band raster; with \e road, cells off the road are blocked and only road
        cells are checked. */
    std::vector<float> readWeights(const GdalRaster &raster, std::optional<double> noData,
                                   const std::vector<bool> *road = nullptr)
    {
        if (raster.bandCount() != 1)
            throw MapError(raster.path(),
                           "a weight raster needs exactly one band, found " + std::to_string(raster.bandCount()));
        const auto values = raster.readBand(1);
        std::vector<float> weights(values.size(), BLOCKED);
        for (std::size_t i = 0; i < values.size(); ++i)
        {
            if (road && !(*road)[i])
                continue;
            weights[i] = weightOf(values[i], noData);
            if (weights[i] != BLOCKED && !(weights[i] > 0.f && std::isfinite(weights[i])))
            {
                std::ostringstream msg;
                msg << "weight at " << (road ? "road " : "") << "pixel (" << i % raster.width() << ", "
                    << i / raster.width() << ") is " << values[i]
                    << "; weights must be finite and > 0 (or give the nodata value that means blocked)";
                throw MapError(raster.path(), msg.str());
            }
        }
        return weights;
    }
    /** Road cells of a mask raster (see loadMaskMap). */
    std::vector<bool> maskOf(const GdalRaster &raster)
    {
        // Brightest colour channel of each pixel (alpha ignored), in the raster's own units.
        std::vector<double> brightest;
        for (int band = 1, used = 0; band <= raster.bandCount() && used < 3; ++band)
        {
            if (raster.isAlpha(band))
                continue;
            ++used;
            auto v = raster.readBand(band);
            if (brightest.empty())
                brightest = std::move(v);
            else
                for (std::size_t i = 0; i < v.size(); ++i)
                    brightest[i] = std::max(brightest[i], v[i]);
        }
        if (brightest.empty())
            throw MapError(raster.path(), "mask has only an alpha band");
        double top = 0.0;
        for (double v : brightest)
            if (std::isfinite(v))
                top = std::max(top, v);
        std::vector<bool> road(brightest.size());
        for (std::size_t i = 0; i < brightest.size(); ++i)
            road[i] = top > 0.0 && brightest[i] > 0.5 * top;
        return road;
    }
}  // namespace

std::vector<bool> terraplan::maps::readMask(const std::string &maskPath, int &width, int &height,
                                            const RasterLimits &limits)
{
    GdalRaster raster(maskPath);
    checkSize(raster, limits);
    width = raster.width();
    height = raster.height();
    return maskOf(raster);
}

terraplan::maps::RoadMap terraplan::maps::loadColourMap(const std::string &path, const Legend &legend,
                                                        std::optional<terraplan::maps::CellSize> cellSize,
                                                        const RasterLimits &limits)
{
    GdalRaster raster(path);
    checkSize(raster, limits);
    std::vector<std::uint8_t> r, g, b;
    raster.readRgb(r, g, b);
    const std::size_t n = r.size();
    std::vector<float> weights(n);
    // Colours repeat a lot: classify each distinct colour once.
    std::vector<std::uint32_t> seen;
    std::vector<float> seenWeight;
    std::size_t unknownCount = 0;
    std::size_t firstUnknown = 0;
    std::uint32_t last = 0xffffffffu;
    float lastWeight = 0.f;
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::uint32_t key = (std::uint32_t(r[i]) << 16) | (std::uint32_t(g[i]) << 8) | b[i];
        if (key != last)
        {
            const auto c = legend.classify(r[i], g[i], b[i]);
            last = key;
            lastWeight = c ? *c : std::numeric_limits<float>::quiet_NaN();
        }
        if (std::isnan(lastWeight))
        {
            if (unknownCount++ == 0)
                firstUnknown = i;
            last = 0xffffffffu;  // count every pixel of the unknown colour
        }
        weights[i] = lastWeight;
    }
    if (unknownCount > 0)
    {
        const std::size_t i = firstUnknown;
        std::ostringstream msg;
        msg << "colour (" << int(r[i]) << ", " << int(g[i]) << ", " << int(b[i]) << ") at pixel (" << i % raster.width()
            << ", " << i / raster.width() << ") matches no rule of legend '" << legend.name() << "' (" << unknownCount
            << " pixel" << (unknownCount == 1 ? "" : "s") << " match no rule)";
        throw MapError(path, msg.str());
    }
    return finish(raster, raster.width(), raster.height(), std::move(weights), cellSize);
}

terraplan::maps::RoadMap terraplan::maps::loadWeightRaster(const std::string &path, std::optional<double> noData,
                                                           std::optional<terraplan::maps::CellSize> cellSize,
                                                           const RasterLimits &limits)
{
    GdalRaster raster(path);
    checkSize(raster, limits);
    auto weights = readWeights(raster, effectiveNoData(raster, noData));
    return finish(raster, raster.width(), raster.height(), std::move(weights), cellSize);
}

terraplan::maps::RoadMap terraplan::maps::loadMaskMap(const std::string &maskPath, float weight,
                                                      std::optional<terraplan::maps::CellSize> cellSize,
                                                      const RasterLimits &limits)
{
    if (!(weight > 0.f) || !std::isfinite(weight))
        throw MapError(maskPath, "uniform road weight must be finite and > 0");
    GdalRaster raster(maskPath);
    checkSize(raster, limits);
    const auto road = maskOf(raster);
    std::vector<float> weights(road.size());
    for (std::size_t i = 0; i < road.size(); ++i)
        weights[i] = road[i] ? weight : BLOCKED;
    return finish(raster, raster.width(), raster.height(), std::move(weights), cellSize);
}

terraplan::maps::RoadMap terraplan::maps::loadMaskMap(const std::string &maskPath, const std::string &weightPath,
                                                      std::optional<double> noData,
                                                      std::optional<terraplan::maps::CellSize> cellSize,
                                                      const RasterLimits &limits)
{
    GdalRaster maskRaster(maskPath);
    checkSize(maskRaster, limits);
    const auto road = maskOf(maskRaster);
    GdalRaster weightRaster(weightPath);
    checkSize(weightRaster, limits);
    if (weightRaster.width() != maskRaster.width() || weightRaster.height() != maskRaster.height())
        throw MapError(weightPath, "weight raster is " + sizeText(weightRaster.width(), weightRaster.height()) +
                                       " cells but mask " + maskPath + " is " +
                                       sizeText(maskRaster.width(), maskRaster.height()));
    auto weights = readWeights(weightRaster, effectiveNoData(weightRaster, noData), &road);
    return finish(maskRaster, maskRaster.width(), maskRaster.height(), std::move(weights), cellSize);
}

terraplan::maps::RoadMap terraplan::maps::applyMask(const RoadMap &weights, const std::string &maskPath,
                                                    const RasterLimits &limits)
{
    GdalRaster maskRaster(maskPath);
    checkSize(maskRaster, limits);
    if (maskRaster.width() != weights.width() || maskRaster.height() != weights.height())
        throw MapError(maskPath, "mask is " + sizeText(maskRaster.width(), maskRaster.height()) + " cells but map " +
                                     weights.source() + " is " + sizeText(weights.width(), weights.height()));
    const auto road = maskOf(maskRaster);
    std::vector<float> w = weights.weights();
    for (std::size_t i = 0; i < w.size(); ++i)
        if (!road[i])
            w[i] = BLOCKED;
    RoadMap out(weights.width(), weights.height(), std::move(w), weights.cell(),
                weights.source() + " masked by " + maskPath);
    out.setGeoReference(weights.geoReference() ? weights.geoReference() : maskRaster.geoReference());
    return out;
}
