// Weighted-slope planning on analytic terrains with closed-form answers, and against brute force.
// The objective, state space and motion validator have their own tests (tests/objectives,
// tests/state_spaces); these are the planning-level ones.
#include <terraplan/maps/MapError.h>
#include <terraplan/objectives/WeightedSlopeObjective.h>
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/state_spaces/RasterProblem.h>
#include "tests/support/BruteForce.h"
#include "tests/support/TestRasters.h"
#include "tests/support/TestTerrain.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace ob = ompl::base;
namespace mp = terraplan::maps;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;

namespace
{
    using terraplan::test::demOf;
    using terraplan::test::openRoads;
    using terraplan::test::Terrain;

    /** GridAStar or GridDijkstra on \e si. */
    ob::PlannerPtr gridPlanner(const ob::SpaceInformationPtr &si, bool astar)
    {
        if (astar)
            return std::make_shared<te::GridAStar>(si);
        return std::make_shared<te::GridDijkstra>(si);
    }

    /** Solve with a grid planner; returns the solution cost (inf if none). */
    double plan(const Terrain &t, bool astar, double sx, double sy, double gx, double gy,
                ompl::geometric::PathGeometric *pathOut = nullptr)
    {
        const auto pdef = terraplan::state_spaces::makeRasterProblem(t.si, sx, sy, gx, gy, t.opt);
        const ob::PlannerPtr planner = gridPlanner(t.si, astar);
        planner->setProblemDefinition(pdef);
        if (planner->solve(10.0) != ob::PlannerStatus::EXACT_SOLUTION)
            return std::numeric_limits<double>::infinity();
        auto *path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        EXPECT_TRUE(path->check());
        if (pathOut)
            *pathOut = *path;
        return path->cost(t.opt).value();
    }

    /** Highest DEM point along the path, sampled every 0.1 cell along each segment. */
    double maxZAlong(const Terrain &t, const ompl::geometric::PathGeometric &path)
    {
        double top = -1e300;
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
        {
            const auto *a = path.getState(i - 1)->as<ob::RealVectorStateSpace::StateType>()->values;
            const auto *b = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            const int n = 1 + static_cast<int>(10 * std::hypot(b[0] - a[0], b[1] - a[1]));
            for (int k = 0; k <= n; ++k)
                top = std::max(top, t.dem->at(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n));
        }
        return top;
    }
    /** The goal region of every state at x >= gx. */
    class RightOf : public ob::GoalRegion
    {
    public:
        RightOf(const ob::SpaceInformationPtr &si, double gx) : ob::GoalRegion(si), gx_(gx) { setThreshold(0.25); }
        double distanceGoal(const ob::State *s) const override
        {
            return std::max(0.0, gx_ - s->as<ob::RealVectorStateSpace::StateType>()->values[0]);
        }

    private:
        double gx_;
    };
}  // namespace

TEST(TerrainPlanning, TiltedPlaneStraightLineUpAndDown)
{
    // The closed forms of tests/objectives/test_weighted_slope_objective.cpp, reached by planning.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const double a = 0.2, cell = 2.0;  // grade 0.2 along x, 2 m cells
    to::SlopeParams p;
    p.kUp = 3.0;
    p.kDown = 0.5;
    Terrain t(openRoads(12, 1, cell), demOf(12, 1, cell, [&](double x, double) { return a * x; }), p);
    const double run = 10 * cell;  // (0.5,0.5) -> (10.5,0.5)
    const double up = run * (1 + p.kUp * a) * std::sqrt(1 + a * a);
    const double down = run * (1 + p.kDown * a) * std::sqrt(1 + a * a);
    // The DEM holds float32 elevations: closed forms agree to float precision.
    const double tol = 1e-6 * up;
    for (bool astar : {false, true})
    {
        EXPECT_NEAR(plan(t, astar, 0.5, 0.5, 10.5, 0.5), up, tol);
        EXPECT_NEAR(plan(t, astar, 10.5, 0.5, 0.5, 0.5), down, tol);
    }
}

TEST(TerrainPlanning, RidgeSteeperThanMaxGradeIsGoneRound)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    // A ridge 6 m high across column 10, except a low pass at rows 0-1; 1 m cells.
    const int w = 21, h = 12;
    auto dem = demOf(w, h, 1.0, [](double x, double y) { return (x > 10 && x < 11 && y > 2) ? 6.0 : 0.0; });
    to::SlopeParams p;
    p.kUp = 1.0;
    p.maxGrade = 1.0;  // 6 m in one cell is grade 6
    Terrain t(openRoads(w, h, 1.0), dem, p);
    ompl::geometric::PathGeometric path(t.si);
    const double cost = plan(t, false, 0.5, 8.5, 20.5, 8.5, &path);
    ASSERT_TRUE(std::isfinite(cost));
    // Never up on the ridge (6 m): only a corner of it is brushed (bilinear z 1.5 there), and
    // the crossing of column 10 is through the pass (rows 0-2).
    EXPECT_LT(maxZAlong(t, path), 2.0);
    bool throughPass = false;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const auto *v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
        throughPass = throughPass || (v[0] >= 10.0 && v[0] < 11.0 && v[1] < 3.0);
    }
    EXPECT_TRUE(throughPass);
    EXPECT_GT(cost, 20.0 + 1.0);  // longer than the straight 20 m
}

TEST(TerrainPlanning, HillBypassedWithLargeKUpCrossedWithZero)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const int n = 41;
    const double peak = 8.0;
    auto dem = demOf(n, n, 1.0,
                     [&](double x, double y)
                     {
                         const double dx = x - 20.5, dy = y - 20.5;
                         return peak * std::exp(-(dx * dx + dy * dy) / (2 * 5.0 * 5.0));
                     });
    to::SlopeParams steep;
    steep.kUp = 50.0;
    steep.kDown = 50.0;
    Terrain t(openRoads(n, n, 1.0), dem, steep);
    ompl::geometric::PathGeometric p1(t.si);
    ASSERT_TRUE(std::isfinite(plan(t, true, 0.5, 20.5, 40.5, 20.5, &p1)));
    EXPECT_LT(maxZAlong(t, p1), 0.3 * peak);
    to::SlopeParams flat;
    flat.kUp = 0.0;
    flat.kDown = 0.0;
    Terrain u(openRoads(n, n, 1.0), dem, flat);
    ompl::geometric::PathGeometric p2(u.si);
    ASSERT_TRUE(std::isfinite(plan(u, true, 0.5, 20.5, 40.5, 20.5, &p2)));
    EXPECT_GT(maxZAlong(u, p2), 0.9 * peak);
}

TEST(TerrainPlanning, AsymmetricCostsAndDirectedPlanners)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    // A slope with two ways between A (low) and B (high): a steep direct road and a gentle long
    // one. With k_up >> k_down the best way up is the gentle one, down the direct one.
    to::SlopeParams p;
    p.kUp = 8.0;
    p.kDown = 0.0;
    auto dem = demOf(15, 15, 1.0, [](double x, double y) { return 0.3 * x + 0.05 * y * y; });
    Terrain t(openRoads(15, 15, 1.0), dem, p);
    const double up = plan(t, false, 0.5, 7.5, 14.5, 7.5);
    const double down = plan(t, false, 14.5, 7.5, 0.5, 7.5);
    EXPECT_GT(up, down * 1.5);
    EXPECT_NEAR(up, terraplan::test::bellmanFordSlope(*t.roads, *t.dem, p, 0, 7, 14, 7), 1e-9 * up);
    EXPECT_NEAR(down, terraplan::test::bellmanFordSlope(*t.roads, *t.dem, p, 14, 7, 0, 7), 1e-9 * down);
}

TEST(TerrainPlanning, RandomDemsAgainstBruteForce)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int solved = 0, failed = 0;
    for (int trial = 0; trial < 150; ++trial)
    {
        const int w = std::uniform_int_distribution<int>(2, 11)(rng);
        const int h = std::uniform_int_distribution<int>(2, 11)(rng);
        auto roads = terraplan::test::randomMap(rng, w, h, 0.2, trial % 2 == 0);
        std::vector<float> z(std::size_t(w) * h);
        for (auto &v : z)
            v = u(rng) < 0.05 ? NAN : static_cast<float>(3.0 * u(rng));
        z[0] = 1.f;
        auto dem = std::make_shared<mp::ElevationMap>(w, h, z, 1.5, "random");
        to::SlopeParams p;
        p.kUp = 4.0 * u(rng);
        p.kDown = 2.0 * u(rng);
        p.maxGrade = trial % 3 == 0 ? std::numeric_limits<double>::infinity() : 0.5 + u(rng);
        std::unique_ptr<Terrain> t;
        try
        {
            t = std::make_unique<Terrain>(roads, dem, p);
        }
        catch (const mp::MapError &)
        {
            continue;  // no road cell with data
        }
        std::vector<std::pair<int, int>> free;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (t->roads->isFree(x, y))
                    free.emplace_back(x, y);
        const auto s = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        const auto g = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        const double expected =
            terraplan::test::bellmanFordSlope(*t->roads, *t->dem, p, s.first, s.second, g.first, g.second);
        const double dijkstra = plan(*t, false, s.first + 0.5, s.second + 0.5, g.first + 0.5, g.second + 0.5);
        const double astar = plan(*t, true, s.first + 0.5, s.second + 0.5, g.first + 0.5, g.second + 0.5);
        if (std::isinf(expected))
        {
            EXPECT_TRUE(std::isinf(dijkstra)) << "trial " << trial;
            EXPECT_TRUE(std::isinf(astar)) << "trial " << trial;
            ++failed;
            continue;
        }
        EXPECT_NEAR(dijkstra, expected, 1e-9 * std::max(1.0, expected)) << "trial " << trial;
        EXPECT_NEAR(astar, dijkstra, 1e-9 * std::max(1.0, expected)) << "trial " << trial;
        ++solved;
    }
    EXPECT_GT(solved, 80);
    EXPECT_GT(failed, 3);
}

TEST(TerrainPlanning, GoalRegionOnRandomDemsAgainstBruteForce)
{
    // A goal region, every cell centre at x >= gx (a strip along the right edge), on gently
    // rough terrain with road weights 1 - 1.3: the edge costs are all distinct, so the planners
    // search on buckets, and the strip's near cells often cost nearly the same (within one
    // bucket). The planners must return the cheapest goal cell, not the first out of its bucket.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int w = 24, h = 18;
    const double gx = w - 4.5;  // the strip's four columns of cell centres
    int solved = 0;
    for (int trial = 0; trial < 30; ++trial)
    {
        std::vector<float> z(std::size_t(w) * h), weight(std::size_t(w) * h);
        for (auto &v : z)
            v = static_cast<float>(0.02 * u(rng));
        for (auto &v : weight)
            v = static_cast<float>(1.0 + 0.3 * u(rng));
        to::SlopeParams p;
        p.kUp = 2.0;
        p.kDown = 0.5;
        const Terrain t(std::make_shared<mp::RoadMap>(w, h, weight, 1.0, "roads"),
                        std::make_shared<mp::ElevationMap>(w, h, z, 1.0, "random"), p);
        const int sx = std::uniform_int_distribution<int>(0, 4)(rng);
        const int sy = std::uniform_int_distribution<int>(0, h - 1)(rng);
        double expected = std::numeric_limits<double>::infinity();
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (t.roads->isFree(x, y) && x + 0.5 >= gx)
                    expected = std::min(expected, terraplan::test::bellmanFordSlope(*t.roads, *t.dem, p, sx, sy, x, y));
        if (std::isinf(expected))
            continue;
        for (bool astar : {false, true})
        {
            const auto pdef = terraplan::state_spaces::makeRasterProblem(t.si, sx + 0.5, sy + 0.5, gx, h / 2.0, t.opt);
            pdef->setGoal(std::make_shared<RightOf>(t.si, gx));
            const ob::PlannerPtr planner = gridPlanner(t.si, astar);
            planner->setProblemDefinition(pdef);
            ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << "trial " << trial;
            EXPECT_NEAR(pdef->getSolutionPath()->cost(t.opt).value(), expected, 1e-9 * expected)
                << "trial " << trial << " A* " << astar;
        }
        ++solved;
    }
    EXPECT_GE(solved, 25);
}
