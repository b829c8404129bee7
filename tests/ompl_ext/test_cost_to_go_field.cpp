// CostToGoField: the cost-to-go of every cell equals GridDijkstra's cost from that cell on random
// maps (both cost models, square and rectangular cells) and the brute force's; its paths are
// valid and cost what the field says; its OMPL cost-to-go is admissible against brute force.
#include <terraplan/ompl_ext/CostToGoField.h>
#include <terraplan/ompl_ext/GridDijkstra.h>

#include "tests/support/BruteForce.h"
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace ob = ompl::base;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;

namespace
{
    std::vector<std::pair<int, int>> freeCells(const terraplan::maps::RoadMap &map)
    {
        std::vector<std::pair<int, int>> free;
        for (int y = 0; y < map.height(); ++y)
            for (int x = 0; x < map.width(); ++x)
                if (map.isFree(x, y))
                    free.emplace_back(x, y);
        return free;
    }

    bool near(double a, double b)
    {
        return std::isinf(b) ? std::isinf(a) : std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
    }

    /** GridDijkstra's cost from cell (sx, sy) to (gx, gy) (inf when it finds none). */
    double dijkstraCost(const terraplan::maps::RoadMapPtr &map, to::CostModel model, int sx, int sy, int gx, int gy)
    {
        terraplan::test::PlanningProblem p(map, model, sx + 0.5, sy + 0.5, gx + 0.5, gy + 0.5);
        te::GridDijkstra planner(p.si);
        planner.setProblemDefinition(p.pdef);
        planner.setup();
        if (planner.solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION)
            return std::numeric_limits<double>::infinity();
        return p.solutionCost();
    }
}  // namespace

TEST(CostToGoField, EqualsGridDijkstraFromManyStartsOnRandomMaps)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(15);
    const terraplan::maps::CellSize cells[] = {{1.0, 1.0}, {1.0, 2.0}, {2.5, 0.4}};
    int compared = 0, unreachable = 0;
    for (int trial = 0; trial < 60; ++trial)
    {
        const int w = std::uniform_int_distribution<int>(2, 16)(rng);
        const int h = std::uniform_int_distribution<int>(2, 16)(rng);
        const auto map = terraplan::test::randomMap(rng, w, h, 0.25, trial % 2 == 0, cells[trial % 3]);
        const auto free = freeCells(*map);
        if (free.empty())
            continue;
        const auto g = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        for (auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
        {
            terraplan::test::PlanningProblem p(map, model, g.first + 0.5, g.second + 0.5, g.first + 0.5,
                                               g.second + 0.5);
            const te::CostToGoField field(p.si, p.opt, static_cast<to::CellIndex>(g.second * w + g.first));
            ASSERT_TRUE(field.complete());
            const auto brute = terraplan::test::costsToGo(*map, model, g.first, g.second);
            for (const auto &s : free)
            {
                const auto c = static_cast<to::CellIndex>(s.second * w + s.first);
                EXPECT_TRUE(near(field.cost(c), brute[c]))
                    << "trial " << trial << " cell " << s.first << "," << s.second << ": field " << field.cost(c)
                    << ", brute force " << brute[c];
                if (compared % 7 == 0)  // GridDijkstra itself on a share of the starts
                {
                    EXPECT_TRUE(near(field.cost(c), dijkstraCost(map, model, s.first, s.second, g.first, g.second)))
                        << "trial " << trial << " model " << to::toString(model);
                }
                ++compared;
                if (std::isinf(brute[c]))
                {
                    ++unreachable;
                    EXPECT_TRUE(field.cellPath(c).empty());
                    continue;
                }
                // The path: from the start to the goal, valid, of the field's cost.
                ob::ScopedState<> start(p.si);
                start[0] = s.first + 0.5;
                start[1] = s.second + 0.5;
                const auto path = field.path(start.get());
                ASSERT_TRUE(path);
                EXPECT_TRUE(path->check());
                EXPECT_TRUE(near(path->cost(p.opt).value(), field.cost(c)));
                const auto chain = field.cellPath(c);
                EXPECT_EQ(chain.front(), c);
                EXPECT_EQ(chain.back(), field.goalCell());
            }
        }
    }
    EXPECT_GT(compared, 2000);
    EXPECT_GT(unreachable, 0);  // the random maps do cut cells off
}

TEST(CostToGoField, HeuristicIsAdmissibleAgainstBruteForce)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(16);
    int checked = 0;
    for (int trial = 0; trial < 40; ++trial)
    {
        const int w = std::uniform_int_distribution<int>(3, 14)(rng);
        const int h = std::uniform_int_distribution<int>(3, 14)(rng);
        const auto map = terraplan::test::randomMap(rng, w, h, 0.2, trial % 2 == 1);
        const auto free = freeCells(*map);
        const auto g = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        auto p = terraplan::test::exactProblem(map, g.first + 0.5, g.second + 0.5, g.first + 0.5, g.second + 0.5);
        const auto field =
            std::make_shared<const te::CostToGoField>(p.si, p.opt, p.pdef->getGoal()->as<ob::GoalState>()->getState());
        const auto h2g = te::costToGoHeuristic(field);
        const auto brute = terraplan::test::costsToGo(*map, to::CostModel::EXACT, g.first, g.second);
        std::uniform_real_distribution<double> frac(0.0, 1.0);
        for (const auto &s : free)
        {
            const auto c = static_cast<to::CellIndex>(s.second * w + s.first);
            // At the centre: exact (the lattice optimum); anywhere in the cell: no more than the
            // cost of the motion to the centre plus the lattice optimum from there.
            ob::ScopedState<> centre(p.si), off(p.si);
            centre[0] = s.first + 0.5;
            centre[1] = s.second + 0.5;
            off[0] = s.first + frac(rng);
            off[1] = s.second + frac(rng);
            const double atCentre = h2g(centre.get(), p.pdef->getGoal().get()).value();
            const double atOff = h2g(off.get(), p.pdef->getGoal().get()).value();
            if (std::isinf(brute[c]))
            {
                EXPECT_TRUE(std::isinf(atCentre));
                continue;
            }
            EXPECT_TRUE(near(atCentre, brute[c])) << atCentre << " vs " << brute[c];
            const double viaCentre = p.opt->motionCost(off.get(), centre.get()).value() + brute[c];
            EXPECT_LE(atOff, viaCentre * (1 + 1e-12)) << "trial " << trial;
            ++checked;
        }
    }
    EXPECT_GT(checked, 500);
}

TEST(CostToGoField, RefusesBlockedGoalAndStopsWhenAsked)
{
    const auto map = terraplan::test::mapFromArt({"....", ".##.", "...."});
    auto p = terraplan::test::exactProblem(map, 0.5, 0.5, 0.5, 0.5);
    EXPECT_THROW(te::CostToGoField(p.si, p.opt, static_cast<to::CellIndex>(1 * 4 + 1)), ompl::Exception);
    EXPECT_THROW(te::CostToGoField(p.si, p.opt, static_cast<to::CellIndex>(99)), ompl::Exception);
    // Stopped at once: incomplete, and every cell not closed keeps a lower bound, never more than the truth.
    std::mt19937 rng(3);
    const auto big = terraplan::test::randomMap(rng, 200, 150, 0.1, true);
    auto q = terraplan::test::exactProblem(big, 0.5, 0.5, 0.5, 0.5);
    const auto free = freeCells(*big);
    const auto g = free[free.size() / 2];
    const auto goal = static_cast<to::CellIndex>(g.second * 200 + g.first);
    const te::CostToGoField partial(q.si, q.opt, goal, ob::PlannerTerminationCondition([] { return true; }));
    EXPECT_FALSE(partial.complete());
    const te::CostToGoField whole(q.si, q.opt, goal);
    ASSERT_TRUE(whole.complete());
    int bounded = 0;
    for (to::CellIndex c = 0; c < 200 * 150; ++c)
    {
        if (!std::isfinite(whole.cost(c)))
            continue;
        EXPECT_LE(partial.cost(c), whole.cost(c));
        if (partial.exact(c))
            EXPECT_EQ(partial.cost(c), whole.cost(c));
        else
            ++bounded;
    }
    EXPECT_GT(bounded, 0);
}
