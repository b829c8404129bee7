#ifndef TERRAPLAN_TESTS_FUZZ_FUZZ_ENTRIES_H
#define TERRAPLAN_TESTS_FUZZ_FUZZ_ENTRIES_H

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace terraplan
{
    namespace fuzz
    {
        /** \brief Feeds one input to a reader. A terraplan error (MapError, std::invalid_argument,
            std::runtime_error) is an expected outcome and is caught; everything else (a crash, a
            sanitizer report, another exception, a broken invariant) is a bug. Returns 0, or -1 for an input skipped
           (not to be added to the fuzzer's corpus). */
        using Entry = int (*)(const std::uint8_t *data, std::size_t size);

        /** \brief An entry and the name of its fuzz target and corpus folder (tests/fuzz/NAME). */
        struct NamedEntry
        {
            const char *name;
            Entry run;
        };

        /** \brief Thrown when a reader accepted an input but produced something its contract
            forbids (e.g. a legend weight of 0). Not caught by the entries: it is a bug. */
        class InvariantBroken : public std::logic_error
        {
        public:
            /** \brief Which reader, and what is wrong. */
            explicit InvariantBroken(const std::string &what) : std::logic_error(what) {}
        };

        /** \brief Every entry, in a fixed order. */
        const std::vector<NamedEntry> &entries();
        /** \brief The entry called \e name; throws std::out_of_range if there is none. */
        Entry entry(const std::string &name);

        /** \brief The loaders' size limit in the fuzz targets [cells]: their default, the memory
            available, lets a header claim more than the fuzzer's malloc limit; small rasters also
            keep the fuzzer fast. */
        constexpr std::uint64_t MAX_RASTER_CELLS = std::uint64_t(1) << 20;
    }  // namespace fuzz
}  // namespace terraplan

#endif
