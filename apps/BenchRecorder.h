#ifndef TERRAPLAN_APPS_BENCH_RECORDER_H
#define TERRAPLAN_APPS_BENCH_RECORDER_H

#include "apps/BenchConfig.h"
#include "apps/BenchPicture.h"
#include "apps/Iterations.h"
#include "apps/Problem.h"

#include <ompl/base/Planner.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <cstddef>
#include <map>
#include <memory>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief What bench keeps of a query's runs, called by the Benchmark's post-run event:
            our properties of each run (path cost, paper cost, length, cusps, the simplified
            figures, the iteration limit), each configuration's best path (for the picture) and,
            with save_paths = all, every solution. Runs are told apart by the planner object that
            made them, not by its name: a planner may rename itself (OMPL's BIT* calls itself
            kBITstar when k-nearest). */
        class BenchRecorder
        {
        public:
            /** \brief \e configured: the planners in config order (null: not run here). */
            BenchRecorder(const BenchConfig &config, const Problem &problem,
                          std::vector<const ompl::base::Planner *> configured,
                          std::shared_ptr<IterationLimit> iterations);

            /** \brief The next run of configuration \e index is its run \e run (a run made in a
                child process: the runs before it were made by others). */
            void nextRunIs(std::size_t index, std::size_t run) { runsDone_[index] = run; }

            /** \brief Records the run \e planner just made. */
            void record(const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run);

            std::map<std::size_t, BestPath> best;  ///< by configuration index
            std::vector<SavedPath> saved;

        private:
            const BenchConfig &config_;
            const Problem &problem_;
            std::vector<const ompl::base::Planner *> configured_;
            std::shared_ptr<IterationLimit> iterations_;
            std::map<std::size_t, std::size_t> runsDone_;
        };
    }  // namespace apps
}  // namespace terraplan

#endif
