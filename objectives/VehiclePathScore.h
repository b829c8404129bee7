#ifndef TERRAPLAN_OBJECTIVES_VEHICLE_PATH_SCORE_H
#define TERRAPLAN_OBJECTIVES_VEHICLE_PATH_SCORE_H

#include <ompl/base/OptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>

#include <vector>

namespace terraplan
{
    namespace objectives
    {
        /** \brief A vehicle path's score, for the path CSV and the reports. */
        struct VehiclePathScore
        {
            double cost{0.0};           ///< the objective's cost of the path (PathGeometric::cost)
            double length{0.0};         ///< distance the reference point travels [m], reversing included
            std::vector<bool> reverse;  ///< per state: whether the curve leaving it starts reversing
                                        ///< (the last state: whether the curve reaching it ends so)
            std::size_t cusps{0};       ///< changes of direction along the path, inside curves included
        };

        /** \brief Score \e path (states of a vehicle space, state_spaces::VehicleSpace) with
            \e objective: its cost, its length [m] (the sum of the curve lengths between
            consecutive states) and the direction per state. A state whose curve to the next one
            is empty (a repeated state) takes the direction of the state before it (forward for
            the first). Throws ompl::Exception when \e si's space is not a vehicle space. */
        VehiclePathScore scoreVehiclePath(const ompl::base::SpaceInformationPtr &si,
                                          const ompl::base::OptimizationObjectivePtr &objective,
                                          const ompl::geometric::PathGeometric &path);
    }  // namespace objectives
}  // namespace terraplan

#endif
