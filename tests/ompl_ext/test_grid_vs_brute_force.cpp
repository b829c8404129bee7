// GridDijkstra and GridAStar against Bellman-Ford on hundreds of random small maps, both cost
// models: equal costs, and A* equal to Dijkstra every time.
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include "tests/support/BruteForce.h"
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <random>

namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;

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
        std::vector<std::pair<int, int>> free;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (map->isFree(x, y))
                    free.emplace_back(x, y);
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
