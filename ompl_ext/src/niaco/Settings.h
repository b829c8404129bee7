#ifndef TERRAPLAN_OMPL_EXT_SRC_NIACO_SETTINGS_H
#define TERRAPLAN_OMPL_EXT_SRC_NIACO_SETTINGS_H

// NIACO's parameters as the colony reads them, and their schedules over the iterations
// (docs/niaco.md, "NIACO's changes").

#include <algorithm>
#include <cstdint>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace niaco
            {
                /** Per-iteration decay of the evaporation rate before its floor (the floored recursion). */
                constexpr double RHO_DECAY = 0.95;

                /** The planner's parameters (NIACO's declareParam names in the comments). */
                struct Settings
                {
                    unsigned ants{12};         ///< ants
                    unsigned iterations{40};   ///< iterations: T
                    double alpha{2.0};         ///< alpha
                    double beta{3.0};          ///< beta
                    double q0Start{0.98};      ///< q0_start
                    double q0End{0.7};         ///< q0_end
                    double rhoStart{0.3};      ///< rho_start
                    double rhoMin{0.05};       ///< rho_min
                    double localRho{0.1};      ///< local_rho: xi
                    double deposit{4.0};       ///< deposit: Q
                    double deadPenalty{0.1};   ///< dead_penalty
                    unsigned refineRadius{8};  ///< refine_radius
                    unsigned stepCap{0};       ///< step_cap (0: automatic)

                    /** The schedules' t of iteration \e t: a resumed colony's stay at their ends. */
                    double scheduleTime(std::uint64_t t) const
                    {
                        return double(std::min<std::uint64_t>(t, iterations - 1));
                    }
                    /** q0 at schedule time \e ts: q0_start -> q0_end linearly over T iterations. */
                    double q0(double ts) const
                    {
                        const unsigned T = iterations;
                        return T > 1 ? q0Start + (q0End - q0Start) * ts / double(T - 1) : q0Start;
                    }
                    /** dtau at schedule time \e ts, in units of tau0: Q (1 - t / (2T)) C_greedy / C_best. */
                    double dtau(double ts, double greedyCost, double bestCost) const
                    {
                        const unsigned T = iterations;
                        return deposit * (1.0 - ts / (2.0 * T)) * greedyCost / bestCost;
                    }
                    /** The evaporation rate after \e rho: max(rho_min, 0.95 rho). */
                    double nextRho(double rho) const { return std::max(rhoMin, RHO_DECAY * rho); }
                    /** Steps per ant after a first ant of \e firstSteps steps. */
                    std::uint64_t cap(std::uint64_t firstSteps) const
                    {
                        return stepCap != 0 ? stepCap : 3 * firstSteps + 1000;
                    }
                };
            }  // namespace niaco
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
