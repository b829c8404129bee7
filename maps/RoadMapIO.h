#ifndef TERRAPLAN_MAPS_ROAD_MAP_IO_H
#define TERRAPLAN_MAPS_ROAD_MAP_IO_H

#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RasterLimits.h>
#include <terraplan/maps/RoadMap.h>

#include <optional>
#include <string>

namespace terraplan
{
    namespace maps
    {
        /** \brief Loads road maps from any raster GDAL reads (PNG, JPEG, GeoTIFF, ...). Every
            failure throws MapError naming the file. The cell size [m] is \e cellSize when given,
            else the geotransform's pixel size (projected CRS, square pixels), else 1 m. */

        /** \brief A colour-coded image: each pixel's colour goes through the legend. A colour no
            rule covers is an error naming its first pixel, the colour and how many such pixels
            there are. Alpha is ignored; grey and palette images work too. */
        RoadMap loadColourMap(const std::string &path, const Legend &legend,
                              std::optional<CellSize> cellSize = std::nullopt, const RasterLimits &limits = {});

        /** \brief A single-band weight raster (8/16-bit or float): cells equal to \e noData (or,
            if not given, the band's own nodata value) are blocked; NaN cells are blocked when the
            nodata value is NaN. Any other weight that is NaN, infinite or <= 0 is an error. */
        RoadMap loadWeightRaster(const std::string &path, std::optional<double> noData = std::nullopt,
                                 std::optional<CellSize> cellSize = std::nullopt, const RasterLimits &limits = {});

        /** \brief A binary mask (road where the brightest colour channel exceeds half the mask's
            largest value: 0/255, 0/1 and noisy JPEG masks all work) with one uniform weight. */
        RoadMap loadMaskMap(const std::string &maskPath, float weight, std::optional<CellSize> cellSize = std::nullopt,
                            const RasterLimits &limits = {});

        /** \brief A binary mask with weights from a weight raster of the same size (nodata and
            masked-out cells blocked). */
        RoadMap loadMaskMap(const std::string &maskPath, const std::string &weightPath,
                            std::optional<double> noData = std::nullopt,
                            std::optional<CellSize> cellSize = std::nullopt, const RasterLimits &limits = {});

        /** \brief \e weights restricted to the road cells of a mask raster of the same size (cells
            off the mask become blocked): e.g. a colour-coded weight image read with a legend,
            then masked by a road mask. Throws MapError naming both sizes if they differ. */
        RoadMap applyMask(const RoadMap &weights, const std::string &maskPath, const RasterLimits &limits = {});

        /** \brief Whether each cell of a mask raster is road (true) or not, as loadMaskMap reads it;
            also reports the raster's size. */
        std::vector<bool> readMask(const std::string &maskPath, int &width, int &height,
                                   const RasterLimits &limits = {});
    }  // namespace maps
}  // namespace terraplan

#endif
