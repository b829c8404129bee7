// GridAStar's ALT landmarks (the "landmarks" parameter): on random maps (both cost models, blocked
// parts, unreachable goals, rectangular cells, terrain with its directed slope costs) the costs of
// GridDijkstra and of Bellman-Ford; the fields are kept across solve() and clear() on one
// objective and dropped for another; the parameter's range.
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include "tests/support/BruteForce.h"
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"
#include "tests/support/TestTerrain.h"

#include <terraplan/maps/MapError.h>
#include <terraplan/state_spaces/RasterProblem.h>

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace mp = terraplan::maps;
namespace ob = ompl::base;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;

namespace
{
    std::vector<std::pair<int, int>> freeCells(const mp::RoadMap &map)
    {
        std::vector<std::pair<int, int>> free;
        for (int y = 0; y < map.height(); ++y)
            for (int x = 0; x < map.width(); ++x)
                if (map.isFree(x, y))
                    free.emplace_back(x, y);
        return free;
    }

    /** Solve \e pdef with \e planner; the cost (inf if unsolved). */
    double solve(te::GridPlanner &planner, const ob::ProblemDefinitionPtr &pdef,
                 const ob::OptimizationObjectivePtr &opt)
    {
        planner.setProblemDefinition(pdef);
        planner.setup();
        if (planner.solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION)
            return std::numeric_limits<double>::infinity();
        EXPECT_TRUE(pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->check());
        return pdef->getSolutionPath()->cost(opt).value();
    }

    ::testing::AssertionResult sameCost(double got, double expected)
    {
        if (std::isinf(expected) ? std::isinf(got) : std::abs(got - expected) <= 1e-9 * std::max(1.0, expected))
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "cost " << got << ", expected " << expected;
    }
}  // namespace

TEST(GridAStarLandmarks, RandomMapsBothModelsAndTerrain)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(515);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const mp::CellSize cells[] = {{1.0, 1.0}, {1.0, 2.0}, {2.5, 0.4}};
    int solved = 0, unreachable = 0, terrain = 0;
    for (int trial = 0; trial < 120; ++trial)
    {
        const int w = std::uniform_int_distribution<int>(3, 24)(rng);
        const int h = std::uniform_int_distribution<int>(3, 24)(rng);
        const auto map = terraplan::test::randomMap(rng, w, h, 0.35, trial % 2 == 0, cells[trial % 3]);
        const auto free = freeCells(*map);
        for (auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
        {
            // One planner per map and model: its landmarks serve every query.
            terraplan::test::PlanningProblem base(map, model, 0.5, 0.5, 0.5, 0.5);
            te::GridAStar planner(base.si);
            planner.setLandmarks(trial % 4 == 0 ? 1 : 8);
            for (int query = 0; query < 4; ++query)
            {
                const auto s = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
                const auto g = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
                const double expected = terraplan::test::bellmanFord(*map, model, s.first, s.second, g.first, g.second);
                const auto pdef = terraplan::state_spaces::makeRasterProblem(base.si, s.first + 0.5, s.second + 0.5,
                                                                             g.first + 0.5, g.second + 0.5, base.opt);
                EXPECT_TRUE(sameCost(solve(planner, pdef, base.opt), expected))
                    << "trial " << trial << " query " << query << " model " << to::toString(model);
                te::GridDijkstra dijkstra(base.si);
                const auto pdef2 = terraplan::state_spaces::makeRasterProblem(base.si, s.first + 0.5, s.second + 0.5,
                                                                              g.first + 0.5, g.second + 0.5, base.opt);
                EXPECT_TRUE(sameCost(solve(dijkstra, pdef2, base.opt), expected)) << "trial " << trial;
                std::isinf(expected) ? ++unreachable : ++solved;
            }
            EXPECT_GT(planner.landmarkBytes(), 0u);
        }
        // Terrain: directed costs (uphill dearer), two fields per landmark.
        std::vector<float> z(std::size_t(w) * h);
        for (auto &v : z)
            v = u(rng) < 0.05 ? NAN : static_cast<float>(2.0 * u(rng));
        const auto params =
            terraplan::test::slopeParams(3.0 * u(rng), 1.5 * u(rng), trial % 3 ? 0.6 + u(rng) : INFINITY);
        std::unique_ptr<terraplan::test::Terrain> t;
        try
        {
            t = std::make_unique<terraplan::test::Terrain>(
                map, std::make_shared<mp::ElevationMap>(w, h, z, cells[trial % 3]), params);
        }
        catch (const mp::MapError &)
        {
            continue;
        }
        const auto tfree = freeCells(*t->roads);
        if (tfree.empty())
            continue;
        te::GridAStar planner(t->si);
        planner.setLandmarks(6);
        for (int query = 0; query < 3; ++query)
        {
            const auto s = tfree[std::uniform_int_distribution<std::size_t>(0, tfree.size() - 1)(rng)];
            const auto g = tfree[std::uniform_int_distribution<std::size_t>(0, tfree.size() - 1)(rng)];
            const double expected =
                terraplan::test::bellmanFordSlope(*t->roads, *t->dem, params, s.first, s.second, g.first, g.second);
            const auto pdef = terraplan::state_spaces::makeRasterProblem(t->si, s.first + 0.5, s.second + 0.5,
                                                                         g.first + 0.5, g.second + 0.5, t->opt);
            EXPECT_TRUE(sameCost(solve(planner, pdef, t->opt), expected)) << "terrain trial " << trial;
            ++terrain;
        }
    }
    EXPECT_GT(solved, 400);
    EXPECT_GT(unreachable, 20);
    EXPECT_GT(terrain, 150);
}

TEST(GridAStarLandmarks, KeptAcrossSolvesDroppedForAnotherObjective)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(516);
    const auto map = terraplan::test::randomMap(rng, 30, 20, 0.2, true);
    const auto free = freeCells(*map);
    terraplan::test::PlanningProblem p(map, to::CostModel::EXACT, free.front().first + 0.5, free.front().second + 0.5,
                                       free.back().first + 0.5, free.back().second + 0.5);
    te::GridAStar planner(p.si);
    EXPECT_TRUE(planner.params().setParam("landmarks", "8"));
    EXPECT_EQ(planner.getLandmarks(), 8);
    EXPECT_FALSE(planner.params().setParam("landmarks", "65"));
    EXPECT_FALSE(planner.params().setParam("landmarks", "-1"));
    EXPECT_EQ(planner.getLandmarks(), 8);
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    const double seconds = planner.landmarkSeconds();
    const std::size_t bytes = planner.landmarkBytes();
    // Symmetric exact costs: one float per landmark and cell, and the landmark cells.
    EXPECT_GE(bytes, 8u * 4u * map->size());
    EXPECT_LT(bytes, 2u * 8u * 4u * map->size());
    ASSERT_EQ(planner.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    planner.clear();
    planner.setup();
    ASSERT_EQ(planner.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    // The same fields: not computed again (the time is that of the first computation).
    EXPECT_EQ(planner.landmarkSeconds(), seconds);
    ob::PlannerData data(p.si);
    planner.getPlannerData(data);
    EXPECT_EQ(data.properties["landmark memory bytes INTEGER"], std::to_string(bytes));
    EXPECT_FALSE(data.properties["landmark preprocessing time REAL"].empty());
    // The paper model (another objective, directed costs): new fields, two per landmark.
    terraplan::test::PlanningProblem q(map, to::CostModel::PAPER, free.front().first + 0.5, free.front().second + 0.5,
                                       free.back().first + 0.5, free.back().second + 0.5);
    planner.setProblemDefinition(q.pdef);
    planner.setup();
    EXPECT_GE(planner.landmarkBytes(), 2u * 8u * 4u * map->size());
    ASSERT_EQ(planner.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(q.solutionCost(),
                terraplan::test::bellmanFord(*map, to::CostModel::PAPER, free.front().first, free.front().second,
                                             free.back().first, free.back().second),
                1e-9 * q.solutionCost());
    // Off: no fields are made.
    te::GridAStar off(p.si);
    off.setProblemDefinition(p.pdef);
    off.setup();
    EXPECT_EQ(off.landmarkBytes(), 0u);
}

TEST(GridAStarBidirectional, RandomMapsBothModelsAgainstBellmanFord)
{
    // The "bidirectional" parameter (off by default): the same costs, valid paths.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(517);
    int solved = 0, unreachable = 0;
    for (int trial = 0; trial < 150; ++trial)
    {
        const int w = std::uniform_int_distribution<int>(2, 16)(rng);
        const int h = std::uniform_int_distribution<int>(2, 16)(rng);
        const auto map = terraplan::test::randomMap(rng, w, h, 0.3, trial % 2 == 0);
        const auto free = freeCells(*map);
        const auto s = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        const auto g = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        for (auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
        {
            const double expected = terraplan::test::bellmanFord(*map, model, s.first, s.second, g.first, g.second);
            terraplan::test::PlanningProblem p(map, model, s.first + 0.5, s.second + 0.5, g.first + 0.5,
                                               g.second + 0.5);
            te::GridAStar planner(p.si);
            ASSERT_TRUE(planner.params().setParam("bidirectional", "1"));
            EXPECT_TRUE(sameCost(solve(planner, p.pdef, p.opt), expected)) << "trial " << trial;
            std::isinf(expected) ? ++unreachable : ++solved;
        }
    }
    EXPECT_GT(solved, 150);
    EXPECT_GT(unreachable, 5);
}
