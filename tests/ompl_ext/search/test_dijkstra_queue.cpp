// Dijkstra's queue (search/DijkstraQueue.h): the exact cost as key, buckets from the first
// expansion on, the cheapest of the goals in the bucket served.
#include "tests/ompl_ext/search/SearchLattices.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
    namespace tt = terraplan::tests;
    using tt::CellIndex;
    namespace detail = terraplan::ompl_ext::detail;
}  // namespace

TEST(DijkstraQueue, ServesCostOrderBucketByBucket)
{
    std::vector<std::uint8_t> flags(8, detail::SEEN);
    std::vector<std::uint32_t> bound(8);
    detail::DijkstraQueue q;
    q.setCells(2.0, flags.data(), bound.data());  // buckets of width ~2
    q.seed({{0.0, 1, detail::START_DIR}});
    q.push({5.0, 2, 0});
    q.push({2.5, 3, 0});
    q.push({3.5, 4, 0});  // the bucket of 2.5: after it, in arrival order
    std::vector<CellIndex> order;
    while (!q.empty())
        order.push_back(q.pop().cell);
    EXPECT_EQ(order, (std::vector<CellIndex>{1, 3, 4, 2}));
}

TEST(DijkstraQueue, CheapestGoalOfTheBucketServed)
{
    // Goal cells 2 (cost 2.6, arrived first) and 3 (cost 2.2) in one bucket: when 2 pops, the
    // queue names 3.
    std::vector<std::uint8_t> flags(8, detail::SEEN);
    flags[2] |= detail::GOAL;
    flags[3] |= detail::GOAL;
    std::vector<std::uint32_t> bound(8);
    detail::DijkstraQueue q;
    q.setCells(2.0, flags.data(), bound.data());
    q.seed({{0.0, 1, detail::START_DIR}});
    ASSERT_FALSE(q.empty());
    EXPECT_EQ(q.pop().cell, 1u);
    q.push({2.6, 2, 0});
    q.push({2.2, 3, 1});
    ASSERT_FALSE(q.empty());
    const auto first = q.pop();
    EXPECT_EQ(first.cell, 2u);
    EXPECT_EQ(q.cheapestGoal(first).cell, 3u);
    EXPECT_EQ(q.cheapestGoal(first).f, 2.2);
}
