#include "apps/BenchResults.h"

#include "apps/AtomicFile.h"
#include "apps/Interrupt.h"
#include "apps/PlotSummary.h"
#include "apps/ShellCommand.h"
#include <terraplan/ompl_ext/BenchmarkLog.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace
{
    using Experiments = std::map<std::string, std::vector<ompl::tools::Benchmark::CompleteExperiment>>;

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

    /** ompl_benchmark_statistics -p: plots.pdf from benchmark.db (a warning if it cannot). */
    void pdfPlots(const std::string &dir, const std::string &in, const std::string &out)
    {
        // -p writes <database name>.pdf
        if (terraplan::apps::runShellCommand(in + "ompl_benchmark_statistics -d benchmark.db -p" + out) == 0 &&
            fs::exists(dir + "/benchmark.pdf"))
            fs::rename(dir + "/benchmark.pdf", dir + "/plots.pdf");
        else
            std::cerr << "terraplan: warning: ompl_benchmark_statistics could not make the PDF plots (see "
                      << "statistics.txt in the results)" << std::endl;
    }

    /** OMPL's database (and, with \e plots, its plots.pdf and our summary.png) from every log in
        the folder. The tools run inside the folder on relative paths, so that statistics.txt,
        which keeps what they print, names files as they are in the results folder (not the
        working name OUT.running-PID or a temporary path). */
    void statistics(const std::string &dir, const std::vector<std::string> &logs, bool plots)
    {
        using terraplan::apps::shellQuote;
        std::string files;
        for (const auto &l : logs)
            files += " " + shellQuote("logs/" + fs::path(l).filename().string());
        const std::string in = "cd " + shellQuote(dir) + " && ", out = " >> statistics.txt 2>&1";
        terraplan::apps::writeFileBytes(dir + "/statistics.txt",
                                        "# What ompl_benchmark_statistics" +
                                            std::string(plots ? " and the summary plot script" : "") +
                                            " printed while making this folder (paths relative to it).\n");
        if (terraplan::apps::runShellCommand(in + "ompl_benchmark_statistics" + files + " -d benchmark.db" + out) != 0)
            throw std::runtime_error("ompl_benchmark_statistics could not read the logs (see its output in " + dir +
                                     "/statistics.txt)");
        if (!plots)
            return;
        pdfPlots(dir, in, out);
        terraplan::apps::throwIfInterrupted();
        terraplan::apps::plotSummary(dir);
    }
}  // namespace

void terraplan::apps::requireBenchmarkStatistics()
{
    if (std::system("command -v ompl_benchmark_statistics > /dev/null 2>&1") != 0)
        throw std::runtime_error("ompl_benchmark_statistics not found (Debian package ompl-demos)");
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
    // FNV-1a of the file's bytes, in hex.
    std::ifstream in(path, std::ios::binary);
    std::uint64_t h = 1469598103934665603ull;
    char c;
    while (in.get(c))
        h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    std::ostringstream s;
    s << std::hex << std::setw(16) << std::setfill('0') << h;
    return s.str();
}

std::string terraplan::apps::shardSuffix(unsigned shard, unsigned shards)
{
    return shards > 1 ? ".shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) : "";
}
