// A*'s queue (search/AStarQueue.h): buckets on the heuristic weakened by the slack, seeded at
// the least weakened key of the starts.
#include "tests/ompl_ext/search/SearchLattices.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
    namespace tt = terraplan::tests;
    using tt::CellIndex;
    namespace detail = terraplan::ompl_ext::detail;
}  // namespace

TEST(AStarQueue, ServesTheWeakenedKey)
{
    // Slack 1/2, least edge cost 1 (buckets of width ~1/2). Keys f = g + h weaken to g + h/2:
    // the start (f 2, g 0) -> 1, (f 3, g 2) -> 2.5, (f 3.4, g 0.2) -> 1.8: the last is served
    // before the second, the other way round from their keys f.
    std::vector<std::uint8_t> flags(8, detail::SEEN);
    std::vector<std::uint32_t> bound(8);
    detail::AStarQueue q;
    q.setCells(1.0, 0.5, flags.data(), bound.data());
    q.seed({{2.0, 0.0, 1, detail::START_DIR}});
    q.push({3.0, 2.0, 2, 0});
    q.push({3.4, 0.2, 3, 0});
    std::vector<CellIndex> order;
    std::vector<double> keys;
    while (!q.empty())
    {
        const auto e = q.pop();
        order.push_back(e.cell);
        keys.push_back(e.f);
    }
    EXPECT_EQ(order, (std::vector<CellIndex>{1, 3, 2}));
    EXPECT_EQ(keys, (std::vector<double>{1.0, 0.2 + 0.5 * (3.4 - 0.2), 2.5}));  // as the queue rounds
}

TEST(AStarQueue, SeedsAtTheLeastStartKey)
{
    // Two starts, the first of far larger key: the lesser is served first. Had the first set the
    // buckets' beginning, the second would be filed into that first bucket, after it.
    std::vector<std::uint8_t> flags(8, detail::SEEN);
    std::vector<std::uint32_t> bound(8);
    detail::AStarQueue q;
    q.setCells(1.0, 1.0 / 64.0, flags.data(), bound.data());
    q.seed({{640.0, 0.0, 1, detail::START_DIR}, {6.4, 0.0, 2, detail::START_DIR}});
    ASSERT_FALSE(q.empty());
    EXPECT_EQ(q.pop().cell, 2u);
    ASSERT_FALSE(q.empty());
    EXPECT_EQ(q.pop().cell, 1u);
    EXPECT_TRUE(q.empty());
}
