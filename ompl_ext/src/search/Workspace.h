#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_WORKSPACE_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_WORKSPACE_H

#include <terraplan/ompl_ext/src/search/AStarQueue.h>
#include <terraplan/ompl_ext/src/search/BinaryHeapQueue.h>
#include <terraplan/ompl_ext/src/search/CellFlags.h>
#include <terraplan/ompl_ext/src/search/DijkstraQueue.h>
#include <terraplan/ompl_ext/src/search/SearchEntries.h>

#include <cstdint>
#include <cstring>
#include <memory>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** Reusable working memory of the lattice search: 5 bytes per cell (search/CellFlags.h)
                plus the queues, kept between searches; a sixth byte per cell, the parent
                direction, on lattices of more than 8 directions (the flag byte holds 3 bits). */
            struct Workspace
            {
                std::size_t cells{0};
                std::unique_ptr<std::uint8_t[]> flags;        ///< per cell, see CellFlags.h
                std::unique_ptr<std::uint32_t[]> bound;       ///< per cell, kept by the queue (CellFlags.h)
                DijkstraQueue dijkstra;                       ///< Dijkstra with a least edge cost
                AStarQueue astar;                             ///< A* (weight 1) with a least edge cost
                BinaryHeapQueue<DijkstraEntry> dijkstraHeap;  ///< Dijkstra without one
                BinaryHeapQueue<AStarEntry> astarHeap;        ///< weighted A*, or A* without one
                std::unique_ptr<std::uint8_t[]> dirs;         ///< per cell, the parent direction (wide lattices)
                bool wide{false};                             ///< whether the last search wrote dirs
                // The bidirectional search's (search/Bidirectional.h): the backward side's flags,
                // bounds and queue, and both sides' exact costs of closed cells (8 bytes per cell each).
                std::unique_ptr<std::uint8_t[]> flagsB;
                std::unique_ptr<std::uint32_t[]> boundB;
                std::unique_ptr<double[]> gF, gB;
                std::size_t cellsB{0};
                DijkstraQueue dijkstraB;

                /** Room for the backward side of \e n cells, its flags cleared (after reserve()). */
                void reserveBackward(std::size_t n)
                {
                    if (cellsB != n)
                    {
                        flagsB.reset(new std::uint8_t[n]);
                        boundB.reset(new std::uint32_t[n]);
                        gF.reset(new double[n]);  // read only where CLOSED
                        gB.reset(new double[n]);
                        cellsB = n;
                    }
                    std::memset(flagsB.get(), 0, n);
                    dijkstraB.clear();
                }

                /** Room for \e n cells, their flags cleared, the queues emptied. */
                void reserve(std::size_t n)
                {
                    if (cells != n)
                    {
                        flags.reset(new std::uint8_t[n]);
                        bound.reset(new std::uint32_t[n]);  // read only where SEEN: never initialised
                        dirs.reset();
                        cells = n;
                    }
                    std::memset(flags.get(), 0, n);
                    wide = false;
                    dijkstra.clear();
                    astar.clear();
                    dijkstraHeap.clear();
                    astarHeap.clear();
                }
                /** The per-cell parent directions of a search over more than 8 directions
                    (allocated on first use, read only where CLOSED: never initialised). */
                std::uint8_t *wideDirections()
                {
                    if (!dirs)
                        dirs.reset(new std::uint8_t[cells]);
                    wide = true;
                    return dirs.get();
                }
                /** The direction closed cell \e c was reached by (not a start). */
                int parentDirection(CellIndex c) const { return wide ? dirs[c] : (flags[c] & DIR_MASK); }
                /** Give all memory back. */
                void release() { *this = Workspace(); }
                std::size_t bytes() const
                {
                    return cells * (sizeof(std::uint8_t) + sizeof(std::uint32_t)) + (dirs ? cells : 0) +
                           dijkstra.bytes() + astar.bytes() + dijkstraHeap.bytes() + astarHeap.bytes() +
                           cellsB * (sizeof(std::uint8_t) + sizeof(std::uint32_t) + 2 * sizeof(double)) +
                           dijkstraB.bytes();
                }
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
