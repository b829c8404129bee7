#ifndef TERRAPLAN_APPS_MAP_INPUT_H
#define TERRAPLAN_APPS_MAP_INPUT_H

#include <terraplan/maps/RasterLimits.h>
#include <terraplan/maps/RoadMap.h>

#include <optional>
#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief How the command line names a road map. */
        struct MapInput
        {
            std::string map;                         ///< --map: colour-coded image (with legend) or weight raster
            std::string legend;                      ///< --legend: "paper" or a legend file; empty = weight raster
            std::string mask;                        ///< --mask: binary road mask
            std::optional<float> weight;             ///< --weight: uniform weight on the mask
            std::string weights;                     ///< --weights: weight raster on the mask
            std::optional<double> noData;            ///< --nodata: weight value meaning blocked
            std::optional<maps::CellSize> cellSize;  ///< --cell-size DX[,DY] [m]
            maps::RasterLimits limits;               ///< --max-cells; the largest raster loaded (DEM too)
        };

        /** \brief Load the map the input names; throws std::exception with a clear message. */
        maps::RoadMapPtr loadMap(const MapInput &in);
    }  // namespace apps
}  // namespace terraplan

#endif
