// The exact cost of a vehicle curve (objectives/VehicleCurveCost.h) against closed forms:
// straights and arcs on uniform, two-weight and checkerboard maps, a brute-force fine polyline,
// and the weighted slope along curves on analytic terrains.
#include <terraplan/objectives/RoadCost.h>
#include <terraplan/objectives/VehicleCurveCost.h>
#include <terraplan/objectives/WeightedSlopeObjective.h>
#include "tests/support/TestRasters.h"
#include "tests/support/TestTerrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace mp = terraplan::maps;
namespace to = terraplan::objectives;
namespace tss = terraplan::state_spaces;

namespace
{
    const double INF = std::numeric_limits<double>::infinity();

    /** A map of \e w x \e h cells whose weight is weight(x, y). */
    template <class F>
    mp::RoadMapPtr mapOf(int w, int h, mp::CellSize cell, F &&weight)
    {
        std::vector<float> v;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                v.push_back(static_cast<float>(weight(x, y)));
        return std::make_shared<mp::RoadMap>(w, h, std::move(v), cell, "test", mp::RoadMap::Storage::FLOATS);
    }

    /** The arc of the circle of centre (cx, cy) [m] and \e radius [m] from polar angle \e theta
        [rad] through the signed angle \e sweep [rad] (> 0 counter-clockwise), driven forwards
        or backwards. */
    tss::CurvePiece arc(double cx, double cy, double radius, double theta, double sweep, bool reverse)
    {
        const int sigma = sweep > 0 ? 1 : -1;  // polar angle's direction of motion
        tss::CurvePiece p;
        p.turn = reverse ? -sigma : sigma;
        p.reverse = reverse;
        p.radius = radius;
        p.length = radius * std::abs(sweep);
        p.start = {cx + radius * std::cos(theta), cy + radius * std::sin(theta), theta + p.turn * M_PI_2};
        return p;
    }

    /** A straight piece from (x, y) [m] heading \e yaw, \e length [m]. */
    tss::CurvePiece straight(double x, double y, double yaw, double length, bool reverse)
    {
        tss::CurvePiece p;
        p.start = {x, y, yaw};
        p.length = length;
        p.reverse = reverse;
        return p;
    }

    /** Brute force: the arc as \e n chords, each chord's exact line integral (exactSegmentCost;
        a chord inside one cell is w x its length, which is what exactSegmentCost returns for it,
        computed directly to keep the test fast). The chord ends come from a rotation recurrence,
        re-anchored on sin / cos every 1000 chords. */
    double polylineCost(const mp::RoadMap &roads, const tss::MetricFrame &frame, double cx, double cy, double radius,
                        double theta, double sweep, int n)
    {
        const double dx = frame.cell.dx, dy = frame.cell.dy;
        const double c = std::cos(sweep / n), s = std::sin(sweep / n);
        double ux = std::cos(theta), uy = std::sin(theta);  // unit vector to the current end
        double xa = (cx + radius * ux) / dx, ya = -(cy + radius * uy) / dy;
        double sum = 0.0;
        for (int i = 1; i <= n; ++i)
        {
            if (i % 1000 == 0)
            {
                ux = std::cos(theta + sweep * i / n);
                uy = std::sin(theta + sweep * i / n);
            }
            else
            {
                const double rx = c * ux - s * uy;
                uy = s * ux + c * uy;
                ux = rx;
            }
            const double xb = (cx + radius * ux) / dx, yb = -(cy + radius * uy) / dy;
            const double fx = std::floor(xa), fy = std::floor(ya);
            if (fx == std::floor(xb) && fy == std::floor(yb) && fx >= 0 && fy >= 0 && fx < roads.width() &&
                fy < roads.height())
                sum += roads.weight(int(fx), int(fy)) *
                       std::sqrt((xb - xa) * (xb - xa) * dx * dx + (yb - ya) * (yb - ya) * dy * dy);
            else
                sum += to::exactSegmentCost(roads, xa, ya, xb, yb);
            xa = xb;
            ya = yb;
        }
        return sum;
    }
}  // namespace

TEST(VehicleCurveCost, ArcsHelperDrawsTheCircleAsked)
{
    // The test's own arc builder, checked against CurvePiece::at: the end lies on the circle at
    // theta + sweep, whichever the direction.
    for (const bool reverse : {false, true})
        for (const double sweep : {1.0, -2.5})
        {
            const auto p = arc(3.0, -4.0, 2.0, 0.3, sweep, reverse);
            const auto e = p.end();
            EXPECT_NEAR(e.x, 3.0 + 2.0 * std::cos(0.3 + sweep), 1e-12);
            EXPECT_NEAR(e.y, -4.0 + 2.0 * std::sin(0.3 + sweep), 1e-12);
            const auto m = p.at(0.5 * p.length);
            EXPECT_NEAR(m.x, 3.0 + 2.0 * std::cos(0.3 + 0.5 * sweep), 1e-12);
        }
}

TEST(VehicleCurveCost, UniformMapStraightsAndQuarterCirclesOnSquareAndRectangularCells)
{
    const double w = 3.5;
    for (const mp::CellSize cell : {mp::CellSize(0.5), mp::CellSize(0.5, 0.8)})
    {
        const auto roads = mapOf(120, 120, cell, [&](int, int) { return w; });
        const tss::MetricFrame frame{cell};
        // A straight of L m, in a few directions, forwards and backwards.
        for (const double yaw : {0.0, 0.7, 2.0, -1.2})
            for (const bool reverse : {false, true})
            {
                const auto p = straight(20.0, -24.0, yaw, 11.3, reverse);
                EXPECT_NEAR(to::pieceRoadCost(*roads, frame, p), w * 11.3, 1e-12 * w * 11.3);
                EXPECT_NEAR(to::curveRoadCost(*roads, frame, {p}, 2.0), (reverse ? 2.0 : 1.0) * w * 11.3, 1e-11);
            }
        // Quarter circles of radius R, both ways round, at arbitrary places and phases.
        for (const double r : {0.3, 5.0, 7.25})
            for (const double theta : {0.0, 0.4, -2.0})
                for (const double sweep : {M_PI_2, -M_PI_2})
                    for (const bool reverse : {false, true})
                    {
                        const auto p = arc(19.7, -23.9, r, theta, sweep, reverse);
                        EXPECT_NEAR(to::pieceRoadCost(*roads, frame, p), w * M_PI * r / 2, 1e-12 * w * r);
                    }
        // A full circle too.
        EXPECT_NEAR(to::pieceRoadCost(*roads, frame, arc(20.0, -24.0, 6.0, 0.0, 2 * M_PI, false)), w * 2 * M_PI * 6.0,
                    1e-11);
    }
}

TEST(VehicleCurveCost, ArcCentredOnTheBorderOfTwoWeights)
{
    // Left of column 20 weight w1, right of it w2: the border is X = 20 dx. An arc of a circle
    // centred on the border spends the polar angles in (pi/2, 3pi/2) on the left.
    const double w1 = 2.0, w2 = 7.0;
    for (const mp::CellSize cell : {mp::CellSize(1.0), mp::CellSize(0.5, 0.8)})
    {
        const auto roads = mapOf(40, 40, cell, [&](int x, int) { return x < 20 ? w1 : w2; });
        const tss::MetricFrame frame{cell};
        const double cx = 20 * cell.dx, cy = -17.3 * cell.dy, r = 4.1 * std::min(cell.dx, cell.dy);
        // From pi/4 counter-clockwise to 4pi/3: pi/4 on the right, then 5pi/6 on the left.
        for (const bool reverse : {false, true})
        {
            const double want = w2 * r * M_PI / 4 + w1 * r * 5 * M_PI / 6;
            EXPECT_NEAR(to::pieceRoadCost(*roads, frame, arc(cx, cy, r, M_PI / 4, 13 * M_PI / 12, reverse)), want,
                        1e-9 * want);
            // The same arc driven the other way round (clockwise from 4pi/3).
            EXPECT_NEAR(to::pieceRoadCost(*roads, frame, arc(cx, cy, r, 4 * M_PI / 3, -13 * M_PI / 12, reverse)), want,
                        1e-9 * want);
        }
        // An arc centred off the border, crossing it at polar angles +-acos(d / r) where d is
        // the border's distance from the centre: the left part is 2 (pi - acos(d / r)) of a full
        // circle, reflected.
        const double d = 1.3 * cell.dx;  // the centre is d left of the border
        const double a = std::acos(d / r);
        const double left = 2 * M_PI - 2 * a;
        const double want = w1 * r * left + w2 * r * 2 * a;
        EXPECT_NEAR(to::pieceRoadCost(*roads, frame, arc(cx - d, cy, r, 0.1, 2 * M_PI, false)), want, 1e-9 * want);
    }
}

TEST(VehicleCurveCost, FullCircleCentredAtACornerOfACheckerboard)
{
    // Reflecting a checkerboard about a grid line through the centre corner swaps its two
    // weights, so the circle's left half costs what its right half would with the weights
    // swapped: the whole circle costs (w1 + w2) pi R, whatever R and the cell shape.
    const double w1 = 1.5, w2 = 6.0;
    for (const mp::CellSize cell : {mp::CellSize(1.0), mp::CellSize(0.5, 0.8), mp::CellSize(2.0, 0.7)})
    {
        const auto roads = mapOf(60, 60, cell, [&](int x, int y) { return (x + y) % 2 ? w2 : w1; });
        const tss::MetricFrame frame{cell};
        const double cx = 30 * cell.dx, cy = -30 * cell.dy;
        for (const double r : {0.3, 1.7, 3.21, 9.9})
            for (const double theta : {0.0, 0.77})
            {
                const double want = (w1 + w2) * M_PI * r;
                EXPECT_NEAR(to::pieceRoadCost(*roads, frame, arc(cx, cy, r, theta, 2 * M_PI, false)), want, 1e-9 * want)
                    << "r " << r << " cell " << cell.dx << " x " << cell.dy;
            }
        // A radius smaller than the cells: one quarter in each cell, alternately w1 and w2.
        const double r = 0.2;
        EXPECT_NEAR(to::pieceRoadCost(*roads, frame, arc(cx, cy, r, M_PI / 4, M_PI / 2, false)),
                    0.5 * (w1 + w2) * M_PI / 2 * r, 1e-9)
            << "half of one quarter and half of the next";
    }
}

TEST(VehicleCurveCost, ArcEqualsAFinePolylineOnRandomMaps)
{
    std::mt19937 rng(20261221);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int arcs = 1000;
    const int chords = 1000000;
    for (int i = 0; i < arcs; ++i)
    {
        const mp::CellSize cell = i % 2 ? mp::CellSize(0.5) : mp::CellSize(0.4 + u(rng), 0.4 + u(rng));
        const auto roads = terraplan::test::randomMap(rng, 30, 30, 0.0, true, cell);
        const tss::MetricFrame frame{cell};
        const double width = 30 * cell.dx, height = 30 * cell.dy;
        const double r = 0.2 + u(rng) * (0.45 * std::min(width, height) - 0.2);
        const double cx = r + u(rng) * (width - 2 * r);
        const double cy = -(r + u(rng) * (height - 2 * r));
        const double theta = 2 * M_PI * u(rng);
        const double sweep = (u(rng) < 0.5 ? -1 : 1) * (0.01 + u(rng) * (2 * M_PI - 0.01));
        const bool reverse = u(rng) < 0.5;
        const double got = to::pieceRoadCost(*roads, frame, arc(cx, cy, r, theta, sweep, reverse));
        const double want = polylineCost(*roads, frame, cx, cy, r, theta, sweep, chords);
        ASSERT_NEAR(got, want, 1e-6 * want) << "arc " << i;
    }
}

TEST(VehicleCurveCost, BlockedCellsAndTheMapEdgeCostInfinity)
{
    const mp::CellSize cell(1.0);
    const tss::MetricFrame frame{cell};
    // A circle of radius 5 m centred at pixel (10, 10) passes exactly through the corner (13, 14)
    // (offset (3, -4) m), from cell (12, 14) into cell (13, 13) (counter-clockwise).
    const auto open = mapOf(30, 30, cell, [](int, int) { return 1.0; });
    const auto p = arc(10.0, -10.0, 5.0, std::atan2(-4.0, 3.0) - 0.3, 0.6, false);
    const double free = to::pieceRoadCost(*open, frame, p);
    EXPECT_NEAR(free, 3.0, 1e-12);
    // Blocking the two side cells of the corner changes nothing (the traversal's corner rule).
    const auto sides =
        mapOf(30, 30, cell, [](int x, int y) { return (x == 13 && y == 14) || (x == 12 && y == 13) ? INF : 1.0; });
    EXPECT_EQ(to::pieceRoadCost(*sides, frame, p), free);
    // Blocking a cell it crosses makes it infinite, and so the whole curve.
    const auto crossed = mapOf(30, 30, cell, [](int x, int y) { return x == 13 && y == 13 ? INF : 1.0; });
    EXPECT_EQ(to::pieceRoadCost(*crossed, frame, p), INF);
    EXPECT_EQ(to::curveRoadCost(*crossed, frame, {straight(2.0, -2.0, 0.0, 3.0, false), p}, 2.0), INF);
    // Leaving the map is infinite too.
    EXPECT_EQ(to::pieceRoadCost(*open, frame, arc(27.0, -15.0, 4.0, 0.0, 1.0, false)), INF);
    EXPECT_EQ(to::pieceRoadCost(*open, frame, straight(27.0, -15.0, 0.0, 4.0, false)), INF);
    // An empty curve costs nothing.
    EXPECT_EQ(to::curveRoadCost(*open, frame, {}, 2.0), 0.0);
}

TEST(VehicleCurveCost, StraightPiecesCostExactlyTheSegmentsCost)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const mp::CellSize cell(0.5, 0.8);
    const auto roads = terraplan::test::randomMap(rng, 40, 40, 0.0, false, cell);
    const tss::MetricFrame frame{cell};
    for (int i = 0; i < 1000; ++i)
    {
        const double x0 = 1 + 38 * u(rng), y0 = 1 + 38 * u(rng), x1 = 1 + 38 * u(rng), y1 = 1 + 38 * u(rng);
        const double yaw = std::atan2(-(y1 - y0) * cell.dy, (x1 - x0) * cell.dx);
        const auto p = straight(x0 * cell.dx, -y0 * cell.dy, yaw, cell.length(x1 - x0, y1 - y0), false);
        const double want = to::exactSegmentCost(*roads, x0, y0, x1, y1);
        EXPECT_NEAR(to::pieceRoadCost(*roads, frame, p), want, 1e-12 * want);
    }
}

TEST(VehicleCurveCost, SlopeAlongAStraightOnAPlaneIsTheClosedForm)
{
    // z = g X: grade g eastwards. East: w L (1 + k_up g) sqrt(1 + g^2); west: the downhill form.
    const double g = 0.125, kUp = 2.0, kDown = 0.5, w = 1.0;  // z exact in the DEM's floats
    for (const mp::CellSize cell : {mp::CellSize(0.5), mp::CellSize(0.5, 0.8)})
    {
        const auto roads = terraplan::test::openRoads(60, 60, cell);
        const auto dem = terraplan::test::demOf(60, 60, cell, [&](double x, double) { return g * x; });
        const tss::MetricFrame frame{cell};
        const auto params = terraplan::test::slopeParams(kUp, kDown);
        const double l = 13.37;
        const double up = w * l * (1 + kUp * g) * std::sqrt(1 + g * g);
        const double down = w * l * (1 + kDown * g) * std::sqrt(1 + g * g);
        const double x0 = 5 * cell.dx, y0 = -20 * cell.dy;
        EXPECT_NEAR(to::curveSlopeCost(*roads, *dem, params, frame, {straight(x0, y0, 0.0, l, false)}, 2.0), up,
                    1e-9 * up);
        EXPECT_NEAR(to::curveSlopeCost(*roads, *dem, params, frame, {straight(x0 + l, y0, M_PI, l, false)}, 2.0), down,
                    1e-9 * down);
        // Facing west and reversing eastwards is still uphill, at twice the price.
        EXPECT_NEAR(to::curveSlopeCost(*roads, *dem, params, frame, {straight(x0, y0, M_PI, l, true)}, 2.0), 2 * up,
                    2e-9 * up);
        // Too steep for max_grade: infinite.
        EXPECT_EQ(to::curveSlopeCost(*roads, *dem, terraplan::test::slopeParams(kUp, kDown, 0.1), frame,
                                     {straight(x0, y0, 0.0, l, false)}, 2.0),
                  INF);
    }
}

TEST(VehicleCurveCost, SlopeOnAFlatDemIsTheRoadCostAndStraightsMatchTheSegmentObjective)
{
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const mp::CellSize cell(0.5, 0.8);
    const int n = 40;
    const auto roads = terraplan::test::randomMap(rng, n, n, 0.0, true, cell);
    const auto flat = terraplan::test::demOf(n, n, cell, [](double, double) { return 12.0; });
    const auto hill = terraplan::test::demOf(
        n, n, cell, [](double x, double y) { return 3.0 * std::sin(0.4 * x) * std::cos(0.3 * y) + 0.05 * x; });
    const tss::MetricFrame frame{cell};
    const auto params = terraplan::test::slopeParams(1.5, 0.4);
    for (int i = 0; i < 300; ++i)
    {
        const double r = 0.3 + 5 * u(rng);
        const double cx = r + 1 + u(rng) * (n * cell.dx - 2 * r - 2);
        const double cy = -(r + 1 + u(rng) * (n * cell.dy - 2 * r - 2));
        const auto p = arc(cx, cy, r, 2 * M_PI * u(rng), (u(rng) - 0.5) * 4 * M_PI, u(rng) < 0.5);
        const double road = to::curveRoadCost(*roads, frame, {p}, 2.0);
        EXPECT_NEAR(to::curveSlopeCost(*roads, *flat, params, frame, {p}, 2.0), road, 1e-12 * road);
        // A straight curve on the hill costs what the 2D weighted-slope objective gives.
        const double x0 = 1 + (n - 2) * u(rng), y0 = 1 + (n - 2) * u(rng);
        const double x1 = 1 + (n - 2) * u(rng), y1 = 1 + (n - 2) * u(rng);
        const double yaw = std::atan2(-(y1 - y0) * cell.dy, (x1 - x0) * cell.dx);
        const auto s = straight(x0 * cell.dx, -y0 * cell.dy, yaw, cell.length(x1 - x0, y1 - y0), false);
        const double want = to::weightedSlopeSegmentCost(*roads, *hill, params, x0, y0, x1, y1);
        EXPECT_NEAR(to::curveSlopeCost(*roads, *hill, params, frame, {s}, 2.0), want, 1e-9 * want) << i;
    }
}
