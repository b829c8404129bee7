// LatticeSE2 (issue 16): its cost equals the brute-force optimum over the same lattice (Bellman-Ford
// over every lattice state with the objective's motionCost and the FCL oracle's checkMotion, not
// the planner's tables) on random tiny maps; every path valid under the oracle and costed as
// PathGeometric::cost; off-lattice start and goal; weighted A*; refusals; life cycle.
#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/VehicleRoadObjective.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/LatticeSE2.h>
#include <terraplan/ompl_ext/PlannerFigures.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include <terraplan/state_spaces/MotionPrimitives.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include <terraplan/state_spaces/VehicleModel.h>
#include <terraplan/state_spaces/VehicleSpaceInformation.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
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
    constexpr double INF = std::numeric_limits<double>::infinity();

    /** A small vehicle for tiny maps: 0.6 x 0.4 m, turning radius 1 m, reverse at factor 2. */
    ss::VehicleModel smallVehicle(bool reverse)
    {
        ss::VehicleModel v;
        v.name = "small";
        v.length = 0.6;
        v.width = 0.4;
        v.footprint = ss::rectangleFootprint(v.length, v.width, 0.15);
        v.turningRadius = 1.0;
        v.reverse = reverse;
        v.reverseFactor = 2.0;
        return v;
    }

    /** A random w x h map of \e cell: weights 1-4, about \e blocked of the cells blocked. */
    mp::RoadMapPtr randomMap(std::mt19937 &rng, int w, int h, mp::CellSize cell, double blocked)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<float> weights(static_cast<std::size_t>(w) * h);
        for (float &x : weights)
            x = u(rng) < blocked ? mp::BLOCKED : static_cast<float>(1 + static_cast<int>(u(rng) * 4));
        return std::make_shared<mp::RoadMap>(w, h, std::move(weights), cell, "random");
    }

    /** A vehicle problem over \e roads from \e start to \e goal (pixels, yaw [rad]). */
    struct Problem
    {
        mp::RoadMapPtr roads;
        ob::SpaceInformationPtr si;
        ob::OptimizationObjectivePtr opt;
        ob::ProblemDefinitionPtr pdef;
        Problem(mp::RoadMapPtr map, const ss::VehicleModel &v, double sx, double sy, double syaw, double gx, double gy,
                double gyaw)
            : roads(std::move(map)), si(ss::makeVehicleSpaceInformation(roads, v))
        {
            opt = to::makeVehicleRoadObjective(si, roads);
            pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::State *s = si->allocState(), *g = si->allocState();
            ss::VehicleSpace::setPose(s, sx, sy, syaw);
            ss::VehicleSpace::setPose(g, gx, gy, gyaw);
            pdef->setStartAndGoalStates(s, g);
            pdef->setOptimizationObjective(opt);
            si->freeState(s);
            si->freeState(g);
        }
        const ss::VehicleSpace &space() const { return *ss::vehicleSpaceOf(si->getStateSpace().get()); }
        og::PathGeometric &path() const { return *pdef->getSolutionPath()->as<og::PathGeometric>(); }

        /** The solution is valid under the oracle, starts at the start, ends at the goal, and
            its stored cost equals PathGeometric::cost to 1e-9 relative; returns that cost. */
        double checkedSolution() const
        {
            EXPECT_TRUE(pdef->hasExactSolution());
            if (!pdef->hasExactSolution())
                return NAN;
            const auto &p = path();
            EXPECT_GE(p.getStateCount(), 2u);
            for (std::size_t i = 0; i < p.getStateCount(); ++i)
                EXPECT_TRUE(si->isValid(p.getState(i))) << "state " << i;
            for (std::size_t i = 1; i < p.getStateCount(); ++i)
                EXPECT_TRUE(si->checkMotion(p.getState(i - 1), p.getState(i))) << "motion " << i;
            EXPECT_TRUE(p.check());
            EXPECT_EQ(si->distance(p.getState(0), pdef->getStartState(0)), 0.0);
            const auto *goal = pdef->getGoal()->as<ob::GoalState>();
            EXPECT_EQ(si->distance(p.getState(p.getStateCount() - 1), goal->getState()), 0.0);
            const double cost = p.cost(opt).value();
            const auto sol = pdef->getSolutions().front();
            EXPECT_TRUE(sol.optimized_);
            EXPECT_NEAR(sol.cost_.value(), cost, 1e-9 * cost);
            return cost;
        }
    };

    /** The optimum over the lattice plus the shots to the goal, by Bellman-Ford over every lattice
        state: edges are the primitives (validated with checkMotion, costed with the objective's
        motionCost) and the curves to the goal from every state whose cell centre lies within
        \e radius [m] of it. Start and goal are lattice states. */
    double bruteForce(const Problem &p, const ss::MotionPrimitives &prims, double radius)
    {
        const auto &space = p.space();
        const int w = space.width(), h = space.height();
        const unsigned K = prims.headings();
        const std::size_t n = static_cast<std::size_t>(w) * h * K;
        const auto cellSize = space.frame().cell;
        std::vector<ob::State *> states(n, nullptr);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (unsigned k = 0; k < K; ++k)
                {
                    ob::State *s = p.si->allocState();
                    ss::VehicleSpace::setPose(s, x + 0.5, y + 0.5, prims.headingYaw(k));
                    states[(static_cast<std::size_t>(y) * w + x) * K + k] = s;
                }
        struct Edge
        {
            std::size_t a, b;
            double c;
        };
        std::vector<Edge> edges;
        const ob::State *start = p.pdef->getStartState(0);
        const ob::State *goal = p.pdef->getGoal()->as<ob::GoalState>()->getState();
        const std::size_t goalNode = n;
        std::size_t startIndex = n;
        const double gx = goal->as<ob::SE2StateSpace::StateType>()->getX();
        const double gy = goal->as<ob::SE2StateSpace::StateType>()->getY();
        for (std::size_t i = 0; i < n; ++i)
        {
            if (p.si->distance(states[i], start) < 1e-12)
                startIndex = i;
            if (!p.si->isValid(states[i]))
                continue;
            const std::size_t c = i / K;
            const int x = static_cast<int>(c % w), y = static_cast<int>(c / w);
            for (const auto &prim : prims.from(static_cast<unsigned>(i % K)))
            {
                const int ex = x + prim.end.dx, ey = y + prim.end.dy;
                if (ex < 0 || ey < 0 || ex >= w || ey >= h)
                    continue;
                const std::size_t j = (static_cast<std::size_t>(ey) * w + ex) * K + prim.toHeading;
                if (!p.si->isValid(states[j]) || !p.si->checkMotion(states[i], states[j]))
                    continue;
                const double cost = p.opt->motionCost(states[i], states[j]).value();
                if (std::isfinite(cost))
                    edges.push_back({i, j, cost});
            }
            if (std::hypot((x + 0.5 - gx) * cellSize.dx, (y + 0.5 - gy) * cellSize.dy) <= radius &&
                p.si->checkMotion(states[i], goal))
            {
                const double cost = p.opt->motionCost(states[i], goal).value();
                if (std::isfinite(cost))
                    edges.push_back({i, goalNode, cost});
            }
        }
        std::size_t goalLattice = n;
        for (std::size_t i = 0; i < n; ++i)
            if (p.si->distance(states[i], goal) < 1e-12)
                goalLattice = i;
        for (ob::State *s : states)
            p.si->freeState(s);
        EXPECT_LT(startIndex, n) << "the start is a lattice state";
        std::vector<double> g(n + 1, INF);
        g[startIndex] = 0.0;
        for (std::size_t round = 0; round <= n; ++round)
        {
            bool changed = false;
            for (const Edge &e : edges)
                if (g[e.a] + e.c < g[e.b])
                {
                    g[e.b] = g[e.a] + e.c;
                    changed = true;
                }
            if (!changed)
                break;
        }
        return std::min(g[goalNode], goalLattice < n ? g[goalLattice] : INF);
    }

    /** A random valid lattice state of \e p's space (x, y, heading index). */
    bool randomLatticeState(std::mt19937 &rng, const Problem &p, const ss::MotionPrimitives &prims, double &x,
                            double &y, double &yaw)
    {
        ob::State *s = p.si->allocState();
        bool found = false;
        for (int attempt = 0; attempt < 200 && !found; ++attempt)
        {
            x = static_cast<int>(rng() % static_cast<unsigned>(p.space().width())) + 0.5;
            y = static_cast<int>(rng() % static_cast<unsigned>(p.space().height())) + 0.5;
            yaw = prims.headingYaw(static_cast<unsigned>(rng() % prims.headings()));
            ss::VehicleSpace::setPose(s, x, y, yaw);
            found = p.si->isValid(s);
        }
        p.si->freeState(s);
        return found;
    }
}  // namespace

// ---------------------------------------------------------------------------------------------
// Brute force

TEST(LatticeSE2, EqualsBruteForceOnRandomTinyMaps)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    int solved = 0, unreachable = 0, equalFast = 0;
    for (const mp::CellSize cell : {mp::CellSize{0.5, 0.5}, mp::CellSize{0.5, 0.7}})
        for (const unsigned K : {8u, 16u})
            for (const bool reverse : {true, false})
                for (unsigned seed = 1; seed <= 5; ++seed)
                {
                    SCOPED_TRACE("cell " + std::to_string(cell.dx) + " x " + std::to_string(cell.dy) + ", K " +
                                 std::to_string(K) + (reverse ? ", reverse" : ", forward") + ", seed " +
                                 std::to_string(seed));
                    std::mt19937 rng(seed * 977 + K);
                    const auto roads = randomMap(rng, 12, 10, cell, 0.05);
                    // Start and goal: random valid lattice states (found on a scratch problem).
                    const Problem scratch(roads, smallVehicle(reverse), 0.5, 0.5, 0.0, 0.5, 0.5, 0.0);
                    ss::PrimitiveOptions o;
                    o.headings = K;
                    const ss::MotionPrimitives prims = ss::makeMotionPrimitives(scratch.space(), o);
                    double sx, sy, syaw, gx, gy, gyaw;
                    if (!randomLatticeState(rng, scratch, prims, sx, sy, syaw) ||
                        !randomLatticeState(rng, scratch, prims, gx, gy, gyaw))
                        continue;
                    const Problem p(roads, smallVehicle(reverse), sx, sy, syaw, gx, gy, gyaw);
                    const double radius = 1.2;  // [m]
                    const double best = bruteForce(p, prims, radius);
                    te::LatticeSE2 planner(p.si);
                    planner.setHeadings(K);
                    planner.setShotRadius(radius);
                    planner.setExactValidity(true);  // grazing primitives asked to the oracle
                    planner.setCurveHeuristic(seed % 2 == 0);
                    planner.setProblemDefinition(p.pdef);
                    planner.setup();
                    ASSERT_TRUE(planner.isSetup());
                    const ob::PlannerStatus status = planner.solve(20.0);
                    if (!std::isfinite(best))
                    {
                        EXPECT_EQ(status, ob::PlannerStatus::ABORT);
                        EXPECT_EQ(planner.statusReason(), "goal unreachable");
                        ++unreachable;
                        continue;
                    }
                    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "brute force: " << best;
                    const double cost = p.checkedSolution();
                    EXPECT_NEAR(cost, best, 1e-9 * best) << "oracle checks " << planner.oracleChecks();
                    EXPECT_NEAR(planner.bestCost(), best, 1e-9 * best);
                    ++solved;
                    // Table look-ups only (the default): the swept cells are a superset, so never
                    // cheaper than the oracle's optimum; valid and exactly costed all the same.
                    p.pdef->clearSolutionPaths();
                    te::LatticeSE2 fast(p.si);
                    fast.setHeadings(K);
                    fast.setShotRadius(radius);
                    fast.setProblemDefinition(p.pdef);
                    const ob::PlannerStatus fastStatus = fast.solve(20.0);
                    EXPECT_EQ(fast.oracleChecks(), 0u);
                    if (fastStatus == ob::PlannerStatus::EXACT_SOLUTION)
                    {
                        const double fastCost = p.checkedSolution();
                        EXPECT_GE(fastCost, best - 1e-9 * best);
                        equalFast += std::abs(fastCost - best) <= 1e-9 * best ? 1 : 0;
                    }
                    else
                        EXPECT_EQ(fast.statusReason(), "goal unreachable");
                }
    std::cout << "brute force: " << solved << " solved (" << equalFast << " also by table look-ups alone), "
              << unreachable << " unreachable" << std::endl;
    EXPECT_GE(solved, 20);  // the comparison is mostly about found paths
}

// ---------------------------------------------------------------------------------------------
// Off the lattice, weighted A*, the time limit

namespace
{
    /** 20 x 10 m of 0.5 m cells, weight 1, a dear band (weight 4) across the middle with a gap. */
    mp::RoadMapPtr bandMap()
    {
        std::vector<float> w(40 * 20, 1.f);
        for (int y = 8; y < 12; ++y)
            for (int x = 0; x < 40; ++x)
                w[static_cast<std::size_t>(y) * 40 + x] = (x >= 30 && x < 36) ? 1.f : 4.f;
        return std::make_shared<mp::RoadMap>(40, 20, std::move(w), mp::CellSize{0.5, 0.5}, "band");
    }
}  // namespace

TEST(LatticeSE2, OffLatticeStartAndGoalAreJoinedByShots)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const Problem p(bandMap(), smallVehicle(true), 3.2, 3.1, 0.3, 16.8, 16.9, -1.0);
    te::LatticeSE2 planner(p.si);
    planner.setProblemDefinition(p.pdef);
    ASSERT_EQ(planner.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    const double cost = p.checkedSolution();
    EXPECT_NEAR(planner.bestCost(), cost, 1e-9 * cost);
    EXPECT_GE(p.path().getStateCount(), 4u);  // start, lattice states, goal
    EXPECT_GT(planner.expansions(), 0u);
    EXPECT_GT(planner.shots(), 0u);
    // Never below the admissible bound w_min x the shortest curve.
    EXPECT_GE(cost, p.space().curveLengthBetween(p.pdef->getStartState(0),
                                                 p.pdef->getGoal()->as<ob::GoalState>()->getState()));
    // The figures plan and bench print.
    const te::PlannerFigures f = te::plannerFigures(planner, 0, 0);
    EXPECT_TRUE(f.memoryReported);
    EXPECT_GE(f.memoryBytes, 40u * 20u * 16u * te::LatticeSE2::bytesPerState());
    ASSERT_TRUE(f.expansions.has_value());
    EXPECT_EQ(*f.expansions, planner.expansions());
    ASSERT_TRUE(f.bestCost.has_value());
    EXPECT_NEAR(*f.bestCost, cost, 1e-9 * cost);
}

TEST(LatticeSE2, WeightedHeuristicStaysWithinItsFactor)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    double optimal = NAN;
    std::uint64_t optimalExpansions = 0;
    for (const double w : {1.0, 2.0})
    {
        SCOPED_TRACE(w);
        const Problem p(bandMap(), smallVehicle(true), 3.5, 3.5, 0.0, 16.5, 16.5, 0.0);
        te::LatticeSE2 planner(p.si);
        ASSERT_TRUE(planner.params().setParam("heuristic_weight", std::to_string(w)));
        planner.setProblemDefinition(p.pdef);
        ASSERT_EQ(planner.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
        const double cost = p.checkedSolution();
        if (w == 1.0)
        {
            optimal = cost;
            optimalExpansions = planner.expansions();
            continue;
        }
        EXPECT_GE(cost, optimal - 1e-9 * optimal);
        EXPECT_LE(cost, w * optimal + 1e-9 * optimal);
        EXPECT_LE(planner.expansions(), optimalExpansions);
    }
}

TEST(LatticeSE2, TerminationConditionStopsTheSearch)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const Problem p(bandMap(), smallVehicle(true), 3.5, 3.5, 0.0, 16.5, 16.5, 0.0);
    te::LatticeSE2 planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setCheckInterval(1);
    int calls = 0;
    const ob::PlannerTerminationCondition after([&calls] { return ++calls > 3; });
    EXPECT_EQ(planner.solve(after), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(p.pdef->hasSolution());
    EXPECT_LE(planner.expansions(), 4u);
    // Then it solves.
    EXPECT_EQ(planner.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    p.checkedSolution();
}

// ---------------------------------------------------------------------------------------------
// Life cycle, parameters, refusals

TEST(LatticeSE2, SolveTwiceAddsTheSolutionOnceAndPlannerDataHasTheTree)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const Problem p(bandMap(), smallVehicle(true), 3.5, 3.5, 0.0, 16.5, 16.5, 0.0);
    const auto planner = te::PlannerRegistry::instance().allocate("LatticeSE2", p.si);
    planner->setProblemDefinition(p.pdef);
    ASSERT_EQ(planner->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    const double first = p.checkedSolution();
    ASSERT_EQ(planner->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p.pdef->getSolutionCount(), 1u);
    EXPECT_NEAR(p.checkedSolution(), first, 1e-12 * first);
    ASSERT_TRUE(planner->params().setParam("planner_data_tree", "1"));
    ob::PlannerData data(p.si);
    planner->getPlannerData(data);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
    const auto &lattice = te::unguarded(*planner);
    const auto *inner = dynamic_cast<const te::LatticeSE2 *>(&lattice);
    ASSERT_NE(inner, nullptr);
    EXPECT_GE(data.numVertices(), inner->expansions());
    EXPECT_GE(data.numEdges(), inner->expansions() - 1);
    EXPECT_EQ(data.properties["expansions INTEGER"], std::to_string(inner->expansions()));
    // Asked again: the same tree, and the first one's states stay valid (the planner keeps them).
    ob::PlannerData again(p.si);
    planner->getPlannerData(again);
    EXPECT_EQ(again.numVertices(), data.numVertices());
    EXPECT_EQ(again.numEdges(), data.numEdges());
    for (unsigned i = 0; i < data.numVertices(); ++i)
        EXPECT_TRUE(p.si->satisfiesBounds(data.getVertex(i).getState())) << i;
    // clear(): solves again from scratch, the same cost.
    planner->clear();
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(p.checkedSolution(), first, 1e-12 * first);
}

TEST(LatticeSE2, ParametersAreChecked)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const Problem p(bandMap(), smallVehicle(true), 3.5, 3.5, 0.0, 16.5, 16.5, 0.0);
    te::LatticeSE2 planner(p.si);
    EXPECT_FALSE(planner.params().setParam("heuristic_weight", "0.5"));
    EXPECT_FALSE(planner.params().setParam("headings", "2"));
    EXPECT_FALSE(planner.params().setParam("shot_radius", "-1"));
    EXPECT_FALSE(planner.params().setParam("check_interval", "0"));
    EXPECT_EQ(planner.getHeadings(), 16u);
    EXPECT_EQ(planner.shotRadiusUsed(), 2.0);  // 2 turning radii
    // 72 headings work.
    ASSERT_TRUE(planner.params().setParam("headings", "72"));
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    ASSERT_TRUE(planner.isSetup());
    EXPECT_GT(planner.primitiveCount(), 72u);
    ASSERT_EQ(planner.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    p.checkedSolution();
    // A primitives file that does not exist is refused when the parameter is set, naming it.
    te::LatticeSE2 other(p.si);
    EXPECT_FALSE(other.params().setParam("primitives_file", "/nonexistent/prims.txt"));
    try
    {
        other.setPrimitivesFile("/nonexistent/prims.txt");
        ADD_FAILURE() << "a missing primitives file was accepted";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/prims.txt"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(other.getPrimitivesFile().empty());
    // A good file is accepted; gone by setup(): setup fails with one message, solve aborts.
    const std::string file = ::testing::TempDir() + "lattice_se2_prims.txt";
    ss::PrimitiveOptions o;
    o.headings = 16;
    ss::writeMotionPrimitivesFile(file, ss::makeMotionPrimitives(p.space(), o));
    ASSERT_TRUE(other.params().setParam("primitives_file", file));
    std::remove(file.c_str());
    other.setProblemDefinition(p.pdef);
    EXPECT_EQ(other.solve(1.0), ob::PlannerStatus::ABORT);
    EXPECT_NE(other.statusReason().find("primitives"), std::string::npos) << other.statusReason();
    // heuristic_weight: 1 to 1e6 (a larger one would overflow the keys).
    EXPECT_FALSE(other.params().setParam("heuristic_weight", "1e308"));
    EXPECT_TRUE(other.params().setParam("heuristic_weight", "1e6"));
}

TEST(LatticeSE2, RefusesThePointAndOtherObjectivesClearly)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    // The point's 2D space: INVALID_START, the reason names the planner and the space.
    const auto roads = bandMap();
    const auto si2 = ss::makeRoadSpaceInformation(roads);
    auto pdef2 = std::make_shared<ob::ProblemDefinition>(si2);
    ob::ScopedState<> a(si2), b(si2);
    a[0] = 1.5;
    a[1] = 1.5;
    b[0] = 30.5;
    b[1] = 15.5;
    pdef2->setStartAndGoalStates(a, b);
    te::LatticeSE2 point(si2);
    point.setProblemDefinition(pdef2);
    point.setup();
    EXPECT_FALSE(point.isSetup());
    EXPECT_EQ(point.solve(1.0), ob::PlannerStatus::INVALID_START);
    EXPECT_EQ(point.statusReason().find("LatticeSE2 plans for a vehicle"), 0u) << point.statusReason();
    // A vehicle problem with another objective: ABORT, and the reason names the road objective.
    const Problem p(roads, smallVehicle(true), 3.5, 3.5, 0.0, 16.5, 16.5, 0.0);
    p.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(p.si));
    te::LatticeSE2 planner(p.si);
    planner.setProblemDefinition(p.pdef);
    EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::ABORT);
    EXPECT_NE(planner.statusReason().find("VehicleRoadObjective"), std::string::npos) << planner.statusReason();
    EXPECT_FALSE(p.pdef->hasSolution());
}

TEST(LatticeSE2, UnreachableGoalIsReportedNotSearchedForever)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    // A wall across the map: no path.
    std::vector<float> w(40 * 20, 1.f);
    for (int y = 0; y < 20; ++y)
        w[static_cast<std::size_t>(y) * 40 + 20] = mp::BLOCKED;
    const auto roads = std::make_shared<mp::RoadMap>(40, 20, std::move(w), mp::CellSize{0.5, 0.5}, "wall");
    const Problem p(roads, smallVehicle(true), 3.5, 3.5, 0.0, 30.5, 6.5, 0.0);
    te::LatticeSE2 planner(p.si);
    planner.setProblemDefinition(p.pdef);
    EXPECT_EQ(planner.solve(20.0), ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner.statusReason(), "goal unreachable");
    EXPECT_FALSE(p.pdef->hasSolution());
}
