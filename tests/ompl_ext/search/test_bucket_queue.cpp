// Dinitz's buckets (search/BucketQueue.h): the order they serve, stale entries, and exact
// searches on them over many pool chunks, over 2- and 4-entry chunks, and over a cost range far
// beyond the bucket ring (its side chain).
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

    /** Dijkstra's buckets alone, with \e CHUNK entries per pool chunk, as the search's queue. */
    template <std::uint32_t CHUNK>
    struct ChunkedBuckets
    {
        detail::BucketQueue<detail::DijkstraEntry, CHUNK> buckets;
        double least;
        std::uint8_t *flags;
        std::uint32_t *bound;
        void seed(const std::vector<detail::DijkstraEntry> &starts)
        {
            buckets.start(least, 0.0, flags, bound);
            for (const auto &s : starts)
                buckets.push(s);
        }
        bool empty() { return buckets.empty(); }
        detail::DijkstraEntry pop() { return buckets.pop(); }
        bool improves(CellIndex cell, double g) const { return buckets.improves(cell, g); }
        detail::DijkstraEntry cheapestGoal(const detail::DijkstraEntry &popped) const
        {
            return buckets.cheapestGoal(popped);
        }
        void push(const detail::DijkstraEntry &e) { buckets.push(e); }
    };

    /** Dijkstra on buckets of \e CHUNK-entry chunks from random starts to random goals matches
        the reference exactly. */
    template <std::uint32_t CHUNK>
    void expectExactOnChunks(const tt::Lattice &L, std::mt19937 &rng, double least, int searches)
    {
        const tt::TableKernel kernel{L.neighbours.data(), L.cost.data(), least, least};
        std::uniform_int_distribution<CellIndex> cell(0, static_cast<CellIndex>(L.neighbours.size() - 1));
        detail::Workspace ws;
        ws.reserve(L.neighbours.size());
        ChunkedBuckets<CHUNK> queue{{}, least, ws.flags.get(), ws.bound.get()};
        for (int i = 0; i < searches; ++i)
        {
            const CellIndex start = cell(rng), goal = cell(rng);
            const auto dist = tt::reference(L, start);
            ws.reserve(L.neighbours.size());
            const auto r = detail::search<detail::DijkstraEntry>(kernel, tt::request(L, {start}, {goal}, false), ws,
                                                                 queue, ompl::base::plannerNonTerminatingCondition());
            SCOPED_TRACE(::testing::Message() << "chunk " << CHUNK << " start " << start << " goal " << goal);
            if (!std::isfinite(dist[goal]))
                EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
            else
                EXPECT_EQ(r.cost, dist[goal]);
        }
    }
}  // namespace

TEST(BucketQueue, ServesBucketsInKeyOrderAndEachInArrivalOrder)
{
    // Width just under 1: keys 0.5 and 0.2 share bucket 1 (served in arrival order), 3.5 comes
    // after 2.1, and a cell queued again with a lower cost leaves its first entry stale.
    std::vector<std::uint8_t> flags(8, detail::SEEN);
    std::vector<std::uint32_t> bound(8);
    detail::BucketQueue<detail::DijkstraEntry, 4> q;
    q.start(1.0, 0.0, flags.data(), bound.data());
    q.push({3.5, 1, 0});
    q.push({0.5, 2, 0});
    q.push({2.1, 3, 0});
    q.push({0.2, 4, 0});
    EXPECT_TRUE(q.improves(1, 3.4));
    EXPECT_FALSE(q.improves(1, 3.5));
    q.push({1.5, 1, 1});  // cell 1 again, cheaper: its entry at 3.5 is stale now
    std::vector<CellIndex> order;
    std::vector<double> keys;
    while (!q.empty())
    {
        const auto e = q.pop();
        order.push_back(e.cell);
        keys.push_back(e.f);
    }
    EXPECT_EQ(order, (std::vector<CellIndex>{2, 4, 1, 3}));
    EXPECT_EQ(keys, (std::vector<double>{0.5, 0.2, 1.5, 2.1}));
}

TEST(BucketQueue, KeysBeyondTheRingWaitInTheSideChain)
{
    // Width ~1 and keys up to 10^6: far past the ring's MAX_RING buckets, yet served in order.
    const std::size_t n = 200;
    std::vector<std::uint8_t> flags(n, detail::SEEN);
    std::vector<std::uint32_t> bound(n);
    detail::BucketQueue<detail::DijkstraEntry, 8> q;
    q.start(1.0, 0.0, flags.data(), bound.data());
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> e(0.0, 6.0);
    for (CellIndex c = 0; c < n; ++c)
        q.push({std::pow(10.0, e(rng)), c, 0});
    double last = -1.0;
    std::size_t popped = 0;
    while (!q.empty())
    {
        const double f = q.pop().f;
        EXPECT_GT(f, last - 1.0) << "a key more than one bucket below the last";
        last = std::max(last, f);
        ++popped;
    }
    EXPECT_EQ(popped, n);
}

TEST(BucketQueue, BucketsSpanningManyPoolChunks)
{
    // Costs within 1e-4 of 1 and 1.4 under a bound of 1: a bucket of width ~1 holds a whole
    // wavefront, hundreds of entries over many chunks, so chains of chunks, full last chunks
    // and chunks reused by later buckets all occur many times.
    std::mt19937 rng(16);
    std::uniform_real_distribution<double> u(0.0, 1e-4);
    std::bernoulli_distribution diagonal(0.5);
    for (int trial = 0; trial < 4; ++trial)
    {
        const auto L =
            tt::randomLattice(120, 110, rng, [&](std::mt19937 &r) { return (diagonal(r) ? 1.4 : 1.0) + u(r); });
        tt::expectExact(L, rng, 1.0, 1.0, 4);
    }
}

TEST(BucketQueue, TinyChunks)
{
    // The buckets alone with chunks of 2 and 4 entries: every few entries a chain moves to its
    // next chunk, last chunks are often full, and freed chunks come back in any order.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(1.0, 2.0);
    std::uniform_int_distribution<int> k(0, 40);
    for (int trial = 0; trial < 10; ++trial)
    {
        const auto continuous = tt::randomLattice(40, 30, rng, [&](std::mt19937 &r) { return u(r); });
        const auto nearTies = tt::randomLattice(40, 30, rng, [&](std::mt19937 &r) { return 1.0 + k(r) * 1e-13; });
        for (const tt::Lattice *L : {&continuous, &nearTies})
        {
            expectExactOnChunks<2>(*L, rng, 1.0, 4);
            expectExactOnChunks<4>(*L, rng, 1.0, 4);
        }
    }
}

TEST(BucketQueue, CostRangeBeyondTheBucketRing)
{
    // Costs 1e4 .. 1e7 (log-uniform) under a loose bound of 1: buckets of width 1, so keys reach
    // far past the ring's 65536 buckets and wait in its side chain, in order.
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> e(4.0, 7.0);
    for (int trial = 0; trial < 15; ++trial)
    {
        const auto L = tt::randomLattice(30, 30, rng, [&](std::mt19937 &r) { return std::pow(10.0, e(r)); });
        tt::expectExact(L, rng, 1.0, 1.0, 5);
    }
}
