#ifndef TERRAPLAN_OMPL_EXT_SRC_NIACO_WORKSPACE_H
#define TERRAPLAN_OMPL_EXT_SRC_NIACO_WORKSPACE_H

// NIACO's memory: flat per-cell arrays and per-ant buffers, kept between solves, and what a
// later solve() without clear() continues from.

#include <terraplan/ompl_ext/src/search/GridSearch.h>

#include <cstdint>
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
                /** Cell flag: a goal cell can be reached from the cell (it has a hop count). */
                constexpr std::uint8_t REACHABLE = 1;
                /** Cell flag: a goal cell. */
                constexpr std::uint8_t GOAL = 2;
                /** Hop count of a cell from which no goal cell can be reached. */
                constexpr std::uint32_t NO_HOP = std::numeric_limits<std::uint32_t>::max();
                /** Ant steps between polls of the termination condition: a step is ~100 ns, so a
                    poll every 256 steps answers well within 1 ms. */
                constexpr std::uint64_t POLL_STEPS = 256;

                /** A worker thread's tabu stamps. */
                struct Worker
                {
                    std::vector<std::uint32_t> stamp;  ///< tabu: stamp[c] == generation means visited
                    std::uint32_t generation{0};

                    /** A fresh generation: no cell is stamped with it (clears the stamps on wrap-around). */
                    std::uint32_t nextGeneration();
                };

                /** One ant's walk. */
                struct Ant
                {
                    std::vector<CellIndex> path;
                    std::vector<CellIndex> dead;  ///< cells the ant backtracked out of
                    double cost{0.0};
                    std::uint64_t steps{0};
                    bool reached{false};
                    bool walked{false};
                };

                /** What a later solve() without clear() continues from (with tau and best). */
                struct Colony
                {
                    bool valid{false};             ///< a colony ran: tau and best hold its pheromone and best path
                    const void *problem{nullptr};  ///< for this problem definition
                    const void *lattice{nullptr};  ///< and this lattice view (the objective's costs)
                    CellIndex start{0};
                    std::vector<CellIndex> goals;
                    double bestCost{0.0}, greedyCost{0.0};
                    double rho{0.0};       ///< evaporation rate of the next iteration
                    std::uint64_t t{0};    ///< the next iteration's number, counted over all solves
                    std::uint64_t cap{0};  ///< steps per ant
                    std::uint64_t seed{0};
                };

                /** Flat per-cell arrays and per-ant buffers, kept between solves. */
                struct Workspace
                {
                    std::vector<float> tau;           ///< pheromone / tau0 per cell
                    std::vector<std::uint8_t> flags;  ///< REACHABLE | GOAL
                    std::vector<std::uint32_t> hop;   ///< lattice hops to the nearest goal cell (NO_HOP: none)
                    std::vector<CellIndex> queue;     ///< goal-side flood
                    std::vector<Worker> workers;
                    std::vector<Ant> ants;
                    std::vector<CellIndex> best;
                    // Corridor refinement [ours]: the grid planners' search core restricted to the
                    // cells near the best path.
                    std::vector<CellIndex> goals;    ///< the goal cells
                    detail::Workspace grid;          ///< the search's 5 bytes per cell and queue
                    std::vector<CellIndex> refined;  ///< the corridor's cheapest path
                    Colony colony;

                    /** Bytes held (capacities), the planner's memoryBytes(). */
                    std::size_t bytes() const;
                };
            }  // namespace niaco
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
