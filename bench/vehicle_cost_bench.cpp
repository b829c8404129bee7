// Vehicle objectives on the paper's maps: median time of one motionCost call (the curve from
// OMPL's Reeds-Shepp / Dubins formulas plus its exact cost) for car motions, on the weighted
// road map 70933 (0.5 m cells) and on the terrain scene 70934 (weighted slope). Motions: a random
// start on a free cell with a random heading, a goal 2-30 m away (uniform) in a random direction
// with a random heading, both cell centres; fixed seed. Prints figures; asserts nothing.
//
// usage: vehicle_cost_bench [PAPER_DIR] [CALLS]   (PAPER_DIR defaults to ../shared/paper, CALLS to 20000)
#include "bench/PaperScenes.h"
#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/objectives/VehicleRoadObjective.h>
#include <terraplan/objectives/VehicleSlopeObjective.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{
    namespace tp = terraplan;
    namespace ob = ompl::base;

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /** Times \e calls motionCost calls of \e opt over random car motions on \e roads. */
    void run(const char *name, const tp::maps::RoadMap &roads, const ob::SpaceInformationPtr &si,
             const ob::OptimizationObjective &opt, int calls)
    {
        std::mt19937 rng(2026);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const auto *space = tp::state_spaces::vehicleSpaceOf(si->getStateSpace().get());
        std::vector<tp::maps::CellIndex> free;
        for (int y = 0; y < roads.height(); ++y)
            for (int x = 0; x < roads.width(); ++x)
                if (roads.isFree(x, y))
                    free.push_back(roads.index(x, y));
        ob::ScopedState<> a(si), b(si);
        std::vector<double> micros, finiteMicros, curveMicros, lengths, pieces;
        std::size_t finite = 0;
        double checksum = 0.0;
        const auto &cell = roads.cell();
        while (static_cast<int>(micros.size()) < calls)
        {
            const auto c = roads.cell(free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)]);
            const double d = 2.0 + 28.0 * u(rng), dir = 2 * M_PI * u(rng);
            const double gx = std::floor(c.x + d * std::cos(dir) / cell.dx) + 0.5;
            const double gy = std::floor(c.y - d * std::sin(dir) / cell.dy) + 0.5;
            if (gx < 0 || gy < 0 || gx >= roads.width() || gy >= roads.height())
                continue;
            tp::state_spaces::VehicleSpace::setPose(a.get(), c.x + 0.5, c.y + 0.5, 2 * M_PI * u(rng));
            tp::state_spaces::VehicleSpace::setPose(b.get(), gx, gy, 2 * M_PI * u(rng));
            const auto t0 = std::chrono::steady_clock::now();
            const double cost = opt.motionCost(a.get(), b.get()).value();
            const auto t1 = std::chrono::steady_clock::now();
            micros.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
            const auto t2 = std::chrono::steady_clock::now();
            const auto curve = space->curve(a.get(), b.get());
            curveMicros.push_back(
                std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t2).count());
            lengths.push_back(tp::state_spaces::curveLength(curve));
            pieces.push_back(static_cast<double>(curve.size()));
            if (std::isfinite(cost))
            {
                ++finite;
                finiteMicros.push_back(micros.back());
                checksum += cost;
            }
        }
        std::printf(
            "%-34s motionCost median %.2f us (p90 %.2f us) over %d calls; curve length median %.1f m, "
            "%.0f pieces; the curve alone %.2f us; %zu finite (sum %.6g), their motionCost median %.2f us\n",
            name, median(micros),
            [&]
            {
                auto v = micros;
                std::sort(v.begin(), v.end());
                return v[v.size() * 9 / 10];
            }(),
            calls, median(lengths), median(pieces), median(curveMicros), finite, checksum,
            finiteMicros.empty() ? 0.0 : median(finiteMicros));
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::string dir = argc > 1 ? argv[1] : "../shared/paper";
    const int calls = argc > 2 ? std::max(1, std::atoi(argv[2])) : 20000;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        const auto roads = std::make_shared<tp::maps::RoadMap>(
            tp::maps::loadColourMap(dir + "/maps/70933_weighted.png", tp::maps::Legend::paper(), 0.5));
        for (const bool reverse : {true, false})
        {
            auto car = tp::state_spaces::carVehicle();
            car.reverse = reverse;
            const auto si = std::make_shared<ob::SpaceInformation>(
                tp::state_spaces::makeVehicleStateSpace(car, roads->width(), roads->height(), roads->cell()));
            const auto opt = tp::objectives::makeVehicleRoadObjective(si, roads);
            run(reverse ? "70933 road, car (Reeds-Shepp)" : "70933 road, car forward (Dubins)", *roads, si, *opt,
                calls);
        }
        const auto scene = tp::bench::paperTerrain(dir);
        const auto si = std::make_shared<ob::SpaceInformation>(tp::state_spaces::makeVehicleStateSpace(
            tp::state_spaces::carVehicle(), scene.roads->width(), scene.roads->height(), scene.roads->cell()));
        const auto opt =
            tp::objectives::makeVehicleSlopeObjective(si, scene.roads, scene.dem, scene.objective->params());
        run("70934 terrain, car (Reeds-Shepp)", *scene.roads, si, *opt, calls);
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "vehicle_cost_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}
