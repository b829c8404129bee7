#include "apps/Iterations.h"

#include "apps/CommandLine.h"
#include <terraplan/maps/TextEscape.h>

#include <stdexcept>

ompl::base::PlannerTerminationCondition terraplan::apps::iterationCondition(
    const std::shared_ptr<IterationLimit> &limit)
{
    return ompl::base::PlannerTerminationCondition([limit] { return (*limit)(); });
}

std::uint64_t terraplan::apps::iterationsArgument(const std::string &what, const std::string &text)
{
    return wholeArgument(what, text, 1, MAX_ITERATIONS);
}

std::uint64_t terraplan::apps::iterationsKey(const std::string &file, const std::string &key, const std::string &value)
{
    const auto v = parseWhole(value, 1, MAX_ITERATIONS);
    if (!v)
        throw std::invalid_argument(file + ": [benchmark] " + key + ": '" + maps::escapeText(value) +
                                    "' is not a whole number from 1 to " + std::to_string(MAX_ITERATIONS));
    return *v;
}
