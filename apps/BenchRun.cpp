#include "apps/BenchRun.h"

#include "apps/BenchPicture.h"
#include "apps/BenchResults.h"
#include "apps/Interrupt.h"
#include "apps/Iterations.h"
#include "apps/RunLimits.h"
#include "apps/Simplify.h"
#include "apps/VehicleProblem.h"
#include <terraplan/ompl_ext/BenchmarkGlue.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>

namespace
{
    using namespace terraplan::apps;
    using Benchmark = ompl::tools::Benchmark;

    std::string real17(double v)
    {
        std::ostringstream text;
        text << std::setprecision(17) << v;
        return text.str();
    }

    /** The vehicle's parameters as experiment properties (ompl_benchmark_statistics and Planner
        Arena show them): its name for the point too, the rest for a vehicle. */
    void addVehicleParameters(const terraplan::state_spaces::VehicleModel &v, Benchmark &bench)
    {
        bench.addExperimentParameter("vehicle name", "VARCHAR", v.name);
        if (v.isPoint())
            return;
        bench.addExperimentParameter("vehicle length", "REAL", real17(v.length));
        bench.addExperimentParameter("vehicle width", "REAL", real17(v.width));
        bench.addExperimentParameter("vehicle turning radius", "REAL", real17(v.turningRadius));
        bench.addExperimentParameter("vehicle reverse", "BOOLEAN", v.reverse ? "1" : "0");
        bench.addExperimentParameter("vehicle reverse factor", "REAL", real17(v.reverseFactor));
        if (std::isfinite(v.maxGrade))
            bench.addExperimentParameter("vehicle max grade", "REAL", real17(v.maxGrade));
        if (std::isfinite(v.maxRoll))
            bench.addExperimentParameter("vehicle max roll", "REAL", real17(v.maxRoll));
    }

    /** The query's SimpleSetup and the Benchmark on it (which keeps a pointer to it), with the
        experiment's properties. */
    struct QueryBenchmark
    {
        ompl::geometric::SimpleSetup setup;
        Benchmark bench;

        QueryBenchmark(const Problem &problem, const BenchQuery &q, Shard shard)
            : setup(problem.si), bench(setup, q.name)
        {
            const auto pdef = makeQueryProblem(problem, {q.start, q.startHeading}, {q.goal, q.goalHeading});
            ompl::base::ScopedState<> s(problem.si), g(problem.si);
            s = pdef->getStartState(0);
            g = pdef->getGoal()->as<ompl::base::GoalState>()->getState();
            setup.setStartAndGoalStates(s, g);
            setup.setOptimizationObjective(problem.objective);
            bench.addExperimentParameter("map", "VARCHAR", problem.roads->source());
            if (problem.dem)
                bench.addExperimentParameter("dem", "VARCHAR", problem.dem->source());
            bench.addExperimentParameter("query", "VARCHAR", q.startText + " -> " + q.goalText);
            bench.addExperimentParameter("cost_model", "VARCHAR", problem.model);
            bench.addExperimentParameter("shard", "VARCHAR",
                                         std::to_string(shard.index) + "/" + std::to_string(shard.count));
            addVehicleParameters(problem.vehicle, bench);
        }
    };

    /** Adds every configured planner to \e bench; returns them in config order. Runs are told
        apart by the planner object that made them, not by its name: a planner may rename itself
        (OMPL's BIT* calls itself kBITstar when k-nearest). */
    std::vector<const ompl::base::Planner *> addPlanners(const BenchConfig &config, const Problem &problem,
                                                         const std::shared_ptr<IterationLimit> &iterations,
                                                         Benchmark &bench)
    {
        std::vector<const ompl::base::Planner *> configured;
        for (const auto &pc : config.planners)
        {
            auto planner = terraplan::ompl_ext::PlannerRegistry::instance().allocate(pc.type, problem.si);
            configured.push_back(planner.get());
            terraplan::ompl_ext::applySettings(*planner, pc.settings);
            // A Ctrl-C ends the run in progress too (Benchmark makes the runs' own conditions).
            if (auto *guarded = dynamic_cast<terraplan::ompl_ext::GuardedPlanner *>(planner.get()))
                guarded->setStopCondition([iterations] { return interruptSignal() != 0 || (*iterations)(); });
            planner->setName(pc.name);
            bench.addPlanner(planner);
        }
        return configured;
    }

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

    /** What the post-run event keeps of one query's runs: our properties of each run, each
        configuration's best path (for the picture) and, with save_paths = all, every solution. */
    class RunRecorder
    {
    public:
        RunRecorder(const BenchConfig &config, const Problem &problem,
                    std::vector<const ompl::base::Planner *> configured, std::shared_ptr<IterationLimit> iterations)
            : config_(config), problem_(problem), configured_(std::move(configured)), iterations_(std::move(iterations))
        {
        }

        void record(const ompl::base::PlannerPtr &planner, Benchmark::RunProperties &run);

        std::map<std::size_t, BestPath> best;
        std::vector<SavedPath> saved;

    private:
        const BenchConfig &config_;
        const Problem &problem_;
        std::vector<const ompl::base::Planner *> configured_;
        std::shared_ptr<IterationLimit> iterations_;
        std::map<std::size_t, std::size_t> runsDone_;
    };

    void RunRecorder::record(const ompl::base::PlannerPtr &planner, Benchmark::RunProperties &run)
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
            recordSimplifiedRun(problem_, *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(),
                                pdef->getGoal(), run);
        auto &b = best[index];
        if (b.points.empty() || score.exact < b.cost)
            b = {score.exact, pts, runIndex, nullptr};
    }

    /** Benchmark::benchmark, then the log. Interrupted: the runs that finished are logged (if
        any), and Interrupted is rethrown. */
    void runAndLog(Benchmark &bench, const Benchmark::Request &request, const std::string &log)
    {
        ompl::msg::OutputHandler *handler = ompl::msg::getOutputHandler();
        try
        {
            bench.benchmark(request);
        }
        catch (const Interrupted &)
        {
            // Benchmark left its quiet output handler in place; the runs that finished are kept.
            ompl::msg::useOutputHandler(handler);
            bool any = false;
            for (const auto &pe : bench.getRecordedExperimentData().planners)
                any = any || !pe.runs.empty();
            if (any)
                terraplan::ompl_ext::saveBenchmarkLog(bench, log);
            throw;
        }
        terraplan::ompl_ext::saveBenchmarkLog(bench, log);
    }
}  // namespace

std::vector<std::string> terraplan::apps::runBenchQuery(const BenchConfig &config, const Problem &problem,
                                                        const BenchQuery &query, Shard shard, unsigned runs,
                                                        const std::string &dir, BenchProgress &progress)
{
    const std::string suffix = shardSuffix(shard.index, shard.count);
    QueryBenchmark qb(problem, query, shard);
    // Each run's iteration budget (reset before every run), or-ed with Benchmark's time limit.
    const auto iterations = std::make_shared<IterationLimit>(config.iterations);
    RunRecorder recorder(config, problem, addPlanners(config, problem, iterations, qb.bench), iterations);
    ompl_ext::recordRunProperties(
        qb.bench,
        [&recorder](const ompl::base::PlannerPtr &planner, Benchmark::RunProperties &run)
        { recorder.record(planner, run); },
        [&progress]
        {
            // A run cut short by a signal is no run: it leaves before Benchmark records it.
            throwIfInterrupted();
            progress.step();
        },
        [iterations]
        {
            throwIfInterrupted();
            iterations->reset();
        });
    // Request::simplify off: OMPL's simplifier shortens by length (raising costs); [benchmark]
    // simplify runs ours, with the objective, in the post-run event above.
    const Benchmark::Request request(benchmarkMaxTime(config.timeLimit), benchmarkMaxMemory(config.memoryLimit), runs,
                                     0.05, false, false, false);
    runAndLog(qb.bench, request, dir + "/logs/" + query.name + suffix + ".log");
    return writeQueryPicture(config, problem, query, suffix, dir, recorder.best, std::move(recorder.saved));
}
