// The search core's queues against a plain binary-heap Dijkstra, on synthetic lattices whose
// edge costs come from a table: few costs (the per-cost FIFOs), continuous costs (Dinitz's
// buckets after the switch), near ties a float cannot tell apart (the hand-over to the buckets
// and their exact bounds), buckets whose entries span many pool chunks, and a cost range far
// beyond the bucket ring (its side chain).
#include <terraplan/ompl_ext/src/GridSearch.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <vector>

namespace
{
    using terraplan::objectives::CellIndex;
    using terraplan::objectives::LATTICE_DX;
    using terraplan::objectives::LATTICE_DY;
    namespace detail = terraplan::ompl_ext::detail;

    /** Edge costs from a table (8 per cell); the heuristic charges the least cost per step. */
    struct TableKernel
    {
        const std::uint8_t *neighbours;
        const double *cost;
        double least;

        std::uint8_t edges(CellIndex c) const { return neighbours[c]; }
        double edge(CellIndex a, CellIndex, int d) const { return cost[8 * static_cast<std::size_t>(a) + d]; }
        double heuristic(int x, int y, int gx, int gy) const
        {
            return least * std::max(std::abs(x - gx), std::abs(y - gy));
        }
        double minEdgeCost() const { return least; }
    };

    struct Lattice
    {
        int w, h;
        std::vector<std::uint8_t> neighbours;
        std::vector<double> cost;
    };

    /** A w x h lattice with a fifth of the cells blocked and each edge's cost from \e draw. */
    template <class Draw>
    Lattice randomLattice(int w, int h, std::mt19937 &rng, Draw draw)
    {
        Lattice L{w, h, std::vector<std::uint8_t>(std::size_t(w) * h, 0), std::vector<double>(8 * std::size_t(w) * h)};
        std::vector<bool> blocked(std::size_t(w) * h);
        std::bernoulli_distribution block(0.2);
        for (std::size_t i = 0; i < blocked.size(); ++i)
            blocked[i] = block(rng);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
            {
                const std::size_t c = std::size_t(y) * w + x;
                for (int d = 0; d < 8; ++d)
                {
                    const int nx = x + LATTICE_DX[d], ny = y + LATTICE_DY[d];
                    L.cost[8 * c + d] = draw(rng);
                    if (nx >= 0 && ny >= 0 && nx < w && ny < h && !blocked[c] && !blocked[std::size_t(ny) * w + nx])
                        L.neighbours[c] |= static_cast<std::uint8_t>(1u << d);
                }
            }
        return L;
    }

    /** The reference: every cell's cost from \e start by a textbook binary-heap Dijkstra. */
    std::vector<double> reference(const Lattice &L, CellIndex start)
    {
        std::vector<double> dist(L.neighbours.size(), std::numeric_limits<double>::infinity());
        using Item = std::pair<double, CellIndex>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
        dist[start] = 0.0;
        pq.push({0.0, start});
        while (!pq.empty())
        {
            const auto [g, c] = pq.top();
            pq.pop();
            if (g > dist[c])
                continue;
            for (int d = 0; d < 8; ++d)
                if (L.neighbours[c] & (1u << d))
                {
                    const CellIndex n = static_cast<CellIndex>(long(c) + LATTICE_DY[d] * long(L.w) + LATTICE_DX[d]);
                    const double ng = g + L.cost[8 * std::size_t(c) + d];
                    if (ng < dist[n])
                    {
                        dist[n] = ng;
                        pq.push({ng, n});
                    }
                }
        }
        return dist;
    }

    /** Both searches (Dijkstra, A*) from one start to many goals match the reference exactly,
        and the path each returns adds up to its cost. */
    void expectExact(const Lattice &L, std::mt19937 &rng, double least, int goals, long fixedStart = -1)
    {
        const TableKernel kernel{L.neighbours.data(), L.cost.data(), least};
        std::uniform_int_distribution<CellIndex> cell(0, static_cast<CellIndex>(L.neighbours.size() - 1));
        const CellIndex start = fixedStart >= 0 ? static_cast<CellIndex>(fixedStart) : cell(rng);
        const auto dist = reference(L, start);
        detail::Workspace ws;
        for (int i = 0; i < goals; ++i)
        {
            const CellIndex goal = cell(rng);
            for (bool informed : {false, true})
            {
                detail::Query q;
                q.width = L.w;
                q.height = L.h;
                q.starts.push_back(start);
                q.goals.push_back(goal);
                q.useHeuristic = informed;
                ws.reserve(L.neighbours.size());
                const auto r = detail::search(kernel, q, ws, ompl::base::plannerNonTerminatingCondition());
                SCOPED_TRACE(::testing::Message() << "start " << start << " goal " << goal << " A* " << informed);
                if (!std::isfinite(dist[goal]))
                {
                    EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
                    continue;
                }
                ASSERT_EQ(r.outcome, detail::Outcome::FOUND);
                EXPECT_EQ(r.cost, dist[goal]);
                const auto path = detail::tracePath(ws, L.w, r.goal);
                ASSERT_EQ(path.front(), start);
                double sum = 0.0;
                for (std::size_t k = 1; k < path.size(); ++k)
                {
                    const long step = long(path[k]) - long(path[k - 1]);
                    int d = 0;
                    while (LATTICE_DY[d] * long(L.w) + LATTICE_DX[d] != step)
                        ++d;
                    sum += L.cost[8 * std::size_t(path[k - 1]) + d];
                }
                EXPECT_EQ(sum, r.cost);
            }
        }
    }

    /** Both searches from one start to a block of \e side x \e side goal cells find the cheapest
        of them, and its path. */
    void expectCheapestGoal(const Lattice &L, std::mt19937 &rng, double least, int side, int searches)
    {
        const TableKernel kernel{L.neighbours.data(), L.cost.data(), least};
        std::uniform_int_distribution<int> x(0, L.w - side), y(0, L.h - side);
        detail::Workspace ws;
        for (int i = 0; i < searches; ++i)
        {
            const CellIndex start = static_cast<CellIndex>(y(rng) * L.w + x(rng));
            const auto dist = reference(L, start);
            const int gx = x(rng), gy = y(rng);
            std::vector<CellIndex> goals;
            double best = std::numeric_limits<double>::infinity();
            for (int dy = 0; dy < side; ++dy)
                for (int dx = 0; dx < side; ++dx)
                {
                    goals.push_back(static_cast<CellIndex>((gy + dy) * L.w + gx + dx));
                    best = std::min(best, dist[goals.back()]);
                }
            for (bool informed : {false, true})
            {
                detail::Query q;
                q.width = L.w;
                q.height = L.h;
                q.starts.push_back(start);
                q.goals = goals;
                q.useHeuristic = informed;
                ws.reserve(L.neighbours.size());
                const auto r = detail::search(kernel, q, ws, ompl::base::plannerNonTerminatingCondition());
                SCOPED_TRACE(::testing::Message()
                             << "start " << start << " goals at " << gx << "," << gy << " A* " << informed);
                if (!std::isfinite(best))
                {
                    EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
                    continue;
                }
                ASSERT_EQ(r.outcome, detail::Outcome::FOUND);
                EXPECT_EQ(r.cost, best);
                EXPECT_EQ(dist[r.goal], best);
                const auto path = detail::tracePath(ws, L.w, r.goal);
                EXPECT_EQ(path.front(), start);
                EXPECT_EQ(path.back(), r.goal);
            }
        }
    }

    /** Dijkstra's buckets alone, with \e CHUNK entries per pool chunk, as the search's queue. */
    template <std::uint32_t CHUNK>
    struct ChunkedBuckets
    {
        detail::BucketQueue<detail::CostEntry, CHUNK> buckets;
        bool empty() { return buckets.empty(); }
        detail::CostEntry pop() { return buckets.pop(); }
        bool improves(CellIndex cell, double g) const { return buckets.improves(cell, g); }
        detail::CostEntry cheapestGoal(const detail::CostEntry &popped) const { return buckets.cheapestGoal(popped); }
        void push(const detail::CostEntry &e, double) { buckets.push(e); }
    };

    /** Dijkstra on buckets of \e CHUNK-entry chunks from random starts to random goals matches
        the reference exactly. */
    template <std::uint32_t CHUNK>
    void expectExactOnChunks(const Lattice &L, std::mt19937 &rng, double least, int searches)
    {
        const TableKernel kernel{L.neighbours.data(), L.cost.data(), least};
        std::uniform_int_distribution<CellIndex> cell(0, static_cast<CellIndex>(L.neighbours.size() - 1));
        detail::Workspace ws;
        ChunkedBuckets<CHUNK> queue;
        for (int i = 0; i < searches; ++i)
        {
            const CellIndex start = cell(rng), goal = cell(rng);
            const auto dist = reference(L, start);
            detail::Query q;
            q.width = L.w;
            q.height = L.h;
            q.starts.push_back(start);
            q.goals.push_back(goal);
            ws.reserve(L.neighbours.size());
            queue.buckets.start(least, 0.0, ws.flags.get(), ws.bound.get());
            const auto r =
                detail::search<detail::CostEntry>(kernel, q, ws, queue, ompl::base::plannerNonTerminatingCondition());
            SCOPED_TRACE(::testing::Message() << "chunk " << CHUNK << " start " << start << " goal " << goal);
            if (!std::isfinite(dist[goal]))
                EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
            else
                EXPECT_EQ(r.cost, dist[goal]);
        }
    }
}  // namespace

TEST(SearchQueues, FewDistinctCostsUseTheFifos)
{
    std::mt19937 rng(11);
    const double costs[4] = {1.0, 1.5, 2.0, 7.25};
    std::uniform_int_distribution<int> pick(0, 3);
    for (int trial = 0; trial < 20; ++trial)
    {
        const auto L = randomLattice(30, 25, rng, [&](std::mt19937 &r) { return costs[pick(r)]; });
        expectExact(L, rng, 1.0, 5);
    }
}

TEST(SearchQueues, ContinuousCostsUseExactBuckets)
{
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(1.0, 4.0);
    for (int trial = 0; trial < 30; ++trial)
    {
        const auto L = randomLattice(40, 30, rng, [&](std::mt19937 &r) { return u(r); });
        expectExact(L, rng, 1.0, 5);
    }
}

TEST(SearchQueues, SwitchFromFewToManyCostsMidSearch)
{
    // Two costs in the left half, continuous costs in the right: the searches start on the left
    // and meet the 17th distinct cost part way, moving their queued entries to the buckets.
    std::mt19937 rng(15);
    const int w = 40, h = 30;
    std::uniform_real_distribution<double> u(1.0, 4.0);
    std::bernoulli_distribution coin(0.5);
    for (int trial = 0; trial < 30; ++trial)
    {
        int index = 0;  // which edge is drawn: 8 per cell, row by row
        const auto L = randomLattice(w, h, rng,
                                     [&](std::mt19937 &r)
                                     {
                                         const int x = (index++ / 8) % w;
                                         return x < w / 2 ? (coin(r) ? 1.0 : 1.5) : u(r);
                                     });
        const long start =
            std::uniform_int_distribution<long>(0, h - 1)(rng) * w + std::uniform_int_distribution<long>(0, w / 4)(rng);
        expectExact(L, rng, 1.0, 6, start);
    }
}

TEST(SearchQueues, NearTiesBelowFloatResolutionKeepTheCheaperEntry)
{
    // Costs 1 + k 1e-13: many paths to a cell differ by less than a float's resolution, so the
    // FIFOs' float bounds cannot tell their entries apart; the hand-over to the buckets and the
    // buckets' exact bounds must.
    std::mt19937 rng(13);
    std::uniform_int_distribution<int> k(0, 40);
    std::bernoulli_distribution diagonal(0.5);
    for (int trial = 0; trial < 30; ++trial)
    {
        const auto L =
            randomLattice(35, 35, rng, [&](std::mt19937 &r) { return (diagonal(r) ? 1.4 : 1.0) + k(r) * 1e-13; });
        expectExact(L, rng, 1.0, 6);
    }
}

TEST(SearchQueues, BucketsSpanningManyPoolChunks)
{
    // Costs within 1e-4 of 1 and 1.4 under a bound of 1: a bucket of width ~1 holds a whole
    // wavefront, hundreds of entries over many chunks, so chains of chunks, full last chunks
    // and chunks reused by later buckets all occur many times.
    std::mt19937 rng(16);
    std::uniform_real_distribution<double> u(0.0, 1e-4);
    std::bernoulli_distribution diagonal(0.5);
    for (int trial = 0; trial < 4; ++trial)
    {
        const auto L = randomLattice(120, 110, rng, [&](std::mt19937 &r) { return (diagonal(r) ? 1.4 : 1.0) + u(r); });
        expectExact(L, rng, 1.0, 4);
    }
}

TEST(SearchQueues, CheapestOfSeveralGoalsInOneBucket)
{
    // A row: 17 starts with edges of distinct costs (the 17th moves Dijkstra and A* to the
    // buckets), and one more start with two goal neighbours, 1.105 east (queued first) and 1.1
    // west. Both lie in one bucket of width ~1, served in arrival order: the search must still
    // return the cheaper goal.
    const int w = 40;
    Lattice L{w, 1, std::vector<std::uint8_t>(w, 0), std::vector<double>(8 * w, 1.0)};
    detail::Query q;
    q.width = w;
    q.height = 1;
    for (int i = 0; i < 17; ++i)
    {
        L.neighbours[2 * i] = 1u << 0;  // east
        L.cost[8 * 2 * i] = 10.0 + 0.1 * i;
        q.starts.push_back(static_cast<CellIndex>(2 * i));
    }
    L.neighbours[36] = (1u << 0) | (1u << 1);  // east to 37, west to 35
    L.cost[8 * 36 + 0] = 1.105;
    L.cost[8 * 36 + 1] = 1.1;
    q.starts.push_back(36);
    q.goals = {37, 35};
    const TableKernel kernel{L.neighbours.data(), L.cost.data(), 1.0};
    for (bool informed : {false, true})
    {
        detail::Workspace ws;
        ws.reserve(w);
        q.useHeuristic = informed;
        const auto r = detail::search(kernel, q, ws, ompl::base::plannerNonTerminatingCondition());
        ASSERT_EQ(r.outcome, detail::Outcome::FOUND) << "A* " << informed;
        EXPECT_EQ(r.goal, 35u) << "A* " << informed;
        EXPECT_EQ(r.cost, 1.1) << "A* " << informed;
        EXPECT_EQ(detail::tracePath(ws, w, r.goal), (std::vector<CellIndex>{36, 35})) << "A* " << informed;
    }
}

TEST(SearchQueues, CheapestOfAGoalRegion)
{
    // Continuous costs of small spread, so that a bucket holds many cells, and goal regions of
    // 3 x 3 and 6 x 6 cells: the cheapest goal cell, against the reference.
    std::mt19937 rng(18);
    std::uniform_real_distribution<double> u(1.0, 1.05);
    for (int trial = 0; trial < 10; ++trial)
    {
        const auto L = randomLattice(40, 30, rng, [&](std::mt19937 &r) { return u(r); });
        expectCheapestGoal(L, rng, 1.0, 3, 4);
        expectCheapestGoal(L, rng, 1.0, 6, 4);
    }
}

TEST(SearchQueues, BucketsWithTinyChunks)
{
    // The buckets alone with chunks of 2 and 4 entries: every few entries a chain moves to its
    // next chunk, last chunks are often full, and freed chunks come back in any order.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(1.0, 2.0);
    std::uniform_int_distribution<int> k(0, 40);
    for (int trial = 0; trial < 10; ++trial)
    {
        const auto continuous = randomLattice(40, 30, rng, [&](std::mt19937 &r) { return u(r); });
        const auto nearTies = randomLattice(40, 30, rng, [&](std::mt19937 &r) { return 1.0 + k(r) * 1e-13; });
        for (const Lattice *L : {&continuous, &nearTies})
        {
            expectExactOnChunks<2>(*L, rng, 1.0, 4);
            expectExactOnChunks<4>(*L, rng, 1.0, 4);
        }
    }
}

TEST(SearchQueues, CostRangeBeyondTheBucketRing)
{
    // Costs 1e4 .. 1e7 (log-uniform) under a loose bound of 1: buckets of width 1, so keys reach
    // far past the ring's 65536 buckets and wait in its side chain, in order.
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> e(4.0, 7.0);
    for (int trial = 0; trial < 15; ++trial)
    {
        const auto L = randomLattice(30, 30, rng, [&](std::mt19937 &r) { return std::pow(10.0, e(r)); });
        expectExact(L, rng, 1.0, 5);
    }
}
