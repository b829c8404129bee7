#include "apps/BenchRunKeys.h"

#include "apps/CommandLine.h"
#include "apps/Iterations.h"

std::optional<std::uint64_t> terraplan::apps::parseIterations(const std::string &value)
{
    return parseWhole(value, 1, MAX_ITERATIONS);
}

std::optional<bool> terraplan::apps::parseSwitch(const std::string &value)
{
    if (value == "true" || value == "on" || value == "yes" || value == "1")
        return true;
    if (value == "false" || value == "off" || value == "no" || value == "0")
        return false;
    return std::nullopt;
}
