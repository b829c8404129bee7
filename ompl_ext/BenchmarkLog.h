#ifndef TERRAPLAN_OMPL_EXT_BENCHMARK_LOG_H
#define TERRAPLAN_OMPL_EXT_BENCHMARK_LOG_H

#include <ompl/tools/benchmark/Benchmark.h>

#include <string>

namespace terraplan
{
    namespace ompl_ext
    {
        /** \brief Read an OMPL benchmark log (the format Benchmark::saveResultsToStream writes and
            ompl_benchmark_statistics reads) back into OMPL's own experiment record: the
            experiment's name, run count and time limit, and per planner its name, common
            properties and runs (property name -> value, empty values left out). Progress data
            is skipped. Throws std::runtime_error naming the file and line on a malformed log;
            several logs of one experiment (shards) merge by appending their runs. */
        ompl::tools::Benchmark::CompleteExperiment readBenchmarkLog(const std::string &path);
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
