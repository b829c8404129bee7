#ifndef TERRAPLAN_OMPL_EXT_SRC_NIACO_PHEROMONE_H
#define TERRAPLAN_OMPL_EXT_SRC_NIACO_PHEROMONE_H

// The pheromone updates at the end of a NIACO iteration (docs/niaco.md).

#include <terraplan/ompl_ext/src/niaco/Workspace.h>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace niaco
            {
                /** Floor of the pheromone of dead-end cells [tau0]: low enough to outweigh eta^beta. */
                constexpr float TAU_DEAD_MIN = 1e-6f;

                /** The rates of one iteration's update. */
                struct PheromoneUpdate
                {
                    double localRho;     ///< ACS local update rate xi
                    double rho;          ///< this iteration's evaporation rate rho(t)
                    double deadPenalty;  ///< factor on dead-end cells
                    double dtau;         ///< deposit dtau(t) [tau0]
                };

                /** One iteration's updates of ws.tau (pheromone / tau0), in this order: the ACS local
                    update of every ant's moves in ant order, tau <- (1 - xi) tau + xi; evaporation
                    of every cell above tau0, tau <- max(1, (1 - rho) tau); the dead-end penalty of
                    the cells each ant backtracked out of, tau <- max(1e-6, dead_penalty tau); the
                    deposit rho dtau on every cell of the best path after its start. */
                void updatePheromone(Workspace &ws, const PheromoneUpdate &u);
            }  // namespace niaco
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
