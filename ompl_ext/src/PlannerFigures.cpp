#include <terraplan/ompl_ext/PlannerFigures.h>

#include <terraplan/ompl_ext/GridAnyAngle.h>
#include <terraplan/ompl_ext/GridPlanner.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/LatticeSE2.h>
#include <terraplan/ompl_ext/NIACO.h>

#include <ompl/base/ProblemDefinition.h>

#include <malloc.h>

namespace
{
    /** The best exact solution's cost: as the planner gave it (PlannerSolution::setOptimized),
        else the path's cost in the objective. OMPL keeps the solutions best first. */
    std::optional<double> bestExactCost(const ompl::base::Planner &planner)
    {
        const auto &pdef = planner.getProblemDefinition();
        if (!pdef || !pdef->hasExactSolution())
            return std::nullopt;
        const auto best = pdef->getSolutions().front();
        if (best.optimized_)
            return best.cost_.value();
        const auto &opt = pdef->getOptimizationObjective();
        if (!opt || !best.path_)
            return std::nullopt;
        return best.path_->cost(opt).value();
    }
}  // namespace

std::size_t terraplan::ompl_ext::heapInUse()
{
    return mallinfo2().uordblks;
}

terraplan::ompl_ext::PlannerFigures terraplan::ompl_ext::plannerFigures(const ompl::base::Planner &planner,
                                                                        std::size_t heapBefore, std::size_t heapAfter)
{
    PlannerFigures f;
    f.memoryBytes = heapAfter > heapBefore ? heapAfter - heapBefore : 0;
    if (const auto *grid = plannerAs<GridPlanner>(planner))
    {
        f.memoryBytes = grid->memoryBytes();
        f.memoryReported = true;
        f.expansions = grid->expansions();
    }
    else if (const auto *anyAngle = plannerAs<GridAnyAngle>(planner))
    {
        f.memoryBytes = anyAngle->memoryBytes();
        f.memoryReported = true;
        f.expansions = anyAngle->expansions();
    }
    else if (const auto *lattice = plannerAs<LatticeSE2>(planner))
    {
        f.memoryBytes = lattice->memoryBytes();
        f.memoryReported = true;
        f.expansions = lattice->expansions();
    }
    else if (const auto *niaco = plannerAs<NIACO>(planner))
    {
        f.memoryBytes = niaco->memoryBytes();
        f.memoryReported = true;
        f.iterations = niaco->iterations();
        f.ants = niaco->antsWalked();
    }
    f.bestCost = bestExactCost(planner);
    return f;
}
