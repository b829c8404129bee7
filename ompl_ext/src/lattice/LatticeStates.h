#ifndef TERRAPLAN_OMPL_EXT_SRC_LATTICE_LATTICE_STATES_H
#define TERRAPLAN_OMPL_EXT_SRC_LATTICE_LATTICE_STATES_H

#include <terraplan/maps/LargeArray.h>
#include <terraplan/ompl_ext/src/search/CellFlags.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace lattice
            {
                /** Parent mark of a state entered from a start (no primitive). */
                constexpr std::uint16_t FROM_START = 0xFFFF;
                /** Flag: the state is closed (expanded). */
                constexpr std::uint8_t STATE_CLOSED = 1;

                /** Queue entry of the lattice search (32 bytes). \e cell is the state index
                    (cell x K + heading), or the goal node (one past the last state). */
                struct Entry
                {
                    double f{0.0};          ///< g + weighted heuristic, the key
                    double cost{0.0};       ///< exact cost from the start
                    std::uint32_t cell{0};  ///< state index, or the goal node
                    std::uint32_t from{0};  ///< primitive id, start index, or the shot's state
                    std::uint16_t goal{0};  ///< goal index of a goal entry
                    std::uint8_t kind{0};   ///< Kind
                    double g() const { return cost; }
                };

                /** How an entry was reached. */
                enum Kind : std::uint8_t
                {
                    BY_PRIMITIVE = 0,    ///< a primitive from a closed state (valid by table)
                    BY_START = 1,        ///< the start itself (a lattice state)
                    BY_START_SHOT = 2,   ///< a curve from an off-lattice start: checked when popped
                    BY_GOAL_SHOT = 3,    ///< a curve to a goal: checked when popped
                    BY_DIRECT = 4,       ///< the curve from an off-lattice start to a goal: checked when popped
                    BY_START_BOUND = 5,  ///< a start shot keyed by its lower bound: costed when popped
                    BY_GOAL_BOUND = 6    ///< a goal shot keyed by its lower bound: costed when popped
                };

                /** The per-state arrays of the search, 7 bytes per state: the float bound of the
                    best queued cost (BinaryHeapQueue's), the parent primitive id and a flag
                    byte. Allocated at the first search, reset at every one. */
                struct LatticeStates
                {
                    std::vector<std::uint32_t> bound;   ///< one more: the goal node
                    std::vector<std::uint16_t> parent;  ///< primitive id, or FROM_START
                    std::vector<std::uint8_t> flags;

                    /** Make room for \e n states (and the goal node) and reset them. */
                    void reset(std::size_t n)
                    {
                        if (bound.size() != n + 1)
                        {
                            bound = maps::largeArray<std::uint32_t>(n + 1);
                            parent = maps::largeArray<std::uint16_t>(n);
                            flags = maps::largeArray<std::uint8_t>(n);
                        }
                        const float inf = std::numeric_limits<float>::infinity();
                        std::uint32_t bits;
                        std::memcpy(&bits, &inf, sizeof bits);
                        std::fill(bound.begin(), bound.end(), bits);
                        std::fill(flags.begin(), flags.end(), std::uint8_t{0});
                    }
                    /** States held. */
                    std::size_t size() const { return flags.size(); }
                    /** Bytes held. */
                    std::size_t bytes() const
                    {
                        return bound.capacity() * sizeof(std::uint32_t) + parent.capacity() * sizeof(std::uint16_t) +
                               flags.capacity();
                    }
                };
            }  // namespace lattice
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
