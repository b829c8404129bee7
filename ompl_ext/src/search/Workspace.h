#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_WORKSPACE_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_WORKSPACE_H

#include <terraplan/ompl_ext/src/search/AStarQueue.h>
#include <terraplan/ompl_ext/src/search/BinaryHeapQueue.h>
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
                plus the queues, kept between searches. */
            struct Workspace
            {
                std::size_t cells{0};
                std::unique_ptr<std::uint8_t[]> flags;        ///< per cell, see CellFlags.h
                std::unique_ptr<std::uint32_t[]> bound;       ///< per cell, kept by the queue (CellFlags.h)
                DijkstraQueue dijkstra;                       ///< Dijkstra with a least edge cost
                AStarQueue astar;                             ///< A* (weight 1) with a least edge cost
                BinaryHeapQueue<DijkstraEntry> dijkstraHeap;  ///< Dijkstra without one
                BinaryHeapQueue<AStarEntry> astarHeap;        ///< weighted A*, or A* without one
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
                        cells = n;
                    }
                    std::memset(flags.get(), 0, n);
                    dijkstra.clear();
                    astar.clear();
                    dijkstraHeap.clear();
                    astarHeap.clear();
                }
                /** Give all memory back. */
                void release() { *this = Workspace(); }
                std::size_t bytes() const
                {
                    return cells * (sizeof(std::uint8_t) + sizeof(std::uint32_t)) + dijkstra.bytes() + astar.bytes() +
                           dijkstraHeap.bytes() + astarHeap.bytes() +
                           cellsB * (sizeof(std::uint8_t) + sizeof(std::uint32_t) + 2 * sizeof(double)) +
                           dijkstraB.bytes();
                }
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
