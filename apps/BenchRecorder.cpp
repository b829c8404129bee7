#include "apps/BenchRecorder.h"

#include "apps/Simplify.h"
#include "apps/VehicleProblem.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace
{
    using namespace terraplan::apps;
    using Benchmark = ompl::tools::Benchmark;

    BenchPoints pointsOf(const ompl::base::PathPtr &solution)
    {
        BenchPoints pts;
        const auto *path = solution->as<ompl::geometric::PathGeometric>();
        const bool vehicle =
            terraplan::state_spaces::vehicleSpaceOf(path->getSpaceInformation()->getStateSpace().get()) != nullptr;
        for (std::size_t i = 0; i < path->getStateCount(); ++i)
        {
            if (vehicle)
            {
                const auto *s = path->getState(i)->as<ompl::base::SE2StateSpace::StateType>();
                pts.push_back({s->getX(), s->getY()});
                continue;
            }
            const auto *v = path->getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            pts.push_back({v[0], v[1]});
        }
        return pts;
    }

    /** \e v as a run property with all its digits, if finite. */
    void recordReal(Benchmark::RunProperties &run, const char *key, double v)
    {
        std::ostringstream text;
        text << std::setprecision(17) << v;
        if (std::isfinite(v))
            run[key] = text.str();
    }

}  // namespace

terraplan::apps::BenchRecorder::BenchRecorder(const BenchConfig &config, const Problem &problem,
                                              std::vector<const ompl::base::Planner *> configured,
                                              std::shared_ptr<IterationLimit> iterations)
    : config_(config), problem_(problem), configured_(std::move(configured)), iterations_(std::move(iterations))
{
}

void terraplan::apps::BenchRecorder::record(const ompl::base::PlannerPtr &planner, Benchmark::RunProperties &run)
{
    const auto &pdef = planner->getProblemDefinition();
    const auto at = std::find(configured_.begin(), configured_.end(), planner.get());
    if (at == configured_.end())
        return;  // not one of ours (Benchmark runs only the planners added)
    const auto index = static_cast<std::size_t>(at - configured_.begin());
    if (config_.iterations != 0)
        run["iteration limit reached BOOLEAN"] = std::to_string(iterations_->reached());
    const std::size_t runIndex = runsDone_[index]++;
    if (config_.savePaths == "all" && pdef->hasSolution())  // approximate ones too, as OMPL.app
        saved.push_back({index, runIndex, pointsOf(pdef->getSolutionPath()),
                         pathYaws(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>())});
    if (!pdef->hasExactSolution())
        return;
    const BenchPoints pts = pointsOf(pdef->getSolutionPath());
    if (problem_.forVehicle())
    {
        // A vehicle's curve: its objective's cost (the step model is the point's; the
        // simplifier is the point's too).
        const auto &path = *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        const auto v = scoreVehicle(problem_, path);
        recordReal(run, "path cost REAL", v.cost);
        recordReal(run, "path length m REAL", v.lengthMetres);
        run["cusps INTEGER"] = std::to_string(v.cusps);
        auto &b = best[index];
        if (b.points.empty() || v.cost < b.cost)
            b = {v.cost, pts, runIndex, std::make_shared<ompl::geometric::PathGeometric>(path)};
        return;
    }
    const auto score = problem_.score(pts);
    recordReal(run, "path cost REAL", score.exact);
    recordReal(run, "paper cost REAL", score.paper);
    if (config_.simplify)
        recordSimplifiedRun(problem_, *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(), pdef->getGoal(),
                            run);
    auto &b = best[index];
    if (b.points.empty() || score.exact < b.cost)
        b = {score.exact, pts, runIndex, nullptr};
}
