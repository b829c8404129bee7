#ifndef TERRAPLAN_OMPL_EXT_STATUS_REASON_H
#define TERRAPLAN_OMPL_EXT_STATUS_REASON_H

#include <ompl/base/Planner.h>

#include <string>

namespace terraplan
{
    namespace ompl_ext
    {
        /** \brief Mixed into planners that say why their last solve() ended without a solution.
            OMPL 1.5.2's PlannerStatus carries no reason (and has no INFEASIBLE): our grid planners
            return ABORT for a goal they proved unreachable, GuardedPlanner returns CRASH for an
            exception; this is where the "goal unreachable" or the exception's message is kept. */
        class StatusReason
        {
        public:
            virtual ~StatusReason() = default;

            /** \brief Why the last solve() returned ABORT or CRASH (e.g. "goal unreachable",
                "out of memory"); empty when it did not, or before any solve(). */
            virtual std::string statusReason() const = 0;
        };

        /** \brief The status as a user reads it: PlannerStatus::asString(), except that ABORT is
            "Aborted" (OMPL 1.5.2 prints "Unknown status" for it) and CRASH is "Crashed"; either is
            followed by ": " and the planner's StatusReason when it gives one, e.g.
            "Aborted: goal unreachable", "Crashed: Could not find solution path". */
        std::string statusText(const ompl::base::Planner &planner, ompl::base::PlannerStatus status);
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
