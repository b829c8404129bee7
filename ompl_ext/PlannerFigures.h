#ifndef TERRAPLAN_OMPL_EXT_PLANNER_FIGURES_H
#define TERRAPLAN_OMPL_EXT_PLANNER_FIGURES_H

#include <ompl/base/Planner.h>

#include <cstddef>
#include <cstdint>
#include <optional>

namespace terraplan
{
    namespace ompl_ext
    {
        /** \brief What one solve() of a planner cost and found, as `plan` prints it and the
            benchmark glue records it: one definition, so the two cannot drift apart. */
        struct PlannerFigures
        {
            /** \brief The planner's own working memory [bytes]: what the planner reports
                (GridPlanner, NIACO), else the growth of the C heap during its solve(). */
            std::size_t memoryBytes{0};
            /** \brief Whether memoryBytes is the planner's own report (false: heap growth). */
            bool memoryReported{false};
            /** \brief Cells expanded (grid planners only). */
            std::optional<std::uint64_t> expansions;
            /** \brief Colony iterations completed (NIACO only). */
            std::optional<std::uint64_t> iterations;
            /** \brief Ants walked (NIACO only). */
            std::optional<std::uint64_t> ants;
            /** \brief Cost of the best exact solution in the problem definition, in its
                objective; unset when there is none. */
            std::optional<double> bestCost;
        };

        /** \brief The C heap in use now [bytes] (glibc's mallinfo2): take it just before and just
            after solve() and give both to plannerFigures(). */
        std::size_t heapInUse();

        /** \brief The figures of \e planner's last solve(), looked at through any GuardedPlanner.
            \e heapBefore and \e heapAfter: heapInUse() around that solve() (used only for planners
            that do not report their own memory; a shrinking heap counts as 0). */
        PlannerFigures plannerFigures(const ompl::base::Planner &planner, std::size_t heapBefore,
                                      std::size_t heapAfter);
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
