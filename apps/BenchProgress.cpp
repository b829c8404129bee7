#include "apps/BenchProgress.h"

#include <iomanip>
#include <iostream>
#include <unistd.h>

terraplan::apps::BenchProgress::BenchProgress(std::size_t total)
    : total_(total), t0_(std::chrono::steady_clock::now()), tty_(::isatty(2))
{
}

void terraplan::apps::BenchProgress::step()
{
    ++done_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double remaining = elapsed / done_ * (total_ - done_);
    std::cerr << (tty_ ? "\r" : "") << "terraplan bench: runs " << done_ << "/" << total_ << ", elapsed " << std::fixed
              << std::setprecision(1) << elapsed << " s, remaining ~" << remaining << " s" << std::defaultfloat
              << (tty_ && done_ < total_ ? "" : "\n") << std::flush;
}
