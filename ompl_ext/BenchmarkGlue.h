#ifndef TERRAPLAN_OMPL_EXT_BENCHMARK_GLUE_H
#define TERRAPLAN_OMPL_EXT_BENCHMARK_GLUE_H

#include <ompl/tools/benchmark/Benchmark.h>

#include <functional>
#include <string>

namespace terraplan
{
    namespace ompl_ext
    {
        /** \brief Adds terraplan's per-run properties to an ompl::tools::Benchmark, which records no
            objective cost and only the whole process's memory by itself:
            - "planner memory bytes INTEGER": the planner's own working memory, as plannerFigures()
              gives it (GridPlanner and NIACO report it; for other planners, the growth of the C
              heap during the run, i.e. the tree or graph it keeps);
            - "expansions INTEGER" for grid planners, "iterations INTEGER" and "ants INTEGER" for
              NIACO;
            - whatever \e extra adds (e.g. "path cost REAL", "paper cost REAL"), called after each
              run with the planner (its problem definition holds the solution).
            \e progress, if given, is called after each run, \e beforeRun before each run (an
            exception it throws that is not a std::runtime_error, which Benchmark's events catch,
            leaves Benchmark::benchmark() with the finished runs recorded: a way to stop a
            benchmark between runs). Replaces the Benchmark's pre- and post-run events. */
        void recordRunProperties(
            ompl::tools::Benchmark &benchmark,
            std::function<void(const ompl::base::PlannerPtr &, ompl::tools::Benchmark::RunProperties &)> extra,
            std::function<void()> progress = nullptr, std::function<void()> beforeRun = nullptr);

        /** \brief The benchmark's log as Benchmark::saveResultsToFile writes it, but with the
            "OMPL version" line filled in (Debian's OMPL 1.5.2 defines OMPL_VERSION as an empty
            string) so that ompl_benchmark_statistics and Planner Arena show it, and the status
            ABORT named "Aborted" (1.5.2 names it "Unknown status"). Throws std::runtime_error
            naming the file on failure. */
        void saveBenchmarkLog(const ompl::tools::Benchmark &benchmark, const std::string &path);

        /** \brief Writes \e experiment as OMPL's benchmark log (the text of
            Benchmark::saveResultsToStream, field for field, with the two names above filled in),
            for experiments put together from runs made elsewhere (bench's child processes).
            Throws std::runtime_error naming the file on failure. */
        void writeBenchmarkLog(const ompl::tools::Benchmark::CompleteExperiment &experiment, const std::string &path);

        /** \brief "1.5.2", from the OMPL_*_VERSION numbers. */
        std::string omplVersion();
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
