#include "apps/MergeCommand.h"

#include "apps/BenchConfig.h"
#include "apps/BenchPicture.h"
#include "apps/BenchResults.h"
#include "apps/BenchTable.h"
#include "apps/CommandLine.h"
#include "apps/Interrupt.h"
#include "apps/Phase.h"
#include "apps/ResultsFolder.h"
#include <terraplan/maps/TextEscape.h>
#include <terraplan/ompl_ext/BenchmarkLog.h>

#include <boost/program_options.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{
    using terraplan::maps::escapeText;

    /** What the command line says. */
    struct MergeOptions
    {
        std::string output, config;
        std::vector<std::string> shards;  // the shards' results folders
        bool overwrite{false}, removeStale{false}, noPlots{false};
    };

    MergeOptions parseOptions(const std::vector<std::string> &args, bool &help)
    {
        MergeOptions o;
        po::options_description desc("options");
        desc.add_options()("output", po::value(&o.output), "the merged results folder (made; as bench --output)")(
            "config", po::value(&o.config),
            "the experiment's config (default: the one the shards' folders name; its bytes must be those the "
            "shards ran)")("overwrite", po::bool_switch(&o.overwrite),
                           "replace the output if it is a results folder terraplan wrote (and holds nothing else)")(
            "remove-stale", po::bool_switch(&o.removeStale),
            "remove the folders OUT.running-PID left by killed runs into the same output")(
            "no-plots", po::bool_switch(&o.noPlots), "no plots.pdf or summary.png (as the config's plots = false)")(
            "folders", po::value(&o.shards)->multitoken(), "the shards' results folders")("help", "print this help");
        po::positional_options_description pos;
        pos.add("folders", -1);
        po::variables_map vm;
        po::store(po::command_line_parser(args).options(desc).positional(pos).run(), vm);
        po::notify(vm);
        help = vm.count("help") || o.shards.empty() || o.output.empty();
        if (help)
        {
            std::cout << "usage: terraplan merge --output OUT SHARD_DIR... [--config CFG] [--overwrite] [--no-plots]\n"
                         "Merges the results folders of the shards of one experiment (bench --shard I/N, "
                         "e.g. one per Slurm array task) into one.\n"
                      << desc;
            if (!vm.count("help"))
                throw std::invalid_argument(o.shards.empty() ? "merge needs the shards' results folders"
                                                             : "merge needs --output OUT");
        }
        return o;
    }

    /** A log's name in a results folder: <query>.shard-I-of-N.log, or <query>.log unsharded. */
    struct LogName
    {
        std::string query;
        unsigned shard{1}, shards{1};
    };

    std::optional<LogName> parseLogName(const std::string &file)
    {
        const std::string ext = ".log";
        if (file.size() <= ext.size() || file.compare(file.size() - ext.size(), ext.size(), ext) != 0)
            return std::nullopt;
        const std::string stem = file.substr(0, file.size() - ext.size());
        const auto at = stem.rfind(".shard-");
        const auto of = stem.rfind("-of-");
        if (at == std::string::npos || of == std::string::npos || of < at)
            return LogName{stem, 1, 1};
        const auto i = terraplan::apps::parseWhole(stem.substr(at + 7, of - at - 7), 1, UINT32_MAX);
        const auto n = terraplan::apps::parseWhole(stem.substr(of + 4), 1, UINT32_MAX);
        if (!i || !n || *i > *n)
            return std::nullopt;
        return LogName{stem.substr(0, at), static_cast<unsigned>(*i), static_cast<unsigned>(*n)};
    }

    std::string bytes(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    std::string shardText(unsigned shard, unsigned shards)
    {
        return std::to_string(shard) + "/" + std::to_string(shards);
    }

    /** The shards' logs and pictures to copy, checked: one experiment, every shard once. */
    struct Plan
    {
        std::string config, configHash;
        unsigned shards{1};
        std::map<std::string, std::string> files;  // name in the merged folder -> source path
    };

    /** One folder's marker, which must say it holds complete results. */
    terraplan::apps::ResultsMarker completeMarker(const std::string &dir)
    {
        std::error_code ec;
        if (!fs::is_directory(dir, ec))
            throw std::invalid_argument("shard folder " + escapeText(dir) +
                                        (fs::exists(dir, ec) ? " is not a folder" : " does not exist"));
        auto m = terraplan::apps::readResultsMarker(dir);
        if (!m.valid)
            throw std::invalid_argument("shard folder " + escapeText(dir) + " holds no terraplan results (no " +
                                        terraplan::apps::RESULTS_MARKER + " marker)");
        if (m.state != "complete")
            throw std::invalid_argument("shard folder " + escapeText(dir) + " holds no complete results (state " +
                                        escapeText(m.state) +
                                        (m.state == "partial" ? ": the shard was interrupted; run it again"
                                                              : ": the shard is still running, or was killed") +
                                        ")");
        return m;
    }

    /** The shards' markers (in o.shards' order), checked: complete, one experiment. Fills the
        plan's config, its hash and shard count from the first folder, \e first. */
    std::vector<terraplan::apps::ResultsMarker> readMarkers(const MergeOptions &o, Plan &plan, std::string &first)
    {
        std::vector<terraplan::apps::ResultsMarker> markers;
        for (const auto &dir : o.shards)
        {
            auto m = completeMarker(dir);
            if (first.empty())
            {
                first = dir;
                plan.configHash = m.configHash;
                plan.shards = m.shards;
                plan.config = m.config;
            }
            else if (m.configHash != plan.configHash || m.shards != plan.shards)
                throw std::invalid_argument(
                    "shard folders " + escapeText(first) + " and " + escapeText(dir) + " are not of one experiment (" +
                    (m.configHash != plan.configHash
                         ? "configs " + escapeText(plan.config) + " and " + escapeText(m.config) + " differ"
                         : std::to_string(plan.shards) + " and " + std::to_string(m.shards) + " shards") +
                    "); merge the folders of the shards 1/N .. N/N of one config");
            markers.push_back(std::move(m));
        }
        return markers;
    }

    /** The config: named by the shards (as given to them, so from the same folder), or given;
        its bytes must be those the shards ran. */
    terraplan::apps::BenchConfig checkedConfig(const MergeOptions &o, Plan &plan, const std::string &first)
    {
        if (!o.config.empty())
            plan.config = o.config;
        std::error_code ec;
        if (!fs::is_regular_file(plan.config, ec))
            throw std::invalid_argument(o.config.empty()
                                            ? "the shards' config " + escapeText(plan.config) + " (named in " +
                                                  escapeText(first) + "/" + terraplan::apps::RESULTS_MARKER +
                                                  ") is not found from here; give it with --config"
                                            : "--config " + escapeText(plan.config) + " is not a file");
        if (terraplan::apps::configFileHash(plan.config) != plan.configHash)
            throw std::invalid_argument(escapeText(plan.config) + " is not the config the shards in " +
                                        escapeText(first) +
                                        " ran (its bytes differ); give the shards' own config with --config");
        return terraplan::apps::readBenchConfig(plan.config);
    }

    using LogOf = std::map<std::pair<std::string, unsigned>, std::string>;  // (query, shard) -> path

    /** Every log once (an identical copy in two folders is one log), with its picture, into
        plan.files; the logs by query and shard. */
    LogOf collectLogs(const MergeOptions &o, const std::vector<terraplan::apps::ResultsMarker> &markers,
                      const terraplan::apps::BenchConfig &config, Plan &plan)
    {
        std::set<std::string> queries;
        for (const auto &q : config.queries)
            queries.insert(q.name);
        std::error_code ec;
        LogOf logOf;
        for (std::size_t k = 0; k < o.shards.size(); ++k)
        {
            const std::string &dir = o.shards[k];
            for (const auto &rel : markers[k].files)
            {
                if (rel.rfind("logs/", 0) != 0)
                    continue;
                const auto name = parseLogName(rel.substr(5));
                if (!name || name->shards != plan.shards || !queries.count(name->query))
                    throw std::invalid_argument("shard folder " + escapeText(dir) + " holds " + escapeText(rel) +
                                                ", which is no log of a query of " + escapeText(plan.config) + " in " +
                                                std::to_string(plan.shards) + " shards");
                const std::string path = (fs::path(dir) / rel).string();
                if (!fs::is_regular_file(path, ec))
                    throw std::invalid_argument("shard folder " + escapeText(dir) + " lost " + escapeText(rel) +
                                                " (its marker lists it)");
                const auto key = std::make_pair(name->query, name->shard);
                const auto seen = logOf.find(key);
                if (seen != logOf.end())
                {
                    if (bytes(seen->second) != bytes(path))
                        throw std::invalid_argument(
                            "shard " + shardText(name->shard, plan.shards) + " of query " + name->query +
                            " is in two folders with different runs: " + escapeText(seen->second) + " and " +
                            escapeText(path) + "; give each shard's folder once");
                    continue;
                }
                logOf[key] = path;
                plan.files[rel] = path;
                const std::string picture =
                    name->query + terraplan::apps::shardSuffix(name->shard, plan.shards) + ".png";
                if (markers[k].files.count(picture))
                    plan.files[picture] = (fs::path(dir) / picture).string();
                // The shard's best paths (georeferenced maps), as its pictures.
                const std::string paths =
                    terraplan::apps::benchPathsFile(terraplan::apps::shardSuffix(name->shard, plan.shards));
                if (markers[k].files.count(paths))
                    plan.files[paths] = (fs::path(dir) / paths).string();
            }
        }
        return logOf;
    }

    /** Throws unless every shard of every query has its log. */
    void checkEveryShard(const terraplan::apps::BenchConfig &config, const Plan &plan, const LogOf &logOf)
    {
        std::string missing;
        std::size_t count = 0;
        for (unsigned i = 1; i <= plan.shards; ++i)
        {
            std::vector<std::string> lacking;
            for (const auto &q : config.queries)
                if (!logOf.count({q.name, i}))
                    lacking.push_back(q.name);
            if (lacking.empty())
                continue;
            ++count;
            if (count > 10)
                continue;
            missing += (missing.empty() ? "" : ", ") + shardText(i, plan.shards);
            if (lacking.size() < config.queries.size())
            {
                missing += " (query";
                for (const auto &q : lacking)
                    missing += " " + q;
                missing += ")";
            }
        }
        if (count > 0)
            throw std::invalid_argument(std::string(count == 1 ? "shard " : "shards ") + missing +
                                        (count > 10 ? " and " + std::to_string(count - 10) + " more" : "") + " of " +
                                        escapeText(plan.config) + (count == 1 ? " is" : " are") +
                                        " missing from the folders given; run " + (count == 1 ? "it" : "them") +
                                        " (bench --shard I/" + std::to_string(plan.shards) +
                                        ") or give the folders that hold " + (count == 1 ? "it" : "them"));
    }

    /** One experiment also means one time limit and the run counts of one --runs. */
    void checkOneExperiment(const terraplan::apps::BenchConfig &config, const Plan &plan, const LogOf &logOf)
    {
        for (const auto &q : config.queries)
        {
            double time = 0;
            std::string timeLog;
            std::vector<std::size_t> runs;
            for (unsigned i = 1; i <= plan.shards; ++i)
            {
                const std::string &log = logOf.at({q.name, i});
                const auto exp = terraplan::ompl_ext::readBenchmarkLog(log);
                if (i > 1 && exp.maxTime != time)
                    throw std::invalid_argument(escapeText(log) + " ran with a time limit of " +
                                                std::to_string(exp.maxTime) + " s, but " + escapeText(timeLog) +
                                                " with " + std::to_string(time) +
                                                " s: shards of one experiment run with one --time");
                time = exp.maxTime;
                timeLog = log;
                runs.push_back(exp.runCount);
            }
            std::size_t total = 0;
            for (auto r : runs)
                total += r;
            for (unsigned i = 1; i <= plan.shards; ++i)
            {
                const std::size_t expected = total / plan.shards + (i - 1 < total % plan.shards ? 1 : 0);
                if (runs[i - 1] != expected)
                {
                    std::string counts;
                    for (unsigned j = 1; j <= plan.shards && j <= 10; ++j)
                        counts += (j > 1 ? ", " : "") + shardText(j, plan.shards) + " " + std::to_string(runs[j - 1]);
                    throw std::invalid_argument("the shards of query " + q.name + " ran different run counts (" +
                                                counts + (plan.shards > 10 ? ", ..." : "") +
                                                " runs per planner): shards of one experiment run with one --runs");
                }
            }
        }
    }

    Plan planMerge(const MergeOptions &o)
    {
        Plan plan;
        std::string first;  // the folder the others are compared with
        const auto markers = readMarkers(o, plan, first);
        const auto config = checkedConfig(o, plan, first);
        const LogOf logOf = collectLogs(o, markers, config, plan);
        checkEveryShard(config, plan, logOf);
        checkOneExperiment(config, plan, logOf);
        return plan;
    }
}  // namespace

int terraplan::apps::mergeCommand(const std::vector<std::string> &args)
{
    bool help = false;
    const MergeOptions o = parseOptions(args, help);
    if (help)
        return 0;
    const Phase merging("merging shards into " + o.output);
    const Plan plan = planMerge(o);
    const BenchConfig config = readBenchConfig(plan.config);
    const bool plots = config.plots && !o.noPlots;
    requireBenchmarkStatistics();

    // The merged folder is one of this experiment's N shards' folders: a later shard run
    // into it adds to it, and it adds to an existing folder of the same experiment.
    ResultsFolder folder(o.output, {plan.config, plan.configHash, plan.shards, 1}, o.overwrite, o.removeStale);
    catchInterrupts("terraplan merge: stopping; nothing is written");
    std::vector<BenchRow> rows;
    try
    {
        std::vector<std::string> rebuilt{"benchmark.db", "plots.pdf", "table.csv", "summary.png", "statistics.txt"};
        for (const auto &[rel, source] : plan.files)
        {
            const fs::path to = fs::path(folder.work()) / rel;
            fs::create_directories(to.parent_path());
            fs::copy_file(source, to);
            rebuilt.push_back(rel);
            throwIfInterrupted();
        }
        folder.inherit(rebuilt);
        rows = writeBenchResults(config, folder.work(), folder.logs(), config.problem.cost == "paper", plots);
        throwIfInterrupted();
        folder.commit();
    }
    catch (const Interrupted &)
    {
        const int signal = interruptSignal();
        std::cerr << "terraplan merge: interrupted by " << signalName(signal) << "; nothing written" << std::endl;
        return 128 + signal;
    }
    bool hasPaths = false;
    for (const auto &[rel, source] : plan.files)
        hasPaths = hasPaths || (rel.rfind("paths", 0) == 0 && fs::path(rel).extension() == ".gpkg");
    std::cout << "merged " << plan.shards << " shard" << (plan.shards > 1 ? "s" : "") << " of " << plan.config
              << " from " << o.shards.size() << " folder" << (o.shards.size() > 1 ? "s" : "") << " into " << o.output
              << "/ (logs/, benchmark.db, " << (plots ? "plots.pdf, summary.png, " : "")
              << "table.csv, one picture per query" << (plan.shards > 1 ? " and shard" : "")
              << (hasPaths
                      ? std::string(", the best paths in paths") + (plan.shards > 1 ? ".shard-I-of-N" : "") + ".gpkg"
                      : "")
              << ")\n"
              << benchSummaryText(rows);
    return 0;
}
