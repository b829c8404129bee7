#include <terraplan/ompl_ext/PathSimplification.h>

#include <ompl/geometric/PathSimplifier.h>

#include <algorithm>

namespace
{
    /** The most path vertices one reduction step replaces by a straight motion. Each vertex tries
        every span up to this length (a motion check and a cost each), so a pass costs
        O(vertices x MAX_SPAN) motions; repeated passes over the reduced path reach further. */
    constexpr std::size_t MAX_SPAN = 64;

    /** Rounds of vertex reduction and shortcutting; each round stops the loop if it changed
        nothing. */
    constexpr int MAX_ROUNDS = 5;

    /** Greedy cost-aware vertex reduction: from each kept vertex, jump to the farthest vertex
        (within MAX_SPAN) whose straight motion is valid and costs no more than the path between
        them. Returns whether vertices were removed. */
    bool reduceVerticesByCost(ompl::geometric::PathGeometric &path, const ompl::base::OptimizationObjective &obj,
                              const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto &si = path.getSpaceInformation();
        const std::vector<ompl::base::State *> &states = path.getStates();
        const std::size_t n = states.size();
        if (n < 3)
            return false;
        std::vector<std::size_t> kept{0};
        std::size_t i = 0;
        while (i + 1 < n)
        {
            std::size_t best = i + 1;
            if (!ptc())
            {
                ompl::base::Cost along = obj.motionCost(states[i], states[i + 1]);
                for (std::size_t j = i + 2; j < n && j <= i + MAX_SPAN; ++j)
                {
                    along = obj.combineCosts(along, obj.motionCost(states[j - 1], states[j]));
                    if (si->checkMotion(states[i], states[j]) &&
                        !obj.isCostBetterThan(along, obj.motionCost(states[i], states[j])))
                        best = j;
                }
            }
            kept.push_back(best);
            i = best;
        }
        if (kept.size() == n)
            return false;
        ompl::geometric::PathGeometric reduced(si);
        for (std::size_t k : kept)
            reduced.append(states[k]);
        path = reduced;
        return true;
    }
}  // namespace

terraplan::ompl_ext::SimplificationResult terraplan::ompl_ext::simplifyWithObjective(
    ompl::geometric::PathGeometric &path, const ompl::base::OptimizationObjectivePtr &objective,
    const ompl::base::PlannerTerminationCondition &ptc, const ompl::base::GoalPtr &goal)
{
    SimplificationResult result;
    const ompl::base::Cost before = path.cost(objective);
    result.costBefore = result.costAfter = before.value();
    if (path.getStateCount() < 3)
        return result;
    ompl::geometric::PathGeometric work(path);
    ompl::geometric::PathSimplifier simplifier(path.getSpaceInformation(), goal, objective);
    bool changed = false;
    for (int round = 0; round < MAX_ROUNDS && !ptc(); ++round)
    {
        const bool reduced = reduceVerticesByCost(work, *objective, ptc);
        // shortcutPath() compares the cost along the path with the shortcut's under the objective
        // (reduceVertices() and collapseCloseVertices() compare nothing).
        const bool shortcut = !ptc() && simplifier.shortcutPath(work);
        if (!reduced && !shortcut)
            break;
        changed = true;
    }
    if (!changed)
        return result;
    const ompl::base::Cost after = work.cost(objective);
    // Kept only if valid and not dearer: the moves above never raise the cost by more than
    // rounding, and this makes sure of it.
    if (objective->isCostBetterThan(before, after) || !work.check())
        return result;
    path = work;
    result.costAfter = after.value();
    result.changed = true;
    return result;
}
