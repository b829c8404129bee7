#include <terraplan/state_spaces/TerrainSpaceInformation.h>

#include <terraplan/state_spaces/RoadValidityChecker.h>
#include <terraplan/state_spaces/TerrainMotionValidator.h>
#include <terraplan/state_spaces/TerrainStateSpace.h>

#include <ompl/util/Exception.h>

ompl::base::SpaceInformationPtr terraplan::state_spaces::makeTerrainSpaceInformation(const maps::RoadMapPtr &roads,
                                                                                     const maps::ElevationMapPtr &dem,
                                                                                     double maxGrade)
{
    if (roads->width() != dem->width() || roads->height() != dem->height())
        throw ompl::Exception("makeTerrainSpaceInformation", "road map and DEM differ in size");
    auto space = std::make_shared<TerrainStateSpace>(dem);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<RoadValidityChecker>(si, roads));
    si->setMotionValidator(std::make_shared<TerrainMotionValidator>(si, roads, dem, maxGrade));
    si->setup();
    return si;
}
