// WeightedSlopeObjective on analytic terrains, against the closed form of the cost definition
// (DESIGN.md, "Terrain (weighted slope)"): piece cost = road line integral x
// (1 + k_up max(g,0) + k_down max(-g,0)) sqrt(1 + g^2), pieces at most one cell along either axis.
#include <terraplan/maps/TerrainRoads.h>
#include <terraplan/objectives/WeightedSlopeObjective.h>
#include "tests/support/BruteForce.h"
#include "tests/support/TestTerrain.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <variant>

namespace ob = ompl::base;
namespace mp = terraplan::maps;
namespace to = terraplan::objectives;
using terraplan::test::demOf;
using terraplan::test::openRoads;
using terraplan::test::Terrain;

using terraplan::test::slopeParams;

namespace
{
    const double INF = std::numeric_limits<double>::infinity();

    /** The objective's cost of the straight motion (x0, y0) -> (x1, y1). */
    double cost(const Terrain &t, double x0, double y0, double x1, double y1)
    {
        ob::ScopedState<> a(t.si), b(t.si);
        a[0] = x0;
        a[1] = y0;
        b[0] = x1;
        b[1] = y1;
        return t.opt->motionCost(a.get(), b.get()).value();
    }

    /** The slope factor written out from the definition (not through objectives::slopeFactor). */
    double factor(double g, const to::SlopeParams &p)
    {
        return (1 + p.kUp * std::max(g, 0.0) + p.kDown * std::max(-g, 0.0)) * std::sqrt(1 + g * g);
    }

}  // namespace

TEST(WeightedSlopeObjective, TiltedPlaneAlongAnAxisUpAndDown)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const double a = 0.2, cell = 2.0;  // grade 0.2 along x, 2 m cells
    const auto p = slopeParams(3.0, 0.5);
    const Terrain t(openRoads(12, 1, cell), demOf(12, 1, cell, [&](double x, double) { return a * x; }), p);
    const double run = 10 * cell;  // (0.5,0.5) -> (10.5,0.5)
    const double up = run * (1 + p.kUp * a) * std::sqrt(1 + a * a);
    const double down = run * (1 + p.kDown * a) * std::sqrt(1 + a * a);
    // The DEM holds float32 elevations: closed forms agree to float precision.
    EXPECT_NEAR(cost(t, 0.5, 0.5, 10.5, 0.5), up, 1e-6 * up);
    EXPECT_NEAR(cost(t, 10.5, 0.5, 0.5, 0.5), down, 1e-6 * up);
    EXPECT_FALSE(t.opt->isSymmetric());
}

TEST(WeightedSlopeObjective, TiltedPlaneAtAnAngle)
{
    // z = X / 4 - Y / 8 [m] on 2 m cells: every centre's z is exact in float32, and bilinear
    // interpolation reproduces a plane, so each piece has the plane's grade along the motion.
    const double cell = 2.0;
    const auto p = slopeParams(2.5, 0.75);
    const Terrain t(openRoads(10, 6, cell), demOf(10, 6, cell, [](double x, double y) { return x / 4 - y / 8; }), p);
    const double run = std::hypot(8.0, 4.0) * cell;  // (0.5,0.5) -> (8.5,4.5) [m]
    const double g = (8 * cell / 4 - 4 * cell / 8) / run;
    EXPECT_NEAR(cost(t, 0.5, 0.5, 8.5, 4.5), run * factor(g, p), 1e-12 * run);
    EXPECT_NEAR(cost(t, 8.5, 4.5, 0.5, 0.5), run * factor(-g, p), 1e-12 * run);
    // Across the fall line (dz = 0): the flat cost, whatever k_up and k_down.
    EXPECT_NEAR(cost(t, 0.5, 0.5, 2.5, 4.5), std::hypot(2.0, 4.0) * cell, 1e-12 * run);
}

TEST(WeightedSlopeObjective, EqualKIsSymmetric)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Terrain t(openRoads(9, 7, 1.5), demOf(9, 7, 1.5, [&](double, double) { return 2.0 * u(rng); }),
                    slopeParams(1.5, 1.5));
    EXPECT_TRUE(t.opt->isSymmetric());
    for (int i = 0; i < 50; ++i)
    {
        const double x0 = 0.5 + 8 * u(rng), y0 = 0.5 + 6 * u(rng), x1 = 0.5 + 8 * u(rng), y1 = 0.5 + 6 * u(rng);
        const double c = cost(t, x0, y0, x1, y1);
        EXPECT_NEAR(cost(t, x1, y1, x0, y0), c, 1e-9 * c) << x0 << "," << y0 << " -> " << x1 << "," << y1;
    }
}

TEST(WeightedSlopeObjective, GradeChangesPieceByPieceAlongEitherAxis)
{
    // z changes along one axis only, from cell to cell; the motion spans 3 cells along that axis
    // and 1 along the other, so it is 3 pieces whose ends lie on the centres' lines: each has
    // its own grade, (h[i+1] - h[i]) / run per piece. One piece for the whole motion (or pieces
    // over a cell long) would average the climbs and descents and cost less.
    const double cell = 1.5;
    const double h[4] = {0.0, 1.0, -0.5, 2.0};
    const auto p = slopeParams(2.0, 0.5);
    const double piece = std::hypot(3.0, 1.0) / 3 * cell;  // [m]
    double expected = 0.0;
    for (int i = 0; i < 3; ++i)
        expected += piece * factor((h[i + 1] - h[i]) / piece, p);
    const auto column = [&](double x, double) { return h[static_cast<int>(x / cell)]; };
    const auto row = [&](double, double y) { return h[static_cast<int>(y / cell)]; };
    const Terrain alongX(openRoads(4, 2, cell), demOf(4, 2, cell, column), p);
    const Terrain alongY(openRoads(2, 4, cell), demOf(2, 4, cell, row), p);
    EXPECT_NEAR(cost(alongX, 0.5, 0.5, 3.5, 1.5), expected, 1e-12 * expected);
    EXPECT_NEAR(cost(alongY, 0.5, 0.5, 1.5, 3.5), expected, 1e-12 * expected);
    const double onePiece = 3 * piece * factor(2.0 / (3 * piece), p);
    EXPECT_GT(expected, 1.2 * onePiece);  // the test tells the two apart
}

TEST(WeightedSlopeObjective, RoadWeightsScaleTheLineIntegral)
{
    // Weights 1..5 along a row of a plane of grade a: cost = cell (w0/2 + w1 + w2 + w3 + w4/2)
    // x the slope factor of a.
    const double a = 0.25, cell = 2.0;
    const auto p = slopeParams(4.0, 1.0);
    auto roads = std::make_shared<mp::RoadMap>(5, 1, std::vector<float>{1, 2, 3, 4, 5}, cell, "weights");
    const Terrain t(roads, demOf(5, 1, cell, [&](double x, double) { return a * x; }), p);
    const double road = cell * (0.5 + 2 + 3 + 4 + 2.5);
    EXPECT_NEAR(cost(t, 0.5, 0.5, 4.5, 0.5), road * factor(a, p), 1e-12 * road);
    EXPECT_NEAR(cost(t, 4.5, 0.5, 0.5, 0.5), road * factor(-a, p), 1e-12 * road);
}

TEST(WeightedSlopeObjective, TiltedPlanesOnAGeographicDemsPixel)
{
    // 0.6 m x 0.55 m cells (a 1/180000 degree pixel near 21.5 deg S): the closed forms in metres
    // along x, along y and along a diagonal, to float precision (the DEM holds float32).
    const mp::CellSize cell(0.6, 0.55);
    const double a = 0.3, b = -0.2;
    const auto p = slopeParams(2.0, 1.0);
    const Terrain t(openRoads(16, 12, cell), demOf(16, 12, cell, [&](double x, double y) { return a * x + b * y; }), p);
    const double runX = 12 * cell.dx, runY = 9 * cell.dy;
    EXPECT_NEAR(cost(t, 1.5, 0.5, 13.5, 0.5), runX * factor(a, p), 1e-6 * runX);
    EXPECT_NEAR(cost(t, 2.5, 10.5, 2.5, 1.5), runY * factor(-b, p), 1e-6 * runY);
    const double run = std::hypot(9 * cell.dx, 9 * cell.dy), g = (a * 9 * cell.dx + b * 9 * cell.dy) / run;
    EXPECT_NEAR(cost(t, 0.5, 0.5, 9.5, 9.5), run * factor(g, p), 1e-6 * run);
}

TEST(WeightedSlopeObjective, APieceSteeperThanMaxGradeCostsInfinity)
{
    // A plane of grade exactly 0.5 (z = X / 2 on 1 m cells, exact in float32).
    const auto plane = demOf(6, 1, 1.0, [](double x, double) { return x / 2; });
    EXPECT_NEAR(cost(Terrain(openRoads(6, 1, 1.0), plane, slopeParams(1, 0, 0.5)), 0.5, 0.5, 5.5, 0.5),
                5 * factor(0.5, slopeParams(1, 0)), 1e-12);  // max_grade itself is allowed
    EXPECT_EQ(cost(Terrain(openRoads(6, 1, 1.0), plane, slopeParams(1, 0, 0.499)), 0.5, 0.5, 5.5, 0.5), INF);
    EXPECT_EQ(cost(Terrain(openRoads(6, 1, 1.0), plane, slopeParams(1, 0, 0.499)), 5.5, 0.5, 0.5, 0.5), INF);
    // A wall 3 m high along column 3: crossing it is out, running along its top is not.
    const Terrain wall(openRoads(6, 4, 1.0), demOf(6, 4, 1.0, [](double x, double) { return x > 3 && x < 4 ? 3 : 0; }),
                       slopeParams(1, 0, 1.0));
    EXPECT_EQ(cost(wall, 0.5, 1.5, 5.5, 1.5), INF);
    EXPECT_NEAR(cost(wall, 3.5, 0.5, 3.5, 3.5), 3.0, 1e-12);
    EXPECT_NEAR(cost(wall, 0.5, 0.5, 2.5, 3.5), std::hypot(2.0, 3.0), 1e-12);
}

TEST(WeightedSlopeObjective, NoDataOrABlockedCellCostsInfinity)
{
    auto dem = std::make_shared<mp::ElevationMap>(4, 1, std::vector<float>{0, 0, NAN, 0}, 1.0, "hole");
    auto roads = openRoads(4, 1, 1.0);
    const auto p = slopeParams(1, 1);
    EXPECT_EQ(to::weightedSlopeSegmentCost(*roads, *dem, p, 0.5, 0.5, 3.5, 0.5), INF);  // through the hole
    EXPECT_NEAR(to::weightedSlopeSegmentCost(*roads, *dem, p, 0.5, 0.5, 1.5, 0.5), 1.0, 1e-12);
    auto blocked = std::make_shared<mp::RoadMap>(4, 1, std::vector<float>{1, mp::BLOCKED, 1, 1}, 1.0, "blocked");
    const auto flat = demOf(4, 1, 1.0, [](double, double) { return 0.0; });
    EXPECT_EQ(to::weightedSlopeSegmentCost(*blocked, *flat, p, 0.5, 0.5, 2.5, 0.5), INF);
    EXPECT_NEAR(to::weightedSlopeSegmentCost(*blocked, *flat, p, 2.5, 0.5, 3.5, 0.5), 1.0, 1e-12);
}

TEST(WeightedSlopeObjective, LatticeEdgesAreMotionCostsBetweenCentres)
{
    // Every lattice edge is one piece, so its cost is motionCost between the two centres; an edge
    // the lattice leaves out (too steep, no data) is a motion of infinite cost.
    for (const mp::CellSize cell : {mp::CellSize(1.25), mp::CellSize(1.0, 2.0), mp::CellSize(0.59, 0.55)})
    {
        SCOPED_TRACE(cell.dx);
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const int w = 8, h = 6;
        std::vector<float> weight(w * h), z(w * h);
        for (auto &v : weight)
            v = static_cast<float>(1 + 3 * u(rng));
        for (auto &v : z)
            v = u(rng) < 0.08 ? NAN : static_cast<float>(2.0 * u(rng));
        z[0] = 0.f;
        const Terrain t(std::make_shared<mp::RoadMap>(w, h, weight, cell, "weights"),
                        std::make_shared<mp::ElevationMap>(w, h, z, cell, "random"), slopeParams(3.0, 1.0, 0.9));
        const auto view = t.opt->latticeView();
        // 48 distinct weights: the map keeps classes, and the kernel reads them.
        ASSERT_TRUE(std::holds_alternative<to::WeightedSlopeKernelT<to::ClassWeights>>(view->kernel()));
        const auto &kernel = std::get<to::WeightedSlopeKernelT<to::ClassWeights>>(view->kernel());
        int edges = 0, missing = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int d = 0; d < 8; ++d)
                {
                    const int nx = x + to::LATTICE_DX[d], ny = y + to::LATTICE_DY[d];
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h)
                        continue;
                    const double motion = cost(t, x + 0.5, y + 0.5, nx + 0.5, ny + 0.5);
                    if (kernel.edges(y * w + x) & (1u << d))
                    {
                        EXPECT_NEAR(kernel.edge(y * w + x, ny * w + nx, d), motion, 1e-12 * motion) << x << "," << y;
                        ++edges;
                    }
                    else
                    {
                        EXPECT_EQ(motion, INF) << x << "," << y << " direction " << d;
                        ++missing;
                    }
                }
        EXPECT_GT(edges, 100);
        EXPECT_GT(missing, 20);
    }
}

TEST(WeightedSlopeObjective, HeuristicIsALowerBound)
{
    for (const mp::CellSize cell : {mp::CellSize(2.0), mp::CellSize(1.0, 2.0), mp::CellSize(3.0, 0.5)})
    {
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<float> weight(10 * 10);
        for (auto &v : weight)
            v = static_cast<float>(0.5 + u(rng));
        const Terrain t(std::make_shared<mp::RoadMap>(10, 10, weight, cell, "weights"),
                        demOf(10, 10, cell, [&](double x, double y) { return std::sin(x / 3) * std::cos(y / 4) * 3; }),
                        slopeParams(2.0, 0.5));
        ob::ScopedState<> a(t.si), b(t.si);
        for (int i = 0; i < 200; ++i)
        {
            a[0] = 0.5 + 9 * u(rng);
            a[1] = 0.5 + 9 * u(rng);
            b[0] = 0.5 + 9 * u(rng);
            b[1] = 0.5 + 9 * u(rng);
            const double motion = t.opt->motionCost(a.get(), b.get()).value();
            EXPECT_LE(t.opt->motionCostHeuristic(a.get(), b.get()).value(), motion);
            ob::GoalState goal(t.si);  // the goal-region bound, through the terrain space's distance
            goal.setState(b);
            EXPECT_LE(t.opt->costToGo(a.get(), &goal).value(), motion * (1 + 1e-12));
        }
    }
    // Flat ground of the lightest weight: the bound is the cost.
    const Terrain flat(openRoads(5, 5, 2.0), demOf(5, 5, 2.0, [](double, double) { return 1.0; }), slopeParams(2, 2));
    ob::ScopedState<> s(flat.si), g(flat.si);
    s[0] = 0.5;
    s[1] = 1.0;
    g[0] = 4.0;
    g[1] = 4.5;
    EXPECT_NEAR(flat.opt->motionCostHeuristic(s.get(), g.get()).value(), std::hypot(3.5, 3.5) * 2.0, 1e-12);
    EXPECT_NEAR(flat.opt->motionCost(s.get(), g.get()).value(), std::hypot(3.5, 3.5) * 2.0, 1e-12);
}

TEST(WeightedSlopeObjective, RefusesBadParametersAndSizes)
{
    const Terrain t(openRoads(3, 3, 1.0), demOf(3, 3, 1.0, [](double, double) { return 0.0; }), slopeParams(1, 0));
    const auto make = [&](const to::SlopeParams &p, const mp::ElevationMapPtr &dem)
    { return std::make_shared<to::WeightedSlopeObjective>(t.si, t.roads, dem, p); };
    EXPECT_NO_THROW(make(slopeParams(0, 0), t.dem));
    EXPECT_THROW(make(slopeParams(-1, 0), t.dem), std::invalid_argument);
    EXPECT_THROW(make(slopeParams(0, -0.5), t.dem), std::invalid_argument);
    EXPECT_THROW(make(slopeParams(NAN, 0), t.dem), std::invalid_argument);
    EXPECT_THROW(make(slopeParams(INF, 0), t.dem), std::invalid_argument);
    EXPECT_THROW(make(slopeParams(1, 0, 0.0), t.dem), std::invalid_argument);
    EXPECT_THROW(make(slopeParams(1, 0, NAN), t.dem), std::invalid_argument);
    EXPECT_THROW(make(slopeParams(1, 0), demOf(4, 3, 1.0, [](double, double) { return 0.0; })), std::invalid_argument);
    EXPECT_THROW(make(slopeParams(1, 0), nullptr), std::invalid_argument);
    // Another cell size: grades and line integrals would be measured on different cells.
    EXPECT_THROW(make(slopeParams(1, 0), demOf(3, 3, mp::CellSize(1.0, 2.0), [](double, double) { return 0.0; })),
                 std::invalid_argument);
}

TEST(WeightedSlopeObjective, TiltedPlanesAlongXAndAlongYOnRectangularCells)
{
    // 1 m x 2 m cells. z = a X rises along x only, z = b Y along y only (X, Y in metres): a motion
    // along x on the first climbs a per metre of run, along y on the second b per metre; across
    // each, nothing.
    const mp::CellSize cell(1.0, 2.0);
    const double a = 0.25, b = 0.125;
    const auto p = slopeParams(3.0, 0.5);
    const Terrain alongX(openRoads(12, 8, cell), demOf(12, 8, cell, [&](double x, double) { return a * x; }), p);
    const Terrain alongY(openRoads(12, 8, cell), demOf(12, 8, cell, [&](double, double y) { return b * y; }), p);
    const double runX = 10 * cell.dx, runY = 6 * cell.dy;  // (0.5,0.5) -> (10.5,0.5), (0.5,0.5) -> (0.5,6.5)
    EXPECT_NEAR(cost(alongX, 0.5, 0.5, 10.5, 0.5), runX * factor(a, p), 1e-12 * runX);
    EXPECT_NEAR(cost(alongX, 10.5, 0.5, 0.5, 0.5), runX * factor(-a, p), 1e-12 * runX);
    EXPECT_NEAR(cost(alongX, 0.5, 0.5, 0.5, 6.5), runY, 1e-12 * runY);  // across the fall line
    EXPECT_NEAR(cost(alongY, 0.5, 0.5, 0.5, 6.5), runY * factor(b, p), 1e-12 * runY);
    EXPECT_NEAR(cost(alongY, 0.5, 6.5, 0.5, 0.5), runY * factor(-b, p), 1e-12 * runY);
    EXPECT_NEAR(cost(alongY, 0.5, 0.5, 10.5, 0.5), runX, 1e-12 * runX);
    // A diagonal on z = a X: run hypot(dx, dy) per cell, rise a dx per cell.
    const double runD = 6 * std::hypot(cell.dx, cell.dy), gD = a * 6 * cell.dx / runD;
    EXPECT_NEAR(cost(alongX, 0.5, 0.5, 6.5, 6.5), runD * factor(gD, p), 1e-12 * runD);
    // The lattice edges are the same pieces: E-W, N-S and diagonal on both planes.
    for (const Terrain *t : {&alongX, &alongY})
    {
        const auto view = t->opt->latticeView();
        const auto &k = std::get<to::WeightedSlopeKernelT<to::ClassWeights>>(view->kernel());
        const int w = 12, c = 3 * w + 4;  // cell (4, 3)
        for (int d = 0; d < 8; ++d)
        {
            const int nx = 4 + to::LATTICE_DX[d], ny = 3 + to::LATTICE_DY[d];
            EXPECT_NEAR(k.edge(c, ny * w + nx, d), cost(*t, 4.5, 3.5, nx + 0.5, ny + 0.5), 1e-12) << d;
        }
    }
    // A max grade between the two planes' grades: the x plane has no E-W edges, the y plane has.
    const Terrain steep(openRoads(12, 8, cell), demOf(12, 8, cell, [&](double x, double) { return a * x; }),
                        slopeParams(1.0, 1.0, 0.2));
    const auto view = steep.opt->latticeView();
    EXPECT_FALSE(view->neighbours()[3 * 12 + 4] & 1u);        // E: grade 0.25
    EXPECT_TRUE(view->neighbours()[3 * 12 + 4] & (1u << 2));  // S: flat
    EXPECT_TRUE(view->neighbours()[3 * 12 + 4] & (1u << 4));  // SE: 0.25 / sqrt(5) = 0.11
}

TEST(WeightedSlopeObjective, LatticeHeuristicNeverAboveTheCostToGoOnRectangularCells)
{
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int compared = 0;
    for (const mp::CellSize cell : {mp::CellSize(1.0, 2.0), mp::CellSize(2.0, 0.7), mp::CellSize(0.59, 0.55)})
        for (int trial = 0; trial < 4; ++trial)
        {
            const int w = 9, h = 7;
            std::vector<float> weight(w * h);
            for (auto &v : weight)
                v = u(rng) < 0.15 ? mp::BLOCKED : static_cast<float>(0.5 + 4 * u(rng));
            weight[0] = 1.f;
            const double phase = 6 * u(rng);
            const Terrain t(std::make_shared<mp::RoadMap>(w, h, weight, cell, "weights"),
                            demOf(w, h, cell, [&](double x, double y) { return 2 * std::sin(x / 2 + phase) + y / 3; }),
                            slopeParams(2.0, 0.5, 1.5));
            const auto view = t.opt->latticeView();
            const auto &k = std::get<to::WeightedSlopeKernelT<to::ClassWeights>>(view->kernel());
            const int gx = trial * 2, gy = trial + 1;
            if (!t.roads->isFree(gx, gy))
                continue;
            const auto toGo = terraplan::test::costsToGoSlope(*t.roads, *t.dem, t.opt->params(), gx, gy);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    if (std::isfinite(toGo[y * w + x]))
                    {
                        EXPECT_LE(k.heuristic(x, y, gx, gy), toGo[y * w + x] * (1 + 1e-12)) << x << "," << y;
                        ++compared;
                    }
        }
    EXPECT_GT(compared, 300);
}
