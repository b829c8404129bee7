#ifndef TERRAPLAN_OMPL_EXT_SRC_NIACO_SPLIT_MIX_H
#define TERRAPLAN_OMPL_EXT_SRC_NIACO_SPLIT_MIX_H

// NIACO's random numbers: one SplitMix64 stream per ant and iteration.

#include <cstdint>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace niaco
            {
                /** SplitMix64 finaliser: a bijective 64-bit mix. */
                inline std::uint64_t mix64(std::uint64_t z)
                {
                    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
                    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
                    return z ^ (z >> 31);
                }

                /** A SplitMix64 stream: counter-based, so the stream of ant k in iteration t depends
                    on (seed, t, k) only, never on which thread runs it. */
                struct SplitMix
                {
                    std::uint64_t state;
                    SplitMix(std::uint64_t seed, std::uint64_t iteration, std::uint64_t ant)
                        : state(mix64(seed ^ mix64(iteration + 0x632BE59BD9B4E019ULL)) ^
                                mix64((ant + 1) * 0xD1B54A32D192ED03ULL))
                    {
                    }
                    std::uint64_t next()
                    {
                        state += 0x9E3779B97F4A7C15ULL;
                        return mix64(state);
                    }
                    /** Uniform in [0, 1). */
                    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
                };
            }  // namespace niaco
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
