#include "apps/CommandLine.h"

#include <cctype>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

const char *const terraplan::apps::TIME_LIMIT_RULE = "a number of seconds > 0 (inf, or more than 1e9, means no limit)";

std::optional<std::uint64_t> terraplan::apps::parseWhole(const std::string &text, std::uint64_t min, std::uint64_t max)
{
    if (text.empty() || text.size() > 20)
        return std::nullopt;
    std::uint64_t v = 0;
    for (char c : text)
    {
        if (c < '0' || c > '9')
            return std::nullopt;
        const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
        if (v > (std::numeric_limits<std::uint64_t>::max() - digit) / 10)
            return std::nullopt;  // beyond 2^64 - 1
        v = 10 * v + digit;
    }
    if (v < min || v > max)
        return std::nullopt;
    return v;
}

std::uint64_t terraplan::apps::wholeArgument(const std::string &what, const std::string &text, std::uint64_t min,
                                             std::uint64_t max)
{
    const auto v = parseWhole(text, min, max);
    if (!v)
        throw std::invalid_argument(what + " must be a whole number from " + std::to_string(min) + " to " +
                                    std::to_string(max) + ", got '" + text + "'");
    return *v;
}

std::optional<double> terraplan::apps::parseTimeLimit(const std::string &text)
{
    if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
        return std::nullopt;
    char *end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || std::isnan(v) || !(v > 0.0))
        return std::nullopt;  // malformed, NaN, zero, negative, or so small that it reads as 0
    return v;                 // an overflow reads as +inf: no limit, as the user meant
}

double terraplan::apps::timeLimitArgument(const std::string &what, const std::string &text)
{
    const auto v = parseTimeLimit(text);
    if (!v)
        throw std::invalid_argument(what + " must be " + TIME_LIMIT_RULE + ", got '" + text + "'");
    return *v;
}

terraplan::apps::Shard terraplan::apps::shardArgument(const std::string &text)
{
    const auto slash = text.find('/');
    const std::uint64_t most = std::numeric_limits<unsigned>::max();
    const auto index = slash == std::string::npos ? std::nullopt : parseWhole(text.substr(0, slash), 1, most);
    const auto count = slash == std::string::npos ? std::nullopt : parseWhole(text.substr(slash + 1), 1, most);
    if (!index || !count || *index > *count)
        throw std::invalid_argument("--shard must be I/N with whole numbers 1 <= I <= N, got '" + text + "'");
    return {static_cast<unsigned>(*index), static_cast<unsigned>(*count)};
}
