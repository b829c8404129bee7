#ifndef TERRAPLAN_APPS_SIMPLIFY_H
#define TERRAPLAN_APPS_SIMPLIFY_H

#include "apps/Problem.h"

#include <ompl/base/Goal.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief A path simplified for a problem's objective, never dearer than the planner's. */
        struct SimplifiedPath
        {
            ompl::geometric::PathGeometric path;        ///< the simplified path (or the planner's)
            objectives::PathScore before, after;        ///< scores of the planner's and of \e path
            bool changed{false};                        ///< whether \e path differs from the planner's
            double seconds{0.0};                        ///< [s] spent simplifying
            std::vector<std::array<double, 2>> points;  ///< \e path's (x, y) states
        };

        /** \brief ompl_ext::simplifyWithObjective with the problem's objective (a Ctrl-C stops it),
            and the planner's path kept also when the simplified one would score higher in the
            model the problem optimises (the scores may differ from the objective's costs by
            rounding): the cost a user reads never rises. */
        SimplifiedPath simplifyForProblem(const Problem &problem, const ompl::geometric::PathGeometric &path,
                                          const ompl::base::GoalPtr &goal);

        /** \brief The (x, y) of each state of \e path. */
        std::vector<std::array<double, 2>> pathPoints(const ompl::geometric::PathGeometric &path);

        /** \brief Simplifies a benchmark run's solution \e path (a copy: the log's other properties,
            path cost and picture stay the planner's) and records what OMPL's Benchmark records with
            Request::simplify ("simplification time REAL", "simplified solution length REAL",
            "... smoothness REAL", "... clearance REAL", "... segments INTEGER", "simplified correct
            solution BOOLEAN" and its "strict" twin) plus "simplified path cost REAL", "simplified
            paper cost REAL" and "simplified path changed BOOLEAN". */
        void recordSimplifiedRun(const Problem &problem, const ompl::geometric::PathGeometric &path,
                                 const ompl::base::GoalPtr &goal, ompl::tools::Benchmark::RunProperties &run);
    }  // namespace apps
}  // namespace terraplan

#endif
