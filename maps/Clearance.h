#ifndef TERRAPLAN_MAPS_CLEARANCE_H
#define TERRAPLAN_MAPS_CLEARANCE_H

#include <terraplan/maps/RoadMap.h>

#include <vector>

namespace terraplan
{
    namespace maps
    {
        /** \brief Per cell, the Euclidean distance [m] from the cell centre to the nearest point
            of a blocked cell or of the map's outside, on the map's cells dx x dy (an exact
            anisotropic distance transform, maps::distanceToBlocked); 0 on blocked cells. */
        std::vector<float> clearanceMap(const RoadMap &map);
    }  // namespace maps
}  // namespace terraplan

#endif
