// The binary heap (search/BinaryHeapQueue.h): its order, its float bounds, and weighted A*, the
// search it serves whatever the kernel states (keys not monotone).
#include "tests/ompl_ext/search/SearchLattices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace
{
    namespace tt = terraplan::tests;
    using tt::CellIndex;
    namespace detail = terraplan::ompl_ext::detail;
}  // namespace

TEST(BinaryHeapQueue, LowerKeyFirstThenLargerCost)
{
    std::vector<std::uint32_t> bound(8);
    detail::BinaryHeapQueue<detail::AStarEntry> q;
    q.setCells(bound.data());
    q.seed({{5.0, 0.0, 1, detail::START_DIR}});
    q.push({3.0, 1.0, 2, 0});
    q.push({3.0, 2.5, 3, 0});  // the same key, closer to the goal: first
    q.push({4.0, 1.0, 4, 0});
    std::vector<CellIndex> order;
    while (!q.empty())
        order.push_back(q.pop().cell);
    EXPECT_EQ(order, (std::vector<CellIndex>{3, 2, 4, 1}));
}

TEST(BinaryHeapQueue, FloatBoundsNeverUndercutTheExactCost)
{
    // A cost just above 1: its bound rounds up to the float above 1, never below the cost. So
    // that float does not improve on it, anything below the cost does, and the cost itself may
    // pass too (the float cannot tell; such a duplicate pops after the entry and is skipped).
    std::vector<std::uint32_t> bound(2);
    detail::BinaryHeapQueue<detail::DijkstraEntry> q;
    q.setCells(bound.data());
    const double g = 1.0 + 1e-12;
    q.push({g, 1, 0});
    EXPECT_FALSE(q.improves(1, static_cast<double>(std::nextafter(1.0f, 2.0f))));
    EXPECT_TRUE(q.improves(1, g));
    EXPECT_TRUE(q.improves(1, 1.0));
}

TEST(BinaryHeapQueue, WeightedAStarStaysWithinItsWeight)
{
    // Weighted A* (weight 2) on continuous costs, with and without a stated least edge cost: the
    // heap serves both; the cost lies between the optimum and twice it, and its path adds up.
    std::mt19937 rng(22);
    std::uniform_real_distribution<double> u(1.0, 3.0);
    detail::Workspace ws;
    for (int trial = 0; trial < 20; ++trial)
    {
        const auto L = tt::randomLattice(40, 30, rng, [&](std::mt19937 &r) { return u(r); });
        std::uniform_int_distribution<CellIndex> cell(0, static_cast<CellIndex>(L.neighbours.size() - 1));
        const CellIndex start = cell(rng), goal = cell(rng);
        const double optimum = tt::reference(L, start)[goal];
        for (double bound : {1.0, 0.0})
        {
            const tt::TableKernel kernel{L.neighbours.data(), L.cost.data(), 1.0, bound};
            auto q = tt::request(L, {start}, {goal}, true);
            q.heuristicWeight = 2.0;
            ws.reserve(L.neighbours.size());
            const auto r = detail::search(kernel, q, ws, ompl::base::plannerNonTerminatingCondition());
            SCOPED_TRACE(::testing::Message() << "trial " << trial << " bound " << bound);
            if (!std::isfinite(optimum))
            {
                EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
                continue;
            }
            ASSERT_EQ(r.outcome, detail::Outcome::FOUND);
            EXPECT_GE(r.cost, optimum);
            EXPECT_LE(r.cost, 2.0 * optimum);
            EXPECT_EQ(tt::pathCost(L, detail::tracePath(ws, L.w, r.goal)), r.cost);
        }
    }
}
