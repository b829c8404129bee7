// Issue 16's benchmark: three car queries on the paper map 70933_weighted.png (the paper's 2D
// queries with lattice headings chosen along the road at each end), RRT* and BIT* (OMPL's, on
// makeVehicleSpaceInformation + makeVehicleRoadObjective, SECONDS each, seeds 1..SEEDS: the cost
// of each run, median and best, successes) against LatticeSE2 (from the planner registry when it
// is registered: medians of 5 solves of time, cost, expansions, memory per lattice state).
// Prints one table; asserts nothing (docs/benchmarks.md).
//
// usage: lattice_bench [PAPER_DIR] [SECONDS] [SEEDS] [PLANNERS] [PLANNER.param=value ...]
//   PAPER_DIR defaults to ../shared/paper (from the repository root), SECONDS to 10, SEEDS to 10;
//   PLANNERS a comma list of RRTstar, BITstar, field (the 2D lower-bound field alone), LatticeSE2
//   (default all four; e.g. field,LatticeSE2 re-runs the lattice part in seconds); then settings
//   of the planners' parameters.
// Every sampling run is a child process of its own (fork) that seeds OMPL's RNG before any OMPL
// object exists, so that run (query, planner, seed) is reproducible on its own; runs go one after
// the other (one core).
#include "bench/PaperScenes.h"
#include <terraplan/maps/Clearance.h>
#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/objectives/PrimitiveCosts.h>
#include <terraplan/objectives/VehicleRoadObjective.h>
#include <terraplan/ompl_ext/src/lattice/LowerBoundField.h>
#include <terraplan/ompl_ext/PlannerFigures.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include <terraplan/state_spaces/MotionPrimitives.h>
#include <terraplan/state_spaces/VehicleModel.h>
#include <terraplan/state_spaces/VehicleSpaceInformation.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
    namespace tp = terraplan;
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    /** The paper map's cell size [m]: as vehicle_collision_bench loads the paper's maps. The
        roads there are 6 to 12 px wide, 3 to 6 m: the car (4.5 x 1.8 m) fits them. */
    constexpr double CELL = 0.5;
    constexpr unsigned HEADINGS = 16;  // the lattice's default K; the query headings are among its headings

    double median(std::vector<double> v)
    {
        if (v.empty())
            return NAN;
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /** The map, the car's space information and objective. */
    struct Scene
    {
        tp::maps::RoadMapPtr roads;
        ob::SpaceInformationPtr si;
        ob::OptimizationObjectivePtr opt;
    };

    Scene loadScene(const std::string &paper)
    {
        Scene s;
        s.roads = std::make_shared<const tp::maps::RoadMap>(tp::maps::loadColourMap(
            paper + "/maps/70933_weighted.png", tp::maps::Legend::paper(), tp::maps::CellSize{CELL}));
        s.si = tp::state_spaces::makeVehicleSpaceInformation(s.roads, tp::state_spaces::carVehicle());
        s.opt = tp::objectives::makeVehicleRoadObjective(s.si, s.roads);
        return s;
    }

    /** A query with headings [rad]. */
    struct CarQuery
    {
        std::string name;
        double sx, sy, syaw, gx, gy, gyaw;  // pixels (cell centres), heading [rad]
    };

    /** Free cells along the ray from cell (x, y) in direction yaw (0 = east, counter-clockwise,
        up is north), in steps of half a cell, until a blocked cell or the map's edge [cells]. */
    double freeRun(const tp::maps::RoadMap &m, double x, double y, double yaw)
    {
        double t = 0.0;
        for (;; t += 0.5)
        {
            const double px = x + t * std::cos(yaw), py = y - t * std::sin(yaw);
            if (px < 0 || py < 0 || px >= m.width() || py >= m.height() ||
                !m.isFree(static_cast<int>(px), static_cast<int>(py)))
                return t;
        }
    }

    /** The lattice heading at (x, y) along the road: the road's axis is the direction of the
        longest free line through the point (both ways, whole degrees), the heading the lattice
        heading (K = 16, HeadingScheme::CELL_VECTORS, LatticeSE2's default) nearest to it at which
        the car's pose is valid, pointing towards (tx, ty) for a
        start or away from it for a goal. */
    double roadHeading(const Scene &s, double x, double y, double tx, double ty, bool start)
    {
        double best = -1.0, axis = 0.0;
        for (int deg = 0; deg < 180; ++deg)
        {
            const double a = deg * M_PI / 180.0;
            const double run = freeRun(*s.roads, x, y, a) + freeRun(*s.roads, x, y, a + M_PI);
            if (run > best)
            {
                best = run;
                axis = a;
            }
        }
        // Towards the other end (start), or continuing away from it (goal).
        const double ex = tx - x, ey = -(ty - y);
        const double along = std::cos(axis) * ex + std::sin(axis) * ey;
        if ((start && along < 0) || (!start && along > 0))
            axis += M_PI;
        double yaw = NAN, off = INFINITY;
        for (const double a : tp::state_spaces::latticeHeadings(HEADINGS, tp::state_spaces::HeadingScheme::CELL_VECTORS,
                                                                s.roads->cell()))
        {
            const double d = std::fabs(std::remainder(a - axis, 2.0 * M_PI));
            ob::ScopedState<> st(s.si);
            tp::state_spaces::VehicleSpace::setPose(st.get(), x, y, a);
            if (d < off && s.si->isValid(st.get()))
            {
                off = d;
                yaw = a;
            }
        }
        if (std::isnan(yaw))
            throw std::runtime_error("the car fits at no lattice heading at (" + std::to_string(x) + ", " +
                                     std::to_string(y) + ")");
        return std::remainder(yaw, 2.0 * M_PI);
    }

    std::vector<CarQuery> carQueries(const Scene &s)
    {
        std::vector<CarQuery> out;
        for (const auto &q : tp::bench::paperQueries2d())
        {
            const double sx = q.sx + 0.5, sy = q.sy + 0.5, gx = q.gx + 0.5, gy = q.gy + 0.5;
            out.push_back(
                {q.name, sx, sy, roadHeading(s, sx, sy, gx, gy, true), gx, gy, roadHeading(s, gx, gy, sx, sy, false)});
        }
        return out;
    }

    ob::ProblemDefinitionPtr problemOf(const Scene &s, const CarQuery &q)
    {
        ob::ScopedState<> a(s.si), b(s.si);
        tp::state_spaces::VehicleSpace::setPose(a.get(), q.sx, q.sy, q.syaw);
        tp::state_spaces::VehicleSpace::setPose(b.get(), q.gx, q.gy, q.gyaw);
        auto pdef = std::make_shared<ob::ProblemDefinition>(s.si);
        pdef->setStartAndGoalStates(a, b);
        pdef->setOptimizationObjective(s.opt);
        return pdef;
    }

    /** The settings given on the command line (PLANNER.param=value). */
    std::vector<std::string> &settings()
    {
        static std::vector<std::string> all;
        return all;
    }

    /** Those of \e planner. */
    std::vector<std::string> settingsFor(const std::string &planner)
    {
        std::vector<std::string> mine;
        for (const std::string &s : settings())
            if (s.rfind(planner + ".", 0) == 0)
                mine.push_back(s);
        return mine;
    }

    /** One sampling run's outcome, as the child writes it to the pipe. */
    struct SampledRun
    {
        int solved{0};  // an exact solution that passes the motion checks
        double cost{NAN};
    };

    /** Child: plan query \e qi with \e planner for \e seconds, seed \e seed; the cost of the exact
        solution, or solved = 0. */
    SampledRun sampledRun(const std::string &paper, std::size_t qi, const std::string &planner, double seconds,
                          unsigned seed)
    {
        ompl::RNG::setSeed(seed);  // before any OMPL object: this run's sampling is its own
        const Scene s = loadScene(paper);
        const CarQuery q = carQueries(s)[qi];
        auto pdef = problemOf(s, q);
        ob::PlannerPtr p = tp::ompl_ext::PlannerRegistry::instance().allocate(planner, s.si);
        tp::ompl_ext::applySettings(*p, settingsFor(planner));
        p->setProblemDefinition(pdef);
        p->setup();
        const ob::PlannerStatus status = p->solve(ob::timedPlannerTerminationCondition(seconds));
        SampledRun r;
        if (status == ob::PlannerStatus::EXACT_SOLUTION && pdef->getSolutionPath())
        {
            const auto &path = *pdef->getSolutionPath()->as<og::PathGeometric>();
            r.cost = path.cost(s.opt).value();
            r.solved = path.check() && std::isfinite(r.cost);
        }
        return r;
    }

    /** Fork, run sampledRun in the child, read its result back. */
    SampledRun forkRun(const std::string &paper, std::size_t qi, const std::string &planner, double seconds,
                       unsigned seed)
    {
        int fd[2];
        if (pipe(fd) != 0)
            throw std::runtime_error("pipe failed");
        std::fflush(stdout);
        const pid_t pid = fork();
        if (pid < 0)
            throw std::runtime_error("fork failed");
        if (pid == 0)
        {
            close(fd[0]);
            SampledRun r;
            try
            {
                r = sampledRun(paper, qi, planner, seconds, seed);
            }
            catch (const std::exception &e)
            {
                std::fprintf(stderr, "lattice_bench: %s seed %u: %s\n", planner.c_str(), seed, e.what());
            }
            const ssize_t n = write(fd[1], &r, sizeof r);
            close(fd[1]);
            _exit(n == static_cast<ssize_t>(sizeof r) ? 0 : 1);
        }
        close(fd[1]);
        SampledRun r;
        const ssize_t n = read(fd[0], &r, sizeof r);
        close(fd[0]);
        int status = 0;
        waitpid(pid, &status, 0);
        if (n != static_cast<ssize_t>(sizeof r))
            r = SampledRun{};  // the child crashed: no solution
        return r;
    }

    struct Row
    {
        std::string query, planner;
        std::string runs;  // the costs of each run, or the lattice's figures
        double median{NAN}, best{NAN};
        int successes{0}, attempts{0};
        double seconds{NAN};
        std::string extra;
    };

    std::string format(const char *fmt, double v)
    {
        char b[64];
        std::snprintf(b, sizeof b, fmt, v);
        return b;
    }

    double secondsSince(std::chrono::steady_clock::time_point t0)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }

    /** The 2D lower-bound field alone on the paper map (LatticeSE2's default primitives, one
        relaxed move per primitive from PrimitiveCostTable's cells), seeded at each query's goal
        cell: what it costs to build, block the tight cells and compute (medians of 5), and its
        value at the start against w_min x the straight distance. */
    void fieldFigures(const Scene &s, const std::vector<CarQuery> &queries)
    {
        namespace tl = tp::ompl_ext::detail::lattice;
        const auto *space = tp::state_spaces::vehicleSpaceOf(s.si->getStateSpace().get());
        const auto car = space->vehicle();
        auto t0 = std::chrono::steady_clock::now();
        const auto prims = tp::state_spaces::makeMotionPrimitives(*space);
        const double primSeconds = secondsSince(t0);
        t0 = std::chrono::steady_clock::now();
        const tp::objectives::PrimitiveCostTable table(s.roads, prims, car.reverseFactor);
        const double tableSeconds = secondsSince(t0);
        std::vector<tl::RelaxedMove> moves;
        std::size_t cells = 0;
        for (unsigned k = 0; k < prims.headings(); ++k)
            for (unsigned i = 0; i < prims.from(k).size(); ++i)
            {
                tl::RelaxedMove m;
                m.dx = prims.from(k)[i].end.dx;
                m.dy = prims.from(k)[i].end.dy;
                for (const auto &cl : table.cells(k, i))
                {
                    m.weightedMetres += cl.metres * (cl.reverse ? car.reverseFactor : 1.0);
                    m.cells.push_back({cl.cell.dx, cl.cell.dy});
                }
                cells += m.cells.size();
                moves.push_back(std::move(m));
            }
        const auto weight = [&table](std::uint32_t c) { return table.weight(c); };
        std::vector<double> build, tight, compute;
        for (int i = 0; i < 5; ++i)
        {
            t0 = std::chrono::steady_clock::now();
            tl::LowerBoundField f(s.roads->width(), s.roads->height(), weight, moves);
            build.push_back(secondsSince(t0));
            t0 = std::chrono::steady_clock::now();
            f.blockTightCells(s.roads->cell(), tl::referenceRadius(car));
            tight.push_back(secondsSince(t0));
        }
        tl::LowerBoundField f(s.roads->width(), s.roads->height(), weight, moves);
        f.blockTightCells(s.roads->cell(), tl::referenceRadius(car));
        tl::LowerBoundField loose(s.roads->width(), s.roads->height(), weight, moves);  // without the tight cells
        std::size_t tightCells = 0, freeCells = 0;
        for (std::uint32_t c = 0; c < s.roads->size(); ++c)
        {
            tightCells += std::isinf(f.weight(c)) && !std::isinf(loose.weight(c));
            freeCells += !std::isinf(loose.weight(c));
        }
        std::printf(
            "\nLowerBoundField on the paper map: %zu primitives (K = %u) -> %zu relaxed moves (%zu cells), "
            "%zu displacements; primitives %.3f s, cost table %.3f s; field build %.3f s, tight cells %.3f "
            "s (medians of 5); %zu of the %zu free cells tight\n",
            prims.size(), prims.headings(), moves.size(), cells, f.groups(), primSeconds, tableSeconds, median(build),
            median(tight), tightCells, freeCells);
        const auto cellOf = [&](double x, double y)
        { return static_cast<std::uint32_t>(static_cast<int>(y) * s.roads->width() + static_cast<int>(x)); };
        for (const CarQuery &q : queries)
        {
            compute.clear();
            for (int i = 0; i < 5; ++i)
            {
                t0 = std::chrono::steady_clock::now();
                f.compute({cellOf(q.gx, q.gy)}, std::numeric_limits<double>::infinity());
                compute.push_back(secondsSince(t0));
            }
            loose.compute({cellOf(q.gx, q.gy)}, std::numeric_limits<double>::infinity());
            // Seeded as LatticeSE2 seeds it: every usable cell within its default shot radius (2 x
            // the turning radius) of the goal, at 0, or at its radial lower bound of the shot.
            std::vector<std::uint32_t> shotCells;
            const double radius = 2.0 * car.turningRadius;
            for (std::uint32_t c = 0; c < s.roads->size(); ++c)
                if (std::hypot((c % s.roads->width() + 0.5 - q.gx) * s.roads->cell().dx,
                               (c / s.roads->width() + 0.5 - q.gy) * s.roads->cell().dy) <= radius &&
                    std::isfinite(f.weight(c)))
                    shotCells.push_back(c);
            tl::LowerBoundField shot(s.roads->width(), s.roads->height(), weight, moves);
            shot.blockTightCells(s.roads->cell(), tl::referenceRadius(car));
            shot.compute(shotCells, std::numeric_limits<double>::infinity());
            const double zeroSeeds = shot.at(cellOf(q.sx, q.sy));
            const auto radial = tl::radialLowerBounds(shot, s.roads->width(), s.roads->cell(), q.gx, q.gy, shotCells);
            std::vector<std::pair<std::uint32_t, double>> valued;
            for (std::size_t i = 0; i < shotCells.size(); ++i)
                valued.emplace_back(shotCells[i], radial[i]);
            shot.computeFrom(valued, std::numeric_limits<double>::infinity());
            const double radialSeeds = shot.at(cellOf(q.sx, q.sy));
            const double straight =
                table.minWeight() * std::hypot((q.gx - q.sx) * s.roads->cell().dx, (q.gy - q.sy) * s.roads->cell().dy);
            std::printf(
                "  %s: compute %.3f s (median of 5), %zu cells settled, %.1f MB; field at the start %.1f, "
                "w_min x straight distance %.1f, without tight cells %.1f; seeded within %.0f m of the goal: at 0 "
                "%.1f, "
                "at the shot's radial bound %.1f\n",
                q.name.c_str(), median(compute), f.settled(), f.bytes() / 1e6, f.at(cellOf(q.sx, q.sy)), straight,
                loose.at(cellOf(q.sx, q.sy)), radius, zeroSeeds, radialSeeds);
        }
    }

    /** LatticeSE2: 5 solves (each after clear()), medians of time, cost, expansions; memory per
        lattice state = the planner's working memory / (width x height x headings). */
    Row latticeRow(const Scene &s, const CarQuery &q)
    {
        Row row{q.name, "LatticeSE2", "", NAN, NAN, 0, 5, NAN, ""};
        auto pdef = problemOf(s, q);
        auto planner = tp::ompl_ext::PlannerRegistry::instance().allocate("LatticeSE2", s.si);
        tp::ompl_ext::applySettings(*planner, settingsFor("LatticeSE2"));
        planner->setProblemDefinition(pdef);
        std::vector<double> times, costs, expansions, perState;
        const auto setup0 = std::chrono::steady_clock::now();
        planner->setup();  // primitives (cached process-wide after the first query), cost table, field arrays
        const double setupSeconds = secondsSince(setup0);
        for (int i = 0; i < 5; ++i)
        {
            planner->clear();
            pdef->clearSolutionPaths();
            const std::size_t heap = tp::ompl_ext::heapInUse();
            const auto t0 = std::chrono::steady_clock::now();
            if (!planner->isSetup())
                planner->setup();
            const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(60.0));
            times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            const auto figures = tp::ompl_ext::plannerFigures(*planner, heap, tp::ompl_ext::heapInUse());
            if (status == ob::PlannerStatus::EXACT_SOLUTION && pdef->getSolutionPath())
            {
                const auto &path = *pdef->getSolutionPath()->as<og::PathGeometric>();
                const double c = path.cost(s.opt).value();
                if (path.check() && std::isfinite(c))
                {
                    ++row.successes;
                    costs.push_back(c);
                }
            }
            if (figures.expansions)
                expansions.push_back(static_cast<double>(*figures.expansions));
            double k = HEADINGS;
            auto &params = planner->params();
            if (params.hasParam("headings"))
                k = std::stod(params["headings"].getValue());
            perState.push_back(double(figures.memoryBytes) / (double(s.roads->size()) * k));
        }
        row.median = median(costs);
        row.best = costs.empty() ? NAN : *std::min_element(costs.begin(), costs.end());
        row.seconds = median(times);
        row.runs = "setup " + format("%.3f s", setupSeconds) + ", solve " + format("%.3f s", row.seconds) +
                   ", expansions " + format("%.0f", median(expansions)) + ", memory " +
                   format("%.2f B/state", median(perState));
        return row;
    }

    Row sampledRow(const std::string &paper, std::size_t qi, const CarQuery &q, const std::string &planner,
                   double seconds, unsigned seeds)
    {
        Row row{q.name, planner, "", NAN, NAN, 0, static_cast<int>(seeds), seconds, ""};
        std::vector<double> costs;
        for (unsigned seed = 1; seed <= seeds; ++seed)
        {
            const SampledRun r = forkRun(paper, qi, planner, seconds, seed);
            if (!row.runs.empty())
                row.runs += " ";
            if (r.solved)
            {
                ++row.successes;
                costs.push_back(r.cost);
                row.runs += format("%.1f", r.cost);
            }
            else
                row.runs += "-";
            std::fprintf(stderr, "  %s %s seed %u: %s\n", q.name.c_str(), planner.c_str(), seed,
                         r.solved ? format("%.2f", r.cost).c_str() : "no solution");
        }
        row.median = median(costs);
        row.best = costs.empty() ? NAN : *std::min_element(costs.begin(), costs.end());
        return row;
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::string paper = argc > 1 ? argv[1] : "../shared/paper";
    const double seconds = argc > 2 ? std::atof(argv[2]) : 10.0;
    const int seedCount = argc > 3 ? std::atoi(argv[3]) : 10;
    const std::string planners = argc > 4 ? argv[4] : "RRTstar,BITstar,field,LatticeSE2";
    if (!(seconds > 0.0) || seedCount < 1)
    {
        std::fprintf(stderr, "usage: lattice_bench [PAPER_DIR] [SECONDS > 0] [SEEDS >= 1] [PLANNERS]\n");
        return 2;
    }
    const unsigned seeds = static_cast<unsigned>(seedCount);
    for (int i = 5; i < argc; ++i)
        settings().push_back(argv[i]);
    const auto wants = [&planners](const char *name)
    { return ("," + planners + ",").find(std::string(",") + name + ",") != std::string::npos; };
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    try
    {
        std::vector<Row> rows;
        std::vector<CarQuery> queries;
        // The queries (and the lattice runs) need the scene in this process. The sampling runs
        // are forked before it is loaded, so their RNG seeds stay their own.
        std::vector<std::string> names;
        for (const auto &q : tp::bench::paperQueries2d())
            names.push_back(q.name);
        for (std::size_t qi = 0; qi < names.size(); ++qi)
            for (const char *p : {"RRTstar", "BITstar"})
                if (wants(p))
                {
                    // The query's headings come from the child's own scene, identical to ours.
                    rows.push_back(sampledRow(paper, qi, CarQuery{names[qi], 0, 0, 0, 0, 0, 0}, p, seconds, seeds));
                }
        const Scene s = loadScene(paper);
        queries = carQueries(s);
        const std::vector<float> clearance = tp::maps::clearanceMap(*s.roads);
        std::printf(
            "Car (4.5 x 1.8 m, turning radius 5 m, reverse at factor 2) on 70933_weighted.png, %g m cells, "
            "exact road cost (weight 1 green, 100 white)\n",
            CELL);
        for (const CarQuery &q : queries)
        {
            const auto at = [&](double x, double y)
            { return clearance[static_cast<std::size_t>(y) * s.roads->width() + static_cast<std::size_t>(x)]; };
            std::printf(
                "  %s: (%.1f, %.1f, %.1f deg) -> (%.1f, %.1f, %.1f deg), road half-width at the ends %.2f "
                "m, %.2f m\n",
                q.name.c_str(), q.sx, q.sy, q.syaw * 180 / M_PI, q.gx, q.gy, q.gyaw * 180 / M_PI, at(q.sx, q.sy),
                at(q.gx, q.gy));
        }
        if (wants("field"))
            fieldFigures(s, queries);
        if (wants("LatticeSE2"))
        {
            if (tp::ompl_ext::PlannerRegistry::instance().has("LatticeSE2"))
                for (const CarQuery &q : queries)
                    rows.push_back(latticeRow(s, q));
            else
                std::printf("  (LatticeSE2 is not registered in this build)\n");
        }
        std::printf("\n%-10s %-11s %9s %9s %9s  %s\n", "query", "planner", "success", "median", "best",
                    "runs (cost per seed, - = none) / lattice figures");
        for (const Row &r : rows)
        {
            char succ[32];
            std::snprintf(succ, sizeof succ, "%d/%d", r.successes, r.attempts);
            std::printf("%-10s %-11s %9s %9.2f %9.2f  %s\n", r.query.c_str(), r.planner.c_str(), succ, r.median, r.best,
                        r.runs.c_str());
        }
        if (wants("RRTstar") || wants("BITstar"))
        {
            std::string given;
            for (const std::string &x : settings())
                given += " " + x;
            std::printf(
                "\nRRT*, BIT*: OMPL's defaults but for the settings given (%s), %g s per run, seeds 1..%u "
                "(one process per run), cost of the exact solution under VehicleRoadObjective [weight x m]\n",
                given.empty() ? "none" : given.c_str() + 1, seconds, seeds);
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "lattice_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}
