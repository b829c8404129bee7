#include <terraplan/state_spaces/VehicleSpaceInformation.h>

#include <terraplan/state_spaces/VehicleCollision.h>
#include <terraplan/state_spaces/VehicleMotionValidator.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>
#include <terraplan/state_spaces/VehicleValidityChecker.h>

#include <ompl/util/Exception.h>

ompl::base::SpaceInformationPtr terraplan::state_spaces::makeVehicleSpaceInformation(const maps::RoadMapPtr &roads,
                                                                                     const VehicleModel &vehicle,
                                                                                     const maps::ElevationMapPtr &dem)
{
    if (!roads)
        throw ompl::Exception("makeVehicleSpaceInformation", "no road map");
    if (dem && (dem->width() != roads->width() || dem->height() != roads->height()))
        throw ompl::Exception("makeVehicleSpaceInformation", "road map and DEM differ in size");
    auto space = makeVehicleStateSpace(vehicle, roads->width(), roads->height(), roads->cell());
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    auto geometry = std::make_shared<const BlockedGeometry>(roads);
    si->setStateValidityChecker(std::make_shared<VehicleValidityChecker>(si, geometry));
    si->setMotionValidator(std::make_shared<VehicleMotionValidator>(si, geometry, dem));
    // Only OMPL's discrete motion validator reads this resolution; ours is exact, so any value
    // works. 1% of the space's extent is OMPL's default.
    si->setStateValidityCheckingResolution(0.01);
    si->setup();
    return si;
}
