// Prints the FCL geometry's build time, box count and memory on the paper's maps and on tiled
// 4096^2 and 8192^2 maps, and the median time of a vehicle state check and motion check (the
// car) on the paper map. Asserts nothing (docs/benchmarks.md).
//   vehicle_collision_bench [PAPER_DIR]   (default ../shared/paper, from the repository root)
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/state_spaces/VehicleCollision.h>
#include <terraplan/state_spaces/VehicleSpaceInformation.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include <malloc.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace terraplan;

namespace
{
    std::size_t heapInUse()
    {
        return mallinfo2().uordblks + mallinfo2().hblkhd;
    }

    void geometryFigures(const std::string &name, const maps::RoadMapPtr &m)
    {
        const std::size_t before = heapInUse();
        state_spaces::BlockedGeometry g(m);
        const std::size_t bytes = heapInUse() - before;
        std::size_t blocked = 0;
        for (maps::CellIndex i = 0; i < m->size(); ++i)
            blocked += !m->isFreeAt(i);
        std::printf(
            "%-22s %5d x %-5d blocked %5.1f%%  boxes %8zu  build %7.3f s  memory %7.1f MB  %6.2f B/cell  "
            "%5.0f B/box\n",
            name.c_str(), m->width(), m->height(), 100.0 * blocked / m->size(), g.boxCount(), g.buildSeconds(),
            bytes / 1e6, double(bytes) / m->size(), double(bytes) / std::max<std::size_t>(1, g.boxCount()));
    }

    /** \e m tiled n x n times (weights kept as classes: one byte a cell). */
    maps::RoadMapPtr tiled(const maps::RoadMap &m, int n)
    {
        const int w = m.width() * n, h = m.height() * n;
        std::vector<std::uint8_t> classes(static_cast<std::size_t>(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                classes[static_cast<std::size_t>(y) * w + x] = m.isFree(x % m.width(), y % m.height()) ? 0 : 1;
        return std::make_shared<const maps::RoadMap>(w, h, std::move(classes), std::vector<float>{1.f, maps::BLOCKED},
                                                     m.cell(), "tiled");
    }

    /** \brief This thread's CPU time [us]: less disturbed than wall time on a loaded machine. */
    double cpuMicros()
    {
        timespec t{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
    }

    double median(std::vector<double> v)
    {
        if (v.empty())
            return 0.0;
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    }

    void timings(const maps::RoadMapPtr &m)
    {
        const auto car = state_spaces::carVehicle();
        auto si = state_spaces::makeVehicleSpaceInformation(m, car);
        std::mt19937 rng(14);
        std::uniform_real_distribution<double> x(0.0, m->width()), y(0.0, m->height()), yaw(-M_PI, M_PI);
        const int n = 20000;
        std::vector<ompl::base::ScopedState<>> any, valid;
        while (static_cast<int>(valid.size()) < n)
        {
            ompl::base::ScopedState<> s(si);
            state_spaces::VehicleSpace::setPose(s.get(), x(rng), y(rng), yaw(rng));
            if (static_cast<int>(any.size()) < n)
                any.push_back(s);
            if (si->isValid(s.get()))
                valid.push_back(s);
        }
        // Medians of batches of 100 calls (thread CPU time; one clock read per batch).
        auto timeChecks = [&](const std::vector<ompl::base::ScopedState<>> &states, int &validCount)
        {
            std::vector<double> t;
            validCount = 0;
            for (std::size_t i = 0; i + 100 <= states.size(); i += 100)
            {
                const double t0 = cpuMicros();
                for (std::size_t j = i; j < i + 100; ++j)
                    validCount += si->isValid(states[j].get());
                t.push_back((cpuMicros() - t0) / 100.0);
            }
            return median(t);
        };
        int va = 0, vv = 0;
        const double ma = timeChecks(any, va), mv = timeChecks(valid, vv);
        std::vector<double> clearance;
        for (int i = 0; i + 100 <= 4000; i += 100)
        {
            const double t0 = cpuMicros();
            for (int j = i; j < i + 100; ++j)
                (void)si->getStateValidityChecker()->clearance(valid[j].get());
            clearance.push_back((cpuMicros() - t0) / 100.0);
        }
        std::printf(
            "isValid, car (thread CPU time, medians of batches of 100): %.2f us over %d uniform poses (%d valid), "
            "%.2f us over %d valid poses; clearance %.2f us\n",
            ma, n, va, mv, n, median(clearance));
        // Motions between valid states, the goal 2 to 30 m from the start (RRT-like ranges).
        std::vector<double> ok, bad, all;
        std::uniform_real_distribution<double> off(-60.0, 60.0);  // pixels of 0.5 m
        const auto *space = state_spaces::vehicleSpaceOf(si->getStateSpace().get());
        ompl::base::ScopedState<> goal(si);
        for (int i = 0; i < 4000; ++i)
        {
            const auto &s = valid[i];
            const auto *se2 = s.get()->as<ompl::base::SE2StateSpace::StateType>();
            do
                state_spaces::VehicleSpace::setPose(goal.get(), se2->getX() + off(rng), se2->getY() + off(rng),
                                                    yaw(rng));
            while (!si->isValid(goal.get()));
            const double t0 = cpuMicros();
            const bool good = si->checkMotion(s.get(), goal.get());
            const double us = cpuMicros() - t0;
            (good ? ok : bad).push_back(us);
            all.push_back(us);
        }
        (void)space;
        std::printf(
            "checkMotion, car (thread CPU time): median %.1f us over %zu motions (%zu valid: median %.1f us; %zu "
            "invalid: "
            "median %.1f us)\n",
            median(all), all.size(), ok.size(), median(ok), bad.size(), median(bad));
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string paper = argc > 1 ? argv[1] : "../shared/paper";
    try
    {
        std::printf("FCL geometry of the blocked cells (0.5 m cells)\n");
        const auto m70933 = std::make_shared<const maps::RoadMap>(
            maps::loadMaskMap(paper + "/maps/70933_mask.png", 1.f, maps::CellSize{0.5}));
        const auto m70934 = std::make_shared<const maps::RoadMap>(
            maps::loadMaskMap(paper + "/maps/70934_mask.png", 1.f, maps::CellSize{0.5}));
        geometryFigures("70933_mask", m70933);
        geometryFigures("70934_mask", m70934);
        geometryFigures("70933 tiled 4x4", tiled(*m70933, 4));
        geometryFigures("70933 tiled 8x8", tiled(*m70933, 8));
        std::printf("\nQueries on 70933_mask (0.5 m cells), one thread\n");
        timings(m70933);
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "vehicle_collision_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}
