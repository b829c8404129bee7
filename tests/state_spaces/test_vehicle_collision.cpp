// The map's blocked cells as FCL geometry and the footprint against it, checked against the
// brute force of VehicleBruteForce.h (clipping for overlaps, exact segment distances).
#include <terraplan/state_spaces/VehicleCollision.h>

#include "VehicleBruteForce.h"

#include <gtest/gtest.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

using namespace terraplan;
using state_spaces::BlockedGeometry;
using state_spaces::Pose;
using state_spaces::VehicleCollision;

namespace
{
    maps::RoadMapPtr mapOf(int w, int h, const std::vector<maps::Cell> &blocked, maps::CellSize cell)
    {
        std::vector<float> weights(static_cast<std::size_t>(w) * h, 1.0f);
        for (const auto &c : blocked)
            weights[static_cast<std::size_t>(c.y) * w + c.x] = maps::BLOCKED;
        return std::make_shared<const maps::RoadMap>(w, h, std::move(weights), cell, "test");
    }

    /** Random poses over (and a little beyond) the map. */
    Pose randomPose(std::mt19937 &rng, const maps::RoadMap &m)
    {
        std::uniform_real_distribution<double> x(-1.0, m.width() * m.cell().dx + 1.0);
        std::uniform_real_distribution<double> y(-m.height() * m.cell().dy - 1.0, 1.0);
        std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
        return {x(rng), y(rng), yaw(rng)};
    }

    std::vector<state_spaces::VehicleModel> vehicles()
    {
        return {state_spaces::carVehicle(), vbf::pentagonVehicle(), vbf::skewedBoxVehicle()};
    }
}  // namespace

TEST(VehicleCollision, BlockedRunsMergeIntoBoxes)
{
    // A 3x2 block (one box), an L of a 2-cell row over a 1-cell run (two boxes), one lone cell.
    auto m = mapOf(10, 8, {{1, 1}, {2, 1}, {3, 1}, {1, 2}, {2, 2}, {3, 2}, {6, 4}, {7, 4}, {6, 5}, {0, 7}}, {0.5, 0.7});
    const BlockedGeometry g(m);
    EXPECT_EQ(g.boxCount(), 4u);
    EXPECT_GE(g.buildSeconds(), 0.0);
}

TEST(VehicleCollision, RectanglesAreBoxesAndOtherPolygonsConvex)
{
    auto g = std::make_shared<const BlockedGeometry>(mapOf(20, 20, {{3, 3}}, {0.5}));
    EXPECT_TRUE(VehicleCollision(g, state_spaces::carVehicle()).isBox());
    EXPECT_TRUE(VehicleCollision(g, vbf::skewedBoxVehicle()).isBox());
    EXPECT_FALSE(VehicleCollision(g, vbf::pentagonVehicle()).isBox());
    EXPECT_THROW(VehicleCollision(g, state_spaces::pointVehicle()), ompl::Exception);
}

TEST(VehicleCollision, TouchingAnEdgeOrCornerDoesNotCollide)
{
    // Cells 0.5 x 0.7 m; cell (10, 5) blocked: [5, 5.5] x [-4.2, -3.5]. The car, heading east, is
    // 4.5 m long with its rear edge 1 m behind the reference point and 0.9 m to each side.
    auto m = mapOf(30, 20, {{10, 5}}, {0.5, 0.7});
    auto g = std::make_shared<const BlockedGeometry>(m);
    const VehicleCollision car(g, state_spaces::carVehicle());
    const Pose frontTouches{5.0 - 3.5, -3.85, 0.0};  // front edge on x = 5
    EXPECT_FALSE(car.collides(frontTouches));
    EXPECT_FALSE(vbf::collides(*m, state_spaces::carVehicle(), frontTouches));
    EXPECT_TRUE(car.collides({frontTouches.x + 1e-3, frontTouches.y, 0.0}));
    const Pose sideTouches{5.0, -3.5 + 0.9 - 0.0, 0.0};  // right side on y = -3.5 (the cell's top)
    EXPECT_FALSE(car.collides(sideTouches));
    EXPECT_TRUE(car.collides({5.0, -3.5 + 0.9 - 1e-3, 0.0}));
    const Pose cornerTouches{5.5 + 1.0, -3.5 + 0.9, 0.0};  // rear-right corner on the cell's corner
    EXPECT_FALSE(car.collides(cornerTouches));
    // The map's edge: touching is inside, a millimetre beyond is out.
    const Pose atEdge{1.0, -0.9, 0.0};  // rear edge on x = 0, left side on y = 0
    EXPECT_FALSE(car.collides(atEdge));
    EXPECT_EQ(car.clearance(atEdge), 0.0);
    EXPECT_TRUE(car.collides({atEdge.x - 1e-3, atEdge.y, 0.0}));
    EXPECT_TRUE(car.report({atEdge.x - 1e-3, atEdge.y, 0.0}).leavesMap);
    EXPECT_NEAR(car.report({atEdge.x - 1e-3, atEdge.y, 0.0}).outside, 1e-3, 1e-12);
    // A pose of NaN is off the map.
    const Pose nan{std::nan(""), -3.0, 0.0};
    EXPECT_TRUE(car.collides(nan));
    EXPECT_EQ(car.clearance(nan), 0.0);
    EXPECT_TRUE(car.report(nan).leavesMap);
}

TEST(VehicleCollision, ValidityEqualsBruteForceOnTenThousandRandomPoses)
{
    // 10 maps x 1,000 poses, cells 0.5 x 0.7 m and 0.5 m square, 30% blocked, three footprints.
    std::mt19937 rng(14);
    int valid = 0, invalid = 0, mismatches = 0, countMismatches = 0;
    for (int k = 0; k < 10; ++k)
    {
        const maps::CellSize cell = k % 2 == 0 ? maps::CellSize{0.5, 0.7} : maps::CellSize{0.5};
        auto m = vbf::randomMap(40, 30, 0.3, k < 5 ? 6 : 2, cell, 100 + k);
        auto g = std::make_shared<const BlockedGeometry>(m);
        const auto vs = vehicles();
        for (int i = 0; i < 1000; ++i)
        {
            const auto &v = vs[i % vs.size()];
            const VehicleCollision fc(g, v);
            // Every other pose is redrawn (up to 100 times) until it is valid: at 30% blocked
            // most random car poses collide, and the valid ones are the interesting side.
            Pose p = randomPose(rng, *m);
            for (int redraw = 0; i % 2 == 1 && redraw < 100 && vbf::collides(*m, v, p); ++redraw)
                p = randomPose(rng, *m);
            const bool brute = vbf::collides(*m, v, p);
            const bool fcl = fc.collides(p);
            mismatches += brute != fcl;
            if (brute != fcl)
                ADD_FAILURE() << v.name << " map " << k << " at " << p.x << ", " << p.y << ", " << p.yaw << ": brute "
                              << brute << ", FCL " << fcl << ", cells "
                              << vbf::overlappedCells(*m, vbf::footprint(v, p)) << ", depth "
                              << fc.report(p).penetration << ", clearance " << vbf::clearance(*m, v, p);
            (brute ? invalid : valid) += 1;
            const auto report = fc.report(p);
            EXPECT_EQ(report.collides(), brute);
            const auto poly = vbf::footprint(v, p);
            countMismatches += report.blockedCells != vbf::overlappedCells(*m, poly);
            EXPECT_EQ(report.leavesMap, vbf::leavesMap(*m, poly));
        }
    }
    EXPECT_EQ(mismatches, 0);
    EXPECT_EQ(countMismatches, 0);
    // Both outcomes are well represented, so the comparison means something.
    EXPECT_GT(valid, 1000);
    EXPECT_GT(invalid, 1000);
}

TEST(VehicleCollision, ClearanceEqualsBruteForceDistanceOnRandomFreePoses)
{
    std::mt19937 rng(1414);
    int checked = 0;
    double worst = 0.0;
    for (int k = 0; checked < 1000; ++k)
    {
        const maps::CellSize cell = k % 2 == 0 ? maps::CellSize{0.5, 0.7} : maps::CellSize{0.5};
        auto m = vbf::randomMap(40, 30, 0.15, 4, cell, 300 + k);
        auto g = std::make_shared<const BlockedGeometry>(m);
        const auto vs = vehicles();
        for (int tries = 0; tries < 20000 && checked < 1000 * (k + 1) / 4; ++tries)
        {
            const auto &v = vs[tries % vs.size()];
            const Pose p = randomPose(rng, *m);
            if (vbf::collides(*m, v, p))
                continue;
            const VehicleCollision fc(g, v);
            const double want = vbf::clearance(*m, v, p);
            const double got = fc.clearance(p);
            worst = std::max(worst, std::abs(got - want));
            EXPECT_NEAR(got, want, 1e-6) << v.name << " at " << p.x << ", " << p.y << ", " << p.yaw;
            ++checked;
        }
    }
    EXPECT_GE(checked, 1000);
    std::printf("clearance: %d free poses, largest |FCL - exact| = %.3g m\n", checked, worst);
}

TEST(VehicleCollision, ReportCountsCellsAndTheDeepestPenetration)
{
    // Cells 0.5 m; column 12 blocked in rows 2..9: [6, 6.5] x [-5, -1]. The car heading east with
    // its front edge at x = 6.42 penetrates the column by 0.42 m over the rows it covers.
    std::vector<maps::Cell> wall;
    for (int r = 2; r < 10; ++r)
        wall.push_back({12, r});
    auto m = mapOf(30, 20, wall, {0.5});
    auto g = std::make_shared<const BlockedGeometry>(m);
    const VehicleCollision car(g, state_spaces::carVehicle());
    const Pose p{6.42 - 3.5, -3.0, 0.0};  // the body spans y in [-3.9, -2.1]: rows 4..7
    const auto r = car.report(p);
    EXPECT_FALSE(r.leavesMap);
    EXPECT_EQ(r.blockedCells, 4);
    EXPECT_NEAR(r.penetration, 0.42, 1e-12);
    EXPECT_TRUE(car.collides(p));
    EXPECT_EQ(car.clearance(p), 0.0);
}

TEST(VehicleCollision, QueriesFromSeveralThreadsAgree)
{
    auto m = vbf::randomMap(40, 30, 0.2, 4, {0.5, 0.7}, 7);
    auto g = std::make_shared<const BlockedGeometry>(m);
    const VehicleCollision car(g, state_spaces::carVehicle());
    std::mt19937 rng(8);
    std::vector<Pose> poses;
    for (int i = 0; i < 2000; ++i)
        poses.push_back(randomPose(rng, *m));
    std::vector<double> want;
    for (const auto &p : poses)
        want.push_back(car.collides(p) ? -1.0 : car.clearance(p));
    std::vector<int> wrong(4, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back(
            [&, t]
            {
                for (int rep = 0; rep < 3; ++rep)
                    for (std::size_t i = 0; i < poses.size(); ++i)
                    {
                        const double got = car.collides(poses[i]) ? -1.0 : car.clearance(poses[i]);
                        wrong[t] += got != want[i];
                    }
            });
    for (auto &th : threads)
        th.join();
    for (int t = 0; t < 4; ++t)
        EXPECT_EQ(wrong[t], 0);
}

TEST(VehicleCollision, CollisionTextSaysWhatAndHowMuch)
{
    state_spaces::CollisionReport r;
    EXPECT_EQ(state_spaces::collisionText(r), "collides with nothing");
    r.blockedCells = 3;
    r.penetration = 0.42;
    EXPECT_EQ(state_spaces::collisionText(r), "overlaps 3 blocked cells (by up to 0.42 m)");
    r.blockedCells = 1;
    r.penetration = 0.001;
    r.leavesMap = true;
    r.outside = 1.2;
    EXPECT_EQ(state_spaces::collisionText(r),
              "leaves the map by 1.20 m and overlaps 1 blocked cell (by less than 0.01 m)");
}

TEST(VehicleCollision, StraightSweptBoxEqualsADenseSweepOnRandomStraights)
{
    // 1,000 straights, forwards and backwards, up to 8 m, from valid poses over random maps; the
    // brute force checks a pose every millimetre.
    std::mt19937 rng(1401);
    const auto car = state_spaces::carVehicle();
    int hits = 0, misses = 0, disagree = 0;
    for (int k = 0; k < 10; ++k)
    {
        auto m = vbf::randomMap(40, 30, 0.05, 3, k % 2 == 0 ? maps::CellSize{0.5, 0.7} : maps::CellSize{0.5}, 700 + k);
        const VehicleCollision fc(std::make_shared<const BlockedGeometry>(m), car);
        std::uniform_real_distribution<double> len(0.0, 8.0);
        for (int i = 0; i < 100; ++i)
        {
            state_spaces::CurvePiece piece;
            do  // from a valid pose, so that many straights stay clear
                piece.start = randomPose(rng, *m);
            while (vbf::collides(*m, car, piece.start));
            piece.length = len(rng);
            piece.reverse = i % 2 == 1;
            const auto got = fc.straightCollides(piece);
            ASSERT_TRUE(got.has_value());
            bool brute = false;
            const int n = static_cast<int>(std::ceil(piece.length / 1e-3));
            for (int j = 0; j <= n && !brute; ++j)
                brute = vbf::collides(*m, car, piece.at(piece.length * j / n));
            disagree += *got != brute;
            (brute ? hits : misses) += 1;
        }
    }
    EXPECT_EQ(disagree, 0);
    EXPECT_GT(hits, 100);
    EXPECT_GT(misses, 100);
    // Only boxes with a side along the body's axis have a swept box; arcs never do.
    auto g = std::make_shared<const BlockedGeometry>(mapOf(20, 20, {{3, 3}}, {0.5}));
    state_spaces::CurvePiece arc;
    arc.length = 1.0;
    arc.turn = 1;
    arc.radius = 5.0;
    EXPECT_FALSE(VehicleCollision(g, car).straightCollides(arc).has_value());
    state_spaces::CurvePiece straight;
    straight.length = 1.0;
    EXPECT_FALSE(VehicleCollision(g, vbf::skewedBoxVehicle()).straightCollides(straight).has_value());
    EXPECT_FALSE(VehicleCollision(g, vbf::pentagonVehicle()).straightCollides(straight).has_value());
}

TEST(VehicleCollision, DegeneratePosesOnTheGridAgreeWithTheBruteForce)
{
    // Headings at multiples of 90 degrees and reference points on a 0.1 m lattice: footprint
    // edges exactly on cell edges (touching, allowed) and parallel to the boxes, the cases where
    // GJK solvers are fragile. Cells 0.5 m; the car's sides are at multiples of 0.1 m.
    std::mt19937 rng(1402);
    auto m = vbf::randomMap(40, 30, 0.1, 4, {0.5}, 900);
    const auto car = state_spaces::carVehicle();
    const VehicleCollision fc(std::make_shared<const BlockedGeometry>(m), car);
    std::uniform_int_distribution<int> x(0, 200), y(-150, 0), quarter(0, 3);
    int valid = 0, mismatches = 0, far = 0;
    for (int i = 0; i < 4000; ++i)
    {
        const Pose p{x(rng) * 0.1, y(rng) * 0.1, quarter(rng) * M_PI / 2};
        const bool brute = vbf::collides(*m, car, p);
        mismatches += fc.collides(p) != brute;
        if (!brute)
        {
            ++valid;
            far += std::abs(fc.clearance(p) - vbf::clearance(*m, car, p)) > 1e-6;
        }
    }
    EXPECT_EQ(mismatches, 0);
    EXPECT_EQ(far, 0);
    EXPECT_GT(valid, 100);
}
