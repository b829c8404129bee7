#ifndef TERRAPLAN_APPS_BENCH_PROGRESS_H
#define TERRAPLAN_APPS_BENCH_PROGRESS_H

#include <chrono>
#include <cstddef>

namespace terraplan
{
    namespace apps
    {
        /** \brief A bench's progress on stderr: runs done of total, elapsed and remaining [s]; one
            line rewritten in place on a terminal, a line per run otherwise. */
        class BenchProgress
        {
        public:
            /** \brief \e total runs to come; the clock starts now. */
            explicit BenchProgress(std::size_t total);
            /** \brief One more run done: prints the line. */
            void step();
            /** \brief Runs done. */
            std::size_t done() const { return done_; }
            /** \brief Runs in all. */
            std::size_t total() const { return total_; }

        private:
            std::size_t total_, done_{0};
            std::chrono::steady_clock::time_point t0_;
            bool tty_;
        };
    }  // namespace apps
}  // namespace terraplan

#endif
