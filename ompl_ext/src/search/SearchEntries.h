#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_SEARCH_ENTRIES_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_SEARCH_ENTRIES_H

// The queue entries of the lattice search (search/GridSearch.h): one cell, its key and its exact
// cost, and the direction it was reached by (fixed when the cell closes).

#include <terraplan/objectives/LatticeView.h>

#include <cstdint>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            using objectives::CellIndex;

            /** Queue entry of Dijkstra, 16 bytes: without a heuristic the key is the exact cost,
                so it is stored once (a third less queue traffic than AStarEntry). Edge costs are
                non-negative, so no queue ever raises such a key (which would change the cost). */
            struct DijkstraEntry
            {
                double f;  ///< exact cost from the start, also the key
                CellIndex cell;
                std::uint8_t dir;  ///< direction from the parent, or START_DIR for a start
                double g() const { return f; }
            };

            /** Queue entry of A*, 24 bytes. */
            struct AStarEntry
            {
                double f;     ///< g + weighted heuristic, the key
                double cost;  ///< exact cost from the start
                CellIndex cell;
                std::uint8_t dir;  ///< direction from the parent, or START_DIR for a start
                double g() const { return cost; }
            };

            /** The direction of a start entry (lattice directions are 0-31). */
            constexpr std::uint8_t START_DIR = 0xFF;

            /** An entry of either kind (f is dropped by DijkstraEntry, where it equals g). */
            template <class E>
            E makeEntry(double f, double g, CellIndex cell, std::uint8_t dir);
            template <>
            inline DijkstraEntry makeEntry<DijkstraEntry>(double, double g, CellIndex cell, std::uint8_t dir)
            {
                return {g, cell, dir};
            }
            template <>
            inline AStarEntry makeEntry<AStarEntry>(double f, double g, CellIndex cell, std::uint8_t dir)
            {
                return {f, g, cell, dir};
            }
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
