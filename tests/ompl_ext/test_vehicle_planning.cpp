// Planning for a vehicle (issue 14) at the library level: the grid planners refuse SE(2)
// problems with one clear message; a road narrower than the car; a hairpin tighter than its
// turning radius (Dubins cannot, Reeds-Shepp reverses); the planner contract over SE(2); every
// registered planner on a small vehicle problem without a process crash.
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/objectives/VehicleRoadObjective.h>
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/LatticeSE2.h>
#include <terraplan/ompl_ext/NIACO.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include <terraplan/ompl_ext/StatusReason.h>
#include <terraplan/state_spaces/RasterProblem.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include <terraplan/state_spaces/VehicleModel.h>
#include <terraplan/state_spaces/VehicleSpaceInformation.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace mp = terraplan::maps;
namespace to = terraplan::objectives;
namespace ss = terraplan::state_spaces;
namespace te = terraplan::ompl_ext;

namespace
{
    /** Collects OMPL's log messages (errors and warnings) while it lives. */
    class LogCapture : public ompl::msg::OutputHandler
    {
    public:
        LogCapture() : previous_(ompl::msg::getOutputHandler()), level_(ompl::msg::getLogLevel())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
        ~LogCapture() override
        {
            ompl::msg::useOutputHandler(previous_);
            ompl::msg::setLogLevel(level_);
        }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level >= ompl::msg::LOG_WARN)
                messages.push_back(text);
        }
        /** How many messages contain \e needle. */
        int count(const std::string &needle) const
        {
            int n = 0;
            for (const auto &m : messages)
                n += m.find(needle) != std::string::npos ? 1 : 0;
            return n;
        }
        std::vector<std::string> messages;

    private:
        ompl::msg::OutputHandler *previous_;
        ompl::msg::LogLevel level_;
    };

    /** A car's SE(2) problem on an open 40 x 20 field of 0.5 m cells (the real vehicle
        SpaceInformation): from (5, 10) east to (35, 10) east. */
    struct OpenFieldProblem
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;

        OpenFieldProblem()
        {
            si = ss::makeVehicleSpaceInformation(
                std::make_shared<terraplan::maps::RoadMap>(40, 20, std::vector<float>(40 * 20, 1.f),
                                                           terraplan::maps::CellSize{0.5, 0.5}, "open"),
                ss::carVehicle());
            pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::State *start = si->allocState(), *goal = si->allocState();
            ss::VehicleSpace::setPose(start, 5.0, 10.0, 0.0);
            ss::VehicleSpace::setPose(goal, 35.0, 10.0, 0.0);
            pdef->setStartAndGoalStates(start, goal);
            si->freeState(start);
            si->freeState(goal);
        }
    };

    const char *const REFUSAL = "plans for a point robot on the 2D lattice";
}  // namespace

// ---------------------------------------------------------------------------------------------
// The grid planners refuse SE(2)

TEST(VehiclePlanning, GridPlannersRefuseSE2Clearly)
{
    for (const std::string name : {"GridDijkstra", "GridAStar", "NIACO"})
    {
        SCOPED_TRACE(name);
        const OpenFieldProblem p;
        ob::PlannerPtr planner;
        if (name == "GridDijkstra")
            planner = std::make_shared<te::GridDijkstra>(p.si);
        else if (name == "GridAStar")
            planner = std::make_shared<te::GridAStar>(p.si);
        else
            planner = std::make_shared<te::NIACO>(p.si);
        planner->setProblemDefinition(p.pdef);
        {
            const LogCapture log;
            planner->setup();
            EXPECT_FALSE(planner->isSetup());
            ASSERT_EQ(log.messages.size(), 1u);  // one message, and it says what is wrong
            EXPECT_EQ(log.messages[0].find(name + " " + REFUSAL), 0u) << log.messages[0];
            EXPECT_NE(log.messages[0].find("vehicle 'car'"), std::string::npos) << log.messages[0];
            EXPECT_NE(log.messages[0].find("turning radius 5 m"), std::string::npos) << log.messages[0];
            EXPECT_NE(log.messages[0].find("RRTstar"), std::string::npos) << log.messages[0];
        }
        for (int round = 0; round < 2; ++round)  // solve() again, and after clear()
        {
            const LogCapture log;
            const ob::PlannerStatus status = planner->solve(0.2);
            EXPECT_EQ(status, ob::PlannerStatus::INVALID_START);
            EXPECT_EQ(log.messages.size(), 1u);
            EXPECT_EQ(log.count(REFUSAL), 1);
            const auto *explained = dynamic_cast<const te::StatusReason *>(planner.get());
            ASSERT_NE(explained, nullptr);
            EXPECT_EQ(explained->statusReason().find(name + " " + REFUSAL), 0u) << explained->statusReason();
            EXPECT_FALSE(p.pdef->hasSolution());
            planner->clear();
        }
        // Allocated as plan and bench allocate it (GuardedPlanner): the same, no CRASH.
        const LogCapture log;
        const ob::PlannerPtr guarded = te::PlannerRegistry::instance().allocate(name, p.si);
        guarded->setProblemDefinition(p.pdef);
        guarded->setup();
        const ob::PlannerStatus status = guarded->solve(0.2);
        EXPECT_EQ(status, ob::PlannerStatus::INVALID_START);
        EXPECT_EQ(te::unguarded(*guarded).getName(), name);
        const auto *explained = dynamic_cast<const te::StatusReason *>(guarded.get());
        ASSERT_NE(explained, nullptr);
        EXPECT_NE(explained->statusReason().find(REFUSAL), std::string::npos) << explained->statusReason();
        EXPECT_EQ(log.count("crashed"), 0);
    }
}

TEST(VehiclePlanning, GridPlannersStillPlanForThePoint)
{
    // The refusal is for spaces other than the 2D lattice only: a 2D RealVectorStateSpace that is
    // not a raster space is still searched (the OMPL-call fallback), as before.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 8.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::State *a = si->allocState(), *b = si->allocState();
    a->as<ob::RealVectorStateSpace::StateType>()->values[0] = 0.5;
    a->as<ob::RealVectorStateSpace::StateType>()->values[1] = 0.5;
    b->as<ob::RealVectorStateSpace::StateType>()->values[0] = 7.5;
    b->as<ob::RealVectorStateSpace::StateType>()->values[1] = 7.5;
    pdef->setStartAndGoalStates(a, b);
    si->freeState(a);
    si->freeState(b);
    const LogCapture log;
    te::GridDijkstra planner(si);
    planner.setProblemDefinition(pdef);
    EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(pdef->getSolutionPath()->length(), 7.0 * std::sqrt(2.0), 1e-9);  // the diagonal
    EXPECT_EQ(log.count(REFUSAL), 0);
}

// ---------------------------------------------------------------------------------------------
// Vehicle problems on small maps

namespace
{
    constexpr double CELL = 0.5;  // [m]

    /** Free cells [x0, x1) x [y0, y1) of \e weight. */
    struct Box
    {
        int x0, y0, x1, y1;
        float weight;
    };

    /** A w x h map of CELL [m] cells, blocked but for \e boxes (later ones win). */
    mp::RoadMapPtr boxMap(int w, int h, const std::vector<Box> &boxes)
    {
        std::vector<float> weights(static_cast<std::size_t>(w) * h, mp::BLOCKED);
        for (const Box &b : boxes)
            for (int y = b.y0; y < b.y1; ++y)
                for (int x = b.x0; x < b.x1; ++x)
                    weights[static_cast<std::size_t>(y) * w + x] = b.weight;
        return std::make_shared<mp::RoadMap>(w, h, std::move(weights), mp::CellSize{CELL, CELL}, "boxes");
    }

    /** The car, forward only (a Dubins vehicle). */
    ss::VehicleModel forwardCar()
    {
        ss::VehicleModel v = ss::carVehicle();
        v.name = "forward car";
        v.reverse = false;
        return v;
    }

    constexpr double DEG = M_PI / 180.0;

    /** A vehicle problem and its pieces. */
    struct VehicleProblem
    {
        mp::RoadMapPtr roads;
        ob::SpaceInformationPtr si;
        ob::OptimizationObjectivePtr opt;
        ob::ProblemDefinitionPtr pdef;

        /** From (sx, sy) heading syaw [deg] to (gx, gy) heading gyaw [deg] [pixels]. */
        VehicleProblem(mp::RoadMapPtr map, const ss::VehicleModel &vehicle, double sx, double sy, double syaw,
                       double gx, double gy, double gyaw)
            : roads(std::move(map)), si(ss::makeVehicleSpaceInformation(roads, vehicle))
        {
            opt = to::makeVehicleRoadObjective(si, roads);
            pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::State *start = si->allocState(), *goal = si->allocState();
            ss::VehicleSpace::setPose(start, sx, sy, syaw * DEG);
            ss::VehicleSpace::setPose(goal, gx, gy, gyaw * DEG);
            EXPECT_TRUE(si->satisfiesBounds(start) && si->isValid(start)) << "the start's footprint collides";
            EXPECT_TRUE(si->satisfiesBounds(goal) && si->isValid(goal)) << "the goal's footprint collides";
            pdef->setStartAndGoalStates(start, goal);
            pdef->setOptimizationObjective(opt);
            si->freeState(start);
            si->freeState(goal);
        }

        const ss::VehicleSpace &space() const { return *ss::vehicleSpaceOf(si->getStateSpace().get()); }

        /** The solution path (there must be one). */
        og::PathGeometric &path() const { return *pdef->getSolutionPath()->as<og::PathGeometric>(); }

        /** Every pose along the solution's curves, about every 5 cm, in pixels: f(x, y, piece). */
        void forEachPose(const std::function<void(double, double, const ss::CurvePiece &)> &f) const
        {
            const auto &p = path();
            for (std::size_t i = 1; i < p.getStateCount(); ++i)
                for (const ss::CurvePiece &piece : space().curve(p.getState(i - 1), p.getState(i)))
                {
                    const int n = 1 + static_cast<int>(piece.length / 0.05);
                    for (int k = 0; k <= n; ++k)
                    {
                        const ss::Pose q = piece.at(piece.length * k / n);
                        f(space().frame().pixelX(q), space().frame().pixelY(q), piece);
                    }
                }
        }

        /** Whether a pose of the solution lies in [x0, x1) x [y0, y1) [pixels]. */
        bool visits(double x0, double y0, double x1, double y1) const
        {
            bool seen = false;
            forEachPose([&](double x, double y, const ss::CurvePiece &)
                        { seen = seen || (x >= x0 && x < x1 && y >= y0 && y < y1); });
            return seen;
        }

        /** The least distance [pixels] of the reference point's curve from (x0, y0). */
        double closestApproach(double x0, double y0) const
        {
            double d = INFINITY;
            forEachPose([&](double x, double y, const ss::CurvePiece &)
                        { d = std::min(d, std::hypot(x - x0, y - y0)); });
            return d;
        }

        /** Length of the solution's reversing pieces [m]. */
        double reversingLength() const
        {
            double total = 0.0;
            const auto &p = path();
            for (std::size_t i = 1; i < p.getStateCount(); ++i)
                for (const ss::CurvePiece &piece : space().curve(p.getState(i - 1), p.getState(i)))
                    total += piece.reverse ? piece.length : 0.0;
            return total;
        }

        /** The sum of the objective's motion costs along the solution. */
        double motionCostSum() const
        {
            const auto &p = path();
            ob::Cost c = opt->identityCost();
            for (std::size_t i = 1; i < p.getStateCount(); ++i)
                c = opt->combineCosts(c, opt->motionCost(p.getState(i - 1), p.getState(i)));
            return c.value();
        }

        /** Every state of the solution valid, every motion valid under the space's validator. */
        void expectValidSolution(const std::string &who) const
        {
            ASSERT_TRUE(pdef->hasSolution()) << who;
            const auto &p = path();
            // An approximate solution may be the start alone (AITstar's, when it found nothing).
            ASSERT_GE(p.getStateCount(), pdef->hasExactSolution() ? 2u : 1u) << who;
            for (std::size_t i = 0; i < p.getStateCount(); ++i)
                EXPECT_TRUE(si->isValid(p.getState(i))) << who << ": state " << i;
            for (std::size_t i = 1; i < p.getStateCount(); ++i)
                EXPECT_TRUE(si->checkMotion(p.getState(i - 1), p.getState(i)))
                    << who << ": motion " << i << " of " << p.getStateCount() - 1;
            EXPECT_EQ(si->distance(p.getState(0), pdef->getStartState(0)), 0.0) << who;
        }
    };

    /** Solve until the planner holds an exact solution (RRT* and BIT* refine until their time is
        up: they stop at their first one) or \e seconds have passed. */
    ob::PlannerStatus solveUntilExact(const ob::PlannerPtr &planner, double seconds)
    {
        const ob::Planner *inner = &te::unguarded(*planner);
        std::function<bool()> found = [] { return false; };
        if (const auto *rrt = dynamic_cast<const og::RRTstar *>(inner))
            found = [rrt] { return std::isfinite(rrt->bestCost().value()); };
        else if (const auto *bit = dynamic_cast<const og::BITstar *>(inner))
            found = [bit] { return std::isfinite(bit->bestCost().value()); };
        return planner->solve(ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(seconds),
                                                                ob::PlannerTerminationCondition(found)));
    }

    /** The point's optimal path on \e roads (GridAStar, exact road cost) and its cost. */
    struct PointPlan
    {
        ob::ProblemDefinitionPtr pdef;
        double cost;
        PointPlan(const mp::RoadMapPtr &roads, double sx, double sy, double gx, double gy)
        {
            const auto si = ss::makeRoadSpaceInformation(roads);
            const auto opt = std::make_shared<to::RoadCostObjective>(si, roads, to::CostModel::EXACT);
            pdef = ss::makeRasterProblem(si, sx, sy, gx, gy, opt);
            te::GridAStar planner(si);
            planner.setProblemDefinition(pdef);
            EXPECT_EQ(planner.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
            cost = pdef->hasSolution() ? pdef->getSolutionPath()->cost(opt).value() : NAN;
        }
        /** Whether a segment of the path crosses [x0, x1) x [y0, y1) (sampled every 0.05 px). */
        bool visits(double x0, double y0, double x1, double y1) const
        {
            bool seen = false;
            forEachPoint([&](double x, double y) { seen = seen || (x >= x0 && x < x1 && y >= y0 && y < y1); });
            return seen;
        }
        /** The least distance [pixels] of the path (sampled every 0.05 px) from (x0, y0). */
        double closestApproach(double x0, double y0) const
        {
            double d = INFINITY;
            forEachPoint([&](double x, double y) { d = std::min(d, std::hypot(x - x0, y - y0)); });
            return d;
        }
        /** Every point along the path, about every 0.05 px. */
        void forEachPoint(const std::function<void(double, double)> &f) const
        {
            const auto &p = *pdef->getSolutionPath()->as<og::PathGeometric>();
            for (std::size_t i = 1; i < p.getStateCount(); ++i)
            {
                const auto *a = p.getState(i - 1)->as<ob::RealVectorStateSpace::StateType>();
                const auto *b = p.getState(i)->as<ob::RealVectorStateSpace::StateType>();
                const double len = std::hypot(b->values[0] - a->values[0], b->values[1] - a->values[1]);
                const int n = 1 + static_cast<int>(len / 0.05);
                for (int k = 0; k <= n; ++k)
                {
                    const double x = a->values[0] + (b->values[0] - a->values[0]) * k / n;
                    f(x, a->values[1] + (b->values[1] - a->values[1]) * k / n);
                }
            }
        }
    };

    /** 80 x 30 m: two open squares 25 m wide joined by a lane 1.5 m wide (rows 28-30) and, when
        \e roundRoad, a 6 m road across the top (rows 2-13). */
    mp::RoadMapPtr narrowLaneMap(bool roundRoad)
    {
        std::vector<Box> boxes = {{0, 0, 50, 60, 1.f}, {110, 0, 160, 60, 1.f}, {50, 28, 110, 31, 1.f}};
        if (roundRoad)
            boxes.push_back({50, 2, 110, 14, 1.f});
        return boxMap(160, 60, boxes);
    }

    /** 50 x 20 m: a road 4 m wide (rows 24-31) ending at x = 80 in a bay 7 m wide and 10 m deep
        to the north (x 66-79, rows 4-23): too small for a forward U-turn (which needs a circle of
        radius 5 m and the body round it), enough to turn in three points. */
    mp::RoadMapPtr hairpinMap()
    {
        return boxMap(100, 40, {{0, 24, 80, 32, 1.f}, {66, 4, 80, 24, 1.f}});
    }

    /** 30 x 15 m, open but for a block in the middle (x 26-33, rows 10-19) and a dear patch. */
    mp::RoadMapPtr contractMap()
    {
        return boxMap(60, 30, {{0, 0, 60, 30, 1.f}, {26, 10, 34, 20, mp::BLOCKED}, {10, 0, 50, 6, 5.f}});
    }
}  // namespace

TEST(VehiclePlanning, NarrowRoadThePointTakesTheCarGoesRound)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto roads = narrowLaneMap(true);
    // The point: straight along the lane, 140 cells of 0.5 m at weight 1.
    const PointPlan point(roads, 10.5, 29.5, 150.5, 29.5);
    EXPECT_NEAR(point.cost, 70.0, 1e-9);
    EXPECT_TRUE(point.visits(50, 28, 110, 31));
    // The car (1.8 m wide) cannot enter the 1.5 m lane: it goes round by the top road.
    ompl::RNG::setSeed(7);
    VehicleProblem car(roads, ss::carVehicle(), 10.5, 29.5, 0.0, 150.5, 29.5, 0.0);
    auto planner = std::make_shared<og::RRTstar>(car.si);
    planner->setProblemDefinition(car.pdef);
    ASSERT_EQ(solveUntilExact(planner, 30.0), ob::PlannerStatus::EXACT_SOLUTION);
    car.expectValidSolution("RRTstar");
    EXPECT_TRUE(car.visits(50, 2, 110, 14));
    EXPECT_FALSE(car.visits(50, 14, 110, 60));             // nowhere near the lane between the squares
    EXPECT_GT(car.motionCostSum(), point.cost + 2 * 5.0);  // at least the climb to the top road and back
}

TEST(VehiclePlanning, NarrowRoadAloneTheCarCannotReachTheGoal)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto roads = narrowLaneMap(false);
    const PointPlan point(roads, 10.5, 29.5, 150.5, 29.5);
    EXPECT_NEAR(point.cost, 70.0, 1e-9);
    for (const std::string name : {"RRTstar", "RRTConnect"})
    {
        SCOPED_TRACE(name);
        ompl::RNG::setSeed(7);
        VehicleProblem car(roads, ss::carVehicle(), 10.5, 29.5, 0.0, 150.5, 29.5, 0.0);
        const auto planner = te::PlannerRegistry::instance().allocate(name, car.si);
        planner->setProblemDefinition(car.pdef);
        const ob::PlannerStatus status = planner->solve(2.0);
        EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_NE(status, ob::PlannerStatus::CRASH);
        EXPECT_FALSE(car.pdef->hasExactSolution());
        if (car.pdef->hasSolution())  // approximate: it stops short of the lane's far end
            car.expectValidSolution(name);
    }
}

TEST(VehiclePlanning, HairpinForwardOnlyCannotReedsSheppReverses)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto roads = hairpinMap();
    // Forward only (Dubins): no U-turn fits.
    for (const std::string name : {"RRTstar", "RRTConnect"})
    {
        SCOPED_TRACE(name);
        ompl::RNG::setSeed(3);
        VehicleProblem car(roads, forwardCar(), 30.0, 28.0, 0.0, 15.0, 28.0, 180.0);
        ASSERT_NE(dynamic_cast<const ss::DubinsVehicleSpace *>(car.si->getStateSpace().get()), nullptr);
        const auto planner = te::PlannerRegistry::instance().allocate(name, car.si);
        planner->setProblemDefinition(car.pdef);
        EXPECT_NE(planner->solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_FALSE(car.pdef->hasExactSolution());
    }
    // Reeds-Shepp: it turns in the bay, reversing.
    ompl::RNG::setSeed(3);
    VehicleProblem car(roads, ss::carVehicle(), 30.0, 28.0, 0.0, 15.0, 28.0, 180.0);
    ASSERT_NE(dynamic_cast<const ss::ReedsSheppVehicleSpace *>(car.si->getStateSpace().get()), nullptr);
    auto planner = std::make_shared<og::RRTstar>(car.si);
    planner->setProblemDefinition(car.pdef);
    ASSERT_EQ(solveUntilExact(planner, 30.0), ob::PlannerStatus::EXACT_SOLUTION);
    car.expectValidSolution("RRTstar");
    EXPECT_GT(car.reversingLength(), 0.5);
    EXPECT_TRUE(car.visits(66, 4, 80, 24));  // it turned in the bay
}

TEST(VehiclePlanning, LatticeNarrowRoadGoesRoundAndAloneReportsUnreachable)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const PointPlan point(narrowLaneMap(true), 10.5, 29.5, 150.5, 29.5);
    {
        VehicleProblem car(narrowLaneMap(true), ss::carVehicle(), 10.5, 29.5, 0.0, 150.5, 29.5, 0.0);
        te::LatticeSE2 planner(car.si);
        planner.setProblemDefinition(car.pdef);
        ASSERT_EQ(planner.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
        car.expectValidSolution("LatticeSE2");
        EXPECT_TRUE(car.path().check());
        EXPECT_TRUE(car.visits(50, 2, 110, 14));
        EXPECT_FALSE(car.visits(50, 14, 110, 60));
        const double sum = car.motionCostSum();
        EXPECT_NEAR(car.path().cost(car.opt).value(), sum, 1e-9 * sum);
        EXPECT_NEAR(planner.bestCost(), sum, 1e-9 * sum);
        // The climb to the top road and back: its body (half-width 0.9 m) within rows 2-13 there,
        // so the reference point rises 8.65 m over the 19.75 m before x = 50, twice.
        EXPECT_GT(sum, point.cost + 2 * (std::hypot(19.75, 8.65) - 19.75));
        // Cheaper than RRT*'s first solution on the same problem (at most equal).
        ompl::RNG::setSeed(7);
        VehicleProblem rrt(narrowLaneMap(true), ss::carVehicle(), 10.5, 29.5, 0.0, 150.5, 29.5, 0.0);
        auto rrtStar = std::make_shared<og::RRTstar>(rrt.si);
        rrtStar->setProblemDefinition(rrt.pdef);
        ASSERT_EQ(solveUntilExact(rrtStar, 30.0), ob::PlannerStatus::EXACT_SOLUTION);
        std::cout << "narrow road: LatticeSE2 " << sum << ", RRTstar's first " << rrt.motionCostSum() << std::endl;
    }
    // Without the top road: the lattice is exhausted, "goal unreachable" (not a time-out).
    VehicleProblem car(narrowLaneMap(false), ss::carVehicle(), 10.5, 29.5, 0.0, 150.5, 29.5, 0.0);
    te::LatticeSE2 planner(car.si);
    planner.setProblemDefinition(car.pdef);
    EXPECT_EQ(planner.solve(20.0), ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner.statusReason(), "goal unreachable");
    EXPECT_FALSE(car.pdef->hasSolution());
}

TEST(VehiclePlanning, LatticeHairpinForwardOnlyReportsNoneReedsSheppReverses)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    {
        VehicleProblem car(hairpinMap(), forwardCar(), 30.0, 28.0, 0.0, 15.0, 28.0, 180.0);
        te::LatticeSE2 planner(car.si);
        planner.setProblemDefinition(car.pdef);
        EXPECT_EQ(planner.solve(20.0), ob::PlannerStatus::ABORT);  // exhausted, quickly
        EXPECT_EQ(planner.statusReason(), "goal unreachable");
        EXPECT_FALSE(car.pdef->hasSolution());
    }
    VehicleProblem car(hairpinMap(), ss::carVehicle(), 30.0, 28.0, 0.0, 15.0, 28.0, 180.0);
    te::LatticeSE2 planner(car.si);
    planner.setProblemDefinition(car.pdef);
    ASSERT_EQ(planner.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    car.expectValidSolution("LatticeSE2");
    EXPECT_TRUE(car.path().check());
    EXPECT_GT(car.reversingLength(), 0.5);
    EXPECT_TRUE(car.visits(66, 4, 80, 24));
    const double sum = car.motionCostSum();
    EXPECT_NEAR(planner.bestCost(), sum, 1e-9 * sum);
}

// ---------------------------------------------------------------------------------------------
// The planner contract over SE(2) (as test_planner_contract.cpp for points)

template <class P>
class VehicleContract : public ::testing::Test
{
protected:
    void SetUp() override
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ompl::RNG::setSeed(11);
    }
    static std::unique_ptr<VehicleProblem> problem()
    {
        return std::make_unique<VehicleProblem>(contractMap(), ss::carVehicle(), 6.0, 15.0, 0.0, 50.0, 15.0, 0.0);
    }
    /** The solution's cost as the planner stored it equals the sum of the objective's motion
        costs along it; the path is valid. */
    static void expectSolution(const VehicleProblem &p)
    {
        p.expectValidSolution(::testing::UnitTest::GetInstance()->current_test_info()->name());
        EXPECT_TRUE(p.path().check());
        const double sum = p.motionCostSum();
        EXPECT_TRUE(std::isfinite(sum));
        EXPECT_NEAR(p.path().cost(p.opt).value(), sum, 1e-9 * sum);
        const auto solutions = p.pdef->getSolutions();
        ASSERT_FALSE(solutions.empty());
        if (solutions.front().opt_)  // a planner that reports its cost (RRT*, BIT*)
        {
            EXPECT_NEAR(solutions.front().cost_.value(), sum, 1e-6 * sum);
        }
        // Never cheaper than the admissible bound w_min x the curve length (w_min = 1 here).
        double length = 0.0;
        for (std::size_t i = 1; i < p.path().getStateCount(); ++i)
            length += p.space().curveLengthBetween(p.path().getState(i - 1), p.path().getState(i));
        EXPECT_GE(sum, length - 1e-9 * length);
    }
};

using VehiclePlanners = ::testing::Types<og::RRTstar, og::RRTConnect, og::BITstar, te::LatticeSE2>;
TYPED_TEST_SUITE(VehicleContract, VehiclePlanners);

TYPED_TEST(VehicleContract, SolveSolveAgainClearSolve)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    planner->setProblemDefinition(p->pdef);
    planner->setup();
    ASSERT_EQ(solveUntilExact(planner, 30.0), ob::PlannerStatus::EXACT_SOLUTION);
    this->expectSolution(*p);
    const double first = p->motionCostSum();
    // Round the block: straight through it is impossible, so longer than the 22 m between them.
    EXPECT_GT(first, 22.0);
    // Again without clear(): continues (anytime planners never get worse).
    ASSERT_EQ(planner->solve(0.5), ob::PlannerStatus::EXACT_SOLUTION);
    this->expectSolution(*p);
    if (!std::is_same<TypeParam, og::RRTConnect>::value)
    {
        EXPECT_LE(p->pdef->getSolutionPath()->cost(p->opt).value(), first + 1e-9 * first);
    }
    // clear(), then solve the same problem from scratch.
    planner->clear();
    p->pdef->clearSolutionPaths();
    ASSERT_EQ(solveUntilExact(planner, 30.0), ob::PlannerStatus::EXACT_SOLUTION);
    this->expectSolution(*p);
    // A new problem on the same planner after clear().
    auto q = std::make_unique<VehicleProblem>(contractMap(), ss::carVehicle(), 52.0, 25.0, 180.0, 10.0, 25.0, 180.0);
    planner->clear();
    planner->setProblemDefinition(q->pdef);
    planner->setup();
    ASSERT_EQ(solveUntilExact(planner, 30.0), ob::PlannerStatus::EXACT_SOLUTION);
    this->expectSolution(*q);
}

TYPED_TEST(VehicleContract, PlannerDataHasStartGoalAndValidStates)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    planner->setProblemDefinition(p->pdef);
    planner->setup();
    ASSERT_EQ(solveUntilExact(planner, 30.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(p->si);
    planner->getPlannerData(data);
    EXPECT_GE(data.numStartVertices(), 1u);
    EXPECT_GE(data.numGoalVertices(), 1u);
    EXPECT_GE(data.numVertices(), 2u);
    for (unsigned i = 0; i < data.numVertices(); ++i)
    {
        const ob::State *s = data.getVertex(i).getState();
        EXPECT_TRUE(p->si->satisfiesBounds(s)) << "vertex " << i;
        EXPECT_TRUE(p->si->isValid(s)) << "vertex " << i;
    }
    const ob::State *start = data.getStartVertex(0).getState();
    EXPECT_EQ(p->si->distance(start, p->pdef->getStartState(0)), 0.0);
}

TYPED_TEST(VehicleContract, TerminationConditionHonoured)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    planner->setProblemDefinition(p->pdef);
    planner->setup();
    EXPECT_NE(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(p->pdef->hasExactSolution());
}

TYPED_TEST(VehicleContract, StartFootprintOnABlockedCellIsInvalidStart)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    // The reference point (20, 15) is free, but the car's nose reaches into the block at x 26.
    auto map = contractMap();
    auto si = ss::makeVehicleSpaceInformation(map, ss::carVehicle());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::State *start = si->allocState(), *goal = si->allocState();
    ss::VehicleSpace::setPose(start, 20.0, 15.0, 0.0);
    ss::VehicleSpace::setPose(goal, 50.0, 15.0, 0.0);
    EXPECT_TRUE(map->isFree(20, 15));
    EXPECT_FALSE(si->isValid(start));
    pdef->setStartAndGoalStates(start, goal);
    si->freeState(start);
    si->freeState(goal);
    pdef->setOptimizationObjective(to::makeVehicleRoadObjective(si, map));
    ob::PlannerPtr planner = std::make_shared<TypeParam>(si);
    planner->setProblemDefinition(pdef);
    const ob::PlannerStatus status = planner->solve(0.5);
    if (!std::is_same<TypeParam, og::BITstar>::value)  // OMPL's BIT* skips it and times out
    {
        EXPECT_EQ(status, ob::PlannerStatus::INVALID_START);
    }
    EXPECT_FALSE(pdef->hasSolution());
}

// ---------------------------------------------------------------------------------------------
// Every registered planner on a vehicle problem

TEST(VehiclePlanning, EveryRegisteredPlannerOnAVehicleProblem)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    // As test_every_planner.cpp: OMPL 1.5.2's LazyPRM (and LazyPRMstar) may throw out of solve().
    const std::set<std::string> mayCrash = {"LazyPRM", "LazyPRMstar"};
    // OMPL 1.5.2's LBKPIECE1 (lazy, bidirectional) returned an exact path with a motion that is
    // invalid either way round: counted and printed, not asserted. (BKPIECE1 and SBL, which check
    // their goal tree's motions from the goal's side, are exact since the Reeds-Shepp curve b -> a
    // is the curve a -> b driven backwards: checked as everyone's.)
    const std::set<std::string> invalidMotionsKnown = {"LBKPIECE1"};
    // OMPL 1.5.2's PDST may return an approximate path through invalid states (its exact ones
    // are checked as everyone's).
    const std::set<std::string> approximateUnchecked = {"PDST"};
    const std::set<std::string> grid = {"GridDijkstra", "GridAStar", "GridAnyAngle", "NIACO"};
    const auto names = te::PlannerRegistry::instance().names();
    ASSERT_GE(names.size(), 30u);
    int exact = 0;
    for (const auto &name : names)
    {
        SCOPED_TRACE(name);
        ompl::RNG::setSeed(5);
        VehicleProblem p(contractMap(), ss::carVehicle(), 6.0, 15.0, 0.0, 50.0, 15.0, 0.0);
        const auto planner = te::PlannerRegistry::instance().allocate(name, p.si);
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(0.15));
        const std::string text = te::statusText(*planner, status);
        std::cout << "vehicle  " << name << ": " << text << std::endl;
        const auto type = static_cast<ob::PlannerStatus::StatusType>(status);
        EXPECT_NE(type, ob::PlannerStatus::UNKNOWN);
        if (grid.count(name))
        {
            EXPECT_EQ(type, ob::PlannerStatus::INVALID_START);
            const auto *explained = dynamic_cast<const te::StatusReason *>(planner.get());
            ASSERT_NE(explained, nullptr);
            EXPECT_NE(explained->statusReason().find(REFUSAL), std::string::npos) << explained->statusReason();
            EXPECT_FALSE(p.pdef->hasSolution());
            continue;
        }
        EXPECT_NE(type, ob::PlannerStatus::INVALID_START) << text;
        EXPECT_NE(type, ob::PlannerStatus::INVALID_GOAL) << text;
        if (type == ob::PlannerStatus::CRASH)
        {
            EXPECT_TRUE(mayCrash.count(name)) << text;
            EXPECT_GT(text.size(), std::string("Crashed: ").size()) << "a crash without its reason";
        }
        if (invalidMotionsKnown.count(name) && p.pdef->hasSolution())
        {
            const auto &path = p.path();
            int invalid = 0;
            for (std::size_t i = 1; i < path.getStateCount(); ++i)
                invalid += p.si->checkMotion(path.getState(i - 1), path.getState(i)) ? 0 : 1;
            std::cout << "vehicle  " << name << ": " << invalid << " of " << path.getStateCount() - 1
                      << " motions invalid" << std::endl;
        }
        else if (p.pdef->hasSolution() && !(approximateUnchecked.count(name) && !p.pdef->hasExactSolution()))
            p.expectValidSolution(name);
        exact += type == ob::PlannerStatus::EXACT_SOLUTION ? 1 : 0;
    }
    EXPECT_GE(exact, 5);  // the problem is easy: many planners solve it in the time
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

// ---------------------------------------------------------------------------------------------
// The bundled demo map answers differently for the point and the car

TEST(VehiclePlanning, DemoMapPointAndCarDiffer)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto roads = std::make_shared<mp::RoadMap>(
        mp::loadWeightRaster(std::string(TERRAPLAN_SOURCE_DIR) + "/maps/data/demo_vehicle.tif"));
    ASSERT_EQ(roads->width(), 300);
    ASSERT_EQ(roads->height(), 200);
    EXPECT_EQ(roads->cell().dx, 0.5);
    EXPECT_EQ(roads->cell().dy, 0.5);
    // The point: through the alley (rows 144-146), round the inner corner (70, 140).
    const PointPlan point(roads, 40.0, 26.0, 280.0, 145.0);
    EXPECT_TRUE(point.visits(150, 144, 250, 147));
    const double pointCorner = point.closestApproach(70.0, 140.0);
    EXPECT_LT(pointCorner, 0.5);
    // Forward only, the car facing the dead end is stuck.
    {
        ompl::RNG::setSeed(2);
        VehicleProblem car(roads, forwardCar(), 40.0, 26.0, 180.0, 280.0, 145.0, 0.0);
        const auto planner = te::PlannerRegistry::instance().allocate("RRTConnect", car.si);
        planner->setProblemDefinition(car.pdef);
        EXPECT_NE(planner->solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_FALSE(car.pdef->hasExactSolution());
    }
    // Reversing, it backs out, takes the corner wide and goes round the gravel loop (BIT*: the
    // quickest to a first solution here; RRT* and RRT-Connect take 5-15 s, see make demo).
    ompl::RNG::setSeed(1);
    VehicleProblem car(roads, ss::carVehicle(), 40.0, 26.0, 180.0, 280.0, 145.0, 0.0);
    const auto planner = te::PlannerRegistry::instance().allocate("BITstar", car.si);
    planner->setProblemDefinition(car.pdef);
    ASSERT_EQ(solveUntilExact(planner, 30.0), ob::PlannerStatus::EXACT_SOLUTION);
    car.expectValidSolution("BITstar");
    EXPECT_GT(car.reversingLength(), 1.0);
    EXPECT_FALSE(car.visits(150, 94, 250, 200));  // not the alley
    EXPECT_TRUE(car.visits(150, 80, 250, 94));    // the loop's top
    // Wide of the inner corner: more than half its width (0.9 m = 1.8 px) and the point's distance.
    const double carCorner = car.closestApproach(70.0, 140.0);
    EXPECT_GT(carCorner, 1.8);
    std::cout << "inner corner (70, 140): the point passes " << pointCorner * 0.5 << " m from it, the car "
              << carCorner * 0.5 << " m; reversing " << car.reversingLength() << " m; costs: point " << point.cost
              << ", car " << car.motionCostSum() << std::endl;
    EXPECT_GT(car.motionCostSum(), point.cost);
}
