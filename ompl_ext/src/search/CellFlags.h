#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_CELL_FLAGS_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_CELL_FLAGS_H

// The per-cell state of a lattice search (see search/GridSearch.h): one flag byte and a 4-byte bound per
// cell. The flags belong to the search loop; the bound to the queue, which alone reads and writes
// it: a float >= the cell's best queued cost (FloatBound), or in Dinitz's buckets the pool index of
// the cell's live entry (BucketQueue).

#include <cstdint>
#include <cstring>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** Per-cell flags, one byte: bits 0-2 the direction the cell was reached by (written
                when it closes; on 16- and 32-connected lattices, whose directions need 4 and 5
                bits, it is kept in Workspace::dirs instead and these bits stay 0), then: */
            enum : std::uint8_t
            {
                DIR_MASK = 0x07,
                START = 0x08,   ///< a start cell (no parent)
                SEEN = 0x10,    ///< queued at least once: the bound is valid
                CLOSED = 0x20,  ///< expanded: its cost and parent are final
                GOAL = 0x40     ///< satisfies the goal
            };

            /** Smallest float >= v: stored bounds never undercut the exact double cost, so every
                improving relaxation is still queued (the queue keeps exact doubles). */
            inline float roundUp(double v)
            {
                float f = static_cast<float>(v);
                if (static_cast<double>(f) < v)
                {
                    // next float up: for finite non-negative floats, the next bit pattern
                    std::uint32_t b;
                    std::memcpy(&b, &f, sizeof b);
                    ++b;
                    std::memcpy(&f, &b, sizeof f);
                }
                return f;
            }

            /** The bound of a queue that keeps every entry (BinaryHeapQueue): the cell's best queued
                cost rounded up to a float. A relaxation below it is queued; one equal to the
                cost queued already may be too (the float cannot tell), and pops as a stale
                duplicate after it, which an exact queue order makes harmless. */
            struct FloatBound
            {
                std::uint32_t *bound;
                [[gnu::always_inline]] bool improves(std::uint32_t cell, double g) const
                {
                    float f;
                    std::memcpy(&f, bound + cell, sizeof f);
                    return g < static_cast<double>(f);
                }
                [[gnu::always_inline]] void set(std::uint32_t cell, double g) const
                {
                    const float f = roundUp(g);
                    std::memcpy(bound + cell, &f, sizeof f);
                }
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
