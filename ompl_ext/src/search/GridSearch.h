#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_GRID_SEARCH_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_GRID_SEARCH_H

// The search core of GridDijkstra, GridAStar and NIACO's corridor refinement: best-first search
// over an 8-connected lattice, generic over the edge-cost kernel (see objectives/LatticeView.h for
// the concept: edges(c), edge(a, b, d), heuristic(x, y, gx, gy), minEdgeCost()) and over the
// queue. Kept apart from the OMPL adapter (GridPlanner), Smac style.

#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/src/search/CellFlags.h>
#include <terraplan/ompl_ext/src/search/KernelTraits.h>
#include <terraplan/ompl_ext/src/search/Landmarks.h>
#include <terraplan/ompl_ext/src/search/SearchEntries.h>
#include <terraplan/ompl_ext/src/search/SearchRequest.h>
#include <terraplan/ompl_ext/src/search/Workspace.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** Flags \e fl of a cell closing, reached by direction \e dir (START_DIR: a start). */
            inline std::uint8_t closed(std::uint8_t fl, std::uint8_t dir)
            {
                fl = static_cast<std::uint8_t>(fl | CLOSED);
                return dir == START_DIR ? static_cast<std::uint8_t>(fl | START)
                                        : static_cast<std::uint8_t>((fl & ~DIR_MASK) | dir);
            }

            /** closed() for a lattice of \e WIDE (more than 8) directions: the direction goes to
                \e dirs, a byte per cell, as the flag byte has room for 8 only. */
            template <bool WIDE>
            [[gnu::always_inline]] inline std::uint8_t closed(std::uint8_t fl, std::uint8_t dir, std::uint8_t *dirs,
                                                              CellIndex c)
            {
                if (!WIDE)
                    return closed(fl, dir);
                if (dir == START_DIR)
                    return closed(fl, dir);
                dirs[c] = dir;
                return closed(fl, 0);
            }

            /** Neighbour offsets as linear index deltas, in the lattice's fixed direction order
                (objectives::WIDE_DX, WIDE_DY, whose first 8 are LATTICE_DX, LATTICE_DY), so that
                tie-breaking is deterministic; the first \e n directions (8, 16 or 32). */
            struct LatticeDeltas
            {
                long d[objectives::MAX_DIRECTIONS];
                explicit LatticeDeltas(int width, int n = 8)
                {
                    for (int k = 0; k < n; ++k)
                        d[k] = objectives::WIDE_DY[k] * static_cast<long>(width) + objectives::WIDE_DX[k];
                }
                CellIndex neighbour(CellIndex c, int k) const
                {
                    return static_cast<CellIndex>(static_cast<long>(c) + d[k]);
                }
            };

            /** The goal cells' coordinates, for the kernel's heuristic (none when \e INFORMED is
                false or the request brings its own per-cell heuristic). */
            template <bool INFORMED>
            std::vector<std::pair<int, int>> goalCoordinates(const SearchRequest &q)
            {
                std::vector<std::pair<int, int>> xy;
                if (INFORMED && !q.cellHeuristic)
                    for (CellIndex g : q.goals)
                        xy.emplace_back(static_cast<int>(g % q.width), static_cast<int>(g / q.width));
                return xy;
            }

            /** The search's heuristic at a cell: the weight times the request's per-cell bound,
                or times the least kernel heuristic to the goal cells (goals are few, see
                GridPlanner); 0 for Dijkstra. Plain values and pointers, no vector: kept in
                registers across the byte stores to the flags, which may alias anything. */
            template <bool INFORMED, class Kernel>
            struct GoalHeuristic
            {
                const Kernel &k;
                int width;
                double weight;
                const double *cellH;
                const std::pair<int, int> *goal0;
                std::size_t goalCount;
                const LandmarkHeuristic *landmarks;  ///< null: none

                [[gnu::always_inline]] double operator()(int x, int y) const
                {
                    if (!INFORMED)
                        return 0.0;
                    const CellIndex c =
                        static_cast<CellIndex>(y) * static_cast<CellIndex>(width) + static_cast<CellIndex>(x);
                    double best = 0.0;
                    if (cellH)
                        best = cellH[c];
                    else if (goalCount != 0)
                    {
                        best = k.heuristic(x, y, goal0[0].first, goal0[0].second);
                        for (std::size_t i = 1; i < goalCount; ++i)
                            best = std::min(best, k.heuristic(x, y, goal0[i].first, goal0[i].second));
                    }
                    if (landmarks)
                        best = std::max(best, (*landmarks)(c));
                    return weight * best;
                }
            };

            /** Flag the goal cells GOAL and queue each start cell once (cost 0, keyed by its
                heuristic). */
            template <class E, class Heuristic, class Queue>
            void seedStarts(const SearchRequest &q, std::uint8_t *flags, const Heuristic &h, Queue &queue)
            {
                for (CellIndex g : q.goals)
                    flags[g] |= GOAL;
                std::vector<E> starts;
                for (CellIndex s : q.starts)
                {
                    if (flags[s] & SEEN)
                        continue;
                    flags[s] |= SEEN;
                    starts.push_back(makeEntry<E>(h(static_cast<int>(s % q.width), static_cast<int>(s / q.width)), 0.0,
                                                  s, START_DIR));
                }
                queue.seed(starts);
            }

            /** Costly edges (a square root each): the open neighbours' edge costs into \e cost,
                all first, from independent arithmetic the processor overlaps, so that the
                hard-to-predict "improves?" branches of the relaxation wait on no long chain.
                Returns the mask of those neighbours. */
            template <class Kernel>
            [[gnu::always_inline]] inline unsigned openEdgeCosts(const Kernel &k, CellIndex c, unsigned m,
                                                                 const std::uint8_t *flags, const LatticeDeltas &delta,
                                                                 double *cost)
            {
                unsigned open = 0;
                for (unsigned mm = m; mm; mm &= mm - 1)
                {
                    const int d = __builtin_ctz(mm);
                    open |= static_cast<unsigned>(!(flags[delta.neighbour(c, d)] & CLOSED)) << d;
                }
                for (unsigned mm = open; mm; mm &= mm - 1)
                {
                    const int d = __builtin_ctz(mm);
                    cost[d] = k.edge(c, delta.neighbour(c, d), d);
                    // A long edge across a blocked cell costs infinity: no edge.
                    if (kernelDirections<Kernel>() > 8 && !(cost[d] < std::numeric_limits<double>::infinity()))
                        open &= ~(1u << d);
                }
                return open;
            }

            /** Relax the edges from the just-closed entry \e e to its open neighbours: queue each
                neighbour whose cost through \e e improves on what its queue holds for it. */
            template <bool INFORMED, class E, class Kernel, class Heuristic, class Queue>
            [[gnu::always_inline]] inline void relax(const Kernel &k, const E &e, std::uint8_t *flags,
                                                     const LatticeDeltas &delta, const Heuristic &h, Queue &queue,
                                                     int width)
            {
                constexpr bool costly = costlyEdges<Kernel>();
                // Cell coordinates only feed the heuristic: one division per expansion.
                const int ex = INFORMED ? static_cast<int>(e.cell % static_cast<CellIndex>(width)) : 0;
                const int ey = INFORMED ? static_cast<int>(e.cell / static_cast<CellIndex>(width)) : 0;
                const double eg = e.g();
                unsigned m = k.edges(e.cell);
                double cost[kernelDirections<Kernel>()];
                if constexpr (costly)
                    m = openEdgeCosts(k, e.cell, m, flags, delta, cost);
                while (m)
                {
                    const int d = __builtin_ctz(m);
                    m &= m - 1;
                    const CellIndex n = delta.neighbour(e.cell, d);
                    const std::uint8_t fn = flags[n];
                    if (!costly && (fn & CLOSED))
                        continue;
                    const double c = costly ? cost[d] : k.edge(e.cell, n, d);
                    const double g = eg + c;
                    if ((fn & SEEN) && !queue.improves(n, g))
                        continue;
                    const double f = INFORMED ? g + h(ex + objectives::WIDE_DX[d], ey + objectives::WIDE_DY[d]) : g;
                    // An infinite bound (landmarks): no goal is reachable from n.
                    if (INFORMED && f == std::numeric_limits<double>::infinity())
                        continue;
                    flags[n] = static_cast<std::uint8_t>(fn | SEEN);
                    queue.push(makeEntry<E>(f, g, n, static_cast<std::uint8_t>(d)));
                }
            }

            /** The result of reaching goal entry \e e: the cheapest goal the queue holds (with
                several goal cells a bucket queue may hold a cheaper one in the bucket served,
                arrival order), closed. */
            template <bool WIDE, class E, class Queue>
            SearchResult found(const Queue &queue, const E &e, std::uint8_t *flags, std::uint8_t *dirs,
                               SearchResult result)
            {
                const E best = queue.cheapestGoal(e);
                if (best.cell != e.cell)
                    flags[best.cell] = closed<WIDE>(flags[best.cell], best.dir, dirs, best.cell);
                result.outcome = Outcome::FOUND;
                result.goal = best.cell;
                result.cost = best.g();
                return result;
            }

            /** Best-first search from q.starts to any cell flagged GOAL, on \e queue. Dijkstra
                when \e E is DijkstraEntry, A* otherwise (the kernel's heuristic is consistent, so
                closed cells are final and the first goal popped is optimal). */
            template <class E, class Kernel, class Queue>
            SearchResult search(const Kernel &kernel, const SearchRequest &q, Workspace &ws, Queue &queue,
                                const ompl::base::PlannerTerminationCondition &ptc)
            {
                constexpr bool informed = !std::is_same<E, DijkstraEntry>::value;
                // More than 8 directions: the parent directions go to a byte array of their own.
                constexpr int directions = kernelDirections<Kernel>();
                constexpr bool wide = directions > 8;
                std::uint8_t *const dirs = wide ? ws.wideDirections() : nullptr;
                // A local copy: its pointers stay in registers (the byte stores to flags may
                // alias anything, so members of a referenced kernel are reloaded after each).
                const Kernel k = kernel;
                std::uint8_t *const flags = ws.flags.get();
                const int w = q.width;  // a local for the same reason
                // 1. Set up: neighbour offsets and the heuristic to the goal cells.
                const LatticeDeltas delta(w, directions);
                const auto goalXY = goalCoordinates<informed>(q);
                const GoalHeuristic<informed, Kernel> h{
                    k, w, q.heuristicWeight, q.cellHeuristic, goalXY.data(), goalXY.size(), q.landmarks};
                // 2. Seed the queue with the start cells, flag the goal cells.
                seedStarts<E>(q, flags, h, queue);
                SearchResult result;
                unsigned untilCheck = q.checkInterval;
                while (!queue.empty())
                {
                    // 3. Pop the next entry (least key; in the buckets, any of the bucket served).
                    //    A stale duplicate is skipped here instead of a decrease-key on push.
                    const E e = queue.pop();
                    std::uint8_t fl = flags[e.cell];
                    if (fl & CLOSED)
                        continue;
                    // 4. Close its cell: cost and parent direction are final.
                    fl = closed<wide>(fl, e.dir, dirs, e.cell);
                    flags[e.cell] = fl;
                    ++result.expansions;
                    // 5. A goal cell: done, with the cheapest goal the queue holds.
                    if (fl & GOAL)
                        return found<wide>(queue, e, flags, dirs, result);
                    // 6. Every checkInterval expansions, ask the termination condition.
                    if (--untilCheck == 0)
                    {
                        untilCheck = q.checkInterval;
                        if (ptc())
                        {
                            result.outcome = Outcome::TERMINATED;
                            return result;
                        }
                    }
                    // 7. Relax the edges to its open neighbours.
                    relax<informed>(k, e, flags, delta, h, queue, w);
                }
                // 8. The queue ran dry: no goal cell is reachable.
                result.outcome = Outcome::EXHAUSTED;
                return result;
            }

            /** The share of the heuristic A* gives up for its buckets (AStarQueue). */
            constexpr double ASTAR_SLACK = 1.0 / 64.0;

            /** search() on the queue that serves the request: Dinitz's buckets (DijkstraQueue, or
                AStarQueue for A* of weight 1) whenever the kernel states a positive, finite
                minEdgeCost(); else, and for weighted A* (keys not monotone), a binary heap. */
            template <class Kernel>
            SearchResult search(const Kernel &kernel, const SearchRequest &q, Workspace &ws,
                                const ompl::base::PlannerTerminationCondition &ptc)
            {
                const double minEdge = kernel.minEdgeCost();
                const bool buckets = minEdge > 0.0 && minEdge < std::numeric_limits<double>::infinity();
                if (!q.useHeuristic && buckets)
                {
                    ws.dijkstra.setCells(minEdge, ws.flags.get(), ws.bound.get());
                    return search<DijkstraEntry>(kernel, q, ws, ws.dijkstra, ptc);
                }
                if (!q.useHeuristic)
                {
                    ws.dijkstraHeap.setCells(ws.bound.get());
                    return search<DijkstraEntry>(kernel, q, ws, ws.dijkstraHeap, ptc);
                }
                // A heuristic that may exceed consistency by U per edge (heuristicExcess): weakened
                // by (1 - s), s = max(ASTAR_SLACK, 2U / (c_min + 2U)): the reduced edge costs
                // c - (1 - s)(h(a) - h(b)) >= s c - (1 - s) U >= s (c_min - (1 - s) U / s) > 0,
                // at least s c_min / 2, so A* stays exact, and the buckets' width is s times that
                // least edge cost c_min - (1 - s) U / s >= c_min / 2.
                const double excess = q.heuristicExcess > 0.0 && minEdge > 0.0 ? q.heuristicExcess : 0.0;
                const double slack = std::max(ASTAR_SLACK, 2.0 * excess / (minEdge + 2.0 * excess));
                if (buckets && q.heuristicWeight == 1.0)
                {
                    ws.astar.setCells(minEdge - (1.0 - slack) * excess / slack, slack, ws.flags.get(), ws.bound.get());
                    return search<AStarEntry>(kernel, q, ws, ws.astar, ptc);
                }
                ws.astarHeap.setCells(ws.bound.get());
                if (excess > 0.0)
                {
                    SearchRequest weakened = q;
                    weakened.heuristicWeight *= 1.0 - slack;
                    return search<AStarEntry>(kernel, weakened, ws, ws.astarHeap, ptc);
                }
                return search<AStarEntry>(kernel, q, ws, ws.astarHeap, ptc);
            }

            /** Cells from a start to \e goal, following the parent directions of closed cells. */
            inline std::vector<CellIndex> tracePath(const Workspace &ws, int width, CellIndex goal)
            {
                const LatticeDeltas delta(width, objectives::MAX_DIRECTIONS);
                std::vector<CellIndex> cells{goal};
                CellIndex c = goal;
                while (!(ws.flags[c] & START))
                {
                    c = static_cast<CellIndex>(static_cast<long>(c) - delta.d[ws.parentDirection(c)]);
                    cells.push_back(c);
                }
                std::reverse(cells.begin(), cells.end());
                return cells;
            }
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
