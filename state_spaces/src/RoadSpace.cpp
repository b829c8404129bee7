#include <terraplan/state_spaces/RoadSpace.h>

#include <terraplan/state_spaces/RasterMotionValidator.h>
#include <terraplan/state_spaces/RasterStateSpace.h>
#include <terraplan/state_spaces/RoadValidityChecker.h>

ompl::base::SpaceInformationPtr terraplan::state_spaces::makeRoadSpaceInformation(const maps::RoadMapPtr &map)
{
    auto space = std::make_shared<RasterStateSpace>(map->width(), map->height());
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<RoadValidityChecker>(si, map));
    si->setMotionValidator(std::make_shared<RasterMotionValidator>(si, map));
    si->setup();
    return si;
}
