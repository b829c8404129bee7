// Motion primitives of the lattice planner: headings, the curves (the space's own), what they
// claim, completeness on an open map, the swept cells against a dense brute-force sweep and the
// FCL motion validator (the oracle), the cache and the primitives file.
#include <terraplan/state_spaces/MotionPrimitives.h>
#include <terraplan/state_spaces/VehicleMotionValidator.h>
#include <terraplan/state_spaces/VehicleSpaceInformation.h>

#include "VehicleBruteForce.h"

#include <terraplan/maps/MapError.h>

#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include <cmath>
#include <fstream>
#include <future>
#include <random>
#include <set>
#include <thread>

using namespace terraplan;
using state_spaces::CellOffset;
using state_spaces::HeadingScheme;
using state_spaces::MotionPrimitives;
using state_spaces::PrimitiveOptions;
using state_spaces::VehicleSpace;

namespace
{
    const VehicleSpace &spaceOf(const ompl::base::SpaceInformationPtr &si)
    {
        return *state_spaces::vehicleSpaceOf(si->getStateSpace().get());
    }

    maps::RoadMapPtr openMap(int w, int h, maps::CellSize cell)
    {
        return std::make_shared<const maps::RoadMap>(w, h, std::vector<float>(std::size_t(w) * h, 1.0f), cell, "open");
    }

    /** The space's curve between two lattice states of \e p (cell (x, y)). */
    state_spaces::VehicleCurve curveAt(const ompl::base::SpaceInformationPtr &si, const MotionPrimitives &p,
                                       const state_spaces::MotionPrimitive &m, int x, int y)
    {
        ompl::base::ScopedState<> a(si), b(si);
        VehicleSpace::setPose(a.get(), x + 0.5, y + 0.5, p.headingYaw(m.fromHeading));
        VehicleSpace::setPose(b.get(), x + m.end.dx + 0.5, y + m.end.dy + 0.5, p.headingYaw(m.toHeading));
        return spaceOf(si).curve(a.get(), b.get());
    }

    struct Setup
    {
        const char *name;
        bool reverse;
        unsigned headings;
        maps::CellSize cell;
        bool gentle{false};
    };

    const std::vector<Setup> &setups()
    {
        static const std::vector<Setup> s = {
            {"rs16", true, 16, {0.5}},           {"dubins16", false, 16, {0.5}},
            {"rs16_rect", true, 16, {0.5, 0.7}}, {"dubins72_rect", false, 72, {0.5, 0.7}},
            {"rs72", true, 72, {0.5}},           {"rs16_gentle", true, 16, {0.5}, true}};
        return s;
    }

    state_spaces::VehicleModel car(bool reverse)
    {
        auto v = state_spaces::carVehicle();
        v.reverse = reverse;
        return v;
    }
}  // namespace

TEST(MotionPrimitives, CellVectorHeadingsAreExactCellDirectionsInTheMetricFrame)
{
    const maps::CellSize cell{0.5, 0.7};
    const auto yaws = state_spaces::latticeHeadings(16, HeadingScheme::CELL_VECTORS, cell);
    ASSERT_EQ(yaws.size(), 16u);
    // (2, 1) east-north: yaw = atan2(1 x 0.7, 2 x 0.5).
    EXPECT_DOUBLE_EQ(yaws[1], std::atan2(0.7, 1.0));
    EXPECT_DOUBLE_EQ(yaws[2], std::atan2(0.7, 0.5));
    EXPECT_DOUBLE_EQ(yaws[4], M_PI / 2);
    EXPECT_DOUBLE_EQ(yaws[8], -M_PI);  // normalised into [-pi, pi) as setPose stores it
    for (unsigned k = 1; k < 16; ++k)  // counter-clockwise, strictly
        EXPECT_GT(std::remainder(yaws[k] - yaws[k - 1], 2 * M_PI), 0.0) << k;
    const auto uniform = state_spaces::latticeHeadings(72, HeadingScheme::CELL_VECTORS, cell);
    EXPECT_NEAR(uniform[5], 2 * M_PI * 5 / 72, 1e-15);
    EXPECT_DOUBLE_EQ(uniform[36], -M_PI);
}

TEST(MotionPrimitives, HeadingOfFindsExactlyTheLatticeHeadings)
{
    auto si = state_spaces::makeVehicleSpaceInformation(openMap(20, 20, {0.5, 0.7}), car(true));
    for (const unsigned K : {16u, 72u})
    {
        PrimitiveOptions o;
        o.headings = K;
        const auto p = state_spaces::makeMotionPrimitives(spaceOf(si), o);
        ASSERT_EQ(p.headings(), K);
        for (unsigned k = 0; k < K; ++k)
        {
            const double yaw = p.headingYaw(k);
            EXPECT_EQ(p.headingOf(yaw), k);
            EXPECT_EQ(p.headingOf(yaw + 2 * M_PI), k);
            EXPECT_EQ(p.headingOf(yaw - 4 * M_PI + 5e-10), k);
            EXPECT_FALSE(p.headingOf(yaw + 1e-6).has_value());
            // What setPose stores is the heading itself.
            ompl::base::ScopedState<> s(si);
            VehicleSpace::setPose(s.get(), 1.5, 1.5, yaw);
            EXPECT_EQ(s->as<ompl::base::SE2StateSpace::StateType>()->getYaw(), yaw);
        }
        EXPECT_FALSE(p.headingOf(std::nan("")).has_value());
    }
}

TEST(MotionPrimitives, EveryPrimitiveIsTheSpacesCurveAndWhatItClaims)
{
    for (const auto &s : setups())
    {
        SCOPED_TRACE(s.name);
        const auto v = car(s.reverse);
        auto si = state_spaces::makeVehicleSpaceInformation(openMap(60, 60, s.cell), v);
        PrimitiveOptions o;
        o.headings = s.headings;
        o.gentleTurns = s.gentle;
        const auto p = state_spaces::makeMotionPrimitives(spaceOf(si), o);
        EXPECT_GT(p.bytes(), p.size() * sizeof(state_spaces::MotionPrimitive));
        // Per heading: two straights and the tightest turn to every other end heading (and a
        // gentle one), as many reverse copies.
        const std::size_t turns = 2 * std::max(1L, std::lround(s.headings / 16.0));
        EXPECT_EQ(p.size(), s.headings * (2 + turns * (s.gentle ? 2 : 1)) * (s.reverse ? 2 : 1));
        std::size_t total = 0, reverse = 0;
        for (unsigned k = 0; k < p.headings(); ++k)
        {
            std::set<std::tuple<unsigned, int, int>> seen;
            bool shortStraight = false, anyLeft = false, anyRight = false;
            for (const auto &m : p.from(k))
            {
                ++total;
                EXPECT_EQ(m.fromHeading, k);
                EXPECT_TRUE(seen.insert({m.toHeading, m.end.dx, m.end.dy}).second) << "duplicate";
                const int K = int(p.headings());
                const int turn = (int(m.toHeading) - int(k) + K + K / 2) % K - K / 2;
                EXPECT_LE(std::abs(turn), std::max(1L, std::lround(K / 16.0)));
                anyLeft |= turn == 1 && !m.reverse;
                anyRight |= turn == -1 && !m.reverse;
                // The curve is the space's own, from cell (0,0) and from another cell.
                for (const auto &[x, y] : {std::pair<int, int>{0, 0}, {17, 23}})
                {
                    const auto c = curveAt(si, p, m, x, y);
                    ASSERT_EQ(c.size(), m.curve.size());
                    for (std::size_t i = 0; i < c.size(); ++i)
                    {
                        EXPECT_EQ(c[i].turn, m.curve[i].turn);
                        EXPECT_EQ(c[i].reverse, m.curve[i].reverse);
                        EXPECT_NEAR(c[i].length, m.curve[i].length, 1e-9);
                        EXPECT_NEAR(c[i].start.x - x * s.cell.dx, m.curve[i].start.x, 1e-9);
                        EXPECT_NEAR(c[i].start.y + y * s.cell.dy, m.curve[i].start.y, 1e-9);
                    }
                }
                const auto e = m.curve.back().end();
                EXPECT_NEAR(e.x, (m.end.dx + 0.5) * s.cell.dx, 1e-9);
                EXPECT_NEAR(e.y, -(m.end.dy + 0.5) * s.cell.dy, 1e-9);
                EXPECT_NEAR(std::remainder(e.yaw - p.headingYaw(m.toHeading), 2 * M_PI), 0.0, 1e-9);
                // Forward-only or backward-only; no loop.
                const bool anyBack = std::any_of(m.curve.begin(), m.curve.end(), [](auto &q) { return q.reverse; });
                const bool anyFwd = std::any_of(m.curve.begin(), m.curve.end(), [](auto &q) { return !q.reverse; });
                EXPECT_EQ(m.reverse, anyBack);
                EXPECT_FALSE(anyBack && anyFwd);
                if (m.reverse)
                {
                    ++reverse;
                    EXPECT_TRUE(v.reverse);
                }
                const double chord = std::hypot(m.end.dx * s.cell.dx, m.end.dy * s.cell.dy);
                EXPECT_NEAR(m.length, state_spaces::curveLength(m.curve), 1e-12);
                const double gap =
                    std::abs(std::remainder(p.headingYaw(m.toHeading) - p.headingYaw(m.fromHeading), 2 * M_PI));
                EXPECT_LE(m.length, 1.3 * chord + v.turningRadius * gap + 1e-9);
                EXPECT_LE(std::abs(m.end.dx), p.reach());
                EXPECT_LE(std::abs(m.end.dy), p.reach());
                for (const auto &c : m.swept)
                    EXPECT_LE(std::max(std::abs(c.dx), std::abs(c.dy)), p.reach());
                if (s.headings == 16 && !m.reverse && turn == 0 && m.curve.size() == 1 && m.curve[0].turn == 0)
                {
                    const double yaw = std::atan2(-m.end.dy * s.cell.dy, m.end.dx * s.cell.dx);
                    EXPECT_NEAR(std::remainder(yaw - p.headingYaw(k), 2 * M_PI), 0.0, 1e-12);
                    shortStraight |= std::max(std::abs(m.end.dx), std::abs(m.end.dy)) <= 2;
                }
            }
            if (s.headings == 16)
            {
                EXPECT_TRUE(shortStraight) << "heading " << k;
            }
            EXPECT_TRUE(anyLeft && anyRight) << "heading " << k;
        }
        EXPECT_EQ(total, p.size());
        EXPECT_EQ(reverse > 0, s.reverse);
    }
}

TEST(MotionPrimitives, ACarReachesEveryLatticeStateOfAnOpenMap)
{
    // Breadth-first search over the primitives' end offsets on a large open region: every
    // (cell, heading) of its central part is reached from one start state.
    for (const auto &s : setups())
    {
        SCOPED_TRACE(s.name);
        auto si = state_spaces::makeVehicleSpaceInformation(openMap(60, 60, s.cell), car(s.reverse));
        PrimitiveOptions o;
        o.headings = s.headings;
        o.gentleTurns = s.gentle;
        const auto p = state_spaces::makeMotionPrimitives(spaceOf(si), o);
        const int N = 140, K = int(p.headings());
        std::vector<char> seen(std::size_t(N) * N * K, 0);
        auto id = [&](int x, int y, int k) { return (std::size_t(y) * N + x) * K + k; };
        std::vector<std::array<int, 3>> open{{N / 2, N / 2, 0}};
        seen[id(N / 2, N / 2, 0)] = 1;
        while (!open.empty())
        {
            const auto [x, y, k] = open.back();
            open.pop_back();
            for (const auto &m : p.from(unsigned(k)))
            {
                const int nx = x + m.end.dx, ny = y + m.end.dy;
                if (nx < 0 || ny < 0 || nx >= N || ny >= N || seen[id(nx, ny, int(m.toHeading))])
                    continue;
                seen[id(nx, ny, int(m.toHeading))] = 1;
                open.push_back({nx, ny, int(m.toHeading)});
            }
        }
        int missing = 0;
        for (int y = N / 2 - 10; y < N / 2 + 10; ++y)
            for (int x = N / 2 - 10; x < N / 2 + 10; ++x)
                for (int k = 0; k < K; ++k)
                {
                    missing += seen[id(x, y, k)] == 0;
                }
        EXPECT_EQ(missing, 0);
    }
}

TEST(MotionPrimitives, SweptCellsHoldEveryCellADenseSweepOverlaps)
{
    // Poses every 5 mm, the footprint's exact overlap area with each cell (brute force):
    // every cell overlapped with positive area is a swept cell.
    for (const auto &s : setups())
    {
        if (s.headings != 16 || s.gentle)
            continue;
        SCOPED_TRACE(s.name);
        for (const auto &v : {car(s.reverse), [&]
                              {
                                  auto p = vbf::pentagonVehicle();
                                  p.reverse = s.reverse;
                                  return p;
                              }()})
        {
            auto si = state_spaces::makeVehicleSpaceInformation(openMap(60, 60, s.cell), v);
            const auto p = state_spaces::makeMotionPrimitives(spaceOf(si));
            double extra = 0, count = 0;
            if ((v.name == "pentagon") == (s.reverse || s.cell.dx != s.cell.dy))
                continue;  // the car on Reeds-Shepp, the pentagon on Dubins, square cells
            for (const unsigned k : {0u, 1u, 2u})
                for (const auto &m : p.from(k))
                {
                    std::set<std::pair<int, int>> dense;
                    const double length = m.length;
                    const int n = std::max(1, int(std::ceil(length / 5e-3)));
                    for (int i = 0; i <= n; ++i)
                    {
                        const auto poly = vbf::footprint(v, state_spaces::poseAlong(m.curve, length * i / n));
                        double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
                        for (const auto &q : poly)
                        {
                            x0 = std::min(x0, q[0]);
                            x1 = std::max(x1, q[0]);
                            y0 = std::min(y0, q[1]);
                            y1 = std::max(y1, q[1]);
                        }
                        for (int r = int(std::floor(-y1 / s.cell.dy)); r <= int(std::floor(-y0 / s.cell.dy)); ++r)
                            for (int c = int(std::floor(x0 / s.cell.dx)); c <= int(std::floor(x1 / s.cell.dx)); ++c)
                                if (vbf::clippedArea(poly, c * s.cell.dx, (c + 1) * s.cell.dx, -(r + 1) * s.cell.dy,
                                                     -r * s.cell.dy) > 1e-12)
                                    dense.insert({c, r});
                    }
                    std::set<std::pair<int, int>> swept;
                    for (const auto &c : m.swept)
                        swept.insert({c.dx, c.dy});
                    for (const auto &c : dense)
                        EXPECT_TRUE(swept.count(c))
                            << "cell (" << c.first << ", " << c.second << ") of primitive " << m.fromHeading << " -> "
                            << m.toHeading << " (" << m.end.dx << ", " << m.end.dy << ")";
                    extra += double(swept.size() - dense.size());
                    count += double(dense.size());
                }
            // Tight: a few per cent more cells than the dense sweep finds.
            EXPECT_LT(extra / count, 0.1) << v.name;
            std::cout << s.name << " " << v.name << ": swept cells " << (count + extra) << ", dense " << count << "\n";
        }
    }
}

TEST(MotionPrimitives, SweptCellsOfAStraightBoxAreTheStretchedBoxInClosedForm)
{
    // A 1.0 x 0.6 m box (reference point 0.2 m in front of its rear edge) driving east sweeps the
    // box stretched by the length; grown by rho = step / 2 + 1e-6 m (a straight), the cells
    // overlapping [X0, X1] x [Y0, Y1] with positive area are the columns floor((X0 - rho) / dx)
    // .. ceil((X1 + rho) / dx) - 1 and the rows floor(-(Y1 + rho) / dy) .. ceil(-(Y0 - rho) / dy)
    // - 1.
    state_spaces::VehicleModel v = state_spaces::carVehicle();
    v.footprint = state_spaces::rectangleFootprint(1.0, 0.6, 0.2);
    const maps::CellSize cell{0.5, 0.7};
    const double step = 0.01, rho = step / 2 + 1e-6;
    auto closedForm = [&](double x0, double x1, double y0, double y1)
    {
        std::vector<CellOffset> want;
        for (int r = int(std::floor(-(y1 + rho) / cell.dy)); r <= int(std::ceil(-(y0 - rho) / cell.dy)) - 1; ++r)
            for (int c = int(std::floor((x0 - rho) / cell.dx)); c <= int(std::ceil((x1 + rho) / cell.dx)) - 1; ++c)
                want.push_back({c, r});
        return want;
    };
    state_spaces::CurvePiece piece;
    piece.start = {0.3, -0.35, 0.0};
    piece.length = 2.0;
    const auto want = closedForm(0.1, 3.1, -0.65, -0.05);  // columns 0..6, rows 0
    EXPECT_EQ(want.size(), 7u);
    EXPECT_EQ(state_spaces::sweptCells(v, cell, {piece}, step), want);
    // Driven backwards from the other end: the same cells.
    piece.reverse = true;
    piece.start = {2.3, -0.35, 0.0};
    EXPECT_EQ(state_spaces::sweptCells(v, cell, {piece}, step), want);
    // A box edge on a grid line (Y = 0, X = 0) takes the next row and column (rho > 0: stricter
    // than the touching rule, by design), one 3 step short of the line X = 3 does not.
    piece.reverse = false;
    piece.start = {0.2, -0.3, 0.0};
    piece.length = 2.0 - 3 * step;
    const auto edge = closedForm(0.0, 3.0 - 3 * step, -0.6, 0.0);  // columns -1..5, rows -1..0
    EXPECT_EQ(edge.size(), 14u);
    EXPECT_EQ(state_spaces::sweptCells(v, cell, {piece}, step), edge);
}

TEST(MotionPrimitives, SweptCellsFreeMeansTheMotionValidatorAccepts)
{
    // Random maps, every primitive (K = 16 and 72) at random cells: when all its swept cells are free and inside
    // the map, VehicleMotionValidator::checkMotion (FCL, the oracle) accepts the motion.
    long accepted = 0, stricter = 0, free = 0, trials = 0;
    for (int t = 0; t < 8; ++t)
    {
        const maps::CellSize cell = t % 2 == 0 ? maps::CellSize{0.5} : maps::CellSize{0.5, 0.7};
        auto v = t % 4 < 2 ? car(t % 8 < 4) : vbf::pentagonVehicle();
        v.reverse = t % 8 < 4;
        auto m = vbf::randomMap(50, 40, 0.04, 2, cell, 900 + t);
        auto si = state_spaces::makeVehicleSpaceInformation(m, v);
        PrimitiveOptions o;
        o.headings = t % 3 == 2 ? 72 : 16;
        const auto p = state_spaces::makeMotionPrimitives(spaceOf(si), o);
        const int placements = int(40 * 16 / o.headings);
        std::mt19937 rng(77 + t);
        std::uniform_int_distribution<int> X(0, m->width() - 1), Y(0, m->height() - 1);
        ompl::base::ScopedState<> a(si), b(si);
        for (unsigned k = 0; k < p.headings(); ++k)
            for (const auto &pr : p.from(k))
                for (int i = 0; i < placements; ++i)
                {
                    const int x = X(rng), y = Y(rng);
                    bool tableFree = true;
                    for (const auto &c : pr.swept)
                        tableFree = tableFree && m->contains(x + c.dx, y + c.dy) && m->isFree(x + c.dx, y + c.dy);
                    VehicleSpace::setPose(a.get(), x + 0.5, y + 0.5, p.headingYaw(pr.fromHeading));
                    VehicleSpace::setPose(b.get(), x + pr.end.dx + 0.5, y + pr.end.dy + 0.5,
                                          p.headingYaw(pr.toHeading));
                    const bool ok = si->checkMotion(a.get(), b.get()) && si->isValid(a.get());
                    ++trials;
                    free += tableFree;
                    accepted += ok;
                    if (tableFree)
                        EXPECT_TRUE(ok) << "primitive " << pr.fromHeading << " -> " << pr.toHeading << " (" << pr.end.dx
                                        << ", " << pr.end.dy << ") at cell (" << x << ", " << y << ")";
                    else
                        stricter += ok;
                }
    }
    std::cout << trials << " motions: " << free << " table-free, " << accepted << " accepted by the validator, "
              << stricter << " accepted but not table-free (" << 100.0 * stricter / std::max(1L, accepted)
              << "% of accepted)\n";
    EXPECT_GT(free, trials / 20);
    EXPECT_LT(stricter, accepted / 10);
}

TEST(MotionPrimitives, AreCachedOncePerVehicleCellAndOptionsThreadSafely)
{
    auto si = state_spaces::makeVehicleSpaceInformation(openMap(30, 30, {0.5, 0.6}), car(true));
    auto si2 = state_spaces::makeVehicleSpaceInformation(openMap(80, 10, {0.5, 0.6}), car(true));
    std::vector<std::future<const std::vector<state_spaces::MotionPrimitive> *>> runs;
    for (int i = 0; i < 4; ++i)
        runs.push_back(
            std::async(std::launch::async, [&] { return &state_spaces::makeMotionPrimitives(spaceOf(si)).from(3); }));
    const auto *first = runs[0].get();
    for (int i = 1; i < 4; ++i)
        EXPECT_EQ(runs[i].get(), first);
    // Another map size, same vehicle and cell: the same primitives.
    EXPECT_EQ(&state_spaces::makeMotionPrimitives(spaceOf(si2)).from(3), first);
    PrimitiveOptions o;
    o.maxLength = 6.0;
    const auto shorter = state_spaces::makeMotionPrimitives(spaceOf(si), o);
    EXPECT_NE(&shorter.from(3), first);
    for (unsigned k = 0; k < shorter.headings(); ++k)
        for (const auto &m : shorter.from(k))
            EXPECT_LE(std::hypot(m.end.dx * 0.5, m.end.dy * 0.6), 6.0 + 1e-9);
    auto dubins = state_spaces::makeVehicleSpaceInformation(openMap(30, 30, {0.5, 0.6}), car(false));
    EXPECT_NE(&state_spaces::makeMotionPrimitives(spaceOf(dubins)).from(3), first);
    EXPECT_THROW(state_spaces::makeMotionPrimitives(spaceOf(si),
                                                    []
                                                    {
                                                        PrimitiveOptions b;
                                                        b.headings = 2;
                                                        return b;
                                                    }()),
                 ompl::Exception);
}

TEST(MotionPrimitives, FileRoundTripsAndBadLinesNameFileAndLine)
{
    auto si = state_spaces::makeVehicleSpaceInformation(openMap(30, 30, {0.5, 0.7}), car(true));
    const auto &space = spaceOf(si);
    const auto p = state_spaces::makeMotionPrimitives(space);
    const std::string path = test::tempDir() + "/car.primitives";
    state_spaces::writeMotionPrimitivesFile(path, p);
    state_spaces::writeMotionPrimitivesFile(path, p);  // our own file: replaced
    const auto q = state_spaces::readMotionPrimitivesFile(path, space);
    ASSERT_EQ(q.headings(), p.headings());
    ASSERT_EQ(q.size(), p.size());
    EXPECT_EQ(q.reach(), p.reach());
    for (unsigned k = 0; k < p.headings(); ++k)
    {
        EXPECT_EQ(q.headingYaw(k), p.headingYaw(k));
        ASSERT_EQ(q.from(k).size(), p.from(k).size());
        for (std::size_t i = 0; i < p.from(k).size(); ++i)
        {
            const auto &a = p.from(k)[i], &b = q.from(k)[i];
            EXPECT_EQ(a.toHeading, b.toHeading);
            EXPECT_EQ(a.end, b.end);
            EXPECT_EQ(a.reverse, b.reverse);
            EXPECT_EQ(a.length, b.length);
            EXPECT_EQ(a.swept.size(), b.swept.size());
        }
    }
    // Someone else's file is not replaced.
    const std::string other = test::writeTextFile("not_ours.txt", "hello\n");
    EXPECT_THROW(state_spaces::writeMotionPrimitivesFile(other, p), maps::MapError);

    auto errorOf = [&](const std::string &name, const std::string &text)
    {
        const std::string f = test::writeTextFile(name, text);
        try
        {
            state_spaces::readMotionPrimitivesFile(f, space);
        }
        catch (const maps::MapError &e)
        {
            const std::string m = e.what();
            EXPECT_EQ(m.rfind(f + ":", 0), 0u) << m;
            EXPECT_EQ(m.find('\n'), std::string::npos) << m;
            return m.substr(f.size());
        }
        return std::string("(no error)");
    };
    const std::string head = "terraplan-primitives 1\nheadings 16 cell_vectors\ncell 0.5 0.7\nradius 5\nreverse 1\n";
    EXPECT_EQ(errorOf("ok.prim", head + "primitives 2\n0 0 1 0 0\n8 8 -1 0 0\n"), "(no error)");
    EXPECT_EQ(errorOf("magic.prim", "hello 1\n"),
              ":1: is not a primitives file (expected 'terraplan-primitives 1' first)");
    EXPECT_EQ(errorOf("cell.prim", "terraplan-primitives 1\nheadings 16 cell_vectors\ncell 0.5 0.5\n"),
              ":3: made for cells of 0.5 x 0.5 m, the map's are 0.5 x 0.7 m");
    EXPECT_EQ(errorOf("radius.prim", "terraplan-primitives 1\nheadings 16 cell_vectors\ncell 0.5 0.7\nradius 4\n"),
              ":4: made for a turning radius of 4 m, the vehicle's is 5 m");
    EXPECT_EQ(errorOf("scheme.prim", "terraplan-primitives 1\nheadings 72 cell_vectors\n"),
              ":2: cell_vectors headings need 16 headings, not 72");
    EXPECT_EQ(errorOf("back.prim", head + "primitives 2\n0 0 1 0 0\n# a comment\n0 0 -1 0 0\n"),
              ":9: the vehicle's curve drives backwards, the line says reverse 0");
    EXPECT_EQ(errorOf("range.prim", head + "primitives 1\n16 0 1 0 0\n"),
              ":7: from must be an integer in [0, 15], not '16'");
    EXPECT_EQ(errorOf("twice.prim", head + "primitives 2\n0 0 1 0 0\n0 0 1 0 0\n"),
              ":8: the primitive 0 0 1 0 0 is there twice");
    EXPECT_EQ(errorOf("short.prim", head + "primitives 3\n0 0 1 0 0\n"),
              ":7: ends after 1 of the 3 primitives it announces");
    EXPECT_EQ(errorOf("long.prim", head + "primitives 1\n0 0 1 0 0\n0 0 2 0 0\n"),
              ":8: more primitive lines than the 1 it announces");
    EXPECT_EQ(errorOf("still.prim", head + "primitives 1\n3 3 0 0 0\n"), ":7: the primitive does not move");
    EXPECT_EQ(errorOf("words.prim", head + "primitives 1\n0 0 1 0\n"),
              ":7: expected 'from to dx dy reverse', found '0 0 1 0'");
    EXPECT_EQ(errorOf("frac.prim", head + "primitives 1\n0 0 1.5 0 0\n"),
              ":7: dx must be an integer in [-100000, 100000], not '1.5'");
    auto dubins = state_spaces::makeVehicleSpaceInformation(openMap(30, 30, {0.5, 0.7}), car(false));
    const std::string f = test::writeTextFile("rev.prim", head + "primitives 0\n");
    try
    {
        state_spaces::readMotionPrimitivesFile(f, spaceOf(dubins));
        ADD_FAILURE() << "no error";
    }
    catch (const maps::MapError &e)
    {
        EXPECT_EQ(std::string(e.what()), f + ":5: made for a vehicle that reverses; 'car' may not");
    }
}

TEST(MotionPrimitives, Figures)
{
    // Not an assertion of time: the figures of docs/lattice.md.
    for (const unsigned K : {16u, 72u})
        for (const bool reverse : {false, true})
        {
            auto si = state_spaces::makeVehicleSpaceInformation(openMap(20, 20, {0.5}), car(reverse));
            PrimitiveOptions o;
            o.headings = K;
            const auto p = state_spaces::makeMotionPrimitives(spaceOf(si), o);
            std::size_t sweptSum = 0, sweptMax = 0;
            for (unsigned k = 0; k < K; ++k)
                for (const auto &m : p.from(k))
                {
                    sweptSum += m.swept.size();
                    sweptMax = std::max(sweptMax, m.swept.size());
                }
            std::cout << "car " << (reverse ? "reeds-shepp" : "dubins") << " K=" << K << " 0.5 m: " << p.size()
                      << " primitives in " << p.seconds() << " s, swept cells mean "
                      << double(sweptSum) / double(p.size()) << " max " << sweptMax << ", reach " << p.reach() << ", "
                      << p.bytes() / 1024.0 << " KiB\n";
            EXPECT_GT(p.size(), 0u);
        }
}
