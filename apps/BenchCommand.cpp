#include "apps/BenchCommand.h"

#include "apps/BenchConfig.h"
#include "apps/BenchPicture.h"
#include "apps/BenchProgress.h"
#include "apps/BenchResults.h"
#include "apps/BenchRun.h"
#include "apps/BenchTable.h"
#include "apps/CommandLine.h"
#include "apps/Interrupt.h"
#include "apps/PathFile.h"
#include "apps/Phase.h"
#include "apps/ResultsFolder.h"
#include "apps/RunLimits.h"
#include "apps/SlurmShard.h"

#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{
    using namespace terraplan::apps;

    /** What the command line says. */
    struct BenchOptions
    {
        std::string config, output, shardText;
        std::optional<unsigned> runs;
        std::optional<double> time;
        std::optional<std::uint64_t> maxCells;
        bool overwrite{false}, removeStale{false}, noPlots{false};
        unsigned shard{1}, shards{1};

        Shard shardOf() const { return {shard, shards}; }
        std::string suffix() const { return shardSuffix(shard, shards); }
        bool plots(const BenchConfig &experiment) const { return experiment.plots && !noPlots; }
    };

    /** --shard I/N, or auto: this Slurm array task's shard (said on stderr). */
    void readShard(BenchOptions &o)
    {
        if (o.shardText.empty())
            return;
        const bool slurm = o.shardText == "auto";
        const auto shard = slurm ? slurmArrayShard() : shardArgument(o.shardText);
        o.shard = shard.index;
        o.shards = shard.count;
        if (slurm)
        {
            o.shardText = std::to_string(o.shard) + "/" + std::to_string(o.shards);
            std::cerr << "terraplan: note: --shard auto: Slurm array task " << std::getenv("SLURM_ARRAY_TASK_ID")
                      << " runs shard " << o.shardText << std::endl;
        }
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
                      << desc << benchConfigFormat();
            if (!vm.count("help"))
                throw std::invalid_argument("bench needs a CONFIG file");
        }
        if (vm.count("runs"))
            o.runs = static_cast<unsigned>(wholeArgument("--runs", vm["runs"].as<std::string>(), 1, UINT32_MAX));
        if (vm.count("time"))
            o.time = timeLimitArgument("--time", vm["time"].as<std::string>());
        if (vm.count("max-cells"))
            o.maxCells = wholeArgument("--max-cells", vm["max-cells"].as<std::string>(), 1,
                                       terraplan::maps::MAX_INDEXABLE_CELLS);
        readShard(o);
        return o;
    }

    /** The config with the command line's overrides. */
    BenchConfig readConfig(const BenchOptions &o)
    {
        BenchConfig config = readBenchConfig(o.config);
        if (o.runs)
            config.runCount = *o.runs;
        if (o.time)
            config.timeLimit = *o.time;
        if (o.maxCells)
            config.problem.map.limits.maxCells = *o.maxCells;
        return config;
    }

    /** This shard's runs of each planner: runs r = 0 .. run_count-1 are dealt round-robin. */
    unsigned runsOfShard(const BenchConfig &config, const BenchOptions &o)
    {
        const unsigned runs = config.runCount / o.shards + (o.shard - 1 < config.runCount % o.shards ? 1 : 0);
        if (runs == 0)
            throw std::invalid_argument("shard " + o.shardText + " has no runs (run_count " +
                                        std::to_string(config.runCount) + ")");
        return runs;
    }

    /** --output, else [benchmark] output, else results/<config name>. */
    std::string outputFolder(const BenchOptions &o, const BenchConfig &config)
    {
        if (!o.output.empty())
            return o.output;
        return config.output.empty() ? "results/" + fs::path(o.config).stem().string() : config.output;
    }

    /** Every query's runs into \e dir; one line per picture: the planners it draws. */
    std::string runQueries(const BenchConfig &config, const Problem &problem, const BenchOptions &o, unsigned runs,
                           const std::string &dir, BenchProgress &progress)
    {
        std::string pictures;
        for (const auto &q : config.queries)
        {
            const auto legend = runBenchQuery(config, problem, q, o.shardOf(), runs, dir, progress);
            pictures += "picture " + q.name + o.suffix() + ".png:";
            for (const auto &name : legend)
                pictures += " " + name;
            pictures += legend.empty() ? " no planner solved\n" : "\n";
        }
        return pictures;
    }

    /** What this shard's run makes anew in the results folder \e output: a shard adds to the
        folder, the other shards' logs and pictures join ours, and the database, plots and table
        are made from all the logs. */
    std::vector<std::string> rebuiltFiles(const BenchConfig &config, const BenchOptions &o, const std::string &output)
    {
        std::vector<std::string> rebuilt{"benchmark.db", "plots.pdf",      "table.csv",
                                         "summary.png",  "statistics.txt", benchPathsFile(o.suffix())};
        for (const auto &q : config.queries)
        {
            rebuilt.push_back("logs/" + q.name + o.suffix() + ".log");
            rebuilt.push_back(q.name + o.suffix() + ".png");
        }
        // This shard's saved paths replace those an earlier run of it left (other runs' indices).
        std::error_code noPaths;
        for (const auto &e : fs::directory_iterator(output + "/paths", noPaths))
            for (const auto &q : config.queries)
                if (e.path().filename().string().rfind(q.name + o.suffix() + "_geometric_", 0) == 0)
                    rebuilt.push_back("paths/" + e.path().filename().string());
        return rebuilt;
    }

    /** After a signal: the finished runs are kept in a partial folder; the exit code. */
    int interrupted(ResultsFolder &folder, const BenchProgress &progress)
    {
        const std::string partial = folder.keepPartial();
        const int signal = interruptSignal();
        std::cerr << "terraplan bench: interrupted by " << signalName(signal) << " after " << progress.done() << " of "
                  << progress.total() << " runs; the finished runs' logs are in " << partial
                  << "/logs/ (ompl_benchmark_statistics reads them; remove the folder if not wanted)" << std::endl;
        return 128 + signal;
    }

    void printResults(const std::string &output, const BenchConfig &config, const BenchOptions &o,
                      const std::vector<BenchRow> &rows, const std::string &pictures, bool georeferenced)
    {
        std::cout << "results in " << output << "/ (logs/, benchmark.db, "
                  << (o.plots(config) ? "plots.pdf, summary.png, " : "") << "table.csv, "
                  << (georeferenced ? benchPathsFile(o.suffix()) + ", " : "") << "one "
                  << "picture per query" << (o.shards > 1 ? " and shard" : "") << ")\n"
                  << benchSummaryText(rows) << pictures;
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
    const BenchConfig config = readConfig(o);
    ompl::RNG::setSeed(config.seed + 7919u * (o.shard - 1));  // before any planner makes its RNG
    const Problem problem = checkBenchConfig(config);
    if (!problem.note.empty())
        std::cerr << "terraplan: note: " << problem.note << std::endl;
    const unsigned runs = runsOfShard(config, o);
    const std::string output = outputFolder(o, config);
    requireBenchmarkStatistics();

    ResultsFolder folder(output, {o.config, configFileHash(o.config), o.shards, o.shard}, o.overwrite, o.removeStale);
    catchInterrupts(
        "terraplan bench: stopping (the run in progress ends now) and keeping the finished runs' logs; "
        "signal again to stop at once");
    BenchProgress progress(config.queries.size() * config.planners.size() * runs);
    std::vector<BenchRow> rows;
    std::string pictures;
    try
    {
        pictures = runQueries(config, problem, o, runs, folder.work(), progress);
        throwIfInterrupted();
        folder.inherit(rebuiltFiles(config, o, output));
        rows = writeBenchResults(config, folder.work(), folder.logs(), problem.model == "paper", o.plots(config));
        throwIfInterrupted();
        folder.commit();
    }
    catch (const Interrupted &)
    {
        return interrupted(folder, progress);
    }
    printResults(output, config, o, rows, pictures, gridGeoReference(*problem.roads, problem.dem.get()).has_value());
    return 0;
}
