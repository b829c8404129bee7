// The vehicle validity checker through makeVehicleSpaceInformation, against the brute force.
#include <terraplan/state_spaces/VehicleSpaceInformation.h>
#include <terraplan/state_spaces/VehicleValidityChecker.h>

#include "VehicleBruteForce.h"

#include <terraplan/state_spaces/RoadSpace.h>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Exception.h>

#include <random>

using namespace terraplan;
using state_spaces::VehicleSpace;
using state_spaces::VehicleValidityChecker;

namespace
{
    const VehicleValidityChecker &checkerOf(const ompl::base::SpaceInformationPtr &si)
    {
        const auto *checker = state_spaces::vehicleValidityCheckerOf(*si);
        EXPECT_NE(checker, nullptr);
        return *checker;
    }
}  // namespace

TEST(VehicleValidityChecker, StatesInPixelsAgreeWithTheBruteForceFootprint)
{
    auto m = vbf::randomMap(40, 30, 0.15, 4, {0.5, 0.7}, 21);
    const auto car = state_spaces::carVehicle();
    auto si = state_spaces::makeVehicleSpaceInformation(m, car);
    const auto &checker = checkerOf(si);
    const auto *space = state_spaces::vehicleSpaceOf(si->getStateSpace().get());
    ASSERT_NE(space, nullptr);
    ompl::base::ScopedState<> s(si);
    std::mt19937 rng(22);
    std::uniform_real_distribution<double> x(0.0, 40.0), y(0.0, 30.0), yaw(-M_PI, M_PI);
    int valid = 0;
    for (int i = 0; i < 2000; ++i)
    {
        VehicleSpace::setPose(s.get(), x(rng), y(rng), yaw(rng));
        const auto pose = space->metricPose(s.get());
        const bool want = !vbf::collides(*m, car, pose);
        EXPECT_EQ(si->isValid(s.get()), want);
        double dist = -1.0;
        EXPECT_EQ(checker.isValid(s.get(), dist), want);
        if (want)
        {
            ++valid;
            EXPECT_NEAR(dist, vbf::clearance(*m, car, pose), 1e-6);
            EXPECT_EQ(checker.clearance(s.get()), dist);
        }
        else
            EXPECT_EQ(dist, 0.0);
        EXPECT_EQ(checker.collisionReport(s.get()).collides(), !want);
    }
    EXPECT_GT(valid, 100);
}

TEST(VehicleValidityChecker, ReportSaysHowManyCellsTheFootprintOverlapsAndByHowMuch)
{
    // Cells 0.5 m; a blocked column x = 12 (metric [6, 6.5]) in rows 2..9. The car heading east
    // with its reference point at pixel (5.84, 6) has its front edge at 2.92 + 3.5 = 6.42 m.
    std::vector<float> w(30 * 20, 1.0f);
    for (int r = 2; r < 10; ++r)
        w[r * 30 + 12] = maps::BLOCKED;
    auto m = std::make_shared<const maps::RoadMap>(30, 20, w, maps::CellSize{0.5}, "wall");
    auto si = state_spaces::makeVehicleSpaceInformation(m, state_spaces::carVehicle());
    ompl::base::ScopedState<> s(si);
    VehicleSpace::setPose(s.get(), 5.84, 6.0, 0.0);
    EXPECT_FALSE(si->isValid(s.get()));
    const auto r = checkerOf(si).collisionReport(s.get());
    EXPECT_FALSE(r.leavesMap);
    EXPECT_EQ(r.blockedCells, 4);  // the body spans metric y [-3.9, -2.1]: rows 4..7
    EXPECT_NEAR(r.penetration, 0.42, 1e-9);
    // Leaving the map: heading west from x = 1 pixel, the front is 3 m beyond the edge.
    VehicleSpace::setPose(s.get(), 1.0, 15.0, M_PI);
    const auto out = checkerOf(si).collisionReport(s.get());
    EXPECT_TRUE(out.leavesMap);
    EXPECT_NEAR(out.outside, 3.0, 1e-9);
    EXPECT_EQ(out.blockedCells, 0);
}

TEST(VehicleValidityChecker, RefusesWhatIsNoVehicleProblem)
{
    auto m = vbf::randomMap(20, 20, 0.1, 2, {0.5}, 3);
    EXPECT_THROW(state_spaces::makeVehicleSpaceInformation(m, state_spaces::pointVehicle()), ompl::Exception);
    auto dem = std::make_shared<const maps::ElevationMap>(10, 10, std::vector<float>(100, 0.f), maps::CellSize{0.5});
    EXPECT_THROW(state_spaces::makeVehicleSpaceInformation(m, state_spaces::carVehicle(), dem), ompl::Exception);
    // A 2D raster space is no vehicle space.
    auto road = state_spaces::makeRoadSpaceInformation(m);
    auto geometry = std::make_shared<const state_spaces::BlockedGeometry>(m);
    EXPECT_THROW(VehicleValidityChecker(road, geometry), ompl::Exception);
    EXPECT_EQ(state_spaces::vehicleValidityCheckerOf(*road), nullptr);
}
