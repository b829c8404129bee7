#ifndef TERRAPLAN_APPS_BENCH_RESULTS_H
#define TERRAPLAN_APPS_BENCH_RESULTS_H

#include "apps/BenchConfig.h"
#include "apps/BenchTable.h"

#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief What `bench` makes from the logs once its runs are done, and `merge` from the
            shards' logs: table.csv, benchmark.db, plots.pdf, summary.png (and statistics.txt,
            the tools' output; summary.png by plot_summary.py, see PlotSummary.h) in \e dir, from every log in \e logs
           (all shards of \e config). \e paperModel: the table's ratio is taken in the paper model (cost = paper). \e
           plots: plots.pdf and summary.png too (off: `--no-plots`, `plots = false`). Returns the table's rows. Throws
           Interrupted when a signal asked to stop. */
        std::vector<BenchRow> writeBenchResults(const BenchConfig &config, const std::string &dir,
                                                const std::vector<std::string> &logs, bool paperModel, bool plots);

        /** \brief Throws std::runtime_error unless ompl_benchmark_statistics, which makes the
            database and plots, is on PATH (checked before any run). */
        void requireBenchmarkStatistics();

        /** \brief ".shard-I-of-N" in the names of a shard's logs and pictures, "" when not
            sharded (N = 1). */
        std::string shardSuffix(unsigned shard, unsigned shards);

        /** \brief The hash of a config file's bytes that a results folder's marker records
            (shards of one experiment have the same). */
        std::string configFileHash(const std::string &path);
    }  // namespace apps
}  // namespace terraplan

#endif
