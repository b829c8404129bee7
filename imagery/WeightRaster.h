#ifndef TERRAPLAN_IMAGERY_WEIGHT_RASTER_H
#define TERRAPLAN_IMAGERY_WEIGHT_RASTER_H

#include <terraplan/imagery/SurfaceClass.h>
#include <terraplan/imagery/SurfaceFeatures.h>
#include <terraplan/maps/Types.h>

#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace imagery
    {
        /** \brief The weight raster's nodata value: 0 is never a weight, so `terraplan plan --map`
            reads these cells as blocked. */
        constexpr float WEIGHT_NODATA = 0.f;

        /** \brief The weight of every cell (row by row): its class's weight on the road
            (WEIGHT_NODATA for an impassable class or a pixel without a class), \e offroad off
            the road when given (a passable off-road weight > 0), else WEIGHT_NODATA. */
        std::vector<float> weightGrid(const SurfaceFeatures &f, const Classification &c,
                                      std::optional<float> offroad = std::nullopt);

        /** \brief Write \e weights (\e width x \e height, row by row) to \e path as a single-band
            Float32 GeoTIFF (DEFLATE, nodata WEIGHT_NODATA) with the georeference \e geo (none:
            pixel coordinates only). The same input gives the same bytes. Throws MapError naming
            \e shownAs (default \e path) when GDAL cannot write. */
        void writeWeightTiff(const std::string &path, int width, int height, const std::vector<float> &weights,
                             const std::optional<maps::GeoReference> &geo, const std::string &shownAs = "");

        /** \brief Write the preview: an RGB PNG with every road pixel in its class's colour,
            pixels without a class magenta, off-road pixels black (dark grey when \e offroad:
            passable). Throws MapError naming \e shownAs (default \e path) on failure. */
        void writePreviewPng(const std::string &path, const SurfaceFeatures &f, const Classification &c, bool offroad,
                             const std::string &shownAs = "");
    }  // namespace imagery
}  // namespace terraplan

#endif
