#ifndef TERRAPLAN_OMPL_EXT_SRC_CELL_FLAGS_H
#define TERRAPLAN_OMPL_EXT_SRC_CELL_FLAGS_H

// The per-cell state of a lattice search (see GridSearch.h): one flag byte and one float bound
// per cell, shared by the search loop and the queue that de-duplicates its entries (BucketQueue).

#include <cstdint>
#include <cstring>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** Per-cell flags, one byte: bits 0-2 the direction the cell was reached by (written
                when it closes; before, bit 0 is REQUEUED), then: */
            enum : std::uint8_t
            {
                DIR_MASK = 0x07,
                REQUEUED = 0x01,  ///< open and queued more than once (may have duplicate entries)
                START = 0x08,     ///< a start cell (no parent)
                SEEN = 0x10,      ///< gUpper is valid
                CLOSED = 0x20,    ///< expanded: its cost and parent are final
                GOAL = 0x40,      ///< satisfies the goal
                MARK = 0x80       ///< BucketQueue's scratch bit (clear outside its bucket opening)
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
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
