#include "apps/SharedGoals.h"

#include "apps/Interrupt.h"
#include "apps/RunLimits.h"
#include <terraplan/objectives/LatticeView.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

#include <chrono>
#include <cmath>

namespace
{
    /** The goal cell of a point query (integer pixel coordinates, as the lattice's cells). */
    terraplan::objectives::CellIndex goalCellOf(const terraplan::apps::Query &q, int width)
    {
        const auto x = static_cast<terraplan::objectives::CellIndex>(std::floor(q.goal.point[0]));
        const auto y = static_cast<terraplan::objectives::CellIndex>(std::floor(q.goal.point[1]));
        return y * static_cast<terraplan::objectives::CellIndex>(width) + x;
    }

    bool insideMap(const terraplan::apps::Query &q, const terraplan::maps::RoadMap &map)
    {
        const auto &p = q.goal.point;
        return p[0] >= 0 && p[1] >= 0 && p[0] < map.width() && p[1] < map.height();
    }
}  // namespace

terraplan::apps::SharedGoals::SharedGoals(const Problem &problem, const PlanOptions &o,
                                          const std::vector<Query> &queries)
    : problem_(problem), options_(o)
{
    const bool gridPlanner = o.planner == "GridDijkstra" || o.planner == "GridAStar";
    enabled_ = o.sharedGoals && gridPlanner && o.settings.empty() && !o.simplify && o.iterations == 0 &&
               !problem.forVehicle() &&
               dynamic_cast<const objectives::LatticeObjective *>(problem.objective.get()) != nullptr;
    if (!enabled_)
        return;
    for (const auto &q : queries)
        if (insideMap(q, *problem.roads))
            ++goalCount_[goalCellOf(q, problem.roads->width())];
}

bool terraplan::apps::SharedGoals::solve(const Query &q, const ompl::base::ProblemDefinitionPtr &pdef, SolveRun &run)
{
    if (!enabled_ || !insideMap(q, *problem_.roads))
        return false;
    const objectives::CellIndex goal = goalCellOf(q, problem_.roads->width());
    const auto count = goalCount_.find(goal);
    if (count == goalCount_.end() || count->second < 2)
        return false;
    const auto t0 = std::chrono::steady_clock::now();
    auto &field = fields_[goal];
    std::uint64_t expansions = 0;
    if (!field)
    {
        // The same limits as one solve: the time limit (none by default for the grid planners) and Ctrl-C.
        const ompl::base::PlannerTerminationCondition ptc =
            ompl::base::plannerOrTerminationCondition(timeLimitCondition(options_.time), interruptCondition());
        field = std::make_shared<ompl_ext::CostToGoField>(problem_.si, problem_.objective, goal, ptc);
        expansions = field->expansions();
        ++searches_;
        seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!field->complete())
        {
            field.reset();
            fields_.erase(goal);
            goalCount_.erase(goal);  // stopped: the planner answers (and stops) by itself
            return false;
        }
    }
    const ompl::base::State *start = pdef->getStartState(0);
    const auto *goalState = pdef->getGoal()->as<ompl::base::GoalState>()->getState();
    const auto path = field->path(start, goalState);
    run.figures.memoryBytes = field->memoryBytes();
    run.figures.expansions = expansions;
    if (!path)
        run.status = ompl::base::PlannerStatus::ABORT;  // goal unreachable from this start
    else
    {
        const auto &opt = problem_.objective;
        ompl::base::PlannerSolution solution(path);
        solution.setPlannerName(options_.planner);
        // The field's lattice cost (plan scores the path itself): no second pass over the path.
        const ompl::base::Cost cost(field->cost(start));
        solution.setOptimized(opt, cost, opt->isSatisfied(cost));
        pdef->addSolutionPath(solution);
        run.status = ompl::base::PlannerStatus::EXACT_SOLUTION;
    }
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return true;
}
