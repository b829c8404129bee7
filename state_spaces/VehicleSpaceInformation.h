#ifndef TERRAPLAN_STATE_SPACES_VEHICLE_SPACE_INFORMATION_H
#define TERRAPLAN_STATE_SPACES_VEHICLE_SPACE_INFORMATION_H

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/RoadMap.h>
#include <terraplan/state_spaces/VehicleModel.h>

#include <ompl/base/SpaceInformation.h>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief SpaceInformation for a vehicle (not the point) on a road map, optionally over a
            DEM on the same grid: the vehicle's SE(2) space (makeVehicleStateSpace), the FCL
            footprint validity checker (VehicleValidityChecker) and the exact swept motion
            validator (VehicleMotionValidator), which also applies the vehicle's grade and roll
            limits when \e dem is given; set up and ready. \e roads must already exclude cells
            without DEM data (maps::roadsWithElevation). */
        ompl::base::SpaceInformationPtr makeVehicleSpaceInformation(const maps::RoadMapPtr &roads,
                                                                    const VehicleModel &vehicle,
                                                                    const maps::ElevationMapPtr &dem = nullptr);
    }  // namespace state_spaces
}  // namespace terraplan

#endif
