// GridAnyAngle (issue 15, section 1): never dearer than the lattice optimum, never below a fine
// brute force (Dijkstra over a dense Steiner-point graph built here, independently of the
// planner), the straight line's exact cost on uniform maps, and segments that never cross a
// blocked cell (checked with an independent traversal).
#include <terraplan/maps/GridTraversal.h>
#include <terraplan/objectives/RoadCost.h>
#include <terraplan/ompl_ext/GridAnyAngle.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <vector>

namespace ob = ompl::base;
namespace mp = terraplan::maps;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;
using terraplan::test::PlanningProblem;

namespace
{
    constexpr double INF = std::numeric_limits<double>::infinity();

    struct XY
    {
        double x, y;
    };

    /** Whether the segment crosses only free cells of the map (an independent check of what the
        planner's motion validator says). */
    bool crossesFreeCellsOnly(const mp::RoadMap &map, XY a, XY b)
    {
        return mp::traverseSegment(a.x, a.y, b.x, b.y,
                                   [&](int cx, int cy, double, double, mp::Step)
                                   { return map.contains(cx, cy) && map.isFree(cx, cy); });
    }

    /** The brute force: Dijkstra over the Steiner graph with \e k points inside each cell side
        (and the corners); an edge joins any two such points on the boundary of one free cell (and
        the start and goal points to those of their cells), costed by exactSegmentCost, kept when
        traverseSegment crosses free cells only. Its optimum is an upper bound of the continuous
        optimum that tends to it as k grows. */
    double steinerBruteForce(const mp::RoadMap &map, XY s, XY g, int k)
    {
        const int w = map.width(), h = map.height();
        std::vector<XY> pts;
        // Points of vertical lines x = i (rows j), then horizontal lines y = j (columns i); the
        // corners belong to the vertical lines (t = 0).
        auto vIndex = [&](int i, int j, int t) { return (static_cast<std::size_t>(i) * (h + 1) + j) * (k + 1) + t; };
        for (int i = 0; i <= w; ++i)
            for (int j = 0; j <= h; ++j)
                for (int t = 0; t <= k; ++t)
                    pts.push_back({double(i), j + double(t) / (k + 1)});
        const std::size_t hBase = pts.size();
        auto hIndex = [&](int i, int j, int t)
        { return hBase + (static_cast<std::size_t>(j) * (w + 1) + i) * k + (t - 1); };
        for (int j = 0; j <= h; ++j)
            for (int i = 0; i <= w; ++i)
                for (int t = 1; t <= k; ++t)
                    pts.push_back({i + double(t) / (k + 1), double(j)});
        const std::size_t start = pts.size(), goal = start + 1;
        pts.push_back(s);
        pts.push_back(g);
        // Per cell, the indices of the points on its boundary.
        auto boundary = [&](int cx, int cy)
        {
            std::vector<std::size_t> b;
            for (int t = 0; t <= k; ++t)
            {
                b.push_back(vIndex(cx, cy, t));
                b.push_back(vIndex(cx + 1, cy, t));
            }
            b.push_back(vIndex(cx, cy + 1, 0));
            b.push_back(vIndex(cx + 1, cy + 1, 0));
            for (int t = 1; t <= k; ++t)
            {
                b.push_back(hIndex(cx, cy, t));
                b.push_back(hIndex(cx, cy + 1, t));
            }
            return b;
        };
        std::vector<std::vector<std::pair<std::size_t, double>>> adj(pts.size());
        auto link = [&](std::size_t a, std::size_t b)
        {
            if (a == b || !crossesFreeCellsOnly(map, pts[a], pts[b]))
                return;
            const double c = to::exactSegmentCost(map, pts[a].x, pts[a].y, pts[b].x, pts[b].y);
            if (std::isfinite(c))
            {
                adj[a].emplace_back(b, c);
                adj[b].emplace_back(a, c);
            }
        };
        for (int cy = 0; cy < h; ++cy)
            for (int cx = 0; cx < w; ++cx)
            {
                if (!map.isFree(cx, cy))
                    continue;
                const auto b = boundary(cx, cy);
                for (std::size_t u = 0; u < b.size(); ++u)
                    for (std::size_t v = u + 1; v < b.size(); ++v)
                        link(b[u], b[v]);
                for (std::size_t e : {start, goal})
                    if (static_cast<int>(std::floor(pts[e].x)) == cx && static_cast<int>(std::floor(pts[e].y)) == cy)
                        for (std::size_t v : b)
                            link(e, v);
            }
        link(start, goal);
        std::vector<double> dist(pts.size(), INF);
        using QE = std::pair<double, std::size_t>;
        std::priority_queue<QE, std::vector<QE>, std::greater<QE>> q;
        dist[start] = 0.0;
        q.push({0.0, start});
        while (!q.empty())
        {
            const auto [d, u] = q.top();
            q.pop();
            if (d > dist[u])
                continue;
            if (u == goal)
                return d;
            for (const auto &[v, c] : adj[u])
                if (d + c < dist[v])
                {
                    dist[v] = d + c;
                    q.push({dist[v], v});
                }
        }
        return INF;
    }

    std::vector<XY> pathPoints(const ob::ProblemDefinition &pdef)
    {
        std::vector<XY> out;
        for (const ob::State *s : pdef.getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates())
        {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            out.push_back({v[0], v[1]});
        }
        return out;
    }

    /** Every segment of the solution: a valid motion for the space, free cells only by the
        independent traversal; returns the sum of their exact costs. */
    double checkedExactCost(const PlanningProblem &p)
    {
        const auto *path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        for (std::size_t k = 0; k + 1 < path->getStateCount(); ++k)
            EXPECT_TRUE(p.si->checkMotion(path->getState(k), path->getState(k + 1))) << "segment " << k;
        const auto pts = pathPoints(*p.pdef);
        double sum = 0.0;
        for (std::size_t k = 0; k + 1 < pts.size(); ++k)
        {
            EXPECT_TRUE(crossesFreeCellsOnly(*p.map, pts[k], pts[k + 1])) << "segment " << k;
            sum += to::exactSegmentCost(*p.map, pts[k].x, pts[k].y, pts[k + 1].x, pts[k + 1].y);
        }
        return sum;
    }

    /** Solve \e p with a planner of type P; its cost (inf without an exact solution). */
    template <class P>
    double solveWith(PlanningProblem &p)
    {
        P planner(p.si);
        planner.setProblemDefinition(p.pdef);
        planner.setup();
        if (planner.solve(10.0) != ob::PlannerStatus::EXACT_SOLUTION)
            return INF;
        return p.solutionCost();
    }
}  // namespace

TEST(GridAnyAngle, RandomMapsBetweenSteinerBruteForceAndLattice)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(15);
    constexpr int K = 8;  // Steiner points per cell side
    int solved = 0;
    double worst = 0.0;  // most any-angle cost above the brute force [relative]
    for (int trial = 0; trial < 12; ++trial)
    {
        const int w = 9 + trial % 4, h = 7 + trial % 3;
        const auto map = terraplan::test::randomMap(rng, w, h, 0.15, trial % 2 == 0);
        std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
        int sx, sy, gx, gy;
        do
        {
            sx = ux(rng);
            sy = uy(rng);
            gx = ux(rng);
            gy = uy(rng);
        } while (!map->isFree(sx, sy) || !map->isFree(gx, gy) || std::abs(sx - gx) + std::abs(sy - gy) < w / 2);
        PlanningProblem lattice(map, to::CostModel::EXACT, sx + 0.5, sy + 0.5, gx + 0.5, gy + 0.5);
        PlanningProblem anyAngle(map, to::CostModel::EXACT, sx + 0.5, sy + 0.5, gx + 0.5, gy + 0.5);
        const double cl = solveWith<te::GridDijkstra>(lattice);
        const double ca = solveWith<te::GridAnyAngle>(anyAngle);
        const double bf = steinerBruteForce(*map, {sx + 0.5, sy + 0.5}, {gx + 0.5, gy + 0.5}, K);
        SCOPED_TRACE("trial " + std::to_string(trial));
        EXPECT_EQ(std::isfinite(cl), std::isfinite(ca));
        if (!std::isfinite(cl))
            continue;
        ++solved;
        EXPECT_TRUE(std::isfinite(bf));
        EXPECT_LE(ca, cl);  // never dearer than the lattice optimum
        EXPECT_NEAR(checkedExactCost(anyAngle), ca, 1e-9 * ca);
        // The brute force lies above the continuous optimum, by little on these maps (k = 8: a
        // boundary crossing moves at most 1/18 of a side): no valid path can be much cheaper.
        EXPECT_GE(ca, bf * (1.0 - 0.03)) << "cheaper than the continuous optimum can be";
        worst = std::max(worst, ca / bf - 1.0);
        std::printf("trial %d: lattice %.4f any-angle %.4f brute force %.4f (%+.2f%%)\n", trial, cl, ca, bf,
                    100.0 * (ca / bf - 1.0));
    }
    EXPECT_GE(solved, 8);
    // Not a guarantee but a regression guard: the refinement is local (around the lattice
    // optimum), and on these rugged maps (15% blocked, weights 0.5-20 or 1-100) the continuous
    // optimum sometimes takes another route; 8.0% above the brute force at worst when written.
    EXPECT_LE(worst, 0.10) << "GridAnyAngle more than 10% above the Steiner brute force";
    std::printf("any-angle vs Steiner brute force (k = %d): at most %.2f%% above, %d maps\n", K, 100.0 * worst, solved);
}

TEST(GridAnyAngle, UniformMapGivesTheStraightLineExactly)
{
    for (const mp::CellSize cell : {mp::CellSize{1.0, 1.0}, mp::CellSize{2.0, 0.5}})
    {
        const auto map = terraplan::test::mapFromArt(std::vector<std::string>(15, std::string(20, '3')), cell);
        for (const auto &q : std::vector<std::array<double, 4>>{
                 {1.5, 2.5, 17.5, 11.5}, {0.5, 0.5, 19.5, 3.5}, {2.25, 13.75, 18.5, 1.5}, {10.5, 0.5, 11.5, 14.5}})
        {
            PlanningProblem p(map, to::CostModel::EXACT, q[0], q[1], q[2], q[3]);
            const double ca = solveWith<te::GridAnyAngle>(p);
            const double straight = 3.0 * std::hypot(cell.dx * (q[2] - q[0]), cell.dy * (q[3] - q[1]));
            EXPECT_NEAR(ca, straight, 1e-9 * straight) << q[0] << "," << q[1] << " -> " << q[2] << "," << q[3];
            EXPECT_NEAR(checkedExactCost(p), ca, 1e-9 * ca);
        }
    }
}

TEST(GridAnyAngle, NeverCrossesABlockedCell)
{
    // A diagonal corner gap (the two walls touch at corners only), a cheap lane along the side
    // of a wall, and a dear field that invites cutting across the wall's end.
    const auto map = terraplan::test::mapFromArt({"9999999999999999",  //
                                                  "9999999#99999999",  //
                                                  "999999#999999999",  //
                                                  "99999#9999999999",  //
                                                  "9999#99999999999",  //
                                                  "111#111111111111",  //
                                                  "###############.",  //
                                                  "1111111111111111"});
    for (const auto &q : std::vector<std::array<double, 4>>{{0.5, 0.5, 15.5, 4.5},
                                                            {0.5, 4.5, 9.5, 0.5},
                                                            {0.5, 5.5, 15.5, 7.5},
                                                            {4.0, 5.5, 13.0, 5.5},
                                                            {0.5, 7.5, 15.5, 0.5}})
    {
        PlanningProblem lattice(map, to::CostModel::EXACT, q[0], q[1], q[2], q[3]);
        PlanningProblem p(map, to::CostModel::EXACT, q[0], q[1], q[2], q[3]);
        const double cl = solveWith<te::GridDijkstra>(lattice);
        const double ca = solveWith<te::GridAnyAngle>(p);
        ASSERT_TRUE(std::isfinite(ca)) << q[0] << "," << q[1];
        EXPECT_LE(ca, cl);
        EXPECT_NEAR(checkedExactCost(p), ca, 1e-9 * ca);
        EXPECT_TRUE(p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->check());
    }
}

TEST(GridAnyAngle, PaperModelPlansItsLattice)
{
    const auto map = terraplan::test::mapFromArt(terraplan::test::twoWallsArt());
    PlanningProblem lattice(map, to::CostModel::PAPER, 0.5, 0.5, 39.5, 11.5);
    PlanningProblem p(map, to::CostModel::PAPER, 0.5, 0.5, 39.5, 11.5);
    const double cl = solveWith<te::GridDijkstra>(lattice);
    ASSERT_TRUE(std::isfinite(cl));
    EXPECT_EQ(solveWith<te::GridAnyAngle>(p), cl);
}

TEST(GridAnyAngle, RefinementBeatsTheLatticeAndReportsItsWork)
{
    const auto map = terraplan::test::mapFromArt(terraplan::test::twoWallsArt());
    PlanningProblem lattice(map, to::CostModel::EXACT, 0.5, 0.5, 39.5, 11.5);
    PlanningProblem p(map, to::CostModel::EXACT, 0.5, 0.5, 39.5, 11.5);
    const double cl = solveWith<te::GridDijkstra>(lattice);
    te::GridAnyAngle planner(p.si);
    planner.setProblemDefinition(p.pdef);
    ASSERT_EQ(planner.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LT(p.solutionCost(), cl * (1.0 - 0.01));
    EXPECT_EQ(planner.latticeCost(), cl);
    EXPECT_GT(planner.expansions(), 0u);
    EXPECT_GT(planner.segmentEvaluations(), 0u);
    EXPECT_GT(planner.memoryBytes(), map->size());
    ob::PlannerData data(p.si);
    planner.getPlannerData(data);
    EXPECT_EQ(data.properties["expansions INTEGER"], std::to_string(planner.expansions()));
    EXPECT_EQ(data.properties["segment evaluations INTEGER"], std::to_string(planner.segmentEvaluations()));
    // No rounds: the lattice optimum itself.
    PlanningProblem q(map, to::CostModel::EXACT, 0.5, 0.5, 39.5, 11.5);
    te::GridAnyAngle plain(q.si);
    ASSERT_TRUE(plain.params().setParam("rounds", "0"));
    plain.setProblemDefinition(q.pdef);
    ASSERT_EQ(plain.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(q.solutionCost(), cl, 1e-9 * cl);
}

TEST(GridAnyAngle, BadParametersRejectedAndRegistered)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto map = terraplan::test::mapFromArt({"...."});
    PlanningProblem p(map, to::CostModel::EXACT, 0.5, 0.5, 3.5, 0.5);
    te::GridAnyAngle planner(p.si);
    for (const auto &kv : std::vector<std::pair<std::string, std::string>>{{"span", "1"},
                                                                           {"segment_length", "0"},
                                                                           {"segment_length", "nan"},
                                                                           {"first_step", "-1"},
                                                                           {"step_levels", "31"},
                                                                           {"passes", "0"},
                                                                           {"rounds", "-1"},
                                                                           {"check_interval", "0"}})
    {
        std::string before, after;
        ASSERT_TRUE(planner.params().getParam(kv.first, before));
        EXPECT_FALSE(planner.params().setParam(kv.first, kv.second)) << kv.first << " = " << kv.second;
        ASSERT_TRUE(planner.params().getParam(kv.first, after));
        EXPECT_EQ(before, after);
    }
    EXPECT_TRUE(te::PlannerRegistry::instance().has("GridAnyAngle"));
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

TEST(GridAnyAngle, StoppedDuringRefinementGivesAValidPathNoDearer)
{
    const auto map = terraplan::test::mapFromArt(terraplan::test::twoWallsArt());
    PlanningProblem lattice(map, to::CostModel::EXACT, 0.5, 0.5, 39.5, 11.5);
    const double cl = solveWith<te::GridDijkstra>(lattice);
    // The lattice search asks the condition once per check_interval expansions (4096: not on this
    // map); the refinement once per vertex. Stop after n questions.
    for (int n : {1, 5, 50, 500})
    {
        PlanningProblem p(map, to::CostModel::EXACT, 0.5, 0.5, 39.5, 11.5);
        te::GridAnyAngle planner(p.si);
        planner.setProblemDefinition(p.pdef);
        int asked = 0;
        const ob::PlannerTerminationCondition ptc([&] { return ++asked > n; });
        ASSERT_EQ(planner.solve(ptc), ob::PlannerStatus::EXACT_SOLUTION) << n;
        EXPECT_LE(p.solutionCost(), cl) << n;
        EXPECT_NEAR(checkedExactCost(p), p.solutionCost(), 1e-9 * p.solutionCost());
        EXPECT_TRUE(p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->check());
    }
}
