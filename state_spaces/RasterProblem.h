#ifndef TERRAPLAN_STATE_SPACES_RASTER_PROBLEM_H
#define TERRAPLAN_STATE_SPACES_RASTER_PROBLEM_H

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief A problem on a raster space (2D, map coordinates in cells: cell (x, y) is
            centred at (x + 0.5, y + 0.5)): start (sx, sy), goal (gx, gy), optimizing \e opt. */
        ompl::base::ProblemDefinitionPtr makeRasterProblem(const ompl::base::SpaceInformationPtr &si, double sx,
                                                           double sy, double gx, double gy,
                                                           const ompl::base::OptimizationObjectivePtr &opt);
    }  // namespace state_spaces
}  // namespace terraplan

#endif
