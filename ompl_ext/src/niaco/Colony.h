#ifndef TERRAPLAN_OMPL_EXT_SRC_NIACO_COLONY_H
#define TERRAPLAN_OMPL_EXT_SRC_NIACO_COLONY_H

// NIACO's colony loop over one lattice kernel (docs/niaco.md): the greedy first ant, then T
// iterations of ants walking in worker threads, reduced in ant order, the corridor refinement
// of every new best path and the pheromone updates.

#include <terraplan/ompl_ext/src/niaco/Corridor.h>
#include <terraplan/ompl_ext/src/niaco/Pheromone.h>
#include <terraplan/ompl_ext/src/niaco/Settings.h>
#include <terraplan/ompl_ext/src/niaco/Walker.h>

#include <algorithm>
#include <atomic>
#include <thread>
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
                /** One solve's query, as the colony sees it. */
                struct Run
                {
                    const void *problem;  ///< the problem definition (what a resumed colony must match)
                    const void *lattice;  ///< the lattice view
                    CellIndex start;
                    std::size_t nReach;  ///< cells with a hop count
                    std::uint64_t seed;  ///< of every ant's SplitMix stream
                    bool resume;         ///< continue ws.colony instead of starting a new one
                    int width;
                    unsigned threads;                                // worker threads (ws.workers holds them)
                    const std::vector<std::pair<int, int>> &goalXY;  // goal cells for the heuristic (empty: none)
                };

                /** The planner's progress counters, readable from other threads. */
                struct Progress
                {
                    std::atomic<std::uint64_t> &ants;
                    std::atomic<std::uint64_t> &iterations;
                    std::atomic<double> &bestCost;
                };

                /** What a colony run gave. */
                struct ColonyResult
                {
                    bool reached;   ///< a best path exists (false: stopped before the first ant reached a goal)
                    bool improved;  ///< ws.best is new (a fresh colony, or a better path found)
                };

                /** The colony over one kernel; see runColony(). */
                template <class Kernel>
                class ColonyRunner
                {
                public:
                    ColonyRunner(const Kernel &kernel, const Settings &s, const Run &run, Workspace &ws,
                                 Progress &progress, const ompl::base::PlannerTerminationCondition &ptc)
                        : s_(s),
                          run_(run),
                          ws_(ws),
                          colony_(ws.colony),
                          progress_(progress),
                          ptc_(ptc),
                          walker_(kernel, ws.flags.data(), ws.tau.data(), ws.hop.data(), run.width, run.goalXY, s.alpha,
                                  s.beta)
                    {
                    }

                    ColonyResult run()
                    {
                        ColonyResult result{false, !run_.resume};
                        if (!run_.resume && !firstAnt())
                            return result;
                        result.reached = true;
                        const int radius = static_cast<int>(s_.refineRadius);
                        if (radius > 0)
                            ws_.refined.reserve(std::min<std::size_t>(run_.nReach + 1, 4 * ws_.best.size() + 1024));
                        if (!run_.resume)
                            refineBest();
                        progress_.bestCost = colony_.bestCost;
                        reserveBuffers();
                        pool_.reserve(run_.threads);
                        // T iterations per solve; a resumed colony's schedules stay at their ends (t >= T).
                        const std::uint64_t tEnd = colony_.t + s_.iterations;
                        for (std::uint64_t t = colony_.t; t < tEnd && !stop_; ++t)
                        {
                            if (ptc_())
                                break;
                            if (iterate(t))
                                result.improved = true;
                            if (stop_)
                                break;  // a partial iteration updates no pheromone
                            finishIteration(t);
                        }
                        return result;
                    }

                private:
                    /** The greedy first ant (q0 = 1, uniform pheromone): C_greedy for tau0, the first
                        best path, and the automatic step cap. Tabu and backtracking make it a
                        depth-first search, so it reaches the goal within 2 n_reach steps. */
                    bool firstAnt()
                    {
                        auto &first = ws_.ants[0];
                        walker_.walk(ws_.workers[0], first, run_.start, 1.0, SplitMix(run_.seed, ~0ULL, 0),
                                     2 * run_.nReach + 2, ptc_, stop_);
                        ++progress_.ants;
                        if (!first.reached)
                            return false;
                        ws_.best = first.path;
                        colony_ = Colony{true,      run_.problem,        run_.lattice, run_.start,
                                         ws_.goals, first.cost,          first.cost,   s_.rhoStart,
                                         0,         s_.cap(first.steps), run_.seed};
                        return true;
                    }

                    /** Buffers sized for the best path and the step cap, before the iterations. */
                    void reserveBuffers()
                    {
                        const std::size_t reserve = std::min<std::size_t>(run_.nReach + 1, 4 * ws_.best.size() + 1024);
                        for (auto &a : ws_.ants)
                        {
                            a.path.reserve(reserve);
                            a.dead.reserve(std::min<std::size_t>(run_.nReach + 1, colony_.cap));
                        }
                        ws_.best.reserve(reserve);
                    }

                    /** Corridor refinement of a new best path [ours]: kept when cheaper. */
                    void refineBest()
                    {
                        const int radius = static_cast<int>(s_.refineRadius);
                        if (radius <= 0 || stop_)
                            return;
                        const double c =
                            refineInCorridor(walker_, ws_.workers[0], ws_, ws_.best, radius, ws_.refined, ptc_, stop_);
                        if (c < colony_.bestCost)
                        {
                            colony_.bestCost = c;
                            ws_.best.swap(ws_.refined);
                        }
                    }

                    /** Iteration \e t's ants, walked by the worker threads; true when one improved the
                        best path (then refined). */
                    bool iterate(std::uint64_t t)
                    {
                        const double q0 = s_.q0(s_.scheduleTime(t));
                        for (auto &a : ws_.ants)
                            a.walked = false;
                        const auto work = [&](unsigned tid)
                        {
                            for (unsigned k = tid; k < s_.ants && !stop_.load(std::memory_order_relaxed);
                                 k += run_.threads)
                                walker_.walk(ws_.workers[tid], ws_.ants[k], run_.start, q0, SplitMix(run_.seed, t, k),
                                             colony_.cap, ptc_, stop_);
                        };
                        pool_.clear();
                        for (unsigned tid = 1; tid < run_.threads; ++tid)
                            pool_.emplace_back(work, tid);
                        work(0);
                        for (auto &th : pool_)
                            th.join();
                        const bool improved = reduceAnts();
                        if (improved)
                            refineBest();
                        progress_.bestCost = colony_.bestCost;
                        return improved;
                    }

                    /** The walked ants in ant order (deterministic for any thread count): the first
                        cheapest goal-reaching path beats the best. */
                    bool reduceAnts()
                    {
                        bool improved = false;
                        for (const auto &a : ws_.ants)
                        {
                            if (!a.walked)
                                continue;
                            ++progress_.ants;
                            if (a.reached && a.cost < colony_.bestCost)
                            {
                                colony_.bestCost = a.cost;
                                ws_.best.assign(a.path.begin(), a.path.end());
                                improved = true;
                            }
                        }
                        return improved;
                    }

                    /** The pheromone updates of a completed iteration \e t and the next rho. */
                    void finishIteration(std::uint64_t t)
                    {
                        const double ts = s_.scheduleTime(t);
                        updatePheromone(ws_, {s_.localRho, colony_.rho, s_.deadPenalty,
                                              s_.dtau(ts, colony_.greedyCost, colony_.bestCost)});
                        colony_.rho = s_.nextRho(colony_.rho);
                        colony_.t = t + 1;
                        ++progress_.iterations;
                    }

                    const Settings &s_;
                    const Run &run_;
                    Workspace &ws_;
                    Colony &colony_;
                    Progress &progress_;
                    const ompl::base::PlannerTerminationCondition &ptc_;
                    const Walker<Kernel> walker_;
                    std::atomic<bool> stop_{false};
                    std::vector<std::thread> pool_;
                };

                /** Runs (or, with run.resume, continues) the colony of \e ws over \e kernel for
                    s.iterations iterations or until \e ptc fires. */
                template <class Kernel>
                ColonyResult runColony(const Kernel &kernel, const Settings &s, const Run &run, Workspace &ws,
                                       Progress &progress, const ompl::base::PlannerTerminationCondition &ptc)
                {
                    return ColonyRunner<Kernel>(kernel, s, run, ws, progress, ptc).run();
                }
            }  // namespace niaco
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
