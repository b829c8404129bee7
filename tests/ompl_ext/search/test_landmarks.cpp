// ALT landmarks (search/Landmarks.h) in the search core: A* with landmarks finds exactly the
// textbook Dijkstra's costs on random lattices (asymmetric and symmetric costs, blocked parts,
// unreachable goals, landmarks given on blocked cells, goal blocks), the heuristic is consistent
// edge by edge up to the stated float excess, and the farthest-point choice is deterministic.
#include "tests/ompl_ext/search/SearchLattices.h"

#include <terraplan/ompl_ext/src/search/Landmarks.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{
    namespace tt = terraplan::tests;
    using tt::CellIndex;
    namespace detail = terraplan::ompl_ext::detail;
    using terraplan::objectives::LATTICE_DX;
    using terraplan::objectives::LATTICE_DY;

    /** Make the table's costs symmetric: edge b -> a costs what a -> b does. */
    void symmetrise(tt::Lattice &L)
    {
        for (std::size_t a = 0; a < L.neighbours.size(); ++a)
            for (int d = 0; d < 8; ++d)
            {
                const long b = long(a) + LATTICE_DY[d] * long(L.w) + LATTICE_DX[d];
                if ((L.neighbours[a] & (1u << d)) && std::size_t(b) > a)
                    L.cost[8 * std::size_t(b) + detail::oppositeDirection(d)] = L.cost[8 * a + d];
            }
    }

    /** A* with the landmarks of \e set (and the kernel's own heuristic) from random starts to
        random goal sets: the reference costs exactly, and paths that add up to them. */
    void expectExactWithLandmarks(const tt::Lattice &L, const detail::LandmarkSet &set, std::mt19937 &rng, double bound,
                                  int searches, int side)
    {
        const tt::TableKernel k{L.neighbours.data(), L.cost.data(), 1.0, bound};
        std::uniform_int_distribution<int> x(0, L.w - side), y(0, L.h - side);
        detail::Workspace ws;
        for (int i = 0; i < searches; ++i)
        {
            const CellIndex start = static_cast<CellIndex>(y(rng) * L.w + x(rng));
            const auto dist = tt::reference(L, start);
            const int gx = x(rng), gy = y(rng);
            std::vector<CellIndex> goals;
            double best = std::numeric_limits<double>::infinity();
            for (int dy = 0; dy < side; ++dy)
                for (int dx = 0; dx < side; ++dx)
                {
                    goals.push_back(static_cast<CellIndex>((gy + dy) * L.w + gx + dx));
                    best = std::min(best, dist[goals.back()]);
                }
            const auto lm = detail::landmarkHeuristic(set, {start}, goals);
            auto q = tt::request(L, {start}, goals, true);
            q.landmarks = &lm;
            q.heuristicExcess = detail::landmarkExcess(set);
            ws.reserve(L.neighbours.size());
            const auto r = detail::search(k, q, ws, ompl::base::plannerNonTerminatingCondition());
            SCOPED_TRACE(::testing::Message() << "start " << start << " goals at " << gx << "," << gy << " bound "
                                              << bound << " landmarks " << set.count());
            if (!std::isfinite(best))
            {
                EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
                continue;
            }
            ASSERT_EQ(r.outcome, detail::Outcome::FOUND);
            EXPECT_EQ(r.cost, best);
            const auto path = detail::tracePath(ws, L.w, r.goal);
            EXPECT_EQ(path.front(), start);
            EXPECT_EQ(tt::pathCost(L, path), r.cost);
        }
    }

    detail::LandmarkSet landmarks(const tt::Lattice &L, int count, const std::vector<CellIndex> &given = {})
    {
        const tt::TableKernel k{L.neighbours.data(), L.cost.data(), 1.0, 1.0};
        detail::LandmarkSet set;
        EXPECT_TRUE(
            detail::buildLandmarks(k, L.w, L.h, count, set, ompl::base::plannerNonTerminatingCondition(), given));
        return set;
    }
}  // namespace

TEST(Landmarks, ExactCostsAsymmetric)
{
    std::mt19937 rng(41);
    std::uniform_real_distribution<double> u(1.0, 6.0);
    for (int trial = 0; trial < 12; ++trial)
    {
        const auto L = tt::randomLattice(36, 28, rng, [&](std::mt19937 &r) { return u(r); });
        const auto set = landmarks(L, trial % 2 ? 16 : 8);
        EXPECT_FALSE(set.symmetric);
        EXPECT_GT(set.count(), 0);
        for (double bound : {1.0, 0.0})
        {
            expectExactWithLandmarks(L, set, rng, bound, 6, 1);
            expectExactWithLandmarks(L, set, rng, bound, 3, 3);
        }
    }
}

TEST(Landmarks, ExactCostsSymmetricAndFewCosts)
{
    std::mt19937 rng(42);
    const double costs[3] = {1.0, 1.5, 2.0};
    std::uniform_int_distribution<int> pick(0, 2);
    for (int trial = 0; trial < 12; ++trial)
    {
        auto L = tt::randomLattice(36, 28, rng, [&](std::mt19937 &r) { return costs[pick(r)]; });
        symmetrise(L);
        const auto set = landmarks(L, 8);
        EXPECT_TRUE(set.symmetric);
        EXPECT_EQ(set.stride, set.count());
        expectExactWithLandmarks(L, set, rng, 1.0, 6, 1);
        expectExactWithLandmarks(L, set, rng, 1.0, 3, 4);
    }
}

TEST(Landmarks, BlockedAndUnreachableLandmarks)
{
    std::mt19937 rng(43);
    std::uniform_real_distribution<double> u(1.0, 3.0);
    for (int trial = 0; trial < 8; ++trial)
    {
        auto L = tt::randomLattice(30, 30, rng, [&](std::mt19937 &r) { return u(r); });
        // A wall down column 15 with no gap: two parts no path joins.
        for (int y = 0; y < L.h; ++y)
            for (int x = 14; x <= 16; ++x)
                for (int d = 0; d < 8; ++d)
                {
                    const int nx = x + LATTICE_DX[d];
                    if ((x == 15) || (nx == 15))
                        L.neighbours[std::size_t(y) * L.w + x] &= static_cast<std::uint8_t>(~(1u << d));
                }
        // Landmarks: a cell of the wall (no edges), one on each side.
        const auto set = landmarks(L, 0, {CellIndex(15), CellIndex(3 * 30 + 2), CellIndex(27 * 30 + 27)});
        EXPECT_EQ(set.count(), 3);
        expectExactWithLandmarks(L, set, rng, 1.0, 10, 1);
        expectExactWithLandmarks(L, set, rng, 0.0, 10, 2);
        // Farthest-point landmarks stay in the seed's part: still exact everywhere.
        expectExactWithLandmarks(L, landmarks(L, 6), rng, 1.0, 10, 1);
    }
}

TEST(Landmarks, ConsistentEdgeByEdgeUpToTheExcess)
{
    std::mt19937 rng(44);
    std::uniform_real_distribution<double> u(1.0, 5.0);
    for (int trial = 0; trial < 6; ++trial)
    {
        const auto L = tt::randomLattice(25, 20, rng, [&](std::mt19937 &r) { return u(r); });
        const auto set = landmarks(L, 8);
        const double excess = detail::landmarkExcess(set);
        EXPECT_GT(excess, 0.0);
        std::uniform_int_distribution<CellIndex> cell(0, static_cast<CellIndex>(L.neighbours.size() - 1));
        const CellIndex goal = cell(rng);
        const auto lm = detail::landmarkHeuristic(set, {cell(rng)}, {goal});
        // The exact cost-to-go to the goal: the reference on the reversed lattice is not at hand,
        // so each cell's Dijkstra to the goal (small map).
        for (std::size_t a = 0; a < L.neighbours.size(); ++a)
        {
            const double ha = lm(CellIndex(a));
            const double toGoal = tt::reference(L, CellIndex(a))[goal];
            if (std::isfinite(toGoal))
            {
                // Admissible up to the excess: the goal's own stored values are rounded down too.
                EXPECT_LE(ha, toGoal + excess) << "cell " << a;
            }
            for (int d = 0; d < 8; ++d)
                if (L.neighbours[a] & (1u << d))
                {
                    const std::size_t b = std::size_t(long(a) + LATTICE_DY[d] * long(L.w) + LATTICE_DX[d]);
                    const double hb = lm(CellIndex(b));
                    if (std::isinf(ha) || std::isinf(hb))
                    {
                        // +inf only where no goal is reachable: then from a only if from b.
                        if (std::isinf(hb))
                        {
                            EXPECT_FALSE(std::isfinite(tt::reference(L, CellIndex(b))[goal]));
                        }
                        continue;
                    }
                    EXPECT_LE(ha - hb, L.cost[8 * a + d] + excess) << "edge " << a << " -> " << b;
                }
        }
    }
}

TEST(Landmarks, FarthestPointChoiceIsDeterministic)
{
    std::mt19937 rng(45);
    std::uniform_real_distribution<double> u(1.0, 2.0);
    const auto L = tt::randomLattice(40, 30, rng, [&](std::mt19937 &r) { return u(r); });
    const auto a = landmarks(L, 8), b = landmarks(L, 8);
    EXPECT_EQ(a.cells, b.cells);
    EXPECT_EQ(a.field, b.field);
    // Distinct cells, each with edges.
    auto cells = a.cells;
    std::sort(cells.begin(), cells.end());
    EXPECT_EQ(std::unique(cells.begin(), cells.end()), cells.end());
    for (CellIndex c : a.cells)
        EXPECT_NE(L.neighbours[c], 0);
}
