// The SE(2) vehicle spaces: curves in metres over pixel states, both OMPL curve families.
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>
#include <random>

using namespace terraplan;
using state_spaces::VehicleSpace;

namespace
{
    state_spaces::VehicleModel forwardCar()
    {
        auto car = state_spaces::carVehicle();
        car.reverse = false;
        return car;
    }

    void setPose(ompl::base::State *s, double x, double y, double yawDeg)
    {
        VehicleSpace::setPose(s, x, y, yawDeg * M_PI / 180.0);
    }

    /** The end of the curve, back in pixels and radians. */
    void expectEndsAt(const VehicleSpace &space, const state_spaces::VehicleCurve &curve, const ompl::base::State *to,
                      double tol)
    {
        ASSERT_FALSE(curve.empty());
        const auto end = curve.back().end();
        const auto want = space.metricPose(to);
        EXPECT_NEAR(end.x, want.x, tol);
        EXPECT_NEAR(end.y, want.y, tol);
        EXPECT_NEAR(std::remainder(end.yaw - want.yaw, 2 * M_PI), 0.0, 1e-9);
    }
}  // namespace

TEST(VehicleStateSpace, ReversingVehiclesGetReedsSheppAndForwardOnesDubins)
{
    auto rs = state_spaces::makeVehicleStateSpace(state_spaces::carVehicle(), 100, 80, {0.5});
    auto du = state_spaces::makeVehicleStateSpace(forwardCar(), 100, 80, {0.5});
    EXPECT_NE(dynamic_cast<state_spaces::ReedsSheppVehicleSpace *>(rs.get()), nullptr);
    EXPECT_NE(dynamic_cast<state_spaces::DubinsVehicleSpace *>(du.get()), nullptr);
    EXPECT_NE(state_spaces::vehicleSpaceOf(rs.get()), nullptr);
    const auto &b = rs->as<ompl::base::SE2StateSpace>()->getBounds();
    EXPECT_EQ(b.high[0], 100.0);
    EXPECT_EQ(b.high[1], 80.0);
    EXPECT_THROW(state_spaces::makeVehicleStateSpace(state_spaces::pointVehicle(), 10, 10, {1.0}), ompl::Exception);
    auto bad = state_spaces::carVehicle();
    bad.turningRadius = -1.0;
    EXPECT_THROW(state_spaces::makeVehicleStateSpace(bad, 10, 10, {1.0}), ompl::Exception);
}

TEST(VehicleStateSpace, StraightAheadIsOnePieceInMetresOnRectangularCells)
{
    for (const bool reverse : {false, true})
    {
        auto vehicle = reverse ? state_spaces::carVehicle() : forwardCar();
        auto space = state_spaces::makeVehicleStateSpace(vehicle, 200, 200, {0.5, 2.0});
        const auto *vs = state_spaces::vehicleSpaceOf(space.get());
        ompl::base::ScopedState<> a(space), b(space);
        setPose(a.get(), 10, 50, 0);  // east
        setPose(b.get(), 50, 50, 0);  // 40 px east = 20 m
        auto curve = vs->curve(a.get(), b.get());
        ASSERT_EQ(curve.size(), 1u);
        EXPECT_EQ(curve[0].turn, 0);
        EXPECT_FALSE(curve[0].reverse);
        EXPECT_NEAR(curve[0].length, 20.0, 1e-9);
        EXPECT_NEAR(space->distance(a.get(), b.get()), 20.0 / 0.5, 1e-9);
        setPose(a.get(), 10, 50, 90);  // north = towards smaller rows
        setPose(b.get(), 10, 40, 90);  // 10 rows north = 20 m
        curve = vs->curve(a.get(), b.get());
        ASSERT_EQ(curve.size(), 1u);
        EXPECT_NEAR(curve[0].length, 20.0, 1e-9);
        expectEndsAt(*vs, curve, b.get(), 1e-9);
    }
}

TEST(VehicleStateSpace, ReedsSheppBacksUpWhereDubinsGoesRound)
{
    auto rs = state_spaces::makeVehicleStateSpace(state_spaces::carVehicle(), 200, 200, {1.0});
    auto du = state_spaces::makeVehicleStateSpace(forwardCar(), 200, 200, {1.0});
    ompl::base::ScopedState<> a(rs), b(rs);
    setPose(a.get(), 100, 100, 0);
    setPose(b.get(), 90, 100, 0);  // 10 m behind, same heading
    const auto back = state_spaces::vehicleSpaceOf(rs.get())->curve(a.get(), b.get());
    ASSERT_EQ(back.size(), 1u);
    EXPECT_TRUE(back[0].reverse);
    EXPECT_NEAR(back[0].length, 10.0, 1e-9);
    // Forward only, the car must turn round: at least a full circle of radius 5 plus 10 m.
    const double forward = state_spaces::vehicleSpaceOf(du.get())->curveLengthBetween(a.get(), b.get());
    EXPECT_GT(forward, 2 * M_PI * 5.0);
}

TEST(VehicleStateSpace, QuarterTurnIsAQuarterCircleOfTheTurningRadius)
{
    auto space = state_spaces::makeVehicleStateSpace(forwardCar(), 200, 200, {0.25});
    const auto *vs = state_spaces::vehicleSpaceOf(space.get());
    ompl::base::ScopedState<> a(space), b(space);
    // Heading east at (40, 100); a left turn of radius 5 m = 20 px ends heading north at
    // (60, 80) (north = smaller rows).
    setPose(a.get(), 40, 100, 0);
    setPose(b.get(), 60, 80, 90);
    const auto curve = vs->curve(a.get(), b.get());
    ASSERT_EQ(curve.size(), 1u);
    EXPECT_EQ(curve[0].turn, 1);
    EXPECT_NEAR(curve[0].length, 0.5 * M_PI * 5.0, 1e-9);
    expectEndsAt(*vs, curve, b.get(), 1e-9);
    // Halfway: 45 degrees, on the circle centred (40, 80) px.
    ompl::base::ScopedState<> mid(space);
    space->interpolate(a.get(), b.get(), 0.5, mid.get());
    const auto *m = mid->as<ompl::base::SE2StateSpace::StateType>();
    EXPECT_NEAR(m->getYaw(), M_PI / 4, 1e-9);
    EXPECT_NEAR(std::hypot(m->getX() - 40.0, m->getY() - 80.0), 20.0, 1e-9);
}

TEST(VehicleStateSpace, RandomCurvesAreContinuousAndEndAtTheirGoal)
{
    std::mt19937 rng(7);
    for (const bool reverse : {false, true})
    {
        auto vehicle = reverse ? state_spaces::carVehicle() : forwardCar();
        auto space = state_spaces::makeVehicleStateSpace(vehicle, 300, 200, {0.59, 0.55});
        const auto *vs = state_spaces::vehicleSpaceOf(space.get());
        ompl::base::ScopedState<> a(space), b(space), s(space);
        auto sampler = space->allocStateSampler();
        for (int i = 0; i < 500; ++i)
        {
            sampler->sampleUniform(a.get());
            sampler->sampleUniform(b.get());
            const auto curve = vs->curve(a.get(), b.get());
            expectEndsAt(*vs, curve, b.get(), 1e-6);
            for (std::size_t k = 1; k < curve.size(); ++k)
            {
                const auto e = curve[k - 1].end();
                EXPECT_NEAR(e.x, curve[k].start.x, 1e-9);
                EXPECT_NEAR(e.y, curve[k].start.y, 1e-9);
            }
            EXPECT_NEAR(state_spaces::curveLength(curve), vs->curveLengthBetween(a.get(), b.get()), 1e-9);
            EXPECT_NEAR(space->distance(a.get(), b.get()) * 0.55, state_spaces::curveLength(curve), 1e-9);
            if (!reverse)
            {
                for (const auto &piece : curve)
                    EXPECT_FALSE(piece.reverse);
            }
            // Interpolation follows the same curve.
            space->interpolate(a.get(), b.get(), 0.3, s.get());
            const auto p = state_spaces::poseAlong(curve, 0.3 * state_spaces::curveLength(curve));
            const auto q = vs->metricPose(s.get());
            EXPECT_NEAR(p.x, q.x, 1e-9);
            EXPECT_NEAR(p.y, q.y, 1e-9);
        }
    }
}

TEST(VehicleStateSpace, FootprintChecksOfTheModel)
{
    EXPECT_EQ(state_spaces::vehicleProblem(state_spaces::carVehicle()), "");
    EXPECT_EQ(state_spaces::vehicleProblem(state_spaces::pointVehicle()), "");
    auto v = state_spaces::carVehicle();
    EXPECT_NEAR(v.bodyRadius(), std::hypot(3.5, 0.9), 1e-12);
    std::reverse(v.footprint.begin(), v.footprint.end());  // clockwise
    EXPECT_NE(state_spaces::vehicleProblem(v), "");
    v = state_spaces::carVehicle();
    v.footprint = {{0, 0}, {2, 0}, {1, 0.1}, {2, 1}, {0, 1}};  // not convex
    EXPECT_NE(state_spaces::vehicleProblem(v), "");
    v = state_spaces::carVehicle();
    // A pentagram: turns left at every vertex but winds twice.
    v.footprint.clear();
    for (int k = 0; k < 5; ++k)
        v.footprint.push_back({std::cos(k * 4 * M_PI / 5), std::sin(k * 4 * M_PI / 5)});
    EXPECT_NE(state_spaces::vehicleProblem(v), "");
    v = state_spaces::carVehicle();
    v.reverseFactor = 0.5;
    EXPECT_NE(state_spaces::vehicleProblem(v), "");
}

TEST(VehicleStateSpace, ReedsSheppCurveBackIsTheCurveThereDrivenBackwards)
{
    auto space = state_spaces::makeVehicleStateSpace(state_spaces::carVehicle(), 300, 200, {0.59, 0.55});
    const auto *vs = state_spaces::vehicleSpaceOf(space.get());
    ompl::base::ScopedState<> a(space), b(space);
    auto sampler = space->allocStateSampler();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 500; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        const auto there = vs->curve(a.get(), b.get());
        const auto back = vs->curve(b.get(), a.get());
        const double length = state_spaces::curveLength(there);
        ASSERT_NEAR(state_spaces::curveLength(back), length, 1e-9);
        for (int k = 0; k < 5; ++k)
        {
            const double s = u(rng) * length;
            const auto p = state_spaces::poseAlong(there, s);
            const auto q = state_spaces::poseAlong(back, length - s);
            EXPECT_NEAR(p.x, q.x, 1e-6);
            EXPECT_NEAR(p.y, q.y, 1e-6);
            EXPECT_NEAR(std::remainder(p.yaw - q.yaw, 2 * M_PI), 0.0, 1e-6);
        }
        // Forward pieces one way are reversing pieces the other way.
        ASSERT_EQ(there.size(), back.size());
        for (std::size_t k = 0; k < there.size(); ++k)
            EXPECT_NE(there[k].reverse, back[there.size() - 1 - k].reverse);
    }
}

TEST(VehicleStateSpace, DubinsWordsAreOmplsShortestWhereOmplDoesNotAbort)
{
    // OMPL 1.5.2's DubinsStateSpace::dubins() asserts on some ordinary inputs (this one aborted
    // the process, state_spaces/src/DubinsWords.h); ours drives it and reaches the goal.
    auto space = state_spaces::makeVehicleStateSpace(forwardCar(), 200, 200, {1.0});
    const auto *vs = state_spaces::vehicleSpaceOf(space.get());
    ompl::base::ScopedState<> a(space), b(space);
    state_spaces::VehicleSpace::setPose(a.get(), 11.638962135677184, 11.464457771173166, 0.30328624935941662);
    state_spaces::VehicleSpace::setPose(b.get(), 35.25, 7.75, M_PI / 2);
    expectEndsAt(*vs, vs->curve(a.get(), b.get()), b.get(), 1e-9);

    // Elsewhere the same lengths as OMPL's own Dubins space (metric states, radius 5).
    auto ompl = std::make_shared<ompl::base::DubinsStateSpace>(5.0);
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(-300);
    bounds.setHigh(300);
    ompl->setBounds(bounds);
    ompl::base::ScopedState<ompl::base::DubinsStateSpace> ma(ompl), mb(ompl);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> xy(0.0, 200.0), yaw(-M_PI, M_PI);
    int compared = 0;
    for (int i = 0; i < 2000; ++i)
    {
        state_spaces::VehicleSpace::setPose(a.get(), xy(rng), xy(rng), yaw(rng));
        state_spaces::VehicleSpace::setPose(b.get(), xy(rng), xy(rng), yaw(rng));
        const auto pa = vs->metricPose(a.get()), pb = vs->metricPose(b.get());
        ma->setXY(pa.x, pa.y);
        ma->setYaw(pa.yaw);
        mb->setXY(pb.x, pb.y);
        mb->setYaw(pb.yaw);
        const double theirs = 5.0 * ompl->dubins(ma.get(), mb.get()).length();
        const double ours = vs->curveLengthBetween(a.get(), b.get());
        EXPECT_LE(ours, theirs + 1e-7);
        EXPECT_NEAR(ours, theirs, 1e-6 * (1.0 + theirs));
        expectEndsAt(*vs, vs->curve(a.get(), b.get()), b.get(), 1e-6);
        ++compared;
    }
    EXPECT_EQ(compared, 2000);
}

TEST(VehicleStateSpace, InterpolatingBetweenOnePoseStaysThere)
{
    for (const bool reverse : {false, true})
    {
        auto vehicle = reverse ? state_spaces::carVehicle() : forwardCar();
        auto space = state_spaces::makeVehicleStateSpace(vehicle, 100, 100, {0.5});
        ompl::base::ScopedState<> a(space), s(space);
        setPose(a.get(), 20.5, 30.5, 45);
        space->interpolate(a.get(), a.get(), 0.5, s.get());
        EXPECT_TRUE(space->equalStates(a.get(), s.get()));
    }
}
