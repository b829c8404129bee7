#ifndef TERRAPLAN_OMPL_EXT_SRC_NIACO_HOP_FLOOD_H
#define TERRAPLAN_OMPL_EXT_SRC_NIACO_HOP_FLOOD_H

// hop(c): the fewest lattice edges from a cell to a goal cell, NIACO's road-network pull
// (docs/niaco.md, "Heuristic eta").

#include <terraplan/ompl_ext/src/niaco/Workspace.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <cstdint>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace niaco
            {
                /** One goal-side breadth-first flood from ws.goals over the lattice's edges followed
                    backwards (p -> c is an edge iff bit d of masks[p] is set, p = c - offset[d]), so
                    one-way edges are respected: ws.hop[c] = fewest lattice steps from c to a goal
                    cell (NO_HOP: none), REACHABLE set in ws.flags (sized width x height) for every
                    cell with a hop count. ws.queue ends holding the reachable cells in flood order.
                    False when \e ptc fired (polled every 65536 cells). */
                bool floodHops(const std::uint8_t *masks, int width, int height, Workspace &ws,
                               const ompl::base::PlannerTerminationCondition &ptc);
            }  // namespace niaco
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
