#ifndef TERRAPLAN_APPS_BENCH_RUN_KEYS_H
#define TERRAPLAN_APPS_BENCH_RUN_KEYS_H

#include <cstdint>
#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief The [benchmark] key \e key (iterations) of \e file: a whole number from 1 to
            MAX_ITERATIONS (apps/Iterations.h), or std::invalid_argument "FILE: [benchmark] KEY:
            'V' is not a whole number from 1 to 4294967295". */
        std::uint64_t iterationsKey(const std::string &file, const std::string &key, const std::string &value);

        /** \brief The [benchmark] switch \e key (simplify) of \e file: true, on, yes, 1 or false,
            off, no, 0; else std::invalid_argument "FILE: [benchmark] KEY: 'V' is not true or
            false". */
        bool switchKey(const std::string &file, const std::string &key, const std::string &value);
    }  // namespace apps
}  // namespace terraplan

#endif
