#ifndef TERRAPLAN_APPS_ITERATIONS_H
#define TERRAPLAN_APPS_ITERATIONS_H

#include <ompl/base/PlannerTerminationCondition.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief The most iterations `plan --iterations` and the bench key `iterations` take (OMPL's
            IterationTerminationCondition counts in an unsigned int). */
        constexpr std::uint64_t MAX_ITERATIONS = 4294967295u;

        /** \brief A run's iteration budget: OMPL's IterationTerminationCondition (false for the first
            N evaluations, true from then on), counted atomically because some planners (NIACO's ant
            threads, PRM's roadmap thread) evaluate their condition from several threads.

            An "iteration" is one evaluation of the termination condition, i.e. what the planner
            counts as one: one sample-extend(-rewire) step for RRT, RRT*, RRT-Connect and OMPL's
            other tree planners, one step of BIT*'s loop; 4096 expansions (GridPlanner's
            check_interval) for GridDijkstra and GridAStar; 256 ant steps per ant (from several
            threads) plus one per colony iteration for NIACO; PRM and PRM* poll it from a roadmap
            thread and a 1 ms solution-check loop, so for them it is not reproducible. With N = 0
            the budget never ends a run. */
        class IterationLimit
        {
        public:
            /** \brief A budget of \e iterations evaluations; 0: unlimited. */
            explicit IterationLimit(std::uint64_t iterations) : limit_(iterations) {}

            /** \brief Counts one evaluation; true once more than the budget were made. */
            bool operator()() { return limit_ != 0 && calls_.fetch_add(1, std::memory_order_relaxed) >= limit_; }

            /** \brief Starts a new run's count. */
            void reset() { calls_.store(0); }

            /** \brief Whether the budget ended (or would have ended) the run. */
            bool reached() const { return limit_ != 0 && calls_.load() > limit_; }

            /** \brief The budget; 0: unlimited. */
            std::uint64_t limit() const { return limit_; }

        private:
            std::uint64_t limit_;
            std::atomic<std::uint64_t> calls_{0};
        };

        /** \brief \e limit as an OMPL termination condition (sharing the count). */
        ompl::base::PlannerTerminationCondition iterationCondition(const std::shared_ptr<IterationLimit> &limit);

        /** \brief A whole number of iterations from 1 to MAX_ITERATIONS, or std::invalid_argument
            "<what> must be a whole number from 1 to 4294967295, got '<text>'". */
        std::uint64_t iterationsArgument(const std::string &what, const std::string &text);
    }  // namespace apps
}  // namespace terraplan

#endif
