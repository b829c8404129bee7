#include "apps/Iterations.h"

#include "apps/CommandLine.h"

ompl::base::PlannerTerminationCondition terraplan::apps::iterationCondition(
    const std::shared_ptr<IterationLimit> &limit)
{
    return ompl::base::PlannerTerminationCondition([limit] { return (*limit)(); });
}

std::uint64_t terraplan::apps::iterationsArgument(const std::string &what, const std::string &text)
{
    return wholeArgument(what, text, 1, MAX_ITERATIONS);
}
