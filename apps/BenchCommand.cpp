#include "apps/BenchCommand.h"

#include "apps/BenchConfig.h"
#include "apps/BenchResults.h"
#include "apps/BenchTable.h"
#include "apps/CommandLine.h"
#include "apps/Interrupt.h"
#include "apps/Iterations.h"
#include "apps/PathImage.h"
#include "apps/Phase.h"
#include "apps/ResultsFolder.h"
#include "apps/RunLimits.h"
#include "apps/Simplify.h"
#include "apps/SlurmShard.h"
#include "apps/AtomicFile.h"
#include <terraplan/maps/ElevationMapIO.h>
#include <terraplan/ompl_ext/BenchmarkGlue.h>
#include <terraplan/ompl_ext/BenchmarkLog.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <tuple>
#include <cerrno>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{
    using Points = std::vector<std::array<double, 2>>;
    using Experiments = std::map<std::string, std::vector<ompl::tools::Benchmark::CompleteExperiment>>;

    /** The paper's colours for its planners (B, G, R), distinct others for the rest. */
    std::array<int, 3> plannerColour(const std::string &type, std::size_t index)
    {
        if (type == "GridAStar")
            return {{230, 80, 0}};  // blue
        if (type == "GridDijkstra")
            return {{0, 190, 255}};  // gold
        if (type == "RRTstar")
            return {{30, 30, 220}};  // red
        if (type == "RRTConnect")
            return {{90, 0, 150}};  // dark red: both are red in the paper, but in different tables
        if (type == "NIACO")
            return {{250, 206, 135}};  // light blue
        static const std::array<int, 3> others[] = {{{180, 0, 180}}, {{0, 140, 0}},  {{0, 100, 200}},
                                                    {{120, 120, 0}}, {{60, 60, 60}}, {{200, 100, 255}}};
        return others[index % (sizeof(others) / sizeof(others[0]))];
    }

    /** The summary plot: time, memory and cost per planner from the database (matplotlib). */
    const char *SUMMARY_SCRIPT = R"PY(
import sqlite3, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
db, out = sys.argv[1], sys.argv[2]
con = sqlite3.connect(db)
cols = [r[1] for r in con.execute("PRAGMA table_info(runs)")]
cost = "path_cost" if "path_cost" in cols else None
mem = "planner_memory_bytes" if "planner_memory_bytes" in cols else "memory"
rows = con.execute("SELECT experiments.name, plannerConfigs.name, runs.time, runs.%s, %s FROM runs "
                   "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                   "JOIN experiments ON runs.experimentid = experiments.id" % (mem, "runs." + cost if cost else "NULL")).fetchall()
planners = sorted({r[1].replace("geometric_", "") for r in rows})
queries = sorted({r[0] for r in rows})
fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
for ax, idx, title, log in ((axes[0], 2, "time [s]", True), (axes[1], 3, "planner memory [bytes]", True),
                            (axes[2], 4, "path cost (solved runs)", False)):
    width = 0.8 / max(1, len(queries))
    for qi, q in enumerate(queries):
        vals = []
        for p in planners:
            v = [r[idx] for r in rows if r[0] == q and r[1].replace("geometric_", "") == p and r[idx] is not None]
            v.sort()
            vals.append(v[len(v) // 2] if v else 0)
        ax.bar([i + qi * width for i in range(len(planners))], vals, width, label=q)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(planners))])
    ax.set_xticklabels(planners, rotation=45, ha="right")
    ax.set_title(title + " (median)")
    if log:
        ax.set_yscale("log")
axes[2].legend(fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=110)
)PY";

    /** Runs \e cmd with /bin/sh; its exit code, or -1. Unlike std::system, which ignores SIGINT
        while the child runs, a Ctrl-C meanwhile reaches our handler too: an interrupted
        post-processing step is an interruption (Interrupted), not a failure. */
    int runCommand(const std::string &cmd)
    {
        const char *argv[] = {"sh", "-c", cmd.c_str(), nullptr};
        pid_t pid = 0;
        if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char *const *>(argv), environ) != 0)
            return -1;
        int status = 0;
        while (waitpid(pid, &status, 0) < 0)
            if (errno != EINTR)
                return -1;
        terraplan::apps::throwIfInterrupted();
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    std::string quote(const std::string &s)
    {
        std::string out = "'";
        for (char c : s)
            out += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return out + "'";
    }

    /** FNV-1a of the file's bytes, in hex: shards of one experiment have the same config. */
    std::string fileHash(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::uint64_t h = 1469598103934665603ull;
        char c;
        while (in.get(c))
            h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        std::ostringstream s;
        s << std::hex << std::setw(16) << std::setfill('0') << h;
        return s.str();
    }

    /** What the command line says. */
    struct BenchOptions
    {
        std::string config, output, shardText;
        std::optional<unsigned> runs;
        std::optional<double> time;
        std::optional<std::uint64_t> maxCells;
        bool overwrite{false}, removeStale{false}, noPlots{false};
        unsigned shard{1}, shards{1};
    };

    std::string shardSuffix(const BenchOptions &o)
    {
        return terraplan::apps::shardSuffix(o.shard, o.shards);
    }

    /** The run's progress on stderr: runs done of total, elapsed and remaining. */
    class Progress
    {
    public:
        explicit Progress(std::size_t total) : total_(total), t0_(std::chrono::steady_clock::now()), tty_(::isatty(2))
        {
        }
        void step()
        {
            ++done_;
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
            const double remaining = elapsed / done_ * (total_ - done_);
            std::cerr << (tty_ ? "\r" : "") << "terraplan bench: runs " << done_ << "/" << total_ << ", elapsed "
                      << std::fixed << std::setprecision(1) << elapsed << " s, remaining ~" << remaining << " s"
                      << std::defaultfloat << (tty_ && done_ < total_ ? "" : "\n") << std::flush;
        }
        std::size_t done() const { return done_; }
        std::size_t total() const { return total_; }

    private:
        std::size_t total_, done_{0};
        std::chrono::steady_clock::time_point t0_;
        bool tty_;
    };

    /** One query with every planner through ompl::tools::Benchmark: its log (only the runs that
        finished, if interrupted: then Interrupted is rethrown) and its picture in \e dir. Returns
        the picture's legend (the configurations whose best path it draws). */
    std::vector<std::string> runQuery(const terraplan::apps::BenchConfig &config,
                                      const terraplan::apps::Problem &problem, const terraplan::apps::BenchQuery &q,
                                      const BenchOptions &o, unsigned runsHere, const std::string &dir,
                                      Progress &progress)
    {
        using namespace terraplan;
        const std::string suffix = shardSuffix(o);
        ompl::geometric::SimpleSetup ss(problem.si);
        ompl::base::ScopedState<> s(problem.si), g(problem.si);
        s[0] = q.start[0];
        s[1] = q.start[1];
        g[0] = q.goal[0];
        g[1] = q.goal[1];
        ss.setStartAndGoalStates(s, g);
        ss.setOptimizationObjective(problem.objective);
        ompl::tools::Benchmark bench(ss, q.name);
        bench.addExperimentParameter("map", "VARCHAR", problem.roads->source());
        if (problem.dem)
            bench.addExperimentParameter("dem", "VARCHAR", problem.dem->source());
        bench.addExperimentParameter("query", "VARCHAR", q.startText + " -> " + q.goalText);
        bench.addExperimentParameter("cost_model", "VARCHAR", problem.model);
        bench.addExperimentParameter("shard", "VARCHAR", std::to_string(o.shard) + "/" + std::to_string(o.shards));
        // Each run's iteration budget (reset before every run), or-ed with Benchmark's time limit.
        const auto iterations = std::make_shared<apps::IterationLimit>(config.iterations);
        // Runs are told apart by the planner object that made them, not by its name: a planner may
        // rename itself (OMPL's BIT* calls itself kBITstar when k-nearest).
        std::vector<const ompl::base::Planner *> configured;
        for (const auto &pc : config.planners)
        {
            auto planner = ompl_ext::PlannerRegistry::instance().allocate(pc.type, problem.si);
            configured.push_back(planner.get());
            ompl_ext::applySettings(*planner, pc.settings);
            // A Ctrl-C ends the run in progress too (Benchmark makes the runs' own conditions).
            if (auto *guarded = dynamic_cast<ompl_ext::GuardedPlanner *>(planner.get()))
                guarded->setStopCondition([iterations] { return apps::interruptSignal() != 0 || (*iterations)(); });
            planner->setName(pc.name);
            bench.addPlanner(planner);
        }
        // Best path of each configuration (index in config.planners), for the picture, with its
        // run; with save_paths = all, every solution path (configuration, run, path).
        struct Best
        {
            double cost;
            Points points;
            std::size_t run;
        };
        std::map<std::size_t, Best> best;
        std::map<std::size_t, std::size_t> runsDone;
        std::vector<std::tuple<std::size_t, std::size_t, Points>> allPaths;
        auto pointsOf = [](const ompl::base::PathPtr &solution)
        {
            Points pts;
            const auto *path = solution->as<ompl::geometric::PathGeometric>();
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
            {
                const auto *v = path->getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                pts.push_back({v[0], v[1]});
            }
            return pts;
        };
        ompl_ext::recordRunProperties(
            bench,
            [&](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
            {
                const auto &pdef = planner->getProblemDefinition();
                const auto at = std::find(configured.begin(), configured.end(), planner.get());
                if (at == configured.end())
                    return;  // not one of ours (Benchmark runs only the planners added above)
                const auto index = static_cast<std::size_t>(at - configured.begin());
                if (config.iterations != 0)
                    run["iteration limit reached BOOLEAN"] = std::to_string(iterations->reached());
                const std::size_t runIndex = runsDone[index]++;
                if (config.savePaths == "all" && pdef->hasSolution())  // approximate ones too, as OMPL.app
                    allPaths.emplace_back(index, runIndex, pointsOf(pdef->getSolutionPath()));
                if (!pdef->hasExactSolution())
                    return;
                const Points pts = pointsOf(pdef->getSolutionPath());
                const auto score = problem.score(pts);
                auto record = [&run](const char *key, double v)
                {
                    std::ostringstream text;
                    text << std::setprecision(17) << v;
                    if (std::isfinite(v))
                        run[key] = text.str();
                };
                record("path cost REAL", score.exact);
                record("paper cost REAL", score.paper);
                if (config.simplify)
                    apps::recordSimplifiedRun(problem, *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(),
                                              pdef->getGoal(), run);
                auto &b = best[index];
                if (b.points.empty() || score.exact < b.cost)
                    b = {score.exact, pts, runIndex};
            },
            [&]
            {
                // A run cut short by a signal is no run: it leaves before Benchmark records it.
                apps::throwIfInterrupted();
                progress.step();
            },
            [iterations]
            {
                apps::throwIfInterrupted();
                iterations->reset();
            });
        // Request::simplify off: OMPL's simplifier shortens by length (raising costs); [benchmark]
        // simplify runs ours, with the objective, in the post-run event above.
        ompl::tools::Benchmark::Request request(terraplan::apps::benchmarkMaxTime(config.timeLimit),
                                                terraplan::apps::benchmarkMaxMemory(config.memoryLimit), runsHere, 0.05,
                                                false, false, false);
        ompl::msg::OutputHandler *handler = ompl::msg::getOutputHandler();
        try
        {
            bench.benchmark(request);
        }
        catch (const apps::Interrupted &)
        {
            // Benchmark left its quiet output handler in place; the runs that finished are kept.
            ompl::msg::useOutputHandler(handler);
            bool any = false;
            for (const auto &pe : bench.getRecordedExperimentData().planners)
                any = any || !pe.runs.empty();
            if (any)
                ompl_ext::saveBenchmarkLog(bench, dir + "/logs/" + q.name + suffix + ".log");
            throw;
        }
        ompl_ext::saveBenchmarkLog(bench, dir + "/logs/" + q.name + suffix + ".log");

        std::vector<apps::DrawnPath> drawn;
        std::vector<std::string> legend;
        for (std::size_t index = 0; index < config.planners.size(); ++index)
        {
            const auto &pc = config.planners[index];
            const auto it = best.find(index);
            if (it == best.end())
                continue;
            drawn.push_back({it->second.points, plannerColour(pc.type, index), pc.name});
            legend.push_back(pc.name);
            if (config.savePaths == "shortest")
                allPaths.emplace_back(index, it->second.run, it->second.points);
        }
        // OMPL.app's save_paths: EXPERIMENT_PLANNER_RUN.path, one state "x y" a line.
        for (const auto &[index, run, points] : allPaths)
        {
            std::ostringstream text;
            text << std::setprecision(17);
            for (const auto &p : points)
                text << p[0] << " " << p[1] << "\n";
            fs::create_directories(dir + "/paths");
            apps::writeFileBytes(dir + "/paths/" + q.name + suffix + "_geometric_" + config.planners[index].name + "_" +
                                     std::to_string(run) + ".path",
                                 text.str());
        }
        const auto shade = problem.dem ? maps::hillshadeMap(*problem.dem) : std::vector<std::uint8_t>();
        const std::string picture = dir + "/" + q.name + suffix + ".png";
        apps::writeFileBytes(picture, apps::encodePathImage(picture, *problem.roads, drawn, q.start, q.goal,
                                                            problem.dem ? &shade : nullptr));
        return legend;
    }

    /** The experiments of every log in \e logs, by query (the log's experiment name). */
    Experiments readLogs(const std::vector<std::string> &logs)
    {
        Experiments out;
        for (const auto &log : logs)
        {
            auto exp = terraplan::ompl_ext::readBenchmarkLog(log);
            out[exp.name].push_back(std::move(exp));
        }
        return out;
    }

    /** OMPL's database (and, with \e plots, its plots.pdf and our summary.png) from every log in
        the folder. The tools run inside the folder on relative paths, so that statistics.txt,
        which keeps what they print, names files as they are in the results folder (not the
        working name OUT.running-PID or a temporary path). */
    void statistics(const std::string &dir, const std::vector<std::string> &logs, bool plots)
    {
        std::string files;
        for (const auto &l : logs)
            files += " " + quote("logs/" + fs::path(l).filename().string());
        const std::string in = "cd " + quote(dir) + " && ", out = " >> statistics.txt 2>&1";
        terraplan::apps::writeFileBytes(dir + "/statistics.txt",
                                        "# What ompl_benchmark_statistics" +
                                            std::string(plots ? " and the summary plot script" : "") +
                                            " printed while making this folder (paths relative to it).\n");
        if (runCommand(in + "ompl_benchmark_statistics" + files + " -d benchmark.db" + out) != 0)
            throw std::runtime_error("ompl_benchmark_statistics could not read the logs (see its output in " + dir +
                                     "/statistics.txt)");
        if (!plots)
            return;
        // -p writes <database name>.pdf
        if (runCommand(in + "ompl_benchmark_statistics -d benchmark.db -p" + out) == 0 &&
            fs::exists(dir + "/benchmark.pdf"))
            fs::rename(dir + "/benchmark.pdf", dir + "/plots.pdf");
        else
            std::cerr << "terraplan: warning: ompl_benchmark_statistics could not make the PDF plots (see "
                      << "statistics.txt in the results)" << std::endl;
        terraplan::apps::throwIfInterrupted();
        terraplan::apps::writeFileBytes(dir + "/summary.py", SUMMARY_SCRIPT);
        if (runCommand(in + "/usr/bin/python3 summary.py benchmark.db summary.png" + out) != 0)
            std::cerr << "terraplan: warning: no summary plot (needs Debian's python3-matplotlib; see "
                      << "statistics.txt in the results)" << std::endl;
        fs::remove(dir + "/summary.py");
    }

    BenchOptions parseOptions(const std::vector<std::string> &args, bool &help)
    {
        BenchOptions o;
        po::options_description desc("options");
        desc.add_options()("config", po::value(&o.config), "experiment config (INI)")(
            "output", po::value(&o.output),
            "results folder (default: [benchmark] output, else results/<config name>); must not exist")(
            "overwrite", po::bool_switch(&o.overwrite),
            "replace the results folder if it is one terraplan wrote (and holds nothing else)")(
            "remove-stale", po::bool_switch(&o.removeStale),
            "remove the folders OUT.running-PID left by killed runs into the same output")(
            "shard", po::value(&o.shardText),
            "I/N: run only shard I of N (1 <= I <= N) of the runs; auto: I/N of this Slurm array task")(
            "runs", po::value<std::string>(), "override [benchmark] run_count")(
            "time", po::value<std::string>(), "override [benchmark] time_limit [s] (inf or more than 1e9: no limit)")(
            "max-cells", po::value<std::string>(), "override [problem] max_cells (largest raster accepted)")(
            "no-plots", po::bool_switch(&o.noPlots),
            "no plots.pdf and summary.png (the slow part of a short bench; [benchmark] plots = false)")(
            "help", "print this help");
        po::positional_options_description pos;
        pos.add("config", 1);
        po::variables_map vm;
        po::store(po::command_line_parser(args).options(desc).positional(pos).run(), vm);
        po::notify(vm);
        help = vm.count("help") || o.config.empty();
        if (help)
        {
            std::cout << "usage: terraplan bench CONFIG [--output DIR] [--overwrite] [--shard I/N] [--runs N] "
                         "[--time S] [--max-cells N] [--no-plots]\n"
                      << desc << terraplan::apps::benchConfigFormat();
            if (!vm.count("help"))
                throw std::invalid_argument("bench needs a CONFIG file");
        }
        if (vm.count("runs"))
            o.runs = static_cast<unsigned>(
                terraplan::apps::wholeArgument("--runs", vm["runs"].as<std::string>(), 1, UINT32_MAX));
        if (vm.count("time"))
            o.time = terraplan::apps::timeLimitArgument("--time", vm["time"].as<std::string>());
        if (vm.count("max-cells"))
            o.maxCells = terraplan::apps::wholeArgument("--max-cells", vm["max-cells"].as<std::string>(), 1,
                                                        terraplan::maps::MAX_INDEXABLE_CELLS);
        if (!o.shardText.empty())
        {
            const bool slurm = o.shardText == "auto";
            const auto shard = slurm ? terraplan::apps::slurmArrayShard() : terraplan::apps::shardArgument(o.shardText);
            o.shard = shard.index;
            o.shards = shard.count;
            if (slurm)
            {
                o.shardText = std::to_string(o.shard) + "/" + std::to_string(o.shards);
                std::cerr << "terraplan: note: --shard auto: Slurm array task " << std::getenv("SLURM_ARRAY_TASK_ID")
                          << " runs shard " << o.shardText << std::endl;
            }
        }
        return o;
    }
}  // namespace

int terraplan::apps::benchCommand(const std::vector<std::string> &args)
{
    bool help = false;
    const BenchOptions o = parseOptions(args, help);
    if (help)
        return 0;

    // Everything is checked before the first run.
    const Phase benchmarking("benchmarking " + o.config);
    BenchConfig config = readBenchConfig(o.config);
    if (o.runs)
        config.runCount = *o.runs;
    if (o.time)
        config.timeLimit = *o.time;
    if (o.maxCells)
        config.problem.map.limits.maxCells = *o.maxCells;
    ompl::RNG::setSeed(config.seed + 7919u * (o.shard - 1));  // before any planner makes its RNG
    const Problem problem = checkBenchConfig(config);
    if (!problem.note.empty())
        std::cerr << "terraplan: note: " << problem.note << std::endl;
    // Runs r = 0 .. run_count-1 are dealt round-robin to shards.
    const unsigned runsHere = config.runCount / o.shards + (o.shard - 1 < config.runCount % o.shards ? 1 : 0);
    if (runsHere == 0)
        throw std::invalid_argument("shard " + o.shardText + " has no runs (run_count " +
                                    std::to_string(config.runCount) + ")");
    const std::string output =
        !o.output.empty() ? o.output
                          : (config.output.empty() ? "results/" + fs::path(o.config).stem().string() : config.output);
    if (system("command -v ompl_benchmark_statistics > /dev/null 2>&1") != 0)
        throw std::runtime_error("ompl_benchmark_statistics not found (Debian package ompl-demos)");

    ResultsFolder folder(output, {o.config, fileHash(o.config), o.shards, o.shard}, o.overwrite, o.removeStale);
    catchInterrupts(
        "terraplan bench: stopping (the run in progress ends now) and keeping the finished runs' logs; "
        "signal again to stop at once");
    const std::string suffix = shardSuffix(o);
    Progress progress(config.queries.size() * config.planners.size() * runsHere);
    std::vector<BenchRow> rows;
    std::string pictures;  // one line per picture: the planners it draws
    try
    {
        for (const auto &q : config.queries)
        {
            const auto legend = runQuery(config, problem, q, o, runsHere, folder.work(), progress);
            pictures += "picture " + q.name + suffix + ".png:";
            for (const auto &name : legend)
                pictures += " " + name;
            pictures += legend.empty() ? " no planner solved\n" : "\n";
        }
        throwIfInterrupted();
        // A shard adds to the folder: the other shards' logs and pictures join ours, and the
        // database, plots and table are made from all the logs.
        std::vector<std::string> rebuilt{"benchmark.db", "plots.pdf", "table.csv", "summary.png", "statistics.txt"};
        for (const auto &q : config.queries)
        {
            rebuilt.push_back("logs/" + q.name + suffix + ".log");
            rebuilt.push_back(q.name + suffix + ".png");
        }
        // This shard's saved paths replace those an earlier run of it left (other runs' indices).
        std::error_code noPaths;
        for (const auto &e : fs::directory_iterator(output + "/paths", noPaths))
            for (const auto &q : config.queries)
                if (e.path().filename().string().rfind(q.name + suffix + "_geometric_", 0) == 0)
                    rebuilt.push_back("paths/" + e.path().filename().string());
        folder.inherit(rebuilt);
        rows = writeBenchResults(config, folder.work(), folder.logs(), problem.model == "paper",
                                 config.plots && !o.noPlots);
        throwIfInterrupted();
        folder.commit();
    }
    catch (const Interrupted &)
    {
        const std::string partial = folder.keepPartial();
        const int signal = interruptSignal();
        std::cerr << "terraplan bench: interrupted by " << signalName(signal) << " after " << progress.done() << " of "
                  << progress.total() << " runs; the finished runs' logs are in " << partial
                  << "/logs/ (ompl_benchmark_statistics reads them; remove the folder if not wanted)" << std::endl;
        return 128 + signal;
    }

    std::cout << "results in " << output << "/ (logs/, benchmark.db, "
              << (config.plots && !o.noPlots ? "plots.pdf, summary.png, " : "") << "table.csv, one "
              << "picture per query" << (o.shards > 1 ? " and shard" : "") << ")\n"
              << benchSummaryText(rows) << pictures;
    return 0;
}

std::vector<terraplan::apps::BenchRow> terraplan::apps::writeBenchResults(const BenchConfig &config,
                                                                          const std::string &dir,
                                                                          const std::vector<std::string> &logs,
                                                                          bool paperModel, bool plots)
{
    auto rows = benchRows(config, readLogs(logs), paperModel);
    writeFileBytes(dir + "/table.csv", benchTableCsv(rows));
    statistics(dir, logs, plots);
    return rows;
}

std::string terraplan::apps::configFileHash(const std::string &path)
{
    return fileHash(path);
}

std::string terraplan::apps::shardSuffix(unsigned shard, unsigned shards)
{
    return shards > 1 ? ".shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) : "";
}
