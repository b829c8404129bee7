// One libFuzzer target: TERRAPLAN_FUZZ_ENTRY is the name (a string) of the entry it feeds.
#include "tests/fuzz/FuzzEntries.h"

#include <cstddef>
#include <cstdint>

#ifndef TERRAPLAN_FUZZ_ENTRY
#error "TERRAPLAN_FUZZ_ENTRY must name an entry of tests/fuzz/FuzzEntries.h"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const terraplan::fuzz::Entry run = terraplan::fuzz::entry(TERRAPLAN_FUZZ_ENTRY);
    return run(data, size);
}
