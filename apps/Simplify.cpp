#include "apps/Simplify.h"

#include "apps/Interrupt.h"
#include <terraplan/ompl_ext/PathSimplification.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace
{
    /** The score a user reads for the problem's model: the paper step model when the problem
        optimises it, else the exact (or terrain) cost. */
    double mainCost(const terraplan::apps::Problem &problem, const terraplan::objectives::PathScore &s)
    {
        return problem.model == "paper" ? s.paper : s.exact;
    }

    std::string real(double v)
    {
        std::ostringstream text;
        text << std::setprecision(17) << v;
        return text.str();
    }
}  // namespace

std::vector<std::array<double, 2>> terraplan::apps::pathPoints(const ompl::geometric::PathGeometric &path)
{
    std::vector<std::array<double, 2>> pts;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const auto *v = path.getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        pts.push_back({v[0], v[1]});
    }
    return pts;
}

terraplan::apps::SimplifiedPath terraplan::apps::simplifyForProblem(const Problem &problem,
                                                                    const ompl::geometric::PathGeometric &path,
                                                                    const ompl::base::GoalPtr &goal)
{
    SimplifiedPath out{path, {}, {}, false, 0.0, pathPoints(path)};
    out.before = out.after = problem.score(out.points);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = ompl_ext::simplifyWithObjective(out.path, problem.objective, interruptCondition(), goal);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r.changed)
        return out;
    auto points = pathPoints(out.path);
    const auto score = problem.score(points);
    if (!(mainCost(problem, score) <= mainCost(problem, out.before)))
    {
        out.path = path;  // dearer by rounding (or in the scoring model): the planner's path stays
        return out;
    }
    out.points = std::move(points);
    out.after = score;
    out.changed = true;
    return out;
}

void terraplan::apps::recordSimplifiedRun(const Problem &problem, const ompl::geometric::PathGeometric &path,
                                          const ompl::base::GoalPtr &goal, ompl::tools::Benchmark::RunProperties &run)
{
    const SimplifiedPath s = simplifyForProblem(problem, path, goal);
    run["simplification time REAL"] = real(s.seconds);
    run["simplified solution length REAL"] = real(s.path.length());
    run["simplified solution smoothness REAL"] = real(s.path.smoothness());
    run["simplified solution clearance REAL"] = real(s.path.clearance());
    run["simplified solution segments INTEGER"] = std::to_string(s.path.getStateCount() - 1);
    // Our motion validator is exact, so OMPL's "strict" check (a finer resolution) is the same.
    const std::string correct = std::to_string(s.path.check());
    run["simplified correct solution BOOLEAN"] = correct;
    run["simplified correct solution strict BOOLEAN"] = correct;
    if (std::isfinite(s.after.exact))
        run["simplified path cost REAL"] = real(s.after.exact);
    if (std::isfinite(s.after.paper))
        run["simplified paper cost REAL"] = real(s.after.paper);
    run["simplified path changed BOOLEAN"] = std::to_string(s.changed);
}
