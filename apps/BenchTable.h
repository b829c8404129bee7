#ifndef TERRAPLAN_APPS_BENCH_TABLE_H
#define TERRAPLAN_APPS_BENCH_TABLE_H

#include "apps/BenchConfig.h"

#include <ompl/tools/benchmark/Benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief For each planner of a logged experiment (in the log's order), the index of the
            configuration of \e config it ran (config.planners), or -1. Matched by what the log
            records: the name (OMPL's "geometric_" or "control_" prefix dropped), then a name OMPL
            gave the planner itself ("kBITstar" for a k-nearest BITstar, "kABITstar"), then the
            position (Benchmark logs planners in the order they were added, the config's). Each
            configuration takes at most one logged planner. */
        std::vector<int> configIndexOfLoggedPlanners(const BenchConfig &config,
                                                     const ompl::tools::Benchmark::CompleteExperiment &experiment);

        /** \brief One planner on one query, as the paper's Tables I and II: medians over runs. */
        struct BenchRow
        {
            std::string query, startText, goalText, planner, type;
            std::size_t runs{0}, solved{0};
            double cost, paper, time, memory, expansions;
            double ratio;  ///< cost / the best planner's, in the model optimised
        };

        /** \brief The rows of every query and planner of \e config (config order), over all runs in
            \e experiments (query name -> the experiments read from its logs, one per shard).
            \e paperModel: the ratio is taken in the paper model (the one the planners optimised
            when cost = paper; another model would rank optimal paths as if they were not). */
        std::vector<BenchRow> benchRows(
            const BenchConfig &config,
            const std::map<std::string, std::vector<ompl::tools::Benchmark::CompleteExperiment>> &experiments,
            bool paperModel);

        /** \brief table.csv: a header line and one line per row. */
        std::string benchTableCsv(const std::vector<BenchRow> &rows);

        /** \brief The table printed at the end of a bench run. */
        std::string benchSummaryText(const std::vector<BenchRow> &rows);
    }  // namespace apps
}  // namespace terraplan

#endif
