#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_BIDIRECTIONAL_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_BIDIRECTIONAL_H

// Bidirectional Dijkstra over the lattice (search/GridSearch.h's kernels): one search from the
// starts, one from the goals over the reversed edges, each on Dinitz's buckets (DijkstraQueue),
// the side with the lower key served first, until the two least keys add up to the best meeting
// cost. On a road map the two balls of radius d/2 hold far fewer cells than one of radius d:
// GridAStar's search when the octile bound is too weak to prune (see GridPlanner).
//
// Exact, for any starts and goals: every cell closed by one side keeps its exact cost (a double
// per cell and side), the best meeting cost mu is updated when a cell closes on both sides and
// when an edge joins a cell just closed on one side to a cell closed on the other; the search
// stops when floorF + floorB >= mu, floors at or below each queue's least key, or when a queue
// runs dry; then the other side's seeds closed by one side join mu. (If the optimal path P were
// dearer than mu then: if one side closed all of P, it closed the other's seed at its end; else
// take x, the first cell of P not closed forwards, and y, the last not closed backwards: x <= y on
// P would make the floors add up to at most d*; a cell between y and x closed on both sides; x
// right after y: the edge y -> x was checked when the later of the two closed.) I. Pohl, Bi-directional search,
// Machine Intelligence 6, 127-140, 1971; A. V. Goldberg, C. Harrelson, SODA 2005, section 2.

#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/src/search/CellFlags.h>
#include <terraplan/ompl_ext/src/search/CostField.h>
#include <terraplan/ompl_ext/src/search/DijkstraQueue.h>
#include <terraplan/ompl_ext/src/search/GridSearch.h>
#include <terraplan/ompl_ext/src/search/KernelTraits.h>
#include <terraplan/ompl_ext/src/search/SearchEntries.h>
#include <terraplan/ompl_ext/src/search/SearchRequest.h>
#include <terraplan/ompl_ext/src/search/Workspace.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** One side of a bidirectional search: its flags, exact costs of closed cells, queue. */
            struct SearchSide
            {
                std::uint8_t *flags;
                double *g;
                DijkstraQueue *queue;
                bool backward;
            };

            /** The final cost side \e y has for cell \e c (closed), else +inf. */
            [[gnu::always_inline]] inline double labelOf(const SearchSide &y, CellIndex c)
            {
                return y.flags[c] & CLOSED ? y.g[c] : std::numeric_limits<double>::infinity();
            }

            /** A side's seed (a start forwards, a goal backwards): the GOAL bit, unused otherwise
                by the bidirectional search, marks it on its own side. */
            constexpr std::uint8_t SEED = GOAL;

            /** The reversed or forward edges of \e c (backward: edges n -> c as steps c -> n). */
            template <class Kernel>
            [[gnu::always_inline]] inline unsigned sideEdges(const Kernel &k, CellIndex c, int width, int height,
                                                             bool backward)
            {
                if (!backward || symmetricMasks<Kernel>())
                    return k.edges(c);
                return fieldEdges(k, c, width, height, FieldDirection::TO_SOURCES);
            }

            /** Bidirectional Dijkstra from q.starts to q.goals (q.useHeuristic is ignored) on the
                kernel's lattice, which must state a positive, finite minEdgeCost(). The result's
                path holds the cells from a start to a goal, its cost their edge costs summed
                from the start (as a one-way search sums them); expansions count both sides. */
            template <class Kernel>
            SearchResult bidirectionalSearch(const Kernel &kernel, const SearchRequest &q, Workspace &ws,
                                             const ompl::base::PlannerTerminationCondition &ptc)
            {
                const Kernel k = kernel;
                const int w = q.width, h = q.height;
                const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
                ws.reserveBackward(n);
                const double minEdge = k.minEdgeCost();
                ws.dijkstra.setCells(minEdge, ws.flags.get(), ws.bound.get());
                ws.dijkstraB.setCells(minEdge, ws.flagsB.get(), ws.boundB.get());
                SearchSide side[2] = {{ws.flags.get(), ws.gF.get(), &ws.dijkstra, false},
                                      {ws.flagsB.get(), ws.gB.get(), &ws.dijkstraB, true}};
                const LatticeDeltas delta(w);
                const double inf = std::numeric_limits<double>::infinity();
                double mu = inf;
                // The meeting: cell a closed forwards, b backwards, a == b or the edge a -> b.
                CellIndex meetA = 0, meetB = 0;
                bool met = false;
                const std::vector<CellIndex> *seeds[2] = {&q.starts, &q.goals};
                for (int s = 0; s < 2; ++s)
                {
                    std::vector<DijkstraEntry> entries;
                    for (CellIndex c : *seeds[s])
                        if (!(side[s].flags[c] & SEEN))
                        {
                            side[s].flags[c] |= SEEN | SEED;
                            entries.push_back({0.0, c, START_DIR});
                        }
                    side[s].queue->seed(entries);
                }
                SearchResult result;
                unsigned untilCheck = q.checkInterval;
                for (;;)
                {
                    const bool emptyF = side[0].queue->empty(), emptyB = side[1].queue->empty();
                    if (emptyF || emptyB)
                        break;
                    const double floorF = side[0].queue->keyFloor(), floorB = side[1].queue->keyFloor();
                    if (floorF + floorB >= mu)
                        break;
                    SearchSide &x = floorF <= floorB ? side[0] : side[1];
                    SearchSide &y = floorF <= floorB ? side[1] : side[0];
                    const DijkstraEntry e = x.queue->pop();
                    std::uint8_t fl = x.flags[e.cell];
                    if (fl & CLOSED)
                        continue;
                    x.flags[e.cell] = closed(fl, e.dir);
                    x.g[e.cell] = e.f;
                    ++result.expansions;
                    if (--untilCheck == 0)
                    {
                        untilCheck = q.checkInterval;
                        if (ptc())
                        {
                            result.outcome = Outcome::TERMINATED;
                            return result;
                        }
                    }
                    if (const double other = labelOf(y, e.cell); e.f + other < mu)
                    {
                        mu = e.f + other;
                        meetA = meetB = e.cell;
                        met = true;
                    }
                    unsigned m = sideEdges(k, e.cell, w, h, x.backward);
                    while (m)
                    {
                        const int d = __builtin_ctz(m);
                        m &= m - 1;
                        const CellIndex nb = delta.neighbour(e.cell, d);
                        const std::uint8_t fn = x.flags[nb];
                        if (fn & CLOSED)
                            continue;
                        const double c = x.backward ? k.edge(nb, e.cell, oppositeDirection(d)) : k.edge(e.cell, nb, d);
                        const double g = e.f + c;
                        if (const double other = labelOf(y, nb); g + other < mu)
                        {
                            mu = g + other;
                            meetA = x.backward ? nb : e.cell;
                            meetB = x.backward ? e.cell : nb;
                            met = true;
                        }
                        if ((fn & SEEN) && !x.queue->improves(nb, g))
                            continue;
                        x.flags[nb] = static_cast<std::uint8_t>(fn | SEEN);
                        x.queue->push({g, nb, static_cast<std::uint8_t>(d)});
                    }
                }
                // A side may close a whole optimal path, the other's seed included, before the
                // other pops that seed (its queue ran dry first): the seeds closed by the far side.
                for (int s = 0; s < 2; ++s)
                    for (CellIndex c : *seeds[1 - s])
                        if ((side[s].flags[c] & CLOSED) && side[s].g[c] < mu)
                        {
                            mu = side[s].g[c];
                            meetA = meetB = c;
                            met = true;
                        }
                if (!met)
                {
                    result.outcome = Outcome::EXHAUSTED;
                    return result;
                }
                // Forwards: start .. meetA by the parents; backwards: meetB .. goal by the steps.
                std::vector<CellIndex> path{meetA};
                for (CellIndex c = meetA; !(ws.flags[c] & SEED);)
                {
                    c = static_cast<CellIndex>(static_cast<long>(c) - delta.d[ws.flags[c] & DIR_MASK]);
                    path.push_back(c);
                }
                std::reverse(path.begin(), path.end());
                if (meetB != meetA)
                    path.push_back(meetB);
                for (CellIndex c = meetB; !(ws.flagsB[c] & SEED);)
                {
                    c = static_cast<CellIndex>(static_cast<long>(c) - delta.d[ws.flagsB[c] & DIR_MASK]);
                    path.push_back(c);
                }
                double cost = 0.0;
                const CellIndex cw = static_cast<CellIndex>(w);
                for (std::size_t i = 1; i < path.size(); ++i)
                {
                    // The direction from the cells' coordinates (offsets alone coincide when w < 3).
                    const int dx = static_cast<int>(path[i] % cw) - static_cast<int>(path[i - 1] % cw);
                    const int dy = static_cast<int>(path[i] / cw) - static_cast<int>(path[i - 1] / cw);
                    int d = 0;
                    while (d < 7 && (objectives::LATTICE_DX[d] != dx || objectives::LATTICE_DY[d] != dy))
                        ++d;
                    cost += k.edge(path[i - 1], path[i], d);
                }
                result.outcome = Outcome::FOUND;
                result.goal = path.back();
                result.cost = cost;
                result.path = std::move(path);
                return result;
            }
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
