#ifndef TERRAPLAN_STATE_SPACES_ROAD_SPACE_H
#define TERRAPLAN_STATE_SPACES_ROAD_SPACE_H

#include <terraplan/maps/RoadMap.h>

#include <ompl/base/SpaceInformation.h>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief SpaceInformation for planning on a road map, wired the way terraplan means it:
            a RasterStateSpace over the map, a RoadValidityChecker and the exact
            RasterMotionValidator; set up and ready. */
        ompl::base::SpaceInformationPtr makeRoadSpaceInformation(const maps::RoadMapPtr &map);
    }  // namespace state_spaces
}  // namespace terraplan

#endif
