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
#include <iostream>
#include <map>
#include <memory>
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

    /** Request::simplify off: OMPL's simplifier shortens by length (raising costs); [benchmark]
        simplify runs ours, with the objective, in the post-run event. */
    Benchmark::Request benchRequest(const BenchConfig &config, unsigned runs)
    {
        return Benchmark::Request(benchmarkMaxTime(config.timeLimit), benchmarkMaxMemory(config.memoryLimit), runs,
                                  0.05, false, false, false);
    }

    /** One run of configuration \e index in this (child) process: OMPL's random generator
        seeded with \e seed, a new planner, a Benchmark of it alone, one run; what it recorded, as
        bytes for the parent. */
    std::string runOne(const BenchConfig &config, const Problem &problem, const BenchQuery &query, Shard shard,
                       std::size_t index, std::size_t run, std::uint32_t seed,
                       const std::shared_ptr<IterationLimit> &iterations)
    {
        ompl::msg::OutputHandler *handler = ompl::msg::getOutputHandler();
        ompl::msg::noOutputHandler();
        // Every generator of this run (the planner's, its samplers', the simplifier's) draws from
        // this seed: 1.5.2 reseeds its sequence after saying that seeds were already given out.
        ompl::RNG::setSeed(seed);
        if (run == 0)
            ompl::msg::useOutputHandler(handler);  // the setup's warnings once per configuration
        const auto planner = makePlanner(config.planners[index], problem, iterations);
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
        RunTransfer t{pe.runs[0],   pe.common,    pe.progressPropertyNames,
                      std::nullopt, std::nullopt, std::move(recorder.saved)};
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

    /** A query's experiment, put together planner by planner (in config order) from runs made
        in this process and in child processes, as one Benchmark would have recorded it; then its
        log, picture and saved paths. */
    class QueryExperiment
    {
    public:
        QueryExperiment(const BenchConfig &config, const Problem &problem, const BenchQuery &query, Shard shard,
                        unsigned runs, BenchProgress &progress)
            : config_(config),
              problem_(problem),
              query_(query),
              shard_(shard),
              runs_(runs),
              progress_(progress),
              iterations_(std::make_shared<IterationLimit>(config.iterations))
        {
            QueryBenchmark qb(problem, query, shard);
            exp_.name = query.name;
            exp_.parameters = qb.bench.getRecordedExperimentData().parameters;
            // Once per process: OMPL asks lscpu for the machine's description.
            static const std::string host = ompl::machine::getHostname(), cpuInfo = ompl::machine::getCPUInfo();
            exp_.host = host;
            exp_.cpuInfo = cpuInfo;
            exp_.seed = ompl::RNG::getSeed();
            exp_.maxTime = benchmarkMaxTime(config.timeLimit);
            exp_.maxMem = benchmarkMaxMemory(config.memoryLimit);
            exp_.runCount = runs;
            exp_.startTime = ompl::time::now();
            exp_.planners.resize(config.planners.size());
            for (std::size_t i = 0; i < config.planners.size(); ++i)  // an interrupted log names them all
                exp_.planners[i].name = "geometric_" + config.planners[i].name;
            qb.setup.print(setupInfo_);
            setupInfo_ << std::endl << "Properties of benchmarked planners:" << std::endl;
        }

        /** Every run of configuration \e i, in this process or each in a child process. */
        void runPlanner(std::size_t i, bool isolated)
        {
            if (isolated)
                runIsolated(i);
            else
                runHere(i);
        }

        /** Whether any run was recorded. */
        bool anyRun() const
        {
            for (const auto &pe : exp_.planners)
                if (!pe.runs.empty())
                    return true;
            return false;
        }

        /** The log, logs/<query><shard suffix>.log in \e dir. */
        void writeLog(const std::string &dir)
        {
            exp_.setupInfo = setupInfo_.str();
            exp_.totalDuration = ompl::time::seconds(ompl::time::now() - exp_.startTime);
            terraplan::ompl_ext::writeBenchmarkLog(exp_, dir + "/logs/" + query_.name + suffix() + ".log");
        }

        /** The picture and saved paths; returns the picture's legend. */
        std::vector<std::string> writePicture(const std::string &dir)
        {
            return writeQueryPicture(config_, problem_, query_, suffix(), dir, best_, std::move(saved_));
        }

    private:
        std::string suffix() const { return shardSuffix(shard_.index, shard_.count); }

        void keepBest(std::size_t i, const BestPath &b)
        {
            const auto at = best_.find(i);
            if (at == best_.end() || b.cost < at->second.cost)
                best_[i] = b;
        }

        /** All runs by one Benchmark in this process, as OMPL runs them. */
        void runHere(std::size_t i)
        {
            QueryBenchmark qb(problem_, query_, shard_);
            const auto planner = makePlanner(config_.planners[i], problem_, iterations_);
            planner->printProperties(setupInfo_);
            qb.bench.addPlanner(planner);
            std::vector<const ompl::base::Planner *> configured(config_.planners.size(), nullptr);
            configured[i] = planner.get();
            BenchRecorder recorder(config_, problem_, configured, iterations_);
            recordRuns(qb.bench, recorder, &progress_, iterations_);
            ompl::msg::OutputHandler *handler = ompl::msg::getOutputHandler();
            auto keep = [&]
            {
                const auto &planners = qb.bench.getRecordedExperimentData().planners;
                if (!planners.empty())
                    exp_.planners[i] = planners[0];
                for (const auto &[index, b] : recorder.best)
                    keepBest(index, b);
                saved_.insert(saved_.end(), recorder.saved.begin(), recorder.saved.end());
            };
            try
            {
                qb.bench.benchmark(benchRequest(config_, runs_));
            }
            catch (const Interrupted &)
            {
                // Benchmark left its quiet output handler in place; the runs that finished are kept.
                ompl::msg::useOutputHandler(handler);
                keep();
                throw;
            }
            keep();
        }

        /** Each run in a child process of its own: a planner that crashes the process (OMPL
            1.5.2's BIT*, now and then) or is killed (the out-of-memory killer) costs that run,
            recorded with status Crash, and the bench goes on. Each run draws its seed here, from
            this process's seeded generator, before the fork; the child seeds OMPL's generator
            with it and makes its planner. A fork copies OMPL's seed sequence: without the seed,
            every child would draw the same numbers. */
        void runIsolated(std::size_t i)
        {
            auto &pe = exp_.planners[i];
            // This process's copy of the planner, never run: its properties for the log's setup
            // text, its progress property names until a run reports them, its parameters if no
            // run does.
            const auto prototype = makePlanner(config_.planners[i], problem_, iterations_);
            prototype->printProperties(setupInfo_);
            pe.progressPropertyNames.emplace_back("time REAL");
            for (const auto &property : prototype->getPlannerProgressProperties())
                pe.progressPropertyNames.push_back(property.first);
            std::sort(pe.progressPropertyNames.begin(), pe.progressPropertyNames.end());
            bool reportsProgress = !prototype->getPlannerProgressProperties().empty(), namesFromRun = false;
            for (unsigned j = 0; j < runs_; ++j)
            {
                const auto seed = static_cast<std::uint32_t>(seeds_.uniformInt(1, 1000000000));
                const auto started = ompl::time::now();
                ChildOutcome end;
                std::string failure;
                try
                {
                    end = runInChild(
                        [&]
                        {
                            try
                            {
                                sendToParent(runOne(config_, problem_, query_, shard_, i, j, seed, iterations_));
                            }
                            catch (const Interrupted &)
                            {
                                _exit(130);
                            }
                        });
                    if (!end.finished())
                        failure = "ended the process running it, " + describeEnd(end);
                }
                catch (const std::runtime_error &e)  // no process or pipe
                {
                    failure = std::string("could not run: ") + e.what();
                }
                const double seconds = ompl::time::seconds(ompl::time::now() - started);
                RunTransfer t;
                if (failure.empty())
                    try
                    {
                        t = decodeRunTransfer(end.output, problem_.si);
                    }
                    catch (const std::runtime_error &e)
                    {
                        failure = e.what();
                    }
                if (!failure.empty() && interruptSignal() != 0)
                    throw Interrupted();  // cut short by the signal: no run
                if (failure.empty())
                {
                    if (pe.common.empty())
                        pe.common = t.common;
                    if (!namesFromRun)
                        pe.progressPropertyNames = t.progressNames;  // as the set-up planner reports them
                    namesFromRun = true;
                    reportsProgress = t.progress.has_value();
                    pe.runs.push_back(t.run);
                    if (t.progress)
                        pe.runsProgressData.push_back(*t.progress);
                    if (t.best)
                        keepBest(i, *t.best);
                    saved_.insert(saved_.end(), t.saved.begin(), t.saved.end());
                }
                else
                {
                    std::cerr << "terraplan: warning: run " << j + 1 << " of " << config_.planners[i].name
                              << " on query " << query_.name << " " << failure << ": recorded as status Crash"
                              << std::endl;
                    pe.runs.push_back(crashedRun(end, seconds));
                    if (reportsProgress)
                        pe.runsProgressData.emplace_back();  // the progress rows line up with the runs
                }
                progress_.step();
                throwIfInterrupted();  // after a finished run, which is kept
            }
            if (pe.common.empty())  // no run reported: the parameters as set
            {
                prototype->params().getParams(pe.common);
                problem_.si->params().getParams(pe.common);
            }
        }

        const BenchConfig &config_;
        const Problem &problem_;
        const BenchQuery &query_;
        Shard shard_;
        unsigned runs_;
        BenchProgress &progress_;
        std::shared_ptr<IterationLimit> iterations_;
        ompl::RNG seeds_;  ///< the isolated runs' seeds, from OMPL's seeded sequence
        Benchmark::CompleteExperiment exp_;
        std::ostringstream setupInfo_;
        std::map<std::size_t, BestPath> best_;
        std::vector<SavedPath> saved_;
    };
}  // namespace

std::vector<std::string> terraplan::apps::runBenchQuery(const BenchConfig &config, const Problem &problem,
                                                        const BenchQuery &query, Shard shard, unsigned runs,
                                                        const std::string &dir, BenchProgress &progress)
{
    QueryExperiment experiment(config, problem, query, shard, runs, progress);
    try
    {
        for (std::size_t i = 0; i < config.planners.size(); ++i)
        {
            const bool own = ompl_ext::PlannerRegistry::instance().isOwn(config.planners[i].type);
            experiment.runPlanner(i, config.isolate == "all" || (config.isolate == "ompl" && !own));
        }
    }
    catch (const Interrupted &)
    {
        if (experiment.anyRun())  // the runs that finished are logged
            experiment.writeLog(dir);
        throw;
    }
    experiment.writeLog(dir);
    return experiment.writePicture(dir);
}
