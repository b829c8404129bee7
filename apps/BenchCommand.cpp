#include "apps/BenchCommand.h"

#include "apps/BenchConfig.h"
#include "apps/CommandLine.h"
#include "apps/PathImage.h"
#include "apps/Phase.h"
#include "apps/RunLimits.h"
#include "maps/ElevationMapIO.h"
#include "ompl_ext/BenchmarkGlue.h"
#include "ompl_ext/PlannerRegistry.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{
    using Points = std::vector<std::array<double, 2>>;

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

    double median(std::vector<double> v)
    {
        v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
        if (v.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    double value(const std::map<std::string, std::string> &run, const std::string &key)
    {
        const auto it = run.find(key);
        if (it == run.end() || it->second.empty())
            return std::numeric_limits<double>::quiet_NaN();
        try
        {
            return std::stod(it->second);
        }
        catch (const std::exception &)
        {
            return std::numeric_limits<double>::quiet_NaN();
        }
    }

    std::string num(double v, int precision = 6)
    {
        if (!std::isfinite(v))
            return "";
        std::ostringstream s;
        s << std::setprecision(precision) << v;
        return s.str();
    }

    /** Removes a folder unless released: no partial results folder is left behind. */
    struct FolderGuard
    {
        std::string path;
        bool keep{false};
        ~FolderGuard()
        {
            if (!keep && !path.empty())
            {
                std::error_code ec;
                fs::remove_all(path, ec);
            }
        }
    };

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

    int runCommand(const std::string &cmd)
    {
        const int rc = std::system(cmd.c_str());
        return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    }

    std::string quote(const std::string &s)
    {
        std::string out = "'";
        for (char c : s)
            out += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return out + "'";
    }
}  // namespace

int terraplan::apps::benchCommand(const std::vector<std::string> &args)
{
    std::string configPath, output, shardText, runsText, timeText, maxCellsText;
    po::options_description desc("options");
    desc.add_options()("config", po::value(&configPath), "experiment config (INI)")(
        "output", po::value(&output), "results folder (default: [benchmark] output, else results/<config name>)")(
        "shard", po::value(&shardText), "I/N: run only shard I of N (1 <= I <= N) of the runs")(
        "runs", po::value(&runsText), "override [benchmark] run_count")(
        "time", po::value(&timeText), "override [benchmark] time_limit [s] (inf or more than 1e9: no limit)")(
        "max-cells", po::value(&maxCellsText), "override [problem] max_cells (largest raster accepted)")(
        "help", "print this help");
    po::positional_options_description pos;
    pos.add("config", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(desc).positional(pos).run(), vm);
    po::notify(vm);
    if (vm.count("help") || configPath.empty())
    {
        std::cout
            << "usage: terraplan bench CONFIG [--output DIR] [--shard I/N] [--runs N] [--time S] [--max-cells N]\n"
            << desc;
        return configPath.empty() && !vm.count("help") ? 2 : 0;
    }

    // Everything is checked before the first run.
    const Phase benchmarking("benchmarking " + configPath);
    BenchConfig config = readBenchConfig(configPath);
    if (vm.count("runs"))
        config.runCount = static_cast<unsigned>(wholeArgument("--runs", runsText, 1, UINT32_MAX));
    if (vm.count("time"))
        config.timeLimit = timeLimitArgument("--time", timeText);
    if (vm.count("max-cells"))
        config.problem.map.limits.maxCells = wholeArgument("--max-cells", maxCellsText, 1, maps::MAX_INDEXABLE_CELLS);
    const Shard shardArg = shardText.empty() ? Shard{} : shardArgument(shardText);
    const unsigned shard = shardArg.index, shards = shardArg.count;
    ompl::RNG::setSeed(config.seed + 7919u * (shard - 1));  // before any planner makes its RNG
    const Problem problem = checkBenchConfig(config);
    if (!problem.note.empty())
        std::cerr << "terraplan: note: " << problem.note << std::endl;
    // Runs r = 0 .. run_count-1 are dealt round-robin to shards.
    const unsigned runsHere = config.runCount / shards + (shard - 1 < config.runCount % shards ? 1 : 0);
    if (runsHere == 0)
        throw std::invalid_argument("shard " + shardText + " has no runs (run_count " +
                                    std::to_string(config.runCount) + ")");
    if (output.empty())
        output = config.output.empty() ? "results/" + fs::path(configPath).stem().string() : config.output;
    if (system("command -v ompl_benchmark_statistics > /dev/null 2>&1") != 0)
        throw std::runtime_error("ompl_benchmark_statistics not found (Debian package ompl-demos)");
    const fs::path finalDir(output);
    if (finalDir.has_parent_path() && !fs::exists(finalDir.parent_path()))
        fs::create_directories(finalDir.parent_path());
    FolderGuard tmp{output + ".tmp" + std::to_string(::getpid())};
    fs::remove_all(tmp.path);
    fs::create_directories(tmp.path + "/logs");

    const std::string suffix = shards > 1 ? ".shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) : "";
    const std::size_t total = config.queries.size() * config.planners.size() * runsHere;
    std::size_t done = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const bool tty = ::isatty(2);
    auto progress = [&]
    {
        ++done;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double remaining = elapsed / done * (total - done);
        std::cerr << (tty ? "\r" : "") << "terraplan bench: runs " << done << "/" << total << ", elapsed " << std::fixed
                  << std::setprecision(1) << elapsed << " s, remaining ~" << remaining << " s" << std::defaultfloat
                  << (tty && done < total ? "" : "\n") << std::flush;
    };

    std::ostringstream table;
    table << "query,start,goal,planner,type,runs,solved,cost,paper_cost,time_s,memory_bytes,expansions,cost_ratio\n";
    std::vector<std::string> summaryLines;
    for (const auto &q : config.queries)
    {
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
        bench.addExperimentParameter("shard", "VARCHAR", std::to_string(shard) + "/" + std::to_string(shards));
        std::map<std::string, std::string> typeOf;
        for (const auto &pc : config.planners)
        {
            auto planner = ompl_ext::PlannerRegistry::instance().allocate(pc.type, problem.si);
            ompl_ext::applySettings(*planner, pc.settings);
            planner->setName(pc.name);
            typeOf[pc.name] = pc.type;
            bench.addPlanner(planner);
        }
        // Best path of each planner, for the picture.
        std::map<std::string, std::pair<double, Points>> best;
        ompl_ext::recordRunProperties(
            bench,
            [&](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
            {
                const auto &pdef = planner->getProblemDefinition();
                if (!pdef->hasExactSolution())
                    return;
                const auto *path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
                Points pts;
                for (std::size_t i = 0; i < path->getStateCount(); ++i)
                {
                    const auto *v = path->getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    pts.push_back({v[0], v[1]});
                }
                const auto score = problem.score(pts);
                run["path cost REAL"] = num(score.exact, 17);
                run["paper cost REAL"] = num(score.paper, 17);
                auto &b = best[planner->getName()];
                if (b.second.empty() || score.exact < b.first)
                    b = {score.exact, pts};
            },
            progress);
        ompl::tools::Benchmark::Request request(benchmarkMaxTime(config.timeLimit),
                                                benchmarkMaxMemory(config.memoryLimit), runsHere, 0.05, false, false,
                                                false);
        bench.benchmark(request);
        ompl_ext::saveBenchmarkLog(bench, tmp.path + "/logs/" + q.name + suffix + ".log");

        // Table rows (medians over runs) and the picture of every planner's best path.
        const auto &data = bench.getRecordedExperimentData();
        struct Row
        {
            std::string name;
            std::size_t runs, solved;
            double cost, paper, time, memory, expansions;
        };
        std::vector<Row> rows;
        for (const auto &pe : data.planners)
        {
            std::string name = pe.name;
            if (name.rfind("geometric_", 0) == 0)
                name = name.substr(10);
            std::vector<double> cost, paper, time, memory, expansions;
            std::size_t solved = 0;
            for (const auto &run : pe.runs)
            {
                const double c = value(run, "path cost REAL");
                if (std::isfinite(c))
                    ++solved;
                cost.push_back(c);
                paper.push_back(value(run, "paper cost REAL"));
                time.push_back(value(run, "time REAL"));
                memory.push_back(value(run, "planner memory bytes INTEGER"));
                expansions.push_back(value(run, "expansions INTEGER"));
            }
            rows.push_back({name, pe.runs.size(), solved, median(cost), median(paper), median(time), median(memory),
                            median(expansions)});
        }
        // The ratio is taken in the model the planners optimised (the paper model when cost =
        // paper): another model's cost would rank optimal paths as if they were not.
        const bool paperModel = problem.model == "paper";
        auto optimised = [&](const Row &r) { return paperModel ? r.paper : r.cost; };
        double bestCost = std::numeric_limits<double>::infinity();
        for (const auto &r : rows)
            if (std::isfinite(optimised(r)))
                bestCost = std::min(bestCost, optimised(r));
        for (const auto &r : rows)
        {
            const double ratio = std::isfinite(optimised(r)) ? optimised(r) / bestCost : NAN;
            table << q.name << ",\"" << q.startText << "\",\"" << q.goalText << "\"," << r.name << "," << typeOf[r.name]
                  << "," << r.runs << "," << r.solved << "," << num(r.cost, 10) << "," << num(r.paper, 10) << ","
                  << num(r.time) << "," << num(r.memory, 12) << "," << num(r.expansions, 12) << "," << num(ratio, 6)
                  << "\n";
            std::ostringstream line;
            line << std::left << std::setw(16) << q.name << " " << std::setw(18) << r.name << std::right << std::setw(8)
                 << (std::to_string(r.solved) + "/" + std::to_string(r.runs)) << std::setw(14) << num(r.cost, 8)
                 << std::setw(12) << num(r.paper, 8) << std::setw(12) << num(r.time, 4) << std::setw(14)
                 << num(r.memory, 10) << std::setw(8) << num(ratio, 4);
            summaryLines.push_back(line.str());
        }
        std::vector<DrawnPath> drawn;
        std::size_t index = 0;
        for (const auto &pc : config.planners)
        {
            const auto it = best.find(pc.name);
            if (it != best.end())
                drawn.push_back({it->second.second, plannerColour(pc.type, index), pc.name});
            ++index;
        }
        const auto shade = problem.dem ? maps::hillshadeMap(*problem.dem) : std::vector<std::uint8_t>();
        writePathImage(tmp.path + "/" + q.name + suffix + ".png", *problem.roads, drawn, q.start, q.goal,
                       problem.dem ? &shade : nullptr);
    }
    {
        std::ofstream csv(tmp.path + "/table" + suffix + ".csv");
        csv << table.str();
        if (!csv)
            throw std::runtime_error(tmp.path + "/table.csv: cannot write");
    }

    // OMPL's own database and plots, then our summary picture from the database.
    std::string logs;
    for (const auto &q : config.queries)
        logs += " " + quote(tmp.path + "/logs/" + q.name + suffix + ".log");
    const std::string db = tmp.path + "/benchmark" + suffix + ".db";
    if (runCommand("ompl_benchmark_statistics" + logs + " -d " + quote(db) + " > " +
                   quote(tmp.path + "/statistics.txt") + " 2>&1") != 0)
        throw std::runtime_error("ompl_benchmark_statistics could not read the logs (see its output in " + tmp.path +
                                 "/statistics.txt)");
    // -p writes <database name>.pdf
    if (runCommand("ompl_benchmark_statistics -d " + quote(db) + " -p >> " + quote(tmp.path + "/statistics.txt") +
                   " 2>&1") == 0 &&
        fs::exists(tmp.path + "/benchmark" + suffix + ".pdf"))
        fs::rename(tmp.path + "/benchmark" + suffix + ".pdf", tmp.path + "/plots" + suffix + ".pdf");
    else
        std::cerr << "terraplan: warning: ompl_benchmark_statistics could not make the PDF plots (see " << output
                  << "/statistics.txt)" << std::endl;
    {
        std::ofstream py(tmp.path + "/summary.py");
        py << SUMMARY_SCRIPT;
    }
    if (runCommand("/usr/bin/python3 " + quote(tmp.path + "/summary.py") + " " + quote(db) + " " +
                   quote(tmp.path + "/summary" + suffix + ".png") + " >> " + quote(tmp.path + "/statistics.txt") +
                   " 2>&1") != 0)
        std::cerr << "terraplan: warning: no summary plot (needs Debian's python3-matplotlib; see " << output
                  << "/statistics.txt)" << std::endl;
    fs::remove(tmp.path + "/summary.py");

    // Everything is there: the folder takes its final name.
    if (fs::exists(finalDir))
        fs::remove_all(finalDir);
    fs::rename(tmp.path, finalDir);
    tmp.keep = true;

    std::cout << "results in " << output << "/ (logs/, benchmark" << suffix << ".db, plots" << suffix << ".pdf, table"
              << suffix << ".csv, summary" << suffix << ".png, one picture per query)\n";
    std::cout << std::left << std::setw(16) << "query"
              << " " << std::setw(18) << "planner" << std::right << std::setw(8) << "solved" << std::setw(14) << "cost"
              << std::setw(12) << "paper_cost" << std::setw(12) << "time_s" << std::setw(14) << "memory_B"
              << std::setw(8) << "ratio"
              << "\n";
    for (const auto &l : summaryLines)
        std::cout << l << "\n";
    return 0;
}
