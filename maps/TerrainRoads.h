#ifndef TERRAPLAN_MAPS_TERRAIN_ROADS_H
#define TERRAPLAN_MAPS_TERRAIN_ROADS_H

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/RoadMap.h>

namespace terraplan
{
    namespace maps
    {
        /** \brief The road map where the vehicle may drive on terrain: road cells whose DEM cell
            has data (others blocked), with the DEM's cell size. Both must have the same size (see alignToRoads); throws
            MapError naming both otherwise, or when no road cell has data. */
        RoadMap roadsWithElevation(const RoadMap &roads, const ElevationMap &dem);
    }  // namespace maps
}  // namespace terraplan

#endif
