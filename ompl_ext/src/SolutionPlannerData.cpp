#include <terraplan/ompl_ext/src/SolutionPlannerData.h>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>

void terraplan::ompl_ext::detail::addSolutionPlannerData(ompl::base::PlannerData &data,
                                                         const ompl::base::SpaceInformation &si,
                                                         const ompl::base::ProblemDefinitionPtr &pdef,
                                                         const ompl::geometric::PathGeometric *path)
{
    namespace ob = ompl::base;
    const bool solved = path && path->getStateCount() > 0;
    const ob::State *pathStart = solved ? path->getState(0) : nullptr;
    if (solved)
    {
        const ob::OptimizationObjectivePtr opt =
            pdef && pdef->hasOptimizationObjective() ? pdef->getOptimizationObjective() : nullptr;
        const std::size_t n = path->getStateCount();
        data.addStartVertex(ob::PlannerDataVertex(path->getState(0)));
        data.addGoalVertex(ob::PlannerDataVertex(path->getState(n - 1)));
        for (std::size_t i = 1; i < n; ++i)
        {
            const ob::State *a = path->getState(i - 1), *b = path->getState(i);
            data.addEdge(ob::PlannerDataVertex(a), ob::PlannerDataVertex(b), ob::PlannerDataEdge(),
                         opt ? opt->motionCost(a, b) : ob::Cost(si.distance(a, b)));
        }
    }
    if (!pdef)
        return;
    // Start states the solution does not begin at (all of them, and the goal states, without one).
    for (unsigned i = 0; i < pdef->getStartStateCount(); ++i)
        if (!pathStart || si.distance(pdef->getStartState(i), pathStart) > 0.0)
            data.addStartVertex(ob::PlannerDataVertex(pdef->getStartState(i)));
    if (solved || !pdef->getGoal())
        return;
    const ob::Goal *goal = pdef->getGoal().get();
    if (const auto *gs = dynamic_cast<const ob::GoalState *>(goal))
        data.addGoalVertex(ob::PlannerDataVertex(gs->getState()));
    else if (const auto *gss = dynamic_cast<const ob::GoalStates *>(goal))
        for (std::size_t i = 0; i < gss->getStateCount(); ++i)
            data.addGoalVertex(ob::PlannerDataVertex(gss->getState(i)));
}
