#ifndef TERRAPLAN_APPS_BENCH_RUN_KEYS_H
#define TERRAPLAN_APPS_BENCH_RUN_KEYS_H

#include <cstdint>
#include <optional>
#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief The value of the [benchmark] key iterations: a whole number from 1 to
            MAX_ITERATIONS (apps/Iterations.h); nothing if it is not one. */
        std::optional<std::uint64_t> parseIterations(const std::string &value);

        /** \brief The value of a [benchmark] switch (simplify, plots): true, on, yes, 1 or false,
            off, no, 0; nothing otherwise. */
        std::optional<bool> parseSwitch(const std::string &value);
    }  // namespace apps
}  // namespace terraplan

#endif
