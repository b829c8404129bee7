#ifndef TERRAPLAN_OMPL_EXT_PATH_SIMPLIFICATION_H
#define TERRAPLAN_OMPL_EXT_PATH_SIMPLIFICATION_H

#include <ompl/base/Goal.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

namespace terraplan
{
    namespace ompl_ext
    {
        /** \brief What simplifyWithObjective did: the path's cost under the objective before and
            after (equal when the path was kept as it was). */
        struct SimplificationResult
        {
            double costBefore{0.0};  ///< the objective's cost of the path given
            double costAfter{0.0};   ///< the objective's cost of the path returned
            bool changed{false};     ///< whether the path returned is the simplified one
        };

        /** \brief Simplifies \e path for \e objective, never raising its cost under \e objective.

            OMPL's SimpleSetup (and so ompl::tools::Benchmark with Request::simplify, its default)
            makes its PathSimplifier without the problem's objective, i.e. with path length, and
            even given the objective, OMPL 1.5's PathSimplifier::simplify() and simplifyMax() also
            run reduceVertices(), collapseCloseVertices() and smoothBSpline(), which replace a piece
            of path by any valid straight motion whatever it costs: on a weighted road map they cut
            across expensive cells and raise the cost. This runs only moves that compare costs
            under \e objective: a deterministic vertex reduction (a run of vertices is replaced by
            the straight motion between its ends when that motion is valid and costs no more than
            the run) and OMPL's PathSimplifier::shortcutPath() given \e objective (random, from
            OMPL's seeded RNG); then the simplified path is kept only if it is valid and its cost
            under \e objective is not higher than before, else \e path is left as it was.
            Stops early when \e ptc fires. \e goal, if sampleable, is handed to the PathSimplifier. */
        SimplificationResult simplifyWithObjective(ompl::geometric::PathGeometric &path,
                                                   const ompl::base::OptimizationObjectivePtr &objective,
                                                   const ompl::base::PlannerTerminationCondition &ptc,
                                                   const ompl::base::GoalPtr &goal = nullptr);
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
