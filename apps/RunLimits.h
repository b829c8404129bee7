#ifndef TERRAPLAN_APPS_RUN_LIMITS_H
#define TERRAPLAN_APPS_RUN_LIMITS_H

#include <ompl/base/PlannerTerminationCondition.h>

namespace terraplan
{
    namespace apps
    {
        /** \brief Time limits above this [s] (about 31.7 years), and infinite ones, mean "no
            limit". OMPL turns a limit into a std::chrono::system_clock duration in nanoseconds
            added to the time since 1970 (about 1.8e18 ns), which overflows 64 bits beyond about
            7e9 s: OMPL 1.5.2's timedPlannerTerminationCondition(1e10) expires at once. */
        constexpr double UNLIMITED_SECONDS = 1e9;

        /** \brief The most memory [MB] a benchmark run is given; OMPL's Benchmark converts the
            limit to bytes in a size_t. */
        constexpr double UNLIMITED_MEGABYTES = 1e12;

        /** \brief Whether \e seconds means no time limit (above UNLIMITED_SECONDS or infinite). */
        bool isUnlimitedTime(double seconds);

        /** \brief A termination condition that fires after \e seconds of wall time, or never on
            time when the limit is unlimited (isUnlimitedTime). */
        ompl::base::PlannerTerminationCondition timeLimitCondition(double seconds);

        /** \brief The time for ompl::tools::Benchmark::Request: \e seconds, clamped to
            UNLIMITED_SECONDS (which OMPL's arithmetic keeps in range and no run reaches). */
        double benchmarkMaxTime(double seconds);

        /** \brief The memory for ompl::tools::Benchmark::Request [MB], clamped to
            UNLIMITED_MEGABYTES. */
        double benchmarkMaxMemory(double megabytes);
    }  // namespace apps
}  // namespace terraplan

#endif
