#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_COST_FIELD_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_COST_FIELD_H

// Per-cell cost fields over a kernel's lattice (objectives/LatticeView.h): the least cost between
// every cell and a set of source cells, by one Dijkstra run to exhaustion. The building block of
// cost-to-go fields (many starts, one goal) and of ALT landmarks.

#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/src/search/BinaryHeapQueue.h>
#include <terraplan/ompl_ext/src/search/CellFlags.h>
#include <terraplan/ompl_ext/src/search/DijkstraQueue.h>
#include <terraplan/ompl_ext/src/search/KernelTraits.h>
#include <terraplan/ompl_ext/src/search/SearchEntries.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** Which way a cost field runs: FROM_SOURCES, cost[c] = least cost of a path from a
                source to c; TO_SOURCES, cost[c] = least cost of a path from c to a source (the
                cost-to-go: edges are taken backwards, an edge n -> c costing edge(n, c)). */
            enum class FieldDirection
            {
                FROM_SOURCES,
                TO_SOURCES
            };

            /** The lattice direction opposite to \e d (LATTICE_DX/DY order: E-W, S-N, SE-NW,
                SW-NE). */
            constexpr int oppositeDirection(int d)
            {
                return d < 4 ? (d ^ 1) : 11 - d;
            }

            /** \e v as a Value that is <= v: exact for double; for float the largest float <= v
                (+inf stays +inf), so a stored field is still a lower bound of the exact double
                costs, as a heuristic needs. */
            template <class Value>
            inline Value roundDownTo(double v)
            {
                if constexpr (std::is_same<Value, double>::value)
                    return v;
                else
                {
                    static_assert(std::is_same<Value, float>::value, "Value: float or double");
                    float f = static_cast<float>(v);
                    if (static_cast<double>(f) > v)
                    {
                        // Non-negative finite costs: the previous float is the previous bit
                        // pattern (v > 0 here, as f > v >= 0 would need v >= 0 and f > 0).
                        std::uint32_t b;
                        std::memcpy(&b, &f, sizeof b);
                        --b;
                        std::memcpy(&f, &b, sizeof f);
                    }
                    return f;
                }
            }

            /** The edges taken by a field's search from cell \e c: bit d set when the field may
                step from c to its neighbour in direction d. FROM_SOURCES: the kernel's edges(c).
                TO_SOURCES: the edges n -> c of the neighbours n, read from edges(n) (no kernel is
                assumed to have symmetric masks), within the lattice's bounds. */
            template <class Kernel>
            inline unsigned fieldEdges(const Kernel &k, CellIndex c, int width, int height, FieldDirection dir)
            {
                if (dir == FieldDirection::FROM_SOURCES)
                    return k.edges(c);
                const int x = static_cast<int>(c % static_cast<CellIndex>(width));
                const int y = static_cast<int>(c / static_cast<CellIndex>(width));
                unsigned m = 0;
                for (int d = 0; d < 8; ++d)
                {
                    const int nx = x + objectives::LATTICE_DX[d], ny = y + objectives::LATTICE_DY[d];
                    if (nx < 0 || ny < 0 || nx >= width || ny >= height)
                        continue;
                    const CellIndex n =
                        static_cast<CellIndex>(ny) * static_cast<CellIndex>(width) + static_cast<CellIndex>(nx);
                    m |= ((static_cast<unsigned>(k.edges(n)) >> oppositeDirection(d)) & 1u) << d;
                }
                return m;
            }

            /** The field's search on \e queue (DijkstraQueue or BinaryHeapQueue<DijkstraEntry>),
                over \e flags (one byte per cell, cleared) whose SEEN and CLOSED bits it uses. */
            template <class Kernel, class Value, class Queue>
            bool costFieldOn(const Kernel &k, int width, int height, const std::vector<CellIndex> &sources,
                             FieldDirection dir, Value *cost, std::uint8_t *parentDir,
                             const ompl::base::PlannerTerminationCondition &ptc, std::uint64_t *expansions,
                             std::uint8_t *flags, Queue &queue)
            {
                const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
                const Value inf = std::numeric_limits<Value>::infinity();
                for (std::size_t c = 0; c < n; ++c)
                    cost[c] = inf;
                if (parentDir)
                    std::memset(parentDir, 0xFF, n);
                long delta[8];
                for (int d = 0; d < 8; ++d)
                    delta[d] = objectives::LATTICE_DY[d] * static_cast<long>(width) + objectives::LATTICE_DX[d];
                std::vector<DijkstraEntry> seeds;
                for (CellIndex s : sources)
                    if (!(flags[s] & SEEN))
                    {
                        flags[s] |= SEEN;
                        seeds.push_back({0.0, s, START_DIR});
                    }
                queue.seed(seeds);
                const bool reverse = dir == FieldDirection::TO_SOURCES;
                std::uint64_t count = 0;
                unsigned untilCheck = 4096;
                bool complete = true;
                while (!queue.empty())
                {
                    const DijkstraEntry e = queue.pop();
                    std::uint8_t fl = flags[e.cell];
                    if (fl & CLOSED)
                        continue;
                    flags[e.cell] = static_cast<std::uint8_t>(fl | CLOSED);
                    ++count;
                    cost[e.cell] = roundDownTo<Value>(e.f);
                    if (parentDir && e.dir != START_DIR)
                        parentDir[e.cell] = reverse ? static_cast<std::uint8_t>(oppositeDirection(e.dir)) : e.dir;
                    if (--untilCheck == 0)
                    {
                        untilCheck = 4096;
                        if (ptc())
                        {
                            complete = false;
                            break;
                        }
                    }
                    unsigned m = fieldEdges(k, e.cell, width, height, dir);
                    while (m)
                    {
                        const int d = __builtin_ctz(m);
                        m &= m - 1;
                        const CellIndex nb = static_cast<CellIndex>(static_cast<long>(e.cell) + delta[d]);
                        const std::uint8_t fn = flags[nb];
                        if (fn & CLOSED)
                            continue;
                        // Backwards the step e.cell -> nb stands for the edge nb -> e.cell.
                        const double c = reverse ? k.edge(nb, e.cell, oppositeDirection(d)) : k.edge(e.cell, nb, d);
                        const double g = e.f + c;
                        if ((fn & SEEN) && !queue.improves(nb, g))
                            continue;
                        flags[nb] = static_cast<std::uint8_t>(fn | SEEN);
                        queue.push({g, nb, static_cast<std::uint8_t>(d)});
                    }
                }
                if (expansions)
                    *expansions = count;
                return complete;
            }

            /** Dijkstra over the kernel's lattice from every source cell to exhaustion (or until
                \e ptc, asked every 4096 expansions): cost[c] = least cost between c and the sources
                in direction \e dir (+inf where unreached, and where \e ptc stopped it before c),
                parentDir[c] (if not null) = the direction of the next step towards the sources
                (TO_SOURCES) / the direction c was reached by from its parent (FROM_SOURCES), 0xFF
                at sources and unreached cells. Value float: each cost is the largest float <= the
                exact double cost (a valid lower bound; the search itself runs on doubles). The
                queue is Dinitz's buckets when the kernel states a positive minEdgeCost(), else a
                binary heap, as for GridDijkstra; the costs are the same either way. Returns false
                if \e ptc stopped it (the field is then partial). \e expansions (if not null): the
                cells closed. Working memory: 5 bytes per cell and the queue, freed on return. */
            template <class Kernel, class Value /* float or double */>
            bool costField(const Kernel &k, int width, int height, const std::vector<CellIndex> &sources,
                           FieldDirection dir, Value *cost, std::uint8_t *parentDir,
                           const ompl::base::PlannerTerminationCondition &ptc, std::uint64_t *expansions = nullptr)
            {
                const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
                std::unique_ptr<std::uint8_t[]> flags(new std::uint8_t[n]());
                std::unique_ptr<std::uint32_t[]> bound(new std::uint32_t[n]);
                const double minEdge = k.minEdgeCost();
                if (minEdge > 0.0 && minEdge < std::numeric_limits<double>::infinity())
                {
                    DijkstraQueue queue;
                    queue.setCells(minEdge, flags.get(), bound.get());
                    return costFieldOn(k, width, height, sources, dir, cost, parentDir, ptc, expansions, flags.get(),
                                       queue);
                }
                BinaryHeapQueue<DijkstraEntry> queue;
                queue.setCells(bound.get());
                return costFieldOn(k, width, height, sources, dir, cost, parentDir, ptc, expansions, flags.get(),
                                   queue);
            }
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
