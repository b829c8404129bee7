#ifndef TERRAPLAN_OMPL_EXT_SRC_NIACO_WALKER_H
#define TERRAPLAN_OMPL_EXT_SRC_NIACO_WALKER_H

// One NIACO ant's walk over a lattice kernel (docs/niaco.md: the pseudo-random proportional
// rule, eta, tabu and backtracking).

#include <terraplan/ompl_ext/src/LatticeGeometry.h>
#include <terraplan/ompl_ext/src/niaco/Power.h>
#include <terraplan/ompl_ext/src/niaco/SplitMix.h>
#include <terraplan/ompl_ext/src/niaco/Workspace.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <utility>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace niaco
            {
                /** One ant's walk over a kernel: the pseudo-random proportional rule with tabu and
                    backtracking. Reads the pheromone only; writes its own buffers. */
                template <class Kernel>
                struct Walker
                {
                    const Kernel &kernel;
                    const std::uint8_t *flags;
                    const float *tau;
                    const std::uint32_t *hop;
                    int width;
                    const std::vector<std::pair<int, int>> &goalXY;  // empty: no heuristic
                    double h1;  // heuristic of the cheaper orthogonal step (E-W or N-S: dx != dy)
                    Power powAlpha, powBeta;
                    int offset[8];

                    Walker(const Kernel &k, const std::uint8_t *f, const float *t, const std::uint32_t *hp, int w,
                           const std::vector<std::pair<int, int>> &g, double alpha, double beta)
                        : kernel(k), flags(f), tau(t), hop(hp), width(w), goalXY(g), powAlpha(alpha), powBeta(beta)
                    {
                        h1 = std::min(k.heuristic(0, 0, 1, 0), k.heuristic(0, 0, 0, 1));
                        if (!(h1 > 0.0))
                            h1 = 1.0;  // no usable heuristic: eta from the edge cost alone
                        for (int d = 0; d < 8; ++d)
                            offset[d] = static_cast<int>(latticeOffset(d, w));
                    }

                    /** The heuristic from \e c to the nearest goal (0 without goalXY). */
                    double h(CellIndex c) const
                    {
                        const int x = cellX(c, width), y = cellY(c, width);
                        double best = std::numeric_limits<double>::infinity();
                        for (const auto &g : goalXY)
                            best = std::min(best, kernel.heuristic(x, y, g.first, g.second));
                        return goalXY.empty() ? 0.0 : best;
                    }

                    /** The kernel's cost of a cell path (the one summation of every path's cost). */
                    double pathCost(const std::vector<CellIndex> &p) const
                    {
                        double c = 0.0;
                        for (std::size_t i = 1; i < p.size(); ++i)
                            c += kernel.edge(p[i - 1], p[i], directionOf(p[i - 1], p[i], width));
                        return c;
                    }

                    /** Walk from \e start until a goal cell, a dead start, the step cap or
                        termination (sets \e stop). */
                    void walk(Worker &w, Ant &ant, CellIndex start, double q0, SplitMix rng, std::uint64_t cap,
                              const ompl::base::PlannerTerminationCondition &ptc, std::atomic<bool> &stop) const
                    {
                        ant.walked = true;
                        ant.path.clear();
                        ant.dead.clear();
                        const std::uint32_t gen = w.nextGeneration();
                        std::uint32_t *stamp = w.stamp.data();
                        auto &path = ant.path;
                        path.push_back(start);
                        stamp[start] = gen;
                        std::uint64_t steps = 0;
                        while (!(flags[path.back()] & GOAL) && steps < cap)
                        {
                            ++steps;
                            if (steps % POLL_STEPS == 0 && (stop.load(std::memory_order_relaxed) || ptc()))
                            {
                                stop = true;
                                break;
                            }
                            if (!step(path, ant.dead, stamp, gen, q0, rng))
                                break;
                        }
                        ant.steps = steps;
                        ant.reached = !path.empty() && (flags[path.back()] & GOAL);
                        ant.cost = ant.reached ? pathCost(path) : std::numeric_limits<double>::infinity();
                    }

                private:
                    /** The candidate steps from \e c (unvisited neighbours with a hop count) and their
                        weights tau^alpha eta^beta; returns their number, \e argmax the heaviest. */
                    int candidates(CellIndex c, const std::uint32_t *stamp, std::uint32_t gen, CellIndex *cand,
                                   double *weight, int &argmax, double &sum) const
                    {
                        const double hc = h(c);
                        const double hopc = double(hop[c]);
                        const std::uint8_t mask = kernel.edges(c);
                        int n = 0;
                        argmax = 0;
                        sum = 0.0;
                        for (int d = 0; d < 8; ++d)
                        {
                            if (!(mask & (1u << d)))
                                continue;
                            const CellIndex nb = static_cast<CellIndex>(static_cast<long long>(c) + offset[d]);
                            if (stamp[nb] == gen || hop[nb] == NO_HOP)
                                continue;
                            const double ec = kernel.edge(c, nb, d);
                            // Reduced cost under the straight-line heuristic or under the road-network
                            // (hop) distance, whichever favours the step [ours]: see docs/niaco.md.
                            const double reduced =
                                std::max(0.0, std::min(ec + h(nb) - hc, ec + h1 * (double(hop[nb]) - hopc)));
                            const double wgt = powAlpha(tau[nb]) * powBeta(h1 / (reduced + h1));
                            cand[n] = nb;
                            weight[n] = wgt;
                            if (wgt > weight[argmax])
                                argmax = n;
                            sum += wgt;
                            ++n;
                        }
                        return n;
                    }

                    /** Index of the pick among \e n candidates: the heaviest with probability q0, else
                        drawn in proportion to the weights. */
                    static int pick(int n, const double *weight, int argmax, double sum, double q0, SplitMix &rng)
                    {
                        if (!(n > 1 && rng.uniform() >= q0 && sum > 0.0))
                            return argmax;
                        double r = rng.uniform() * sum;
                        for (int i = 0; i < n; ++i)
                        {
                            r -= weight[i];
                            if (r < 0.0)
                                return i;
                        }
                        return n - 1;
                    }

                    /** One move from path.back(): forward to a picked neighbour, or back out of a dead
                        end (which stays tabu, so the walk never re-enters it). False when the walk
                        backtracked out of its start. */
                    bool step(std::vector<CellIndex> &path, std::vector<CellIndex> &dead, std::uint32_t *stamp,
                              std::uint32_t gen, double q0, SplitMix &rng) const
                    {
                        const CellIndex c = path.back();
                        CellIndex cand[8];
                        double weight[8];
                        int argmax = 0;
                        double sum = 0.0;
                        const int n = candidates(c, stamp, gen, cand, weight, argmax, sum);
                        if (n == 0)
                        {
                            dead.push_back(c);
                            path.pop_back();
                            return !path.empty();
                        }
                        const CellIndex next = cand[pick(n, weight, argmax, sum, q0, rng)];
                        stamp[next] = gen;
                        path.push_back(next);
                        return true;
                    }
                };
            }  // namespace niaco
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
