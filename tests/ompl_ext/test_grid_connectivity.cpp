// GridDijkstra and GridAStar with connectivity 16 and 32: against a textbook Dijkstra over the
// same edges built independently (validity by the exact traversal, costs by exactSegmentCost) on
// random small maps, A* equal to Dijkstra, cost(32) <= cost(16) <= cost(8), straight lines in
// closed form on uniform maps, no path across a blocked cell, the paper model refused, the
// parameter's life cycle, and the OMPL-call and weighted-slope searches.
#include <terraplan/maps/GridTraversal.h>
#include <terraplan/objectives/RoadCost.h>
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/state_spaces/RasterProblem.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"
#include "tests/support/TestTerrain.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <vector>

namespace mp = terraplan::maps;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;

namespace
{
    constexpr double INF = std::numeric_limits<double>::infinity();

    /** The moves of connectivity n, written out here apart from the library's tables. */
    std::vector<std::pair<int, int>> moves(int n)
    {
        std::vector<std::pair<int, int>> m;
        for (int ex = -3; ex <= 3; ++ex)
            for (int ey = -3; ey <= 3; ++ey)
            {
                const int ax = std::abs(ex), ay = std::abs(ey);
                const bool eight = std::max(ax, ay) == 1;
                const bool knight = (ax == 1 && ay == 2) || (ax == 2 && ay == 1);
                const bool far = (ax == 3 && (ay == 1 || ay == 2)) || (ay == 3 && (ax == 1 || ax == 2));
                if (eight || (n >= 16 && knight) || (n >= 32 && far))
                    m.emplace_back(ex, ey);
            }
        return m;
    }

    /** Whether the segment between the centres of (x, y) and (x + ex, y + ey) crosses only free
        cells of \e map, by the exact traversal. */
    bool segmentFree(const mp::RoadMap &map, double x0, double y0, double x1, double y1)
    {
        return mp::traverseSegment(x0, y0, x1, y1,
                                   [&](int cx, int cy, double, double, mp::Step)
                                   { return map.contains(cx, cy) && map.isFree(cx, cy); });
    }

    /** Textbook Dijkstra (binary heap, lazy deletion) over the cell centres of \e map with the
        moves of connectivity n: an edge exists iff its segment crosses only free cells and
        costs exactSegmentCost. The cost from (sx, sy) to (gx, gy), or infinity. */
    double textbookDijkstra(const mp::RoadMap &map, int n, int sx, int sy, int gx, int gy)
    {
        const int w = map.width(), h = map.height();
        const auto mv = moves(n);
        std::vector<double> dist(static_cast<std::size_t>(w) * h, INF);
        using Item = std::pair<double, int>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
        dist[static_cast<std::size_t>(sy) * w + sx] = 0.0;
        open.push({0.0, sy * w + sx});
        while (!open.empty())
        {
            const auto [d, c] = open.top();
            open.pop();
            if (d > dist[static_cast<std::size_t>(c)])
                continue;
            const int x = c % w, y = c / w;
            if (x == gx && y == gy)
                return d;
            for (const auto &[ex, ey] : mv)
            {
                const int nx = x + ex, ny = y + ey;
                if (!map.contains(nx, ny) || !segmentFree(map, x + 0.5, y + 0.5, nx + 0.5, ny + 0.5))
                    continue;
                const double nd = d + to::exactSegmentCost(map, x + 0.5, y + 0.5, nx + 0.5, ny + 0.5);
                const std::size_t i = static_cast<std::size_t>(ny) * w + nx;
                if (nd < dist[i])
                {
                    dist[i] = nd;
                    open.push({nd, ny * w + nx});
                }
            }
        }
        return INF;
    }

    /** The planner \e which (0 Dijkstra, 1 A*) with connectivity \e n. */
    ob::PlannerPtr planner(const ob::SpaceInformationPtr &si, int which, int n)
    {
        ob::PlannerPtr p = which == 0 ? ob::PlannerPtr(std::make_shared<te::GridDijkstra>(si))
                                      : ob::PlannerPtr(std::make_shared<te::GridAStar>(si));
        EXPECT_TRUE(p->params().setParam("connectivity", std::to_string(n)));
        return p;
    }

    /** Every segment of the solution crosses only free cells (the exact traversal), and
        PathGeometric::check() agrees. */
    void expectFreePath(const mp::RoadMap &map, const ob::ProblemDefinitionPtr &pdef)
    {
        const auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
        EXPECT_TRUE(path->check());
        for (std::size_t i = 1; i < path->getStateCount(); ++i)
        {
            const double *a = path->getState(i - 1)->as<ob::RealVectorStateSpace::StateType>()->values;
            const double *b = path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            EXPECT_TRUE(segmentFree(map, a[0], a[1], b[0], b[1]))
                << "(" << a[0] << "," << a[1] << ") -> (" << b[0] << "," << b[1] << ")";
        }
    }

    /** Solve; the solution's cost under the objective (inf when not solved). */
    double solveCost(terraplan::test::PlanningProblem &p, int which, int n, ob::PlannerStatus *status = nullptr)
    {
        p.pdef->clearSolutionPaths();
        const auto pl = planner(p.si, which, n);
        pl->setProblemDefinition(p.pdef);
        const auto s = pl->solve(5.0);
        if (status)
            *status = s;
        if (s != ob::PlannerStatus::EXACT_SOLUTION)
            return INF;
        expectFreePath(*p.map, p.pdef);
        return p.solutionCost();
    }

    bool near(double a, double b)
    {
        return std::isinf(b) ? std::isinf(a) : std::abs(a - b) <= 1e-9 * std::max(1.0, b);
    }
}  // namespace

TEST(GridConnectivity, RandomMapsEqualATextbookDijkstraOverTheSameEdges)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(1616);
    const mp::CellSize cells[] = {{1.0, 1.0}, {1.0, 2.0}, {2.5, 0.4}, {0.59, 0.55}};
    int solved = 0, unreachable = 0, shorter = 0;
    for (int trial = 0; trial < 160; ++trial)
    {
        const int w = std::uniform_int_distribution<int>(2, 13)(rng);
        const int h = std::uniform_int_distribution<int>(2, 13)(rng);
        const auto map = terraplan::test::randomMap(rng, w, h, 0.3, trial % 2 == 0, cells[trial % 4]);
        std::vector<std::pair<int, int>> free;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (map->isFree(x, y))
                    free.emplace_back(x, y);
        if (free.empty())
            continue;
        const auto s = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        const auto g = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        double previous = INF;
        for (int n : {8, 16, 32})
        {
            const double expected = textbookDijkstra(*map, n, s.first, s.second, g.first, g.second);
            double cost[2];
            for (int which = 0; which < 2; ++which)
            {
                auto p =
                    terraplan::test::exactProblem(map, s.first + 0.5, s.second + 0.5, g.first + 0.5, g.second + 0.5);
                ob::PlannerStatus status;
                cost[which] = solveCost(p, which, n, &status);
                EXPECT_TRUE(near(cost[which], expected)) << "trial " << trial << " n " << n << " planner " << which
                                                         << ": " << cost[which] << ", textbook " << expected;
                if (std::isinf(expected))
                {
                    EXPECT_EQ(status, ob::PlannerStatus::ABORT) << trial;
                }
            }
            EXPECT_TRUE(near(cost[1], cost[0])) << "A* != Dijkstra, trial " << trial << " n " << n;
            // More edges never cost more.
            if (n > 8)
            {
                EXPECT_LE(cost[0], previous * (1 + 1e-12)) << trial << " n " << n;
                shorter += cost[0] < previous * (1 - 1e-9);
            }
            previous = cost[0];
            if (std::isinf(expected))
                ++unreachable;
            else
                ++solved;
        }
    }
    EXPECT_GT(solved, 300);
    EXPECT_GT(unreachable, 10);
    EXPECT_GT(shorter, 50);  // long edges do find cheaper paths
}

TEST(GridConnectivity, UniformMapsStraightLinesInClosedForm)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    // Weight 2, cells 1.5 x 0.5 m: along (k ex, k ey) the straight line costs 2 k hypot(1.5 ex, 0.5 ey),
    // the optimum of every lattice that has the move (ex, ey).
    const mp::CellSize cell{1.5, 0.5};
    const auto map = std::make_shared<mp::RoadMap>(20, 20, std::vector<float>(400, 2.f), cell);
    struct Case
    {
        int ex, ey, k, n;
    };
    for (const Case &c : {Case{2, 1, 4, 16}, Case{1, 2, 4, 16}, Case{-2, 1, 3, 16}, Case{3, 1, 3, 32},
                          Case{3, 2, 3, 32}, Case{2, 3, 3, 32}, Case{2, 1, 4, 32}})
    {
        const int sx = c.ex < 0 ? 19 : 1, sy = c.ey < 0 ? 19 : 1;
        const int gx = sx + c.k * c.ex, gy = sy + c.k * c.ey;
        for (int which = 0; which < 2; ++which)
        {
            auto p = terraplan::test::exactProblem(map, sx + 0.5, sy + 0.5, gx + 0.5, gy + 0.5);
            EXPECT_NEAR(solveCost(p, which, c.n), 2.0 * c.k * std::hypot(1.5 * c.ex, 0.5 * c.ey), 1e-9)
                << c.ex << "," << c.ey << " n " << c.n << " planner " << which;
        }
    }
    // A knight move's target on the 8-connected lattice: one diagonal and one straight step.
    auto p = terraplan::test::exactProblem(map, 1.5, 1.5, 3.5, 2.5);
    EXPECT_NEAR(solveCost(p, 0, 8), 2.0 * (std::hypot(1.5, 0.5) + 1.5), 1e-12);
    EXPECT_NEAR(solveCost(p, 0, 16), 2.0 * std::hypot(3.0, 0.5), 1e-12);
}

TEST(GridConnectivity, LongEdgesNeverCrossABlockedCellOrCorner)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    // A knight move (2, 1) from (0, 0) crosses (1, 0) and (1, 1): each blocked in turn forces a
    // detour. The move (3, 1) passes exactly through a corner and enters neither (1, 1) nor
    // (2, 0): blocking those leaves it, blocking (1, 0) does not.
    struct Case
    {
        std::vector<std::string> art;
        int gx, gy;
        double direct;  // the one long move's cost, which the optimum is (0) or must not be (> 0)
        bool direct_ok;
    };
    const double k21 = std::hypot(2.0, 1.0), k31 = std::hypot(3.0, 1.0);
    for (const Case &c : {Case{{"...", "..."}, 2, 1, k21, true}, Case{{".#.", "..."}, 2, 1, k21, false},
                          Case{{"...", ".#."}, 2, 1, k21, false}, Case{{"..#.", ".#.."}, 3, 1, k31, true},
                          Case{{".#..", "...."}, 3, 1, k31, false}, Case{{"....", "..#."}, 3, 1, k31, false}})
    {
        const auto map = terraplan::test::mapFromArt(c.art);
        for (int which = 0; which < 2; ++which)
        {
            auto p = terraplan::test::exactProblem(map, 0.5, 0.5, c.gx + 0.5, c.gy + 0.5);
            const double got = solveCost(p, which, 32);
            const double expected = textbookDijkstra(*map, 32, 0, 0, c.gx, c.gy);
            EXPECT_TRUE(near(got, expected)) << c.art[0] << "/" << c.art[1] << ": " << got << " vs " << expected;
            if (c.direct_ok)
            {
                EXPECT_NEAR(got, c.direct, 1e-12) << c.art[0] << "/" << c.art[1];
            }
            else if (!std::isinf(got))
            {
                EXPECT_GT(got, c.direct + 1e-9) << c.art[0] << "/" << c.art[1];
            }
        }
    }
}

TEST(GridConnectivity, PaperModelRefusesLongEdges)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto map = terraplan::test::mapFromArt({".....", ".....", "....."});
    terraplan::test::PlanningProblem p(map, to::CostModel::PAPER, 0.5, 0.5, 4.5, 2.5);
    for (int which = 0; which < 2; ++which)
    {
        p.pdef->clearSolutionPaths();
        const auto pl = planner(p.si, which, 16);
        pl->setProblemDefinition(p.pdef);
        EXPECT_EQ(pl->solve(1.0), ob::PlannerStatus::ABORT);
        const auto reason = std::dynamic_pointer_cast<te::GridPlanner>(pl)->statusReason();
        EXPECT_NE(reason.find("paper"), std::string::npos) << reason;
        EXPECT_NE(reason.find("connectivity 16"), std::string::npos) << reason;
        EXPECT_FALSE(p.pdef->hasExactSolution());
        // Connectivity 8 serves it.
        EXPECT_TRUE(pl->params().setParam("connectivity", "8"));
        EXPECT_EQ(pl->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    }
}

TEST(GridConnectivity, ParameterLifeCycle)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::mt19937 rng(77);
    const auto map = terraplan::test::randomMap(rng, 24, 24, 0.15, true);
    std::vector<std::pair<int, int>> free;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x)
            if (map->isFree(x, y))
                free.emplace_back(x, y);
    const auto s = free.front(), g = free.back();
    auto p = terraplan::test::exactProblem(map, s.first + 0.5, s.second + 0.5, g.first + 0.5, g.second + 0.5);
    double expected[33];
    for (int n : {8, 16, 32})
        expected[n] = textbookDijkstra(*map, n, s.first, s.second, g.first, g.second);
    ASSERT_FALSE(std::isinf(expected[8]));
    auto pl = std::make_shared<te::GridAStar>(p.si);
    EXPECT_EQ(pl->getConnectivity(), 8);
    std::string value;
    EXPECT_TRUE(pl->params().getParam("connectivity", value));
    EXPECT_EQ(value, "8");
    for (const char *bad : {"0", "12", "24", "64", "-8", "abc", ""})
        EXPECT_FALSE(pl->params().setParam("connectivity", bad)) << bad;
    EXPECT_EQ(pl->getConnectivity(), 8);
    EXPECT_THROW(pl->setConnectivity(9), ompl::Exception);
    pl->setProblemDefinition(p.pdef);
    // Solve, change the parameter, solve again (without and with clear()), and back.
    for (int n : {8, 16, 32, 16, 8, 32})
    {
        ASSERT_TRUE(pl->params().setParam("connectivity", std::to_string(n)));
        EXPECT_TRUE(pl->params().getParam("connectivity", value));
        EXPECT_EQ(value, std::to_string(n));
        for (int again = 0; again < 2; ++again)
        {
            if (again)
                pl->clear();
            p.pdef->clearSolutionPaths();
            ASSERT_EQ(pl->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << n;
            EXPECT_TRUE(near(p.solutionCost(), expected[n])) << n << ": " << p.solutionCost();
            expectFreePath(*map, p.pdef);
            // The parent directions' byte: there with 16 and 32 (a sixth byte per cell).
            if (n > 8)
            {
                EXPECT_GE(pl->memoryBytes(), 6u * 24u * 24u);
            }
        }
    }
    // The search tree of a wide search: every edge from a parent closed before.
    pl->setPlannerDataTree(true);
    ob::PlannerData data(p.si);
    pl->getPlannerData(data);
    EXPECT_GT(data.numEdges(), 20u);
}

TEST(GridConnectivity, OmplCallFallbackAndSlope)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::mt19937 rng(909);
    for (int trial = 0; trial < 12; ++trial)
    {
        const int w = std::uniform_int_distribution<int>(3, 9)(rng);
        const int h = std::uniform_int_distribution<int>(3, 9)(rng);
        const auto map = terraplan::test::randomMap(rng, w, h, 0.2, true);
        std::vector<std::pair<int, int>> free;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (map->isFree(x, y))
                    free.emplace_back(x, y);
        if (free.size() < 2)
            continue;
        const auto s = free.front(), g = free.back();
        // An objective without a lattice view: path length (w = 1 everywhere, blocked cells
        // by the motion validator); the lattice of the same edges with unit weights.
        std::vector<float> ones(static_cast<std::size_t>(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                ones[map->index(x, y)] = map->isFree(x, y) ? 1.f : mp::BLOCKED;
        const auto unit = std::make_shared<mp::RoadMap>(w, h, ones);
        for (int n : {16, 32})
        {
            const double expected = textbookDijkstra(*unit, n, s.first, s.second, g.first, g.second);
            for (int which = 0; which < 2; ++which)
            {
                auto p =
                    terraplan::test::exactProblem(map, s.first + 0.5, s.second + 0.5, g.first + 0.5, g.second + 0.5);
                const auto length = std::make_shared<ob::PathLengthOptimizationObjective>(p.si);
                p.pdef->setOptimizationObjective(length);
                const auto pl = planner(p.si, which, n);
                pl->setProblemDefinition(p.pdef);
                const auto status = pl->solve(5.0);
                EXPECT_FALSE(std::dynamic_pointer_cast<te::GridPlanner>(pl)->usesLatticeView());
                if (std::isinf(expected))
                {
                    EXPECT_EQ(status, ob::PlannerStatus::ABORT);
                    continue;
                }
                ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
                expectFreePath(*map, p.pdef);
                EXPECT_NEAR(p.pdef->getSolutionPath()->cost(length).value(), expected, 1e-9)
                    << trial << " n " << n << " planner " << which;
            }
        }
        // The weighted-slope cost: through its objective; A* equals Dijkstra, 32 <= 16 <= 8.
        const auto dem = terraplan::test::demOf(w, h, mp::CellSize{1.0, 1.0},
                                                [](double x, double y) { return 0.3 * x + 0.1 * y * y; });
        terraplan::test::Terrain t(map, dem, terraplan::test::slopeParams(2.0, 0.5));
        if (!t.roads->isFree(s.first, s.second) || !t.roads->isFree(g.first, g.second))
            continue;
        double previous = INF;
        for (int n : {8, 16, 32})
        {
            double cost[2];
            for (int which = 0; which < 2; ++which)
            {
                const auto pdef = terraplan::state_spaces::makeRasterProblem(t.si, s.first + 0.5, s.second + 0.5,
                                                                             g.first + 0.5, g.second + 0.5, t.opt);
                const auto pl = planner(t.si, which, n);
                pl->setProblemDefinition(pdef);
                cost[which] = pl->solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION
                                  ? pdef->getSolutionPath()->cost(t.opt).value()
                                  : INF;
            }
            EXPECT_TRUE(near(cost[1], cost[0])) << "slope A* != Dijkstra, trial " << trial << " n " << n;
            EXPECT_LE(cost[0], previous * (1 + 1e-12)) << trial << " n " << n;
            previous = cost[0];
        }
    }
}
