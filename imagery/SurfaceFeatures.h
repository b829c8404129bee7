#ifndef TERRAPLAN_IMAGERY_SURFACE_FEATURES_H
#define TERRAPLAN_IMAGERY_SURFACE_FEATURES_H

#include <terraplan/imagery/ImageBands.h>
#include <terraplan/maps/Types.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace imagery
    {
        /** \brief The per-road-pixel features a surface is told by. */
        enum class Feature
        {
            NDVI,  ///< (NIR - R) / (NIR + R) [1], in [-1, 1]; needs a near-infrared band
            EXG,   ///< excess green 2g - r - b of the chromatic coordinates (r = R / (R+G+B), ...) [1], in [-1, 2]
            VARI,  ///< (G - R) / (G + R - B) [1], clamped to [-1, 1]
            BRIGHTNESS,  ///< (R + G + B) / 3 [1]
            TEXTURE,     ///< standard deviation of the brightness over the road pixels of the window [1]
            WIDTH,       ///< road width [m]: the diameter of the widest disc inside the road that holds the pixel
            SLOPE        ///< grade (rise/run) [1] from a DEM (Horn); needs --dem
        };

        /** \brief How many features there are. */
        constexpr int FEATURE_COUNT = 7;

        /** \brief The feature's name in rules files and messages ("ndvi", "exg", ...). */
        const char *featureName(Feature f);

        /** \brief The least value feature \e f takes: -1 for ndvi, exg and vari, 0 for the others
            (brightness, texture, width, slope). */
        double featureLeast(Feature f);

        /** \brief The feature named \e name, or nothing. */
        std::optional<Feature> featureByName(const std::string &name);

        /** \brief NDVI of near-infrared \e nir and red \e red reflectances; 0 when both are 0. */
        float ndvi(float nir, float red);
        /** \brief Excess green of the chromatic coordinates; 0 for black. */
        float excessGreen(float r, float g, float b);
        /** \brief VARI, clamped to [-1, 1]; 0 where G + R - B is 0. */
        float vari(float r, float g, float b);

        /** \brief How the features are computed. */
        struct FeatureOptions
        {
            int window{5};        ///< the texture window's side [cells], odd, >= 3
            maps::CellSize cell;  ///< the mask's cell size [m], for the width
        };

        /** \brief The features of every road pixel of a mask, pixel k = roadCells[k]. */
        struct SurfaceFeatures
        {
            int width{0};                            ///< [cells]
            int height{0};                           ///< [cells]
            std::vector<maps::CellIndex> roadCells;  ///< linear indices (y * width + x), increasing
            /** \brief Per feature (by its enum value), per road pixel; empty when not available. */
            std::array<std::vector<float>, FEATURE_COUNT> values;
            /** \brief Whether feature \e f was computed. */
            bool has(Feature f) const { return !values[static_cast<int>(f)].empty(); }
            /** \brief Feature \e f of road pixel \e k. */
            float value(Feature f, std::size_t k) const { return values[static_cast<int>(f)][k]; }
            /** \brief The vegetation feature used by default: NDVI with a near-infrared band, else ExG. */
            Feature vegetation() const { return has(Feature::NDVI) ? Feature::NDVI : Feature::EXG; }
        };

        /** \brief Road width [m] of every cell of a mask (0 off the road): 2 x the distance to the
            nearest non-road cell or the grid's edge (maps::distanceToBlocked) at the ridge cells
            (a local maximum of that distance across one of the four directions: horizontal,
            vertical, the two diagonals), each painting the disc (an ellipse in cells on
            rectangular cells) of that radius [m], at most 32 cells along each axis, with its
            width; every road cell keeps the largest width painted on it, at least twice its
            own distance. Exact for roads up to 64 cells wide. */
        std::vector<float> roadWidth(int width, int height, const std::vector<bool> &road, maps::CellSize cell);

        /** \brief The features of the road pixels (\e road, one per cell of \e bands' grid):
            NDVI when \e bands has near-infrared, ExG, VARI, brightness, texture, width; slope
            when \e slope (a grade per cell, NaN without data) is given. Throws
            std::invalid_argument for a window that is even, < 3 or > 101, and MapError naming
            the image when a road pixel has no image data (NaN in a band: nodata), with their
            count and the first one. */
        SurfaceFeatures computeFeatures(const ImageBands &bands, const std::vector<bool> &road,
                                        const FeatureOptions &options, const std::vector<float> *slope = nullptr);
    }  // namespace imagery
}  // namespace terraplan

#endif
