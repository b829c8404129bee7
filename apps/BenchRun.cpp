#include "apps/BenchRun.h"

#include "apps/BenchPicture.h"
#include "apps/BenchRecorder.h"
#include "apps/BenchResults.h"
#include "apps/ChildProcess.h"
#include "apps/Interrupt.h"
#include "apps/Iterations.h"
#include "apps/RunLimits.h"
#include "apps/RunTransfer.h"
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
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/String.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <iostream>
#include <optional>
#include <sstream>
#include <unistd.h>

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

    /** A planner of configuration \e pc, set up as bench runs it: its settings, its name, and a
        stop condition that a Ctrl-C or the iteration budget fires (Benchmark makes the runs' own
        conditions). */
    ompl::base::PlannerPtr makePlanner(const BenchPlanner &pc, const Problem &problem,
                                       const std::shared_ptr<IterationLimit> &iterations)
    {
        auto planner = terraplan::ompl_ext::PlannerRegistry::instance().allocate(pc.type, problem.si);
        terraplan::ompl_ext::applySettings(*planner, pc.settings);
        if (auto *guarded = dynamic_cast<terraplan::ompl_ext::GuardedPlanner *>(planner.get()))
            guarded->setStopCondition([iterations] { return interruptSignal() != 0 || (*iterations)(); });
        planner->setName(pc.name);
        return planner;
    }

    /** Per-run recording on \e bench: \e recorder's properties, a progress step after each run,
        the iteration budget reset before each; a pending Ctrl-C leaves between runs. */
    void recordRuns(Benchmark &bench, BenchRecorder &recorder, BenchProgress *progress,
                    const std::shared_ptr<IterationLimit> &iterations)
    {
        terraplan::ompl_ext::recordRunProperties(
            bench,
            [&recorder](const ompl::base::PlannerPtr &planner, Benchmark::RunProperties &run)
            { recorder.record(planner, run); },
            [progress]
            {
                // A run cut short by a signal is no run: it leaves before Benchmark records it.
                throwIfInterrupted();
                if (progress)
                    progress->step();
            },
            [iterations]
            {
                throwIfInterrupted();
                iterations->reset();
            });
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

    /** Request::simplify off: OMPL's simplifier shortens by length (raising costs); [benchmark]
        simplify runs ours, with the objective, in the post-run event. */
    Benchmark::Request benchRequest(const BenchConfig &config, unsigned runs)
    {
        return Benchmark::Request(benchmarkMaxTime(config.timeLimit), benchmarkMaxMemory(config.memoryLimit), runs,
                                  0.05, false, false, false);
    }

    /** Every run in this process, by one ompl::tools::Benchmark ([benchmark] isolate = false). */
    std::vector<std::string> benchInProcess(const BenchConfig &config, const Problem &problem, const BenchQuery &query,
                                            Shard shard, unsigned runs, const std::string &dir, BenchProgress &progress)
    {
        QueryBenchmark qb(problem, query, shard);
        // Each run's iteration budget (reset before every run), or-ed with Benchmark's time limit.
        const auto iterations = std::make_shared<IterationLimit>(config.iterations);
        std::vector<const ompl::base::Planner *> configured;
        for (const auto &pc : config.planners)
        {
            auto planner = makePlanner(pc, problem, iterations);
            configured.push_back(planner.get());
            qb.bench.addPlanner(planner);
        }
        BenchRecorder recorder(config, problem, configured, iterations);
        recordRuns(qb.bench, recorder, &progress, iterations);
        const std::string suffix = shardSuffix(shard.index, shard.count);
        runAndLog(qb.bench, benchRequest(config, runs), dir + "/logs/" + query.name + suffix + ".log");
        return writeQueryPicture(config, problem, query, suffix, dir, recorder.best, std::move(recorder.saved));
    }

    /** One run of \e planner in this (child) process: a Benchmark of that planner alone, one
        run; what it recorded, as bytes for the parent. */
    std::string runOne(const BenchConfig &config, const Problem &problem, const BenchQuery &query, Shard shard,
                       std::size_t index, std::size_t run, const ompl::base::PlannerPtr &planner,
                       const std::shared_ptr<IterationLimit> &iterations)
    {
        QueryBenchmark qb(problem, query, shard);
        qb.bench.addPlanner(planner);
        std::vector<const ompl::base::Planner *> configured(config.planners.size(), nullptr);
        configured[index] = planner.get();
        BenchRecorder recorder(config, problem, configured, iterations);
        recorder.nextRunIs(index, run);
        recordRuns(qb.bench, recorder, nullptr, iterations);
        qb.bench.benchmark(benchRequest(config, 1));
        const auto &pe = qb.bench.getRecordedExperimentData().planners.at(0);
        if (pe.runs.size() != 1)
            throw std::runtime_error("the run was not recorded");
        RunTransfer t{pe.runs[0], pe.common, std::nullopt, std::nullopt, std::move(recorder.saved)};
        if (!pe.runsProgressData.empty())
            t.progress = pe.runsProgressData[0];
        const auto best = recorder.best.find(index);
        if (best != recorder.best.end())
            t.best = best->second;
        return encodeRunTransfer(t);
    }

    /** The record of a run whose process ended before it reported: status Crash, the time it
        took, how it ended. */
    Benchmark::RunProperties crashedRun(const ChildOutcome &end, double seconds)
    {
        Benchmark::RunProperties run;
        run["time REAL"] = ompl::toString(seconds);
        run["status ENUM"] = std::to_string(static_cast<int>(ompl::base::PlannerStatus::CRASH));
        run["solved BOOLEAN"] = "0";
        if (end.signal != 0)
            run["crash signal INTEGER"] = std::to_string(end.signal);
        return run;
    }

    /** Every run in a child process of its own ([benchmark] isolate = true): a planner that
        crashes the process (OMPL 1.5.2's BIT*, now and then) or is killed (the out-of-memory
        killer) costs that run, recorded with status Crash, and the bench goes on. Each run gets
        a new planner, made here before the fork so that its random-number generator, and those
        the child makes, come from this process's sequence: the runs differ, and a seed
        reproduces them. */
    std::vector<std::string> benchIsolated(const BenchConfig &config, const Problem &problem, const BenchQuery &query,
                                           Shard shard, unsigned runs, const std::string &dir, BenchProgress &progress)
    {
        QueryBenchmark qb(problem, query, shard);
        const auto iterations = std::make_shared<IterationLimit>(config.iterations);
        Benchmark::CompleteExperiment exp;
        exp.name = query.name;
        exp.parameters = qb.bench.getRecordedExperimentData().parameters;
        exp.host = ompl::machine::getHostname();
        exp.cpuInfo = ompl::machine::getCPUInfo();
        exp.seed = ompl::RNG::getSeed();
        exp.maxTime = benchmarkMaxTime(config.timeLimit);
        exp.maxMem = benchmarkMaxMemory(config.memoryLimit);
        exp.runCount = runs;
        exp.startTime = ompl::time::now();
        exp.planners.resize(config.planners.size());
        std::ostringstream setupInfo;
        qb.setup.print(setupInfo);
        setupInfo << std::endl << "Properties of benchmarked planners:" << std::endl;

        std::map<std::size_t, BestPath> best;
        std::vector<SavedPath> saved;
        const std::string suffix = shardSuffix(shard.index, shard.count);
        const std::string log = dir + "/logs/" + query.name + suffix + ".log";
        auto finish = [&]
        {
            exp.setupInfo = setupInfo.str();
            exp.totalDuration = ompl::time::seconds(ompl::time::now() - exp.startTime);
            terraplan::ompl_ext::writeBenchmarkLog(exp, log);
        };
        bool any = false;
        for (std::size_t i = 0; i < config.planners.size(); ++i)
        {
            auto &pe = exp.planners[i];
            for (unsigned j = 0; j < runs; ++j)
            {
                const auto planner = makePlanner(config.planners[i], problem, iterations);
                if (j == 0)
                {
                    pe.name = "geometric_" + planner->getName();
                    planner->printProperties(setupInfo);
                    pe.progressPropertyNames.emplace_back("time REAL");
                    for (const auto &property : planner->getPlannerProgressProperties())
                        pe.progressPropertyNames.push_back(property.first);
                    std::sort(pe.progressPropertyNames.begin(), pe.progressPropertyNames.end());
                }
                const auto started = ompl::time::now();
                const ChildOutcome end = runInChild(
                    [&]
                    {
                        try
                        {
                            sendToParent(runOne(config, problem, query, shard, i, j, planner, iterations));
                        }
                        catch (const Interrupted &)
                        {
                            std::cout.flush();
                            _exit(130);
                        }
                    });
                if (interruptSignal() != 0)
                {
                    // The run was cut short: it is no run. The finished ones are logged.
                    if (any)
                        finish();
                    throw Interrupted();
                }
                const double seconds = ompl::time::seconds(ompl::time::now() - started);
                std::optional<RunTransfer> t;
                if (end.finished())
                    t = decodeRunTransfer(end.output, problem.si);
                if (t)
                {
                    if (pe.common.empty())
                        pe.common = t->common;
                    pe.runs.push_back(t->run);
                    if (t->progress)
                        pe.runsProgressData.push_back(*t->progress);
                    if (t->best && (best.count(i) == 0 || t->best->cost < best[i].cost))
                        best[i] = *t->best;
                    saved.insert(saved.end(), t->saved.begin(), t->saved.end());
                }
                else
                {
                    std::cerr << "terraplan: warning: run " << j + 1 << " of " << config.planners[i].name << " on query "
                              << query.name << " ended the process running it, " << describeEnd(end)
                              << ": recorded as status Crash" << std::endl;
                    pe.runs.push_back(crashedRun(end, seconds));
                    if (!planner->getPlannerProgressProperties().empty())
                        pe.runsProgressData.emplace_back();
                }
                any = true;
                progress.step();
            }
            if (pe.common.empty())  // every run crashed: the parameters as set
            {
                const auto planner = makePlanner(config.planners[i], problem, iterations);
                planner->params().getParams(pe.common);
                problem.si->params().getParams(pe.common);
            }
        }
        finish();
        return writeQueryPicture(config, problem, query, suffix, dir, best, std::move(saved));
    }
}  // namespace

std::vector<std::string> terraplan::apps::runBenchQuery(const BenchConfig &config, const Problem &problem,
                                                        const BenchQuery &query, Shard shard, unsigned runs,
                                                        const std::string &dir, BenchProgress &progress)
{
    if (config.isolate)
        return benchIsolated(config, problem, query, shard, runs, dir, progress);
    return benchInProcess(config, problem, query, shard, runs, dir, progress);
}
