// The search core (search/GridSearch.h) against a textbook binary-heap Dijkstra, through the
// queue it picks: Dinitz's buckets when the kernel states a positive least edge cost (bound 1),
// the binary heap when it states none (bound 0). Few distinct costs, continuous costs, both in
// one lattice, near ties a float cannot tell apart, several starts, the cheapest of several
// goals, and a termination condition that fires.
#include "tests/ompl_ext/search/SearchLattices.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

namespace
{
    namespace tt = terraplan::tests;
    using tt::CellIndex;
    namespace detail = terraplan::ompl_ext::detail;

    constexpr double BUCKETS = 1.0;  ///< the kernel's least edge cost: the buckets serve
    constexpr double HEAP = 0.0;     ///< none stated: the binary heap serves
}  // namespace

TEST(GridSearch, FewDistinctCosts)
{
    std::mt19937 rng(11);
    const double costs[4] = {1.0, 1.5, 2.0, 7.25};
    std::uniform_int_distribution<int> pick(0, 3);
    for (int trial = 0; trial < 20; ++trial)
    {
        const auto L = tt::randomLattice(30, 25, rng, [&](std::mt19937 &r) { return costs[pick(r)]; });
        for (double bound : {BUCKETS, HEAP})
            tt::expectExact(L, rng, 1.0, bound, 5);
    }
}

TEST(GridSearch, ContinuousCosts)
{
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(1.0, 4.0);
    for (int trial = 0; trial < 30; ++trial)
    {
        const auto L = tt::randomLattice(40, 30, rng, [&](std::mt19937 &r) { return u(r); });
        for (double bound : {BUCKETS, HEAP})
            tt::expectExact(L, rng, 1.0, bound, 5);
    }
}

TEST(GridSearch, FewCostsInOneHalfContinuousInTheOther)
{
    std::mt19937 rng(15);
    const int w = 40, h = 30;
    std::uniform_real_distribution<double> u(1.0, 4.0);
    std::bernoulli_distribution coin(0.5);
    for (int trial = 0; trial < 30; ++trial)
    {
        int index = 0;  // which edge is drawn: 8 per cell, row by row
        const auto L = tt::randomLattice(w, h, rng,
                                         [&](std::mt19937 &r)
                                         {
                                             const int x = (index++ / 8) % w;
                                             return x < w / 2 ? (coin(r) ? 1.0 : 1.5) : u(r);
                                         });
        const long start =
            std::uniform_int_distribution<long>(0, h - 1)(rng) * w + std::uniform_int_distribution<long>(0, w / 4)(rng);
        tt::expectExact(L, rng, 1.0, BUCKETS, 6, start);
    }
}

TEST(GridSearch, NearTiesBelowFloatResolutionKeepTheCheaperEntry)
{
    // Costs 1 + k 1e-13: many paths to a cell differ by less than a float's resolution. The
    // buckets compare exact doubles; the heap's float bounds let equal-looking entries through,
    // which its exact order then serves cheapest first.
    std::mt19937 rng(13);
    std::uniform_int_distribution<int> k(0, 40);
    std::bernoulli_distribution diagonal(0.5);
    for (int trial = 0; trial < 30; ++trial)
    {
        const auto L =
            tt::randomLattice(35, 35, rng, [&](std::mt19937 &r) { return (diagonal(r) ? 1.4 : 1.0) + k(r) * 1e-13; });
        for (double bound : {BUCKETS, HEAP})
            tt::expectExact(L, rng, 1.0, bound, 6);
    }
}

TEST(GridSearch, SeveralStartsOfDifferentHeuristic)
{
    // A* seeds its buckets at the least weakened key of the starts: a far start queued first must
    // not hide a nearer one. Every start is at cost 0, so the answer is the least over starts.
    std::mt19937 rng(19);
    std::uniform_real_distribution<double> u(1.0, 3.0);
    std::uniform_int_distribution<CellIndex> cell(0, 40 * 30 - 1);
    detail::Workspace ws;
    for (int trial = 0; trial < 20; ++trial)
    {
        const auto L = tt::randomLattice(40, 30, rng, [&](std::mt19937 &r) { return u(r); });
        const std::vector<CellIndex> starts{cell(rng), cell(rng), cell(rng)};
        const CellIndex goal = cell(rng);
        double best = std::numeric_limits<double>::infinity();
        for (CellIndex s : starts)
            best = std::min(best, tt::reference(L, s)[goal]);
        const tt::TableKernel kernel{L.neighbours.data(), L.cost.data(), 1.0, BUCKETS};
        for (bool informed : {false, true})
        {
            ws.reserve(L.neighbours.size());
            const auto r = detail::search(kernel, tt::request(L, starts, {goal}, informed), ws,
                                          ompl::base::plannerNonTerminatingCondition());
            SCOPED_TRACE(::testing::Message() << "trial " << trial << " A* " << informed);
            if (!std::isfinite(best))
            {
                EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
                continue;
            }
            ASSERT_EQ(r.outcome, detail::Outcome::FOUND);
            EXPECT_EQ(r.cost, best);
            const auto path = detail::tracePath(ws, L.w, r.goal);
            EXPECT_EQ(tt::reference(L, path.front())[goal], best);
            EXPECT_EQ(tt::pathCost(L, path), r.cost);
        }
    }
}

TEST(GridSearch, CheapestOfSeveralGoalsInOneBucket)
{
    // A row: one start with two goal neighbours, 1.105 east (queued first) and 1.1 west. Both lie
    // in one bucket of width ~1, served in arrival order: the search must still return the
    // cheaper goal (as must the heap, which pops it first).
    const int w = 5;
    tt::Lattice L{w, 1, std::vector<std::uint8_t>(w, 0), std::vector<double>(8 * w, 1.0)};
    L.neighbours[2] = (1u << 0) | (1u << 1);  // east to 3, west to 1
    L.cost[8 * 2 + 0] = 1.105;
    L.cost[8 * 2 + 1] = 1.1;
    for (double bound : {BUCKETS, HEAP})
        for (bool informed : {false, true})
        {
            const tt::TableKernel kernel{L.neighbours.data(), L.cost.data(), 1.0, bound};
            detail::Workspace ws;
            ws.reserve(w);
            const auto r = detail::search(kernel, tt::request(L, {2}, {3, 1}, informed), ws,
                                          ompl::base::plannerNonTerminatingCondition());
            SCOPED_TRACE(::testing::Message() << "A* " << informed << " bound " << bound);
            ASSERT_EQ(r.outcome, detail::Outcome::FOUND);
            EXPECT_EQ(r.goal, 1u);
            EXPECT_EQ(r.cost, 1.1);
            EXPECT_EQ(detail::tracePath(ws, w, r.goal), (std::vector<CellIndex>{2, 1}));
        }
}

TEST(GridSearch, CheapestOfAGoalRegion)
{
    // Continuous costs of small spread, so that a bucket holds many cells, and goal regions of
    // 3 x 3 and 6 x 6 cells: the cheapest goal cell, against the reference.
    std::mt19937 rng(18);
    std::uniform_real_distribution<double> u(1.0, 1.05);
    for (int trial = 0; trial < 10; ++trial)
    {
        const auto L = tt::randomLattice(40, 30, rng, [&](std::mt19937 &r) { return u(r); });
        for (double bound : {BUCKETS, HEAP})
        {
            tt::expectCheapestGoal(L, rng, 1.0, bound, 3, 4);
            tt::expectCheapestGoal(L, rng, 1.0, bound, 6, 4);
        }
    }
}

TEST(GridSearch, TerminationConditionIsAskedEveryCheckInterval)
{
    // A 50 x 50 lattice cut in two by its column 25, the goal on the far side: with a condition
    // that is true from the start, the search stops after exactly checkInterval expansions.
    const int w = 50, h = 50;
    tt::Lattice L{w, h, std::vector<std::uint8_t>(std::size_t(w) * h, 0),
                  std::vector<double>(8 * std::size_t(w) * h, 1.0)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int d = 0; d < 8; ++d)
            {
                const int nx = x + terraplan::objectives::LATTICE_DX[d], ny = y + terraplan::objectives::LATTICE_DY[d];
                if (nx >= 0 && ny >= 0 && nx < w && ny < h && x != 25 && nx != 25)
                    L.neighbours[std::size_t(y) * w + x] |= static_cast<std::uint8_t>(1u << d);
            }
    const CellIndex goal = 25 * w + 40;
    for (double bound : {BUCKETS, HEAP})
        for (bool informed : {false, true})
        {
            const tt::TableKernel kernel{L.neighbours.data(), L.cost.data(), 1.0, bound};
            detail::Workspace ws;
            ws.reserve(L.neighbours.size());
            auto q = tt::request(L, {0}, {goal}, informed);
            q.checkInterval = 100;
            SCOPED_TRACE(::testing::Message() << "A* " << informed << " bound " << bound);
            const auto stopped =
                detail::search(kernel, q, ws, ompl::base::PlannerTerminationCondition([] { return true; }));
            EXPECT_EQ(stopped.outcome, detail::Outcome::TERMINATED);
            EXPECT_EQ(stopped.expansions, 100u);
            ws.reserve(L.neighbours.size());
            const auto whole = detail::search(kernel, q, ws, ompl::base::plannerNonTerminatingCondition());
            EXPECT_EQ(whole.outcome, detail::Outcome::EXHAUSTED);
            EXPECT_EQ(whole.expansions, 25u * h);  // the start's side, every cell once
        }
}
