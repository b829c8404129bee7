#ifndef TERRAPLAN_OMPL_EXT_SRC_SOLUTION_PLANNER_DATA_H
#define TERRAPLAN_OMPL_EXT_SRC_SOLUTION_PLANNER_DATA_H

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** The planner data that GridDijkstra, GridAStar and NIACO always give: the solution
                \e path of the current problem (null if none) as its states, the first tagged as
                the start vertex and the last as the goal vertex, with edges weighted by the
                objective's motion cost (the distance without an objective); every start state of
                \e pdef the path does not begin at; and, without a solution, \e pdef's goal
                states (GoalState, GoalStates). */
            void addSolutionPlannerData(ompl::base::PlannerData &data, const ompl::base::SpaceInformation &si,
                                        const ompl::base::ProblemDefinitionPtr &pdef,
                                        const ompl::geometric::PathGeometric *path);
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
