#ifndef TERRAPLAN_APPS_BENCH_RUN_H
#define TERRAPLAN_APPS_BENCH_RUN_H

#include "apps/BenchConfig.h"
#include "apps/BenchProgress.h"
#include "apps/CommandLine.h"
#include "apps/Problem.h"

#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief One query of a bench, every planner of \e config through
            ompl::tools::Benchmark, \e runs runs each (this \e shard's): its log
            logs/<query><shard suffix>.log in \e dir (only the runs that finished, if interrupted:
            then Interrupted is rethrown), its picture and saved paths (writeQueryPicture). Each
            run counts one \e progress step. Returns the picture's legend (the configurations
            whose best path it draws). */
        std::vector<std::string> runBenchQuery(const BenchConfig &config, const Problem &problem,
                                               const BenchQuery &query, Shard shard, unsigned runs,
                                               const std::string &dir, BenchProgress &progress);
    }  // namespace apps
}  // namespace terraplan

#endif
