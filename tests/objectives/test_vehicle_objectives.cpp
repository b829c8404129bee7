// The vehicle objectives (VehicleRoadObjective, VehicleSlopeObjective) over OMPL's Dubins and
// Reeds-Shepp vehicle spaces: closed forms through states, admissible heuristics on random state
// pairs, and the path score the path CSV uses.
#include <terraplan/objectives/RoadCost.h>
#include <terraplan/objectives/VehicleCurveCost.h>
#include <terraplan/objectives/VehiclePathScore.h>
#include <terraplan/objectives/VehicleRoadObjective.h>
#include <terraplan/objectives/VehicleSlopeObjective.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>
#include "tests/support/TestRasters.h"
#include "tests/support/TestTerrain.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace ob = ompl::base;
namespace mp = terraplan::maps;
namespace to = terraplan::objectives;
namespace tss = terraplan::state_spaces;

namespace
{
    const double INF = std::numeric_limits<double>::infinity();

    tss::VehicleModel car(bool reverse)
    {
        auto v = tss::carVehicle();
        v.reverse = reverse;
        return v;
    }

    /** The SpaceInformation of \e vehicle over \e roads' raster (no validity checker: the
        objectives do not look at it). */
    ob::SpaceInformationPtr vehicleSi(const mp::RoadMap &roads, const tss::VehicleModel &vehicle)
    {
        return std::make_shared<ob::SpaceInformation>(
            tss::makeVehicleStateSpace(vehicle, roads.width(), roads.height(), roads.cell()));
    }

    /** A uniform map of weight \e w. */
    mp::RoadMapPtr uniform(int width, int height, mp::CellSize cell, float w)
    {
        return std::make_shared<mp::RoadMap>(width, height, std::vector<float>(std::size_t(width) * height, w), cell);
    }

    void set(ob::State *s, double x, double y, double yaw)
    {
        tss::VehicleSpace::setPose(s, x, y, yaw);
    }
}  // namespace

TEST(VehicleObjectives, StraightsQuarterCirclesAndReversingOnAUniformMap)
{
    const float w = 2.5f;
    for (const mp::CellSize cell : {mp::CellSize(0.5), mp::CellSize(0.5, 0.8)})
        for (const bool reverse : {false, true})
        {
            const auto roads = uniform(80, 80, cell, w);
            const auto si = vehicleSi(*roads, car(reverse));
            const auto opt = to::makeVehicleRoadObjective(si, roads);
            ob::ScopedState<> a(si), b(si);
            // 20 px east.
            set(a.get(), 20, 60, 0);
            set(b.get(), 40, 60, 0);
            EXPECT_NEAR(opt->motionCost(a.get(), b.get()).value(), w * 20 * cell.dx, 1e-9);
            // A left quarter circle of the turning radius R = 5 m: (R, R) m further, heading north.
            const double r = 5.0;
            set(b.get(), 20 + r / cell.dx, 60 - r / cell.dy, M_PI_2);
            EXPECT_NEAR(opt->motionCost(a.get(), b.get()).value(), w * M_PI * r / 2, 1e-9);
            EXPECT_NEAR(opt->motionCostHeuristic(a.get(), b.get()).value(), w * M_PI * r / 2, 1e-9);
            if (reverse)
            {
                // Reeds-Shepp backs up 10 px west at twice the price; the heuristic counts it at 1.
                set(b.get(), 10, 60, 0);
                EXPECT_NEAR(opt->motionCost(a.get(), b.get()).value(), 2.0 * w * 10 * cell.dx, 1e-9);
                EXPECT_NEAR(opt->motionCostHeuristic(a.get(), b.get()).value(), w * 10 * cell.dx, 1e-9);
            }
            EXPECT_EQ(opt->stateCost(a.get()).value(), 0.0);
            EXPECT_FALSE(opt->isSymmetric());
        }
}

TEST(VehicleObjectives, RefuseSpacesThatAreNotTheMapsVehicleSpace)
{
    const auto roads = uniform(40, 30, 0.5, 1.f);
    auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
    plane->setBounds(0, 40);
    const auto planeSi = std::make_shared<ob::SpaceInformation>(plane);
    EXPECT_THROW(to::makeVehicleRoadObjective(planeSi, roads), ompl::Exception);
    const auto other = uniform(41, 30, 0.5, 1.f);
    EXPECT_THROW(to::makeVehicleRoadObjective(vehicleSi(*other, car(true)), roads), ompl::Exception);
    const auto otherCell = uniform(40, 30, {0.5, 0.6}, 1.f);
    EXPECT_THROW(to::makeVehicleRoadObjective(vehicleSi(*otherCell, car(true)), roads), ompl::Exception);
    EXPECT_THROW(to::makeVehicleRoadObjective(vehicleSi(*roads, car(true)), nullptr), ompl::Exception);
    const auto dem = terraplan::test::demOf(40, 30, 0.5, [](double, double) { return 0.0; });
    const auto small = terraplan::test::demOf(39, 30, 0.5, [](double, double) { return 0.0; });
    const auto si = vehicleSi(*roads, car(true));
    EXPECT_THROW(to::makeVehicleSlopeObjective(si, roads, small, {}), std::invalid_argument);
    EXPECT_THROW(to::makeVehicleSlopeObjective(si, roads, dem, terraplan::test::slopeParams(-1, 0)),
                 std::invalid_argument);
    EXPECT_THROW(to::makeVehicleSlopeObjective(planeSi, roads, dem, {}), ompl::Exception);
    EXPECT_NO_THROW(to::makeVehicleSlopeObjective(si, roads, dem, {}));
}

TEST(VehicleObjectives, HeuristicsNeverExceedTheMotionCostOnRandomStatePairs)
{
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 60;
    const mp::CellSize cell(0.5, 0.8);
    const auto raw = terraplan::test::randomMap(rng, n, n, 0.005, true, cell);
    const auto dem = terraplan::test::demOf(
        n, n, cell, [](double x, double y) { return 4.0 * std::sin(0.2 * x) * std::cos(0.15 * y) + 0.1 * y; });
    for (const bool reverse : {false, true})
    {
        const auto si = vehicleSi(*raw, car(reverse));
        const auto road = to::makeVehicleRoadObjective(si, raw);
        const auto slope = to::makeVehicleSlopeObjective(si, raw, dem, terraplan::test::slopeParams(2.0, 0.5));
        ob::ScopedState<> a(si), b(si);
        int finiteRoad = 0, finiteSlope = 0;
        for (int i = 0; i < 10000; ++i)
        {
            set(a.get(), n * u(rng), n * u(rng), 2 * M_PI * u(rng));
            set(b.get(), n * u(rng), n * u(rng), 2 * M_PI * u(rng));
            const ob::OptimizationObjective *both[] = {road.get(), slope.get()};
            for (const ob::OptimizationObjective *opt : both)
            {
                const double c = opt->motionCost(a.get(), b.get()).value();
                const double h = opt->motionCostHeuristic(a.get(), b.get()).value();
                ASSERT_LE(h, c * (1 + 1e-12)) << opt->getDescription() << " pair " << i;
                ASSERT_GE(h, 0.0);
                if (c < INF)
                    ++(opt == road.get() ? finiteRoad : finiteSlope);
            }
            // The road cost is the slope cost's lower bound too (slope factor >= 1).
            const double rc = road->motionCost(a.get(), b.get()).value();
            const double sc = slope->motionCost(a.get(), b.get()).value();
            ASSERT_LE(rc, sc * (1 + 1e-12));
        }
        // Enough pairs were finite for the comparison to mean something.
        EXPECT_GT(finiteRoad, 1000);
        EXPECT_GT(finiteSlope, 1000);
    }
}

TEST(VehicleObjectives, CostToGoIsAdmissibleForGoalStatesWithAThreshold)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 60;
    const mp::CellSize cell(0.5);
    const auto roads = terraplan::test::randomMap(rng, n, n, 0.0, true, cell);
    for (const bool reverse : {false, true})
    {
        const auto si = vehicleSi(*roads, car(reverse));
        const auto opt = to::makeVehicleRoadObjective(si, roads);
        const auto *space = tss::vehicleSpaceOf(si->getStateSpace().get());
        ASSERT_TRUE(opt->hasCostToGoHeuristic());
        ob::GoalState goal(si);
        ob::ScopedState<> g(si), s(si), near(si);
        for (int i = 0; i < 2000; ++i)
        {
            set(g.get(), n * u(rng), n * u(rng), 2 * M_PI * u(rng));
            goal.setState(g);
            const double threshold = i % 2 ? 0.0 : 8.0 * u(rng);  // [space units: m / 0.5]
            goal.setThreshold(threshold);
            set(s.get(), n * u(rng), n * u(rng), 2 * M_PI * u(rng));
            const double h = opt->costToGo(s.get(), &goal).value();
            EXPECT_NEAR(
                h, roads->minWeight() * std::max(0.0, space->curveLengthBetween(s.get(), g.get()) - threshold * 0.5),
                1e-9 * (1 + h));
            // Any state of the goal region costs at least h to reach.
            for (int k = 0; k < 5; ++k)
            {
                si->getStateSpace()->interpolate(g.get(), s.get(), u(rng) * 0.3, near.get());
                if (!goal.isSatisfied(near.get()))
                    continue;
                ASSERT_LE(h, opt->motionCost(s.get(), near.get()).value() * (1 + 1e-12));
            }
        }
    }
}

TEST(VehicleObjectives, SlopeObjectiveOnAPlaneIsTheClosedForm)
{
    // z = g X: a straight east of L m costs w L (1 + k_up g) sqrt(1 + g^2); reversing east at the
    // reverse factor (2) is uphill too.
    const double g = 0.125, kUp = 3.0;  // z at the centres exact in the DEM's floats
    const mp::CellSize cell(0.5, 0.8);
    const auto roads = terraplan::test::openRoads(100, 60, cell);
    const auto dem = terraplan::test::demOf(100, 60, cell, [&](double x, double) { return g * x; });
    const auto si = vehicleSi(*roads, car(true));
    const auto opt = to::makeVehicleSlopeObjective(si, roads, dem, terraplan::test::slopeParams(kUp, 0.0));
    ob::ScopedState<> a(si), b(si);
    set(a.get(), 10.3, 30, 0);
    set(b.get(), 57.9, 30, 0);
    const double l = (57.9 - 10.3) * cell.dx;
    const double want = l * (1 + kUp * g) * std::sqrt(1 + g * g);
    EXPECT_NEAR(opt->motionCost(a.get(), b.get()).value(), want, 1e-9 * want);
    set(a.get(), 10.3, 30, M_PI);
    set(b.get(), 57.9, 30, M_PI);
    EXPECT_NEAR(opt->motionCost(a.get(), b.get()).value(), 2 * want, 2e-9 * want);
    EXPECT_NEAR(opt->motionCost(b.get(), a.get()).value(), l * std::sqrt(1 + g * g), 1e-9 * want);  // downhill
}

TEST(VehicleObjectives, PathScoreGivesCostLengthAndDirections)
{
    const float w = 1.5f;
    const mp::CellSize cell(0.5);
    const auto roads = uniform(80, 60, cell, w);
    const auto si = vehicleSi(*roads, car(true));
    const ob::OptimizationObjectivePtr opt = to::makeVehicleRoadObjective(si, roads);
    ompl::geometric::PathGeometric path(si);
    ob::ScopedState<> s(si);
    set(s.get(), 20, 30, 0);
    path.append(s.get());
    set(s.get(), 40, 30, 0);  // 10 m forwards
    path.append(s.get());
    path.append(s.get());     // a repeated state
    set(s.get(), 30, 30, 0);  // 5 m backwards
    path.append(s.get());
    const auto score = to::scoreVehiclePath(si, opt, path);
    EXPECT_NEAR(score.length, 15.0, 1e-9);
    EXPECT_NEAR(score.cost, w * (10.0 + 2.0 * 5.0), 1e-9);
    EXPECT_EQ(score.reverse, (std::vector<bool>{false, false, true, true}));
    EXPECT_EQ(score.cusps, 1u);
    auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
    plane->setBounds(0, 10);
    EXPECT_THROW(to::scoreVehiclePath(std::make_shared<ob::SpaceInformation>(plane), opt, path), ompl::Exception);
}

TEST(VehicleObjectives, InformedPlannersSolveWithTheHeuristics)
{
    // BIT* and Informed RRT* over a car on a uniform map, states valid inside the raster's bounds
    // (the FCL footprint checker is another part's; the objective does not depend on it). BIT*
    // tries the start -> goal edge first (its heuristic is the smallest f-value); on a uniform
    // map that curve is the optimum, w x its length, and BIT* must return it.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(14);
    const float w = 2.f;
    const auto roads = uniform(100, 100, 0.5, w);
    for (const bool bit : {true, false})
    {
        const auto si = vehicleSi(*roads, car(true));
        si->setStateValidityChecker([si](const ob::State *s) { return si->satisfiesBounds(s); });
        si->setup();
        const auto opt = to::makeVehicleRoadObjective(si, roads);
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> start(si), goal(si);
        set(start.get(), 30, 60, 0.3);
        set(goal.get(), 70, 40, 0.6);  // ahead to the left: the shortest curve drives forwards
        pdef->setStartAndGoalStates(start, goal);
        pdef->setOptimizationObjective(opt);
        ob::PlannerPtr planner;
        if (bit)
            planner = std::make_shared<ompl::geometric::BITstar>(si);
        else
            planner = std::make_shared<ompl::geometric::InformedRRTstar>(si);
        planner->setProblemDefinition(pdef);
        planner->setup();
        ob::IterationTerminationCondition iterations(bit ? 20 : 300);
        ASSERT_EQ(planner->solve(iterations), ob::PlannerStatus::EXACT_SOLUTION) << planner->getName();
        const auto &path = *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        const auto score = to::scoreVehiclePath(si, opt, path);
        const auto *space = tss::vehicleSpaceOf(si->getStateSpace().get());
        const double best = w * space->curveLengthBetween(start.get(), goal.get());
        for (const auto &piece : space->curve(start.get(), goal.get()))
            ASSERT_FALSE(piece.reverse);
        EXPECT_NEAR(opt->costToGo(start.get(), pdef->getGoal().get()).value(), best, 1e-9);
        EXPECT_NEAR(score.cost, pdef->getSolutionPath()->cost(opt).value(), 1e-9);
        EXPECT_GE(score.cost, best * (1 - 1e-12)) << planner->getName();
        EXPECT_GE(score.length, best / w * (1 - 1e-12));
        if (bit)
        {
            EXPECT_NEAR(score.cost, best, 1e-9 * best);
        }
    }
}

TEST(VehicleObjectives, MotionCostEqualsAFinePolylineAlongTheWholeCurve)
{
    // End to end: OMPL's curve between two random states, its pieces as 10,000 chords each, every
    // chord's exact line integral, reversing pieces at the reverse factor.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 80;
    const mp::CellSize cell(0.5, 0.7);
    const auto roads = terraplan::test::randomMap(rng, n, n, 0.0, true, cell);
    for (const bool reverse : {false, true})
    {
        const auto si = vehicleSi(*roads, car(reverse));
        const auto opt = to::makeVehicleRoadObjective(si, roads);
        const auto *space = tss::vehicleSpaceOf(si->getStateSpace().get());
        ob::ScopedState<> a(si), b(si);
        int compared = 0;
        for (int i = 0; i < 200; ++i)
        {
            set(a.get(), 20 + 40 * u(rng), 20 + 40 * u(rng), 2 * M_PI * u(rng));
            set(b.get(), 20 + 40 * u(rng), 20 + 40 * u(rng), 2 * M_PI * u(rng));
            const double got = opt->motionCost(a.get(), b.get()).value();
            double want = 0.0;
            for (const auto &piece : space->curve(a.get(), b.get()))
            {
                const int chords = 10000;
                double sum = 0.0;
                tss::Pose p = piece.start;
                for (int k = 1; k <= chords; ++k)
                {
                    const tss::Pose q = piece.at(piece.length * k / chords);
                    sum += to::exactSegmentCost(*roads, space->frame().pixelX(p), space->frame().pixelY(p),
                                                space->frame().pixelX(q), space->frame().pixelY(q));
                    p = q;
                }
                want += sum * (piece.reverse ? space->vehicle().reverseFactor : 1.0);
            }
            if (want == INF)
            {
                EXPECT_EQ(got, INF);
                continue;
            }
            ++compared;
            ASSERT_NEAR(got, want, 1e-6 * want) << "pair " << i;
        }
        EXPECT_GT(compared, 100);
    }
}
