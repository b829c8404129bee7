#ifndef TERRAPLAN_OMPL_EXT_SRC_GRID_SEARCH_H
#define TERRAPLAN_OMPL_EXT_SRC_GRID_SEARCH_H

// The search core of GridDijkstra and GridAStar: best-first search over an 8-connected
// lattice, generic over the edge-cost kernel (see objectives/LatticeView.h for the concept:
// edges(c), edge(a, b, d), heuristic(x, y, gx, gy), minEdgeCost()). Kept apart from the OMPL adapter (Smac style).

#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/src/AStarQueue.h>
#include <terraplan/ompl_ext/src/CellFlags.h>
#include <terraplan/ompl_ext/src/CostQueue.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <type_traits>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            using objectives::CellIndex;

            /** Queue entry of Dijkstra, 16 bytes: without a heuristic the key is the exact cost,
                so it is stored once (a third less queue traffic than Entry). Edge costs are
                non-negative, so no queue ever raises such a key (which would change the cost). */
            struct CostEntry
            {
                double f;  ///< exact cost from the start, also the key
                CellIndex cell;
                std::uint8_t dir;  ///< direction from the parent, or 8 for a start
                double g() const { return f; }
            };

            /** Queue entry of A*; the parent direction rides along and is fixed when the cell closes. */
            struct Entry
            {
                double f;     ///< g + weighted heuristic, the key
                double cost;  ///< exact cost from the start
                CellIndex cell;
                std::uint8_t dir;  ///< direction from the parent, or 8 for a start
                double g() const { return cost; }
            };

            /** An entry of either kind (f is dropped by CostEntry, where it equals g). */
            template <class E>
            E makeEntry(double f, double g, CellIndex cell, std::uint8_t dir);
            template <>
            inline CostEntry makeEntry<CostEntry>(double, double g, CellIndex cell, std::uint8_t dir)
            {
                return {g, cell, dir};
            }
            template <>
            inline Entry makeEntry<Entry>(double f, double g, CellIndex cell, std::uint8_t dir)
            {
                return {f, g, cell, dir};
            }

            /** Reusable working memory: 5 bytes per cell plus the queue. */
            struct Workspace
            {
                std::size_t cells{0};
                std::unique_ptr<std::uint8_t[]> flags;   ///< per cell, see CellFlags.h
                std::unique_ptr<std::uint32_t[]> bound;  ///< per cell, kept by the queue (CellFlags.h)
                CostQueue<CostEntry> dijkstra;           ///< the queue of Dijkstra (FIFOs per edge cost)
                AStarQueue<Entry> astar;                 ///< the queue of A* (weight 1: keys are monotone)
                std::vector<Entry> heap;                 ///< the queue of weighted A* (keys not monotone)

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
                    heap.clear();
                }
                void release()
                {
                    flags.reset();
                    bound.reset();
                    dijkstra = CostQueue<CostEntry>();
                    astar = AStarQueue<Entry>();
                    std::vector<Entry>().swap(heap);
                    cells = 0;
                }
                std::size_t bytes() const
                {
                    return cells * (sizeof(std::uint8_t) + sizeof(std::uint32_t)) + dijkstra.bytes() + astar.bytes() +
                           heap.capacity() * sizeof(Entry);
                }
            };

            /** What a search asks for. */
            struct Query
            {
                int width{0};
                int height{0};
                std::vector<CellIndex> starts;
                std::vector<CellIndex> goals;  ///< cells flagged GOAL
                bool useHeuristic{false};
                /** Per cell, an admissible and consistent lower bound of the cost to the goal
                    (a goal region's), used instead of the kernel's heuristic to the goal cells;
                    null: the kernel's. */
                const double *cellHeuristic{nullptr};
                double heuristicWeight{1.0};
                unsigned checkInterval{4096};  ///< expansions between termination checks
            };

            enum class Outcome
            {
                FOUND,
                EXHAUSTED,
                TERMINATED
            };

            /** What a search found. */
            struct Result
            {
                Outcome outcome{Outcome::EXHAUSTED};
                CellIndex goal{0};
                double cost{0.0};
                std::uint64_t expansions{0};
            };

            /** Lower f first; on equal f, larger g first (closer to the goal). */
            struct Later
            {
                bool operator()(const Entry &a, const Entry &b) const
                {
                    return a.f > b.f || (a.f == b.f && a.cost < b.cost);
                }
            };

            /** Binary heap for keys that are not monotone, with float bounds. */
            class BinaryQueue
            {
            public:
                BinaryQueue(std::vector<Entry> &v, std::uint32_t *bound) : v_(v), bound_{bound} {}
                bool empty() const { return v_.empty(); }
                bool improves(CellIndex cell, double g) const { return bound_.improves(cell, g); }
                /** \e popped: a heap pops the cheapest goal first. */
                const Entry &cheapestGoal(const Entry &popped) const { return popped; }
                void push(const Entry &e, double)
                {
                    bound_.set(e.cell, e.cost);
                    v_.push_back(e);
                    std::push_heap(v_.begin(), v_.end(), Later());
                }
                Entry pop()
                {
                    std::pop_heap(v_.begin(), v_.end(), Later());
                    const Entry e = v_.back();
                    v_.pop_back();
                    return e;
                }

            private:
                std::vector<Entry> &v_;
                FloatBound bound_;
            };

            /** Flags \e fl of a cell closing, reached by direction \e dir (8: a start). */
            inline std::uint8_t closed(std::uint8_t fl, std::uint8_t dir)
            {
                fl = static_cast<std::uint8_t>(fl | CLOSED);
                return dir == 8 ? static_cast<std::uint8_t>(fl | START)
                                : static_cast<std::uint8_t>((fl & ~DIR_MASK) | dir);
            }

            /** Whether a kernel says its edges are costly to evaluate (member COSTLY_EDGES). */
            template <class Kernel, class = void>
            struct CostlyEdges : std::false_type
            {
            };
            template <class Kernel>
            struct CostlyEdges<Kernel, std::void_t<decltype(Kernel::COSTLY_EDGES)>>
                : std::integral_constant<bool, Kernel::COSTLY_EDGES>
            {
            };
            template <class Kernel>
            constexpr bool costlyEdges()
            {
                return CostlyEdges<Kernel>::value;
            }

            /** Best-first search from q.starts to any cell flagged GOAL. Dijkstra when \e E is
                CostEntry, A* otherwise (the kernel's heuristic is consistent, so closed cells are
                final and the first goal popped is optimal). */
            template <class E, class Kernel, class Queue>
            Result search(const Kernel &kernel, const Query &q, Workspace &ws, Queue &heap,
                          const ompl::base::PlannerTerminationCondition &ptc)
            {
                constexpr bool informed = !std::is_same<E, CostEntry>::value;
                // A local copy: its pointers stay in registers (the byte stores to flags may
                // alias anything, so members of a referenced kernel are reloaded after each).
                const Kernel k = kernel;
                Result result;
                const int w = q.width;
                std::uint8_t *const flags = ws.flags.get();

                // Neighbour offsets as linear index deltas, in the lattice's fixed order.
                long delta[8];
                for (int d = 0; d < 8; ++d)
                    delta[d] = objectives::LATTICE_DY[d] * static_cast<long>(w) + objectives::LATTICE_DX[d];

                // Heuristic to the nearest goal cell (goals are few, see GridPlanner).
                std::vector<std::pair<int, int>> goalXY;
                if (informed && !q.cellHeuristic)
                    for (CellIndex g : q.goals)
                        goalXY.emplace_back(static_cast<int>(g % w), static_cast<int>(g / w));
                const double hw = q.heuristicWeight;
                // Locals, not the vector: kept in registers across the byte stores to flags.
                const std::pair<int, int> *const goal0 = goalXY.data();
                const std::size_t goalCount = goalXY.size();
                const double *const cellH = q.cellHeuristic;
                auto h = [&, goal0, goalCount, cellH](int x, int y)
                {
                    if (informed && cellH)
                        return hw *
                               cellH[static_cast<CellIndex>(y) * static_cast<CellIndex>(w) + static_cast<CellIndex>(x)];
                    if (!informed || goalCount == 0)
                        return 0.0;
                    double best = k.heuristic(x, y, goal0[0].first, goal0[0].second);
                    for (std::size_t i = 1; i < goalCount; ++i)
                        best = std::min(best, k.heuristic(x, y, goal0[i].first, goal0[i].second));
                    return hw * best;
                };

                for (CellIndex g : q.goals)
                    flags[g] |= GOAL;
                for (CellIndex s : q.starts)
                {
                    if (flags[s] & SEEN)
                        continue;
                    flags[s] |= SEEN;
                    heap.push(makeEntry<E>(h(static_cast<int>(s % w), static_cast<int>(s / w)), 0.0, s, 8), 0.0);
                }

                unsigned untilCheck = q.checkInterval;
                while (!heap.empty())
                {
                    const E e = heap.pop();
                    std::uint8_t fl = flags[e.cell];
                    if (fl & CLOSED)
                        continue;  // a stale duplicate: skipped on pop instead of decrease-key
                    fl = closed(fl, e.dir);
                    flags[e.cell] = fl;
                    ++result.expansions;
                    const double eg = e.g();
                    if (fl & GOAL)
                    {
                        // With several goal cells a bucket queue may hold a cheaper one in the
                        // bucket served (arrival order): the queue names the cheapest.
                        const E best = heap.cheapestGoal(e);
                        if (best.cell != e.cell)
                            flags[best.cell] = closed(flags[best.cell], best.dir);
                        result.outcome = Outcome::FOUND;
                        result.goal = best.cell;
                        result.cost = best.g();
                        return result;
                    }
                    if (--untilCheck == 0)
                    {
                        untilCheck = q.checkInterval;
                        if (ptc())
                        {
                            result.outcome = Outcome::TERMINATED;
                            return result;
                        }
                    }
                    // Cell coordinates only feed the heuristic: one division per expansion.
                    const int ex = informed ? static_cast<int>(e.cell % static_cast<CellIndex>(w)) : 0;
                    const int ey = informed ? static_cast<int>(e.cell / static_cast<CellIndex>(w)) : 0;
                    unsigned m = k.edges(e.cell);
                    double cost[8];
                    if constexpr (costlyEdges<Kernel>())
                    {
                        // Costly edges (a square root each): their costs first, from independent
                        // arithmetic the processor overlaps, so that the hard-to-predict
                        // "improves?" branches below wait on no long chain.
                        unsigned open = 0;
                        for (unsigned mm = m; mm; mm &= mm - 1)
                        {
                            const int d = __builtin_ctz(mm);
                            open |= static_cast<unsigned>(!(flags[static_cast<long>(e.cell) + delta[d]] & CLOSED)) << d;
                        }
                        m = open;
                        for (unsigned mm = m; mm; mm &= mm - 1)
                        {
                            const int d = __builtin_ctz(mm);
                            cost[d] = k.edge(e.cell, static_cast<CellIndex>(static_cast<long>(e.cell) + delta[d]), d);
                        }
                    }
                    while (m)
                    {
                        const int d = __builtin_ctz(m);
                        m &= m - 1;
                        const CellIndex n = static_cast<CellIndex>(static_cast<long>(e.cell) + delta[d]);
                        const std::uint8_t fn = flags[n];
                        if (!costlyEdges<Kernel>() && (fn & CLOSED))
                            continue;
                        const double c = costlyEdges<Kernel>() ? cost[d] : k.edge(e.cell, n, d);
                        const double g = eg + c;
                        if ((fn & SEEN) && !heap.improves(n, g))
                            continue;
                        flags[n] = static_cast<std::uint8_t>(fn | SEEN);
                        heap.push(
                            makeEntry<E>(
                                informed ? g + h(ex + objectives::LATTICE_DX[d], ey + objectives::LATTICE_DY[d]) : g, g,
                                n, static_cast<std::uint8_t>(d)),
                            c);
                    }
                }
                result.outcome = Outcome::EXHAUSTED;
                return result;
            }

            /** The share of the heuristic A* gives up once it searches with buckets (AStarQueue). */
            constexpr double ASTAR_SLACK = 1.0 / 64.0;

            /** search() with the queue the query needs: for Dijkstra the per-edge-cost FIFOs of
                CostQueue (Dinitz's buckets, or a radix heap without a positive least edge cost,
                when the costs are many); for A* with weight 1 the AStarQueue (a radix heap, then
                buckets on a heuristic weakened by ASTAR_SLACK when the costs are many and a
                positive least edge cost is known); a binary heap for weighted A*
                (keys not monotone). */
            template <class Kernel>
            Result search(const Kernel &kernel, const Query &q, Workspace &ws,
                          const ompl::base::PlannerTerminationCondition &ptc)
            {
                if (!q.useHeuristic)
                {
                    ws.dijkstra.setCells(kernel.minEdgeCost(), ws.flags.get(), ws.bound.get());
                    return search<CostEntry>(kernel, q, ws, ws.dijkstra, ptc);
                }
                if (q.heuristicWeight != 1.0)
                {
                    BinaryQueue queue(ws.heap, ws.bound.get());
                    return search<Entry>(kernel, q, ws, queue, ptc);
                }
                ws.astar.setCells(kernel.minEdgeCost(), ASTAR_SLACK, ws.flags.get(), ws.bound.get());
                return search<Entry>(kernel, q, ws, ws.astar, ptc);
            }

            /** Cells from a start to \e goal, following the parent directions of closed cells. */
            inline std::vector<CellIndex> tracePath(const Workspace &ws, int width, CellIndex goal)
            {
                std::vector<CellIndex> cells{goal};
                CellIndex c = goal;
                while (!(ws.flags[c] & START))
                {
                    const int d = ws.flags[c] & DIR_MASK;
                    c = static_cast<CellIndex>(
                        static_cast<long>(c) -
                        (objectives::LATTICE_DY[d] * static_cast<long>(width) + objectives::LATTICE_DX[d]));
                    cells.push_back(c);
                }
                std::reverse(cells.begin(), cells.end());
                return cells;
            }
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
