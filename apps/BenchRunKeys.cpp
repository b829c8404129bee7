#include "apps/BenchRunKeys.h"

#include "apps/CommandLine.h"
#include "apps/Iterations.h"
#include <terraplan/maps/TextEscape.h>

#include <stdexcept>

std::uint64_t terraplan::apps::iterationsKey(const std::string &file, const std::string &key, const std::string &value)
{
    const auto v = parseWhole(value, 1, MAX_ITERATIONS);
    if (!v)
        throw std::invalid_argument(file + ": [benchmark] " + key + ": '" + maps::escapeText(value) +
                                    "' is not a whole number from 1 to " + std::to_string(MAX_ITERATIONS));
    return *v;
}

bool terraplan::apps::switchKey(const std::string &file, const std::string &key, const std::string &value)
{
    if (value == "true" || value == "on" || value == "yes" || value == "1")
        return true;
    if (value == "false" || value == "off" || value == "no" || value == "0")
        return false;
    throw std::invalid_argument(file + ": [benchmark] " + key + ": '" + maps::escapeText(value) +
                                "' is not true or false");
}
