#ifndef TERRAPLAN_APPS_COMMAND_LINE_H
#define TERRAPLAN_APPS_COMMAND_LINE_H

#include <cstdint>
#include <optional>
#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief Counts, seeds, shards and time limits as the command line and the configs write
            them. They are read from text here rather than by boost::program_options, whose
            unsigned types take "-1" for 2^32 - 1. */

        /** \brief The whole number \e text spells in decimal digits (no sign, no exponent) if it is
            from \e min to \e max. */
        std::optional<std::uint64_t> parseWhole(const std::string &text, std::uint64_t min, std::uint64_t max);

        /** \brief parseWhole, or std::invalid_argument "<what> must be a whole number from <min>
            to <max>, got '<text>'". */
        std::uint64_t wholeArgument(const std::string &what, const std::string &text, std::uint64_t min,
                                    std::uint64_t max);

        /** \brief What a time limit may be, for messages. */
        extern const char *const TIME_LIMIT_RULE;

        /** \brief A time limit [s]: a number > 0; "inf" and numbers too large for a double are
            infinite (no limit). Nothing for NaN, zero, negative or malformed text. */
        std::optional<double> parseTimeLimit(const std::string &text);

        /** \brief parseTimeLimit, or std::invalid_argument "<what> must be <TIME_LIMIT_RULE>,
            got '<text>'". */
        double timeLimitArgument(const std::string &what, const std::string &text);

        /** \brief One shard of a benchmark's runs: \e index of \e count, 1 <= index <= count. */
        struct Shard
        {
            unsigned index{1};
            unsigned count{1};
        };

        /** \brief "I/N" with whole numbers 1 <= I <= N, or std::invalid_argument naming --shard
            and what is accepted. */
        Shard shardArgument(const std::string &text);
    }  // namespace apps
}  // namespace terraplan

#endif
