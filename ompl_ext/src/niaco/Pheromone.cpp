#include <terraplan/ompl_ext/src/niaco/Pheromone.h>

#include <algorithm>

void terraplan::ompl_ext::detail::niaco::updatePheromone(Workspace &ws, const PheromoneUpdate &u)
{
    float *tau = ws.tau.data();
    const std::size_t n = ws.tau.size();
    // ACS local update of every ant's moves, in ant order: tau <- (1 - xi) tau + xi tau0.
    const float xi = static_cast<float>(u.localRho);
    for (const auto &a : ws.ants)
        for (std::size_t i = 1; i < a.path.size(); ++i)
            tau[a.path[i]] = (1.0f - xi) * tau[a.path[i]] + xi;
    // NIACO evaporation on every cell, floored at tau0.
    const float keep = static_cast<float>(1.0 - u.rho);
    for (std::size_t c = 0; c < n; ++c)
        if (tau[c] > 1.0f)
            tau[c] = std::max(1.0f, keep * tau[c]);
    // Dead-end penalty [chosen]: cells an ant backtracked out of lose pheromone, so later ants
    // learn to skip the pockets the goal-directed heuristic leads into.
    const float deadKeep = static_cast<float>(u.deadPenalty);
    for (const auto &a : ws.ants)
        for (const CellIndex c : a.dead)
            tau[c] = std::max(TAU_DEAD_MIN, deadKeep * tau[c]);
    // The decreasing deposit along the best-so-far path, proportional to 1 / C_best.
    const float add = static_cast<float>(u.rho * u.dtau);
    for (std::size_t i = 1; i < ws.best.size(); ++i)
        tau[ws.best[i]] += add;
}
