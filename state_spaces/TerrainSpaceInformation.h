#ifndef TERRAPLAN_STATE_SPACES_TERRAIN_SPACE_INFORMATION_H
#define TERRAPLAN_STATE_SPACES_TERRAIN_SPACE_INFORMATION_H

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/RoadMap.h>

#include <ompl/base/SpaceInformation.h>

#include <limits>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief SpaceInformation for planning on roads over terrain: a TerrainStateSpace over
            the DEM, a RoadValidityChecker over \e roads (which must already exclude cells
            without DEM data: maps::roadsWithElevation) and the TerrainMotionValidator with
            \e maxGrade [rise/run]; set up and ready. */
        ompl::base::SpaceInformationPtr makeTerrainSpaceInformation(
            const maps::RoadMapPtr &roads, const maps::ElevationMapPtr &dem,
            double maxGrade = std::numeric_limits<double>::infinity());
    }  // namespace state_spaces
}  // namespace terraplan

#endif
