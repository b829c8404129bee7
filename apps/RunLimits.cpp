#include "apps/RunLimits.h"

#include <algorithm>

bool terraplan::apps::isUnlimitedTime(double seconds)
{
    return !(seconds <= UNLIMITED_SECONDS);
}

ompl::base::PlannerTerminationCondition terraplan::apps::timeLimitCondition(double seconds)
{
    if (isUnlimitedTime(seconds))
        return ompl::base::plannerNonTerminatingCondition();
    return ompl::base::timedPlannerTerminationCondition(seconds);
}

double terraplan::apps::benchmarkMaxTime(double seconds)
{
    return std::min(seconds, UNLIMITED_SECONDS);
}

double terraplan::apps::benchmarkMaxMemory(double megabytes)
{
    return std::min(megabytes, UNLIMITED_MEGABYTES);
}
