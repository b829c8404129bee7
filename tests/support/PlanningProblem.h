#ifndef TERRAPLAN_TESTS_SUPPORT_PLANNING_PROBLEM_H
#define TERRAPLAN_TESTS_SUPPORT_PLANNING_PROBLEM_H

// A road map, its space, an objective and a query, wired as a user would.

#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/state_spaces/RasterProblem.h>
#include <terraplan/state_spaces/RoadSpace.h>

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

namespace terraplan
{
    namespace test
    {
        struct PlanningProblem
        {
            maps::RoadMapPtr map;
            ompl::base::SpaceInformationPtr si;
            std::shared_ptr<objectives::RoadCostObjective> opt;
            ompl::base::ProblemDefinitionPtr pdef;

            PlanningProblem(maps::RoadMapPtr m, objectives::CostModel model, double sx, double sy, double gx, double gy)
                : map(std::move(m)),
                  si(state_spaces::makeRoadSpaceInformation(map)),
                  opt(std::make_shared<objectives::RoadCostObjective>(si, map, model)),
                  pdef(state_spaces::makeRasterProblem(si, sx, sy, gx, gy, opt))
            {
            }

            /** Cost of the solution path under the objective (inf if none). */
            double solutionCost() const
            {
                if (!pdef->hasExactSolution())
                    return std::numeric_limits<double>::infinity();
                return pdef->getSolutionPath()->cost(opt).value();
            }
        };

        /** The problem of the exact road cost (the line integral) from (sx, sy) to (gx, gy). */
        inline PlanningProblem exactProblem(maps::RoadMapPtr map, double sx, double sy, double gx, double gy)
        {
            return PlanningProblem(std::move(map), objectives::CostModel::EXACT, sx, sy, gx, gy);
        }
    }  // namespace test
}  // namespace terraplan

#endif
