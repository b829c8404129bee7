// GridDijkstra and GridAStar against Bellman-Ford on hundreds of random small maps, both cost
// models and terrain, square and rectangular cells: equal costs, and A* equal to Dijkstra every time.
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include "tests/support/BruteForce.h"
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"
#include "tests/support/TestTerrain.h"

#include <terraplan/maps/MapError.h>
#include <terraplan/state_spaces/RasterProblem.h>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace mp = terraplan::maps;
namespace ob = ompl::base;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;

namespace
{
    /** Rectangular cells: taller, wider, and a geographic DEM's pixel near 21.5 deg S [m]. */
    const mp::CellSize RECTANGLES[] = {{1.0, 2.0}, {2.5, 0.4}, {0.59, 0.55}};

    /** Free cells of \e map. */
    std::vector<std::pair<int, int>> freeCells(const mp::RoadMap &map)
    {
        std::vector<std::pair<int, int>> free;
        for (int y = 0; y < map.height(); ++y)
            for (int x = 0; x < map.width(); ++x)
                if (map.isFree(x, y))
                    free.emplace_back(x, y);
        return free;
    }

    /** Solve \e pdef with GridDijkstra (0) or GridAStar (1); the cost (inf if unsolved). */
    double solve(const ob::SpaceInformationPtr &si, const ob::ProblemDefinitionPtr &pdef, int which,
                 const ob::OptimizationObjectivePtr &opt)
    {
        ob::PlannerPtr planner;
        if (which == 0)
            planner = std::make_shared<te::GridDijkstra>(si);
        else
            planner = std::make_shared<te::GridAStar>(si);
        planner->setProblemDefinition(pdef);
        if (planner->solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION)
            return std::numeric_limits<double>::infinity();
        EXPECT_TRUE(pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->check());
        return pdef->getSolutionPath()->cost(opt).value();
    }

    /** The planner's cost is the brute force's: both infinite, or equal to 1e-9. */
    ::testing::AssertionResult sameCost(double got, double expected)
    {
        if (std::isinf(expected) ? std::isinf(got) : std::abs(got - expected) <= 1e-9 * std::max(1.0, expected))
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "cost " << got << ", brute force " << expected;
    }

    /** The goal region of every state at x >= g (axis 0) or y >= g (axis 1) [pixels], with
        threshold 1/4. On cells dx x dy a state g - x pixels away along x is at least (g - x) dx
        metres away, at least (g - x) units of either space: a valid distanceGoal. */
    class Strip : public ob::GoalRegion
    {
    public:
        Strip(const ob::SpaceInformationPtr &si, int axis, double g) : ob::GoalRegion(si), axis_(axis), g_(g)
        {
            setThreshold(0.25);
        }
        double distanceGoal(const ob::State *s) const override
        {
            return std::max(0.0, g_ - s->as<ob::RealVectorStateSpace::StateType>()->values[axis_]);
        }

    private:
        int axis_;
        double g_;
    };
}  // namespace

TEST(GridVsBruteForce, RandomMapsBothModels)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(2024);
    int solved = 0, unreachable = 0;
    for (int trial = 0; trial < 400; ++trial)
    {
        const int w = std::uniform_int_distribution<int>(2, 14)(rng);
        const int h = std::uniform_int_distribution<int>(2, 14)(rng);
        const bool continuous = trial % 2 == 0;
        const auto map = terraplan::test::randomMap(rng, w, h, 0.3, continuous);
        // Free start and goal cells.
        const auto free = freeCells(*map);
        const auto s = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        const auto g = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        for (auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
        {
            const double expected = terraplan::test::bellmanFord(*map, model, s.first, s.second, g.first, g.second);
            double costs[2];
            for (int which = 0; which < 2; ++which)
            {
                terraplan::test::PlanningProblem p(map, model, s.first + 0.5, s.second + 0.5, g.first + 0.5,
                                                   g.second + 0.5);
                ompl::base::PlannerPtr planner;
                if (which == 0)
                    planner = std::make_shared<te::GridDijkstra>(p.si);
                else
                    planner = std::make_shared<te::GridAStar>(p.si);
                planner->setProblemDefinition(p.pdef);
                planner->setup();
                const auto status = planner->solve(5.0);
                costs[which] = p.solutionCost();
                if (std::isinf(expected))
                    EXPECT_EQ(status, ompl::base::PlannerStatus::ABORT) << "trial " << trial;
                else
                {
                    ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << "trial " << trial;
                    EXPECT_NEAR(costs[which], expected, 1e-9 * std::max(1.0, expected))
                        << planner->getName() << " trial " << trial << " model " << to::toString(model);
                    // The path is valid and its reported solution cost agrees.
                    const auto *path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
                    EXPECT_TRUE(path->check());
                }
            }
            if (!std::isinf(expected))
            {
                EXPECT_NEAR(costs[1], costs[0], 1e-9 * std::max(1.0, expected)) << "A* != Dijkstra, trial " << trial;
                ++solved;
            }
            else
                ++unreachable;
        }
    }
    // The random maps exercise both outcomes.
    EXPECT_GT(solved, 500);
    EXPECT_GT(unreachable, 10);
}

TEST(GridVsBruteForce, RectangularCellsBothModelsAndTerrain)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(1313);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int solved = 0, unreachable = 0, terrain = 0;
    for (int trial = 0; trial < 240; ++trial)
    {
        const mp::CellSize cell = RECTANGLES[trial % 3];
        const int w = std::uniform_int_distribution<int>(2, 13)(rng);
        const int h = std::uniform_int_distribution<int>(2, 13)(rng);
        const auto map = terraplan::test::randomMap(rng, w, h, 0.3, trial % 2 == 0, cell);
        const auto free = freeCells(*map);
        const auto s = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        const auto g = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        for (auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
        {
            const double expected = terraplan::test::bellmanFord(*map, model, s.first, s.second, g.first, g.second);
            double costs[2];
            for (int which = 0; which < 2; ++which)
            {
                terraplan::test::PlanningProblem p(map, model, s.first + 0.5, s.second + 0.5, g.first + 0.5,
                                                   g.second + 0.5);
                costs[which] = solve(p.si, p.pdef, which, p.opt);
                EXPECT_TRUE(sameCost(costs[which], expected))
                    << "trial " << trial << " planner " << which << " model " << to::toString(model);
            }
            if (std::isinf(expected))
            {
                EXPECT_TRUE(std::isinf(costs[1])) << trial;
                ++unreachable;
                continue;
            }
            EXPECT_NEAR(costs[1], costs[0], 1e-9 * std::max(1.0, expected)) << "A* != Dijkstra, trial " << trial;
            ++solved;
        }
        // The same roads over a random DEM with the weighted-slope cost.
        std::vector<float> z(std::size_t(w) * h);
        for (auto &v : z)
            v = u(rng) < 0.05 ? NAN : static_cast<float>(2.0 * u(rng));
        z[map->index(s.first, s.second)] = 1.f;
        const auto params =
            terraplan::test::slopeParams(3.0 * u(rng), 1.5 * u(rng), trial % 3 ? 0.6 + u(rng) : INFINITY);
        std::unique_ptr<terraplan::test::Terrain> t;
        try
        {
            t = std::make_unique<terraplan::test::Terrain>(map, std::make_shared<mp::ElevationMap>(w, h, z, cell),
                                                           params);
        }
        catch (const mp::MapError &)
        {
            continue;
        }
        if (!t->roads->isFree(g.first, g.second))
            continue;
        const double expected =
            terraplan::test::bellmanFordSlope(*t->roads, *t->dem, params, s.first, s.second, g.first, g.second);
        double costs[2];
        for (int which = 0; which < 2; ++which)
        {
            const auto pdef = terraplan::state_spaces::makeRasterProblem(t->si, s.first + 0.5, s.second + 0.5,
                                                                         g.first + 0.5, g.second + 0.5, t->opt);
            costs[which] = solve(t->si, pdef, which, t->opt);
            EXPECT_TRUE(sameCost(costs[which], expected)) << "terrain trial " << trial;
        }
        if (std::isfinite(expected))
        {
            EXPECT_NEAR(costs[1], costs[0], 1e-9 * std::max(1.0, expected)) << "terrain trial " << trial;
        }
        ++terrain;
    }
    EXPECT_GT(solved, 250);
    EXPECT_GT(unreachable, 10);
    EXPECT_GT(terrain, 150);
}

TEST(GridVsBruteForce, GoalRegionOnRectangularCells)
{
    // A goal region (a strip of columns at x >= g, or of rows at y >= g): A* then bounds each cell
    // by w_min x min(dx, dy) per unit of distance to the region, and must still return Dijkstra's
    // cost, the cheapest goal cell's. A bound of w_min x dx would overestimate across rows when
    // dy < dx (the 2.5 m x 0.4 m cells).
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(31);
    int solved = 0;
    for (int trial = 0; trial < 48; ++trial)
    {
        const mp::CellSize cell = RECTANGLES[trial % 3];
        const int axis = (trial / 3) % 2;
        const int w = 14, h = 12;
        const double g = (axis == 0 ? w : h) - 3.5;
        // Weights 1 - 1.3 (and some blocked cells): costs close to the bound, so that a bound too
        // large would show.
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<float> weights(std::size_t(w) * h);
        for (auto &v : weights)
            v = u(rng) < 0.15 ? mp::BLOCKED : static_cast<float>(1.0 + 0.3 * u(rng));
        weights[0] = 1.f;
        const auto map = std::make_shared<mp::RoadMap>(w, h, std::move(weights), cell, "weights");
        const auto model = (trial / 6) % 2 ? to::CostModel::EXACT : to::CostModel::PAPER;
        std::vector<std::pair<int, int>> starts;
        for (const auto &c : freeCells(*map))
            if ((axis == 0 ? c.first : c.second) < 3)
                starts.push_back(c);
        if (starts.empty())
            continue;
        const auto s = starts[std::uniform_int_distribution<std::size_t>(0, starts.size() - 1)(rng)];
        double expected = std::numeric_limits<double>::infinity();
        for (const auto &c : freeCells(*map))
            if ((axis == 0 ? c.first : c.second) + 0.5 >= g)
                expected =
                    std::min(expected, terraplan::test::bellmanFord(*map, model, s.first, s.second, c.first, c.second));
        if (std::isinf(expected))
            continue;
        for (int which = 0; which < 2; ++which)
        {
            terraplan::test::PlanningProblem p(map, model, s.first + 0.5, s.second + 0.5, w / 2.0, h / 2.0);
            p.pdef->setGoal(std::make_shared<Strip>(p.si, axis, g));
            EXPECT_TRUE(sameCost(solve(p.si, p.pdef, which, p.opt), expected))
                << "trial " << trial << " planner " << which << " axis " << axis;
        }
        ++solved;
    }
    EXPECT_GE(solved, 35);
}
