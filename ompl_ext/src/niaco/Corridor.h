#ifndef TERRAPLAN_OMPL_EXT_SRC_NIACO_CORRIDOR_H
#define TERRAPLAN_OMPL_EXT_SRC_NIACO_CORRIDOR_H

// NIACO's corridor refinement [ours] (docs/niaco.md): the grid planners' exact A* over the
// reachable cells near the best path.

#include <terraplan/ompl_ext/src/search/GridSearch.h>
#include <terraplan/ompl_ext/src/LatticeQuery.h>
#include <terraplan/ompl_ext/src/niaco/Walker.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace niaco
            {
                /** A lattice kernel restricted to a corridor: only edges into cells stamped \e gen. */
                template <class Kernel>
                struct CorridorKernel
                {
                    const Kernel &kernel;
                    const std::uint32_t *stamp;
                    std::uint32_t gen;
                    const int *offset;

                    std::uint8_t edges(CellIndex c) const
                    {
                        unsigned m = kernel.edges(c), inside = 0;
                        while (m)
                        {
                            const int d = __builtin_ctz(m);
                            m &= m - 1;
                            if (stamp[static_cast<CellIndex>(static_cast<long long>(c) + offset[d])] == gen)
                                inside |= 1u << d;
                        }
                        return static_cast<std::uint8_t>(inside);
                    }
                    double edge(CellIndex a, CellIndex b, int d) const { return kernel.edge(a, b, d); }
                    double heuristic(int x, int y, int gx, int gy) const { return kernel.heuristic(x, y, gx, gy); }
                    double minEdgeCost() const { return kernel.minEdgeCost(); }
                    static constexpr bool COSTLY_EDGES = costlyEdges<Kernel>();
                };

                /** Stamps with a fresh generation of \e w the reachable cells within Chebyshev
                    distance \e radius of \e path; returns the generation. */
                inline std::uint32_t stampCorridor(Worker &w, const std::uint8_t *flags, int width,
                                                   const std::vector<CellIndex> &path, int radius)
                {
                    const std::uint32_t gen = w.nextGeneration();
                    std::uint32_t *stamp = w.stamp.data();
                    const int height = static_cast<int>(w.stamp.size() / std::size_t(width));
                    for (const CellIndex c : path)
                    {
                        const int cx = cellX(c, width), cy = cellY(c, width);
                        for (int y = std::max(0, cy - radius); y <= std::min(height - 1, cy + radius); ++y)
                            for (int x = std::max(0, cx - radius); x <= std::min(width - 1, cx + radius); ++x)
                            {
                                const CellIndex q = static_cast<CellIndex>(y) * width + static_cast<CellIndex>(x);
                                if (flags[q] & REACHABLE)
                                    stamp[q] = gen;
                            }
                    }
                    return gen;
                }

                /** The cheapest path from path.front() to a goal cell among the reachable cells
                    within Chebyshev distance \e radius of \e path: the grid planners' exact A*
                    (detail::search) over the kernel restricted to that corridor, marked with a fresh
                    tabu generation of \e w. Writes \e out and returns its cost, or infinity when
                    stopped (sets \e stop). */
                template <class Kernel>
                double refineInCorridor(const Walker<Kernel> &walker, Worker &w, Workspace &ws,
                                        const std::vector<CellIndex> &path, int radius, std::vector<CellIndex> &out,
                                        const ompl::base::PlannerTerminationCondition &ptc, std::atomic<bool> &stop)
                {
                    const int width = walker.width;
                    const std::uint32_t gen = stampCorridor(w, walker.flags, width, path, radius);
                    const CorridorKernel<Kernel> corridor{walker.kernel, w.stamp.data(), gen, walker.offset};
                    detail::SearchRequest q;
                    q.width = width;
                    q.height = static_cast<int>(w.stamp.size() / std::size_t(width));
                    q.starts = {path.front()};
                    q.goals = ws.goals;
                    q.useHeuristic = ws.goals.size() <= MAX_HEURISTIC_GOALS;
                    q.checkInterval = POLL_STEPS;
                    ws.grid.reserve(w.stamp.size());
                    const ompl::base::PlannerTerminationCondition halt([&] { return stop.load() || ptc(); });
                    const SearchResult r = search(corridor, q, ws.grid, halt);
                    if (r.outcome == Outcome::TERMINATED)
                    {
                        stop = true;
                        return std::numeric_limits<double>::infinity();
                    }
                    if (r.outcome != Outcome::FOUND)
                        return std::numeric_limits<double>::infinity();  // cannot happen: the path lies in the corridor
                    out = tracePath(ws.grid, width, r.goal);
                    return walker.pathCost(out);  // the same summation as the ants' costs
                }
            }  // namespace niaco
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
