#include <terraplan/maps/RoadMapIO.h>

#include <terraplan/maps/LargeArray.h>
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/RasterWarp.h>
#include <terraplan/maps/src/GdalRaster.h>

#include <algorithm>
#include <array>
#include <cstring>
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

    /** classOfByte: a byte value not met yet. */
    constexpr std::uint16_t NOT_SEEN = 0x100;

    /** Builds a road map's weights cell by cell in 1-byte classes while there are at most
        RoadMap::MAX_WEIGHT_CLASSES distinct free weights, in floats from the first one more. */
    class WeightBuilder
    {
    public:
        explicit WeightBuilder(std::size_t cells)
            : classes_(terraplan::maps::largeArray<std::uint8_t>(cells)), table_{BLOCKED}, bits_{bitsOf(BLOCKED)}
        {
        }

        /** The class of weight \e w (BLOCKED or valid), adding it if new; -1 once in floats. */
        int classOf(float w)
        {
            if (!floats_.empty())
                return -1;
            const std::uint32_t b = bitsOf(w);
            for (std::size_t c = 0; c < bits_.size(); ++c)
                if (bits_[c] == b)
                    return static_cast<int>(c);
            if (table_.size() == terraplan::maps::RoadMap::MAX_WEIGHT_CLASSES + 1)
            {
                toFloats();
                return -1;
            }
            bits_.push_back(b);
            table_.push_back(w);
            return static_cast<int>(table_.size() - 1);
        }
        /** The class array to write into directly, while in classes. */
        std::uint8_t *classData() { return classes_.data(); }
        /** Cell \e i gets weight \e w, of class \e c (from classOf(w), any time before). */
        void set(std::size_t i, float w, int c)
        {
            if (floats_.empty())
                classes_[i] = static_cast<std::uint8_t>(c);
            else
                floats_[i] = w;
        }
        /** The map, with the size, path, cell size and georeference of \e raster. */
        terraplan::maps::RoadMap finish(const GdalRaster &raster, std::optional<terraplan::maps::CellSize> cellSize)
        {
            const int w = raster.width(), h = raster.height();
            auto map = floats_.empty() ? terraplan::maps::RoadMap(w, h, std::move(classes_), std::move(table_),
                                                                  raster.cellSize(cellSize), raster.path())
                                       : terraplan::maps::RoadMap(w, h, std::move(floats_), raster.cellSize(cellSize),
                                                                  raster.path());
            map.setGeoReference(raster.geoReference());
            return map;
        }

    private:
        static std::uint32_t bitsOf(float w)
        {
            std::uint32_t b;
            std::memcpy(&b, &w, sizeof b);
            return b;
        }
        void toFloats()
        {
            floats_.resize(classes_.size());
            for (std::size_t i = 0; i < classes_.size(); ++i)
                floats_[i] = table_[classes_[i]];
            std::vector<std::uint8_t>().swap(classes_);
        }

        std::vector<std::uint8_t> classes_;
        std::vector<float> table_;
        std::vector<std::uint32_t> bits_;
        std::vector<float> floats_;
    };

    std::optional<double> effectiveNoData(const GdalRaster &raster, std::optional<double> given)
    {
        return given ? given : raster.noData(1);
    }

    /** The error for a bad weight \e v at linear index \e i. */
    [[noreturn]] void badWeight(const GdalRaster &raster, std::size_t i, double v, bool road)
    {
        std::ostringstream msg;
        msg << "weight at " << (road ? "road " : "") << "pixel (" << i % raster.width() << ", " << i / raster.width()
            << ") is " << v << "; weights must be finite and > 0 (or give the nodata value that means blocked)";
        throw MapError(raster.path(), msg.str());
    }

    /** The road map of a one-band weight raster, read strip by strip; with \e road, cells off
        the road are blocked and only road cells are checked. */
    WeightBuilder readWeights(const GdalRaster &raster, std::optional<double> noData,
                              const std::vector<bool> *road = nullptr)
    {
        if (raster.bandCount() != 1)
            throw MapError(raster.path(),
                           "a weight raster needs exactly one band, found " + std::to_string(raster.bandCount()));
        const std::size_t width = static_cast<std::size_t>(raster.width());
        WeightBuilder out(width * static_cast<std::size_t>(raster.height()));
        if (raster.isByte(1))
        {
            // 256 values: each one's weight and class once, then a table look-up per cell. A byte
            // raster always fits in classes (at most 255 free values besides nodata).
            std::array<std::uint16_t, 256> classOfByte;
            classOfByte.fill(NOT_SEEN);
            std::uint8_t *classes = out.classData();
            raster.readByteStrips(1,
                                  [&](int y0, int rows, const std::uint8_t *v)
                                  {
                                      const std::size_t base = static_cast<std::size_t>(y0) * width;
                                      const std::size_t n = static_cast<std::size_t>(rows) * width;
                                      std::uint8_t *dst = classes + base;
                                      if (!road)
                                      {
                                          // Fast pass, branch-free: a look-up per cell, noting any
                                          // value not met yet. Only when there is one does the
                                          // strip go through the checking loop below, which then
                                          // meets values in the same order as always.
                                          // (restrict: the stores to the classes alias neither
                                          // the strip nor the table, so nothing is reloaded).
                                          const std::uint16_t *__restrict table = classOfByte.data();
                                          const std::uint8_t *__restrict src = v;
                                          std::uint8_t *__restrict cls = dst;
                                          unsigned seen = 0;
                                          for (std::size_t k = 0; k < n; ++k)
                                          {
                                              const std::uint16_t c = table[src[k]];
                                              cls[k] = static_cast<std::uint8_t>(c);
                                              seen |= c;
                                          }
                                          const bool unseen = (seen & NOT_SEEN) != 0;
                                          if (!unseen)
                                              return;
                                      }
                                      for (std::size_t k = 0; k < n; ++k)
                                      {
                                          const std::size_t i = base + k;
                                          if (road && !(*road)[i])
                                              continue;  // blocked: class 0
                                          const std::uint8_t b = v[k];
                                          std::uint16_t c = classOfByte[b];
                                          if (c == NOT_SEEN)
                                          {
                                              const float w = weightOf(b, noData);
                                              if (w != BLOCKED && !(w > 0.f && std::isfinite(w)))
                                                  badWeight(raster, i, b, road);
                                              c = classOfByte[b] = static_cast<std::uint16_t>(out.classOf(w));
                                          }
                                          dst[k] = static_cast<std::uint8_t>(c);
                                      }
                                  });
            return out;
        }
        double lastValue = std::numeric_limits<double>::quiet_NaN();
        float lastWeight = BLOCKED;
        int lastClass = 0;
        bool haveLast = false;
        raster.readBandStrips(1,
                              [&](int y0, int rows, const double *v)
                              {
                                  const std::size_t base = static_cast<std::size_t>(y0) * width;
                                  const std::size_t n = static_cast<std::size_t>(rows) * width;
                                  for (std::size_t k = 0; k < n; ++k)
                                  {
                                      const std::size_t i = base + k;
                                      if (road && !(*road)[i])
                                          continue;
                                      if (!haveLast || !(v[k] == lastValue))
                                      {
                                          const float w = weightOf(v[k], noData);
                                          if (w != BLOCKED && !(w > 0.f && std::isfinite(w)))
                                              badWeight(raster, i, v[k], road);
                                          lastValue = v[k];
                                          lastWeight = w;
                                          lastClass = out.classOf(w);
                                          haveLast = true;
                                      }
                                      out.set(i, lastWeight, lastClass);
                                  }
                              });
        return out;
    }

    /** Refuses a mask on another georeferenced grid than its weights (the same pixel count or
        not): its cells would be other places. `terraplan plan` and `bench` warp such a mask onto
        the weights' grid first (apps/WarpInput.h). */
    void checkSameGrid(const std::string &maskPath, const GdalRaster &mask, const std::string &weightsSource,
                       const terraplan::maps::RasterFrame &weights)
    {
        const terraplan::maps::RasterFrame m{mask.width(), mask.height(), mask.geoReference()};
        using terraplan::maps::extentText;
        using terraplan::maps::gridExtent;
        if (m.geo && weights.geo && !terraplan::maps::sameGrid(m, weights))
            throw MapError(
                maskPath, "mask and " + weightsSource + " are on different grids: the mask covers " +
                              extentText(gridExtent(*m.geo, m.width, m.height), m.geo->crsWkt) + " in " +
                              std::to_string(m.width) + " x " + std::to_string(m.height) + " cells, the weights " +
                              extentText(gridExtent(*weights.geo, weights.width, weights.height), weights.geo->crsWkt) +
                              " in " + std::to_string(weights.width) + " x " + std::to_string(weights.height) +
                              " cells; warp one onto the other (terraplan plan and bench do)");
    }

    /** Road cells of a mask raster (see loadMaskMap), in two strip-wise passes: the largest
        value, then the threshold at half of it. */
    std::vector<bool> maskOf(const GdalRaster &raster)
    {
        // Brightest colour channel of each pixel (alpha ignored), in the raster's own units.
        std::vector<int> bands;
        for (int band = 1; band <= raster.bandCount() && bands.size() < 3; ++band)
            if (!raster.isAlpha(band))
                bands.push_back(band);
        if (bands.empty())
            throw MapError(raster.path(), "mask has only an alpha band");
        const std::size_t width = static_cast<std::size_t>(raster.width());
        double top = 0.0;
        raster.readBandsStrips(bands,
                               [&](int, int rows, const std::vector<const double *> &p)
                               {
                                   const std::size_t n = static_cast<std::size_t>(rows) * width;
                                   for (const double *plane : p)
                                       for (std::size_t k = 0; k < n; ++k)
                                           if (std::isfinite(plane[k]))
                                               top = std::max(top, plane[k]);
                               });
        std::vector<bool> road(width * static_cast<std::size_t>(raster.height()));
        if (!(top > 0.0))
            return road;
        raster.readBandsStrips(bands,
                               [&](int y0, int rows, const std::vector<const double *> &p)
                               {
                                   const std::size_t base = static_cast<std::size_t>(y0) * width;
                                   const std::size_t n = static_cast<std::size_t>(rows) * width;
                                   for (std::size_t k = 0; k < n; ++k)
                                   {
                                       double brightest = p[0][k];
                                       for (std::size_t b = 1; b < p.size(); ++b)
                                           brightest = std::max(brightest, p[b][k]);
                                       road[base + k] = brightest > 0.5 * top;
                                   }
                               });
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
    const std::size_t width = static_cast<std::size_t>(raster.width());
    WeightBuilder out(width * static_cast<std::size_t>(raster.height()));
    // Colours repeat a lot: classify each distinct colour once.
    std::size_t unknownCount = 0;
    std::size_t firstUnknown = 0;
    std::array<std::uint8_t, 3> firstColour{};
    std::uint32_t last = 0xffffffffu;
    float lastWeight = 0.f;
    int lastClass = 0;
    raster.readRgbStrips(
        [&](int y0, int rows, const std::uint8_t *r, const std::uint8_t *g, const std::uint8_t *b)
        {
            const std::size_t base = static_cast<std::size_t>(y0) * width;
            const std::size_t n = static_cast<std::size_t>(rows) * width;
            for (std::size_t k = 0; k < n; ++k)
            {
                const std::uint32_t key = (std::uint32_t(r[k]) << 16) | (std::uint32_t(g[k]) << 8) | b[k];
                if (key != last)
                {
                    const auto c = legend.classify(r[k], g[k], b[k]);
                    last = key;
                    lastWeight = c ? *c : std::numeric_limits<float>::quiet_NaN();
                    lastClass = c ? out.classOf(*c) : 0;
                }
                if (std::isnan(lastWeight))
                {
                    if (unknownCount++ == 0)
                    {
                        firstUnknown = base + k;
                        firstColour = {r[k], g[k], b[k]};
                    }
                    last = 0xffffffffu;  // count every pixel of the unknown colour
                    continue;
                }
                out.set(base + k, lastWeight, lastClass);
            }
        });
    if (unknownCount > 0)
    {
        const std::size_t i = firstUnknown;
        std::ostringstream msg;
        msg << "colour (" << int(firstColour[0]) << ", " << int(firstColour[1]) << ", " << int(firstColour[2])
            << ") at pixel (" << i % raster.width() << ", " << i / raster.width() << ") matches no rule of legend '"
            << legend.name() << "' (" << unknownCount << " pixel" << (unknownCount == 1 ? "" : "s")
            << " match no rule)";
        throw MapError(path, msg.str());
    }
    return out.finish(raster, cellSize);
}

terraplan::maps::RoadMap terraplan::maps::loadWeightRaster(const std::string &path, std::optional<double> noData,
                                                           std::optional<terraplan::maps::CellSize> cellSize,
                                                           const RasterLimits &limits)
{
    GdalRaster raster(path);
    checkSize(raster, limits);
    return readWeights(raster, effectiveNoData(raster, noData)).finish(raster, cellSize);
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
    std::vector<std::uint8_t> classes(road.size());
    for (std::size_t i = 0; i < road.size(); ++i)
        classes[i] = road[i] ? 1 : 0;
    RoadMap map(raster.width(), raster.height(), std::move(classes), {BLOCKED, weight}, raster.cellSize(cellSize),
                raster.path());
    map.setGeoReference(raster.geoReference());
    return map;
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
    checkSameGrid(maskPath, maskRaster, weightPath,
                  RasterFrame{weightRaster.width(), weightRaster.height(), weightRaster.geoReference()});
    if (weightRaster.width() != maskRaster.width() || weightRaster.height() != maskRaster.height())
        throw MapError(weightPath, "weight raster is " + sizeText(weightRaster.width(), weightRaster.height()) +
                                       " cells but mask " + maskPath + " is " +
                                       sizeText(maskRaster.width(), maskRaster.height()));
    // The mask's path, cell size and georeference.
    return readWeights(weightRaster, effectiveNoData(weightRaster, noData), &road).finish(maskRaster, cellSize);
}

terraplan::maps::RoadMap terraplan::maps::applyMask(const RoadMap &weights, const std::string &maskPath,
                                                    const RasterLimits &limits)
{
    GdalRaster maskRaster(maskPath);
    checkSize(maskRaster, limits);
    checkSameGrid(maskPath, maskRaster, weights.source(),
                  RasterFrame{weights.width(), weights.height(), weights.geoReference()});
    if (maskRaster.width() != weights.width() || maskRaster.height() != weights.height())
        throw MapError(maskPath, "mask is " + sizeText(maskRaster.width(), maskRaster.height()) + " cells but map " +
                                     weights.source() + " is " + sizeText(weights.width(), weights.height()));
    const auto road = maskOf(maskRaster);
    RoadMap out = weights.withBlocked([&](std::size_t i) { return !road[i]; }, weights.cell(),
                                      weights.source() + " masked by " + maskPath);
    out.setGeoReference(weights.geoReference() ? weights.geoReference() : maskRaster.geoReference());
    return out;
}
