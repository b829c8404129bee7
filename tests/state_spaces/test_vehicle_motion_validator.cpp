// The swept vehicle motion check against a brute-force dense sweep (poses every millimetre,
// each checked by the brute-force footprint), the cases a point check misses, and terrain.
#include <terraplan/state_spaces/VehicleMotionValidator.h>
#include <terraplan/state_spaces/VehicleSpaceInformation.h>

#include "VehicleBruteForce.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include <cmath>
#include <random>

using namespace terraplan;
using state_spaces::Pose;
using state_spaces::VehicleMotionValidator;
using state_spaces::VehicleSpace;

namespace
{
    /** The brute-force sweep step [m]. */
    constexpr double STEP = 1e-3;

    /** Arc length of the first colliding pose of a dense sweep (every STEP), or -1. */
    double denseFirstCollision(const maps::RoadMap &m, const state_spaces::VehicleModel &v,
                               const state_spaces::VehicleCurve &curve)
    {
        const double length = state_spaces::curveLength(curve);
        const int n = std::max(1, static_cast<int>(std::ceil(length / STEP)));
        for (int i = 0; i <= n; ++i)
        {
            const double s = length * i / n;
            if (vbf::collides(m, v, state_spaces::poseAlong(curve, s)))
                return s;
        }
        return -1.0;
    }

    maps::RoadMapPtr mapWith(int w, int h, maps::CellSize cell, const std::vector<maps::Cell> &blocked)
    {
        std::vector<float> weights(static_cast<std::size_t>(w) * h, 1.0f);
        for (const auto &c : blocked)
            weights[static_cast<std::size_t>(c.y) * w + c.x] = maps::BLOCKED;
        return std::make_shared<const maps::RoadMap>(w, h, std::move(weights), cell, "test");
    }

    const VehicleSpace &vehicleSpace(const ompl::base::SpaceInformationPtr &si)
    {
        return *state_spaces::vehicleSpaceOf(si->getStateSpace().get());
    }

    void setMetric(const ompl::base::SpaceInformationPtr &si, ompl::base::State *s, const Pose &p)
    {
        vehicleSpace(si).setMetricPose(s, p);
    }

    /** A plane z = grade X [m] on cells \e cell, all free. */
    std::pair<maps::RoadMapPtr, maps::ElevationMapPtr> plane(int w, int h, maps::CellSize cell, double grade)
    {
        std::vector<float> z(static_cast<std::size_t>(w) * h);
        for (int r = 0; r < h; ++r)
            for (int c = 0; c < w; ++c)
                z[static_cast<std::size_t>(r) * w + c] = static_cast<float>(grade * (c + 0.5) * cell.dx);
        return {mapWith(w, h, cell, {}), std::make_shared<const maps::ElevationMap>(w, h, z, cell, "plane")};
    }
}  // namespace

TEST(VehicleMotionValidator, SweepEqualsADenseBruteForceSweepOnAThousandRandomMotions)
{
    std::mt19937 rng(1400);
    int valid = 0, invalid = 0, disagree = 0;
    double worstLastValid = 0.0;
    for (int k = 0; k < 20; ++k)
    {
        const maps::CellSize cell = k % 2 == 0 ? maps::CellSize{0.5, 0.7} : maps::CellSize{0.5};
        auto m = vbf::randomMap(40, 30, 0.05, 3, cell, 500 + k);
        auto v = k % 4 < 2 ? state_spaces::carVehicle() : vbf::pentagonVehicle();
        v.reverse = k % 4 != 1;  // Reeds-Shepp, but Dubins on every fourth map
        auto si = state_spaces::makeVehicleSpaceInformation(m, v);
        const auto &space = vehicleSpace(si);
        const auto mv = si->getMotionValidator();
        ompl::base::ScopedState<> a(si), b(si), last(si);
        std::uniform_real_distribution<double> x(0.0, 40.0), y(0.0, 30.0), yaw(-M_PI, M_PI), near(-8.0, 8.0);
        for (int i = 0; i < 50; ++i)
        {
            do
                VehicleSpace::setPose(a.get(), x(rng), y(rng), yaw(rng));
            while (!si->isValid(a.get()));
            const auto pa = space.metricPose(a.get());
            do
                setMetric(si, b.get(), {pa.x + near(rng), pa.y + near(rng), yaw(rng)});
            while (!si->isValid(b.get()));
            const auto curve = space.curve(a.get(), b.get());
            const double brute = denseFirstCollision(*m, v, curve);
            const bool ok = mv->checkMotion(a.get(), b.get());
            disagree += ok != (brute < 0.0);
            EXPECT_EQ(ok, brute < 0.0) << "map " << k << " motion " << i;
            std::pair<ompl::base::State *, double> lastValid{last.get(), -1.0};
            EXPECT_EQ(mv->checkMotion(a.get(), b.get(), lastValid), ok);
            if (ok)
            {
                ++valid;
                continue;
            }
            ++invalid;
            // The last valid pose is valid, before the dense sweep's first contact, and within
            // its sampling step (plus the sweep's floor) of it.
            const double length = state_spaces::curveLength(curve);
            const double s = lastValid.second * length;
            EXPECT_TRUE(si->isValid(last.get())) << "map " << k << " motion " << i;
            EXPECT_LE(s, brute + 1e-9) << "map " << k << " motion " << i;
            EXPECT_GE(s, brute - STEP - 2 * VehicleMotionValidator::FLOOR) << "map " << k << " motion " << i;
            worstLastValid = std::max(worstLastValid, brute - s);
        }
    }
    EXPECT_EQ(disagree, 0);
    EXPECT_GT(valid, 150);
    EXPECT_GT(invalid, 150);
    std::printf(
        "motions: %d valid, %d invalid, %d disagreements; last valid pose at most %.3g m before the "
        "dense sweep's first contact\n",
        valid, invalid, disagree, worstLastValid);
}

TEST(VehicleMotionValidator, AStraightMotionAcrossAOneCellWallIsCaught)
{
    // Cells 0.5 m, 60 x 20; column 30 ([15, 15.5] m) blocked in every row.
    std::vector<maps::Cell> wall;
    for (int r = 0; r < 20; ++r)
        wall.push_back({30, r});
    auto m = mapWith(60, 20, {0.5}, wall);
    auto car = state_spaces::carVehicle();
    car.reverse = false;
    auto si = state_spaces::makeVehicleSpaceInformation(m, car);
    ompl::base::ScopedState<> a(si), b(si), last(si);
    VehicleSpace::setPose(a.get(), 10.0, 10.0, 0.0);  // reference at 5 m, front at 8.5 m
    VehicleSpace::setPose(b.get(), 50.0, 10.0, 0.0);  // reference at 25 m, rear at 24 m
    ASSERT_TRUE(si->isValid(a.get()));
    ASSERT_TRUE(si->isValid(b.get()));
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
    std::pair<ompl::base::State *, double> lastValid{last.get(), 0.0};
    EXPECT_FALSE(si->getMotionValidator()->checkMotion(a.get(), b.get(), lastValid));
    // The front reaches the wall at x = 15 m: reference at 11.5 m, (11.5 - 5) / 20 of the way.
    EXPECT_NEAR(lastValid.second, 6.5 / 20.0, 1e-3 / 20.0);
    EXPECT_TRUE(si->isValid(last.get()));
    // Without the wall the same motion is valid.
    auto open = state_spaces::makeVehicleSpaceInformation(mapWith(60, 20, {0.5}, {}), car);
    EXPECT_TRUE(open->checkMotion(a.get(), b.get()));
}

TEST(VehicleMotionValidator, AnArcWhoseFrontOverhangClipsACornerIsCaught)
{
    // Cells 0.1 m. A forward left quarter circle of radius 5 about C = (10, -15) m from (10, -20)
    // heading east to (15, -15) heading north. The car's front-right corner (3.5, -0.9) runs at
    // radius 6.86 m from C, the body at the rear axle at 5.9 m; a cell at radius 6.7 m, 45
    // degrees round, is reached only by the part of the body more than 3 m ahead of the axle.
    auto car = state_spaces::carVehicle();
    car.reverse = false;
    const double cx = 10.0, cy = -15.0, ang = M_PI / 4;
    const double px = cx + 6.7 * std::sin(ang), py = cy - 6.7 * std::cos(ang);
    const maps::Cell cellHit{static_cast<int>(std::floor(px / 0.1)), static_cast<int>(std::floor(-py / 0.1))};
    auto m = mapWith(300, 300, {0.1}, {cellHit});
    auto si = state_spaces::makeVehicleSpaceInformation(m, car);
    ompl::base::ScopedState<> a(si), b(si);
    setMetric(si, a.get(), {10.0, -20.0, 0.0});
    setMetric(si, b.get(), {15.0, -15.0, M_PI / 2});
    const auto curve = vehicleSpace(si).curve(a.get(), b.get());
    ASSERT_EQ(curve.size(), 1u);
    EXPECT_EQ(curve[0].turn, 1);
    EXPECT_NEAR(curve[0].length, 5.0 * M_PI / 2, 1e-9);
    ASSERT_TRUE(si->isValid(a.get()));
    ASSERT_TRUE(si->isValid(b.get()));
    // The brute force agrees, and only the front overhang (x > 3 m in the body frame) touches it.
    const double first = denseFirstCollision(*m, car, curve);
    ASSERT_GE(first, 0.0);
    auto rearPart = car;
    rearPart.footprint = state_spaces::rectangleFootprint(4.0, 1.8, 1.0);  // body x in [-1, 3]
    const auto curveLength = state_spaces::curveLength(curve);
    for (double s = 0.0; s <= curveLength; s += STEP)
        ASSERT_FALSE(vbf::collides(*m, rearPart, state_spaces::poseAlong(curve, s))) << s;
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
    auto open = state_spaces::makeVehicleSpaceInformation(mapWith(300, 300, {0.1}, {}), car);
    EXPECT_TRUE(open->checkMotion(a.get(), b.get()));
}

TEST(VehicleMotionValidator, TheRearSwingingOutOnATightReverseArcIsCaught)
{
    // Cells 0.04 m. Reversing on a left arc of radius 5 about C = (15, -10) m from (15, -15)
    // heading east: the car swings clockwise round C, rear first. The body's right side runs at
    // radius sqrt(5.9^2 + x^2) (x along the body): 5.9 m at the rear axle, 5.98 m at the rear
    // corner. A cell at radius 5.93 m, 24.9 degrees round, is swept by the rear overhang, and at
    // the end of the 24.9 degree arc it sits beside the rear axle, clear of the body again.
    const auto car = state_spaces::carVehicle();
    const double cx = 15.0, cy = -10.0, phi = -M_PI / 2 - 24.9 * M_PI / 180.0;
    const double px = cx + 5.93 * std::cos(phi), py = cy + 5.93 * std::sin(phi);
    const maps::Cell cellHit{static_cast<int>(std::floor(px / 0.04)), static_cast<int>(std::floor(-py / 0.04))};
    auto m = mapWith(625, 625, {0.04}, {cellHit});
    auto si = state_spaces::makeVehicleSpaceInformation(m, car);
    state_spaces::CurvePiece piece;
    piece.start = {15.0, -15.0, 0.0};
    piece.length = 5.0 * 24.9 * M_PI / 180.0;
    piece.turn = 1;
    piece.reverse = true;
    piece.radius = 5.0;
    ompl::base::ScopedState<> a(si), b(si);
    setMetric(si, a.get(), piece.start);
    setMetric(si, b.get(), piece.end());
    const auto curve = vehicleSpace(si).curve(a.get(), b.get());
    ASSERT_EQ(curve.size(), 1u);
    EXPECT_TRUE(curve[0].reverse);
    EXPECT_NEAR(curve[0].length, piece.length, 1e-9);
    ASSERT_TRUE(si->isValid(a.get()));
    ASSERT_TRUE(si->isValid(b.get()));
    const double first = denseFirstCollision(*m, car, curve);
    ASSERT_GE(first, 0.0);
    // At the first contact only the part behind the rear axle touches the cell.
    auto front = car;
    front.footprint = state_spaces::rectangleFootprint(3.5, 1.8, 0.0);  // body x in [0, 3.5]
    EXPECT_FALSE(vbf::collides(*m, front, state_spaces::poseAlong(curve, first)));
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
}

TEST(VehicleMotionValidator, GradeAlongAndRollAcrossAPlane)
{
    // z = 0.2 X: grade 0.2 heading east, roll 0.2 heading north; cells 0.5 x 0.7 m.
    const auto [roads, dem] = plane(80, 60, {0.5, 0.7}, 0.2);
    auto car = state_spaces::carVehicle();
    auto check = [&](double maxGrade, double maxRoll, double yaw, double x0, double y0, double x1, double y1)
    {
        auto v = car;
        v.maxGrade = maxGrade;
        v.maxRoll = maxRoll;
        auto si = state_spaces::makeVehicleSpaceInformation(roads, v, dem);
        ompl::base::ScopedState<> a(si), b(si);
        VehicleSpace::setPose(a.get(), x0, y0, yaw);
        VehicleSpace::setPose(b.get(), x1, y1, yaw);
        EXPECT_TRUE(si->isValid(a.get()));
        EXPECT_TRUE(si->isValid(b.get()));
        return si->checkMotion(a.get(), b.get());
    };
    EXPECT_TRUE(check(0.25, HUGE_VAL, 0.0, 20, 30, 50, 30));    // east, grade 0.2
    EXPECT_FALSE(check(0.15, HUGE_VAL, 0.0, 20, 30, 50, 30));   // east, grade 0.2 > 0.15
    EXPECT_FALSE(check(0.15, HUGE_VAL, M_PI, 50, 30, 20, 30));  // west, downhill 0.2
    EXPECT_TRUE(check(0.15, 0.25, M_PI / 2, 40, 45, 40, 15));   // north: grade 0, roll 0.2
    EXPECT_FALSE(check(0.15, 0.1, M_PI / 2, 40, 45, 40, 15));   // roll 0.2 > 0.1
    EXPECT_TRUE(check(0.25, 0.1, 0.0, 20, 30, 50, 30));         // east: roll 0
}

TEST(VehicleMotionValidator, NoElevationIsInvalid)
{
    auto [roads, dem] = plane(80, 60, {0.5}, 0.0);
    auto z = dem->values();
    z[30 * 80 + 35] = std::nanf("");
    auto holed = std::make_shared<const maps::ElevationMap>(80, 60, z, maps::CellSize{0.5}, "holed");
    auto si = state_spaces::makeVehicleSpaceInformation(roads, state_spaces::carVehicle(), holed);
    ompl::base::ScopedState<> a(si), b(si);
    VehicleSpace::setPose(a.get(), 20.5, 30.5, 0.0);
    VehicleSpace::setPose(b.get(), 50.5, 30.5, 0.0);
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
    VehicleSpace::setPose(a.get(), 20.5, 45.5, 0.0);
    VehicleSpace::setPose(b.get(), 50.5, 45.5, 0.0);
    EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
}
