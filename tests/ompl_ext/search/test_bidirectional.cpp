// Bidirectional Dijkstra (search/Bidirectional.h) against the textbook Dijkstra: random lattices
// with asymmetric costs and asymmetric edge masks, few distinct costs (ties), several starts and
// goal blocks, unreachable goals, a start that is a goal; the path adds up to the cost.
#include "tests/ompl_ext/search/SearchLattices.h"

#include <terraplan/ompl_ext/src/search/Bidirectional.h>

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

    void dropDirectedEdges(tt::Lattice &L, std::mt19937 &rng)
    {
        std::bernoulli_distribution drop(0.2);
        for (auto &m : L.neighbours)
            for (int d = 0; d < 8; ++d)
                if ((m & (1u << d)) && drop(rng))
                    m = static_cast<std::uint8_t>(m & ~(1u << d));
    }

    /** Bidirectional searches from \e starts random starts to blocks of side x side goals. */
    void expectExact(const tt::Lattice &L, std::mt19937 &rng, int searches, int startCount, int side)
    {
        const tt::TableKernel k{L.neighbours.data(), L.cost.data(), 1.0, 1.0};
        std::uniform_int_distribution<int> x(0, L.w - side), y(0, L.h - side);
        std::uniform_int_distribution<CellIndex> cell(0, static_cast<CellIndex>(L.neighbours.size() - 1));
        detail::Workspace ws;
        for (int i = 0; i < searches; ++i)
        {
            std::vector<CellIndex> starts;
            std::vector<double> best(L.neighbours.size(), std::numeric_limits<double>::infinity());
            for (int s = 0; s < startCount; ++s)
            {
                starts.push_back(cell(rng));
                const auto d = tt::reference(L, starts.back());
                for (std::size_t c = 0; c < best.size(); ++c)
                    best[c] = std::min(best[c], d[c]);
            }
            const int gx = x(rng), gy = y(rng);
            std::vector<CellIndex> goals;
            double expected = std::numeric_limits<double>::infinity();
            for (int dy = 0; dy < side; ++dy)
                for (int dx = 0; dx < side; ++dx)
                {
                    goals.push_back(static_cast<CellIndex>((gy + dy) * L.w + gx + dx));
                    expected = std::min(expected, best[goals.back()]);
                }
            ws.reserve(L.neighbours.size());
            auto q = tt::request(L, starts, goals, true);
            q.bidirectional = true;
            const auto r = detail::bidirectionalSearch(k, q, ws, ompl::base::plannerNonTerminatingCondition());
            SCOPED_TRACE(::testing::Message() << "search " << i << " goals at " << gx << "," << gy);
            if (!std::isfinite(expected))
            {
                EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
                continue;
            }
            ASSERT_EQ(r.outcome, detail::Outcome::FOUND);
            EXPECT_NEAR(r.cost, expected, 1e-12 * expected);
            ASSERT_FALSE(r.path.empty());
            EXPECT_NE(std::find(starts.begin(), starts.end(), r.path.front()), starts.end());
            EXPECT_NE(std::find(goals.begin(), goals.end(), r.path.back()), goals.end());
            EXPECT_EQ(r.goal, r.path.back());
            EXPECT_EQ(tt::pathCost(L, r.path), r.cost);
        }
    }
}  // namespace

TEST(Bidirectional, ContinuousAsymmetricCostsAndMasks)
{
    std::mt19937 rng(61);
    std::uniform_real_distribution<double> u(1.0, 4.0);
    for (int trial = 0; trial < 30; ++trial)
    {
        auto L = tt::randomLattice(40, 30, rng, [&](std::mt19937 &r) { return u(r); });
        if (trial % 2)
            dropDirectedEdges(L, rng);
        expectExact(L, rng, 4, 1, 1);
        expectExact(L, rng, 2, 3, 3);
    }
}

TEST(Bidirectional, FewDistinctCostsExactlyEqual)
{
    // Sums of these costs are exact in doubles: the cost must be the reference's to the bit.
    std::mt19937 rng(62);
    const double costs[4] = {1.0, 1.5, 2.0, 7.25};
    std::uniform_int_distribution<int> pick(0, 3);
    detail::Workspace ws;
    for (int trial = 0; trial < 30; ++trial)
    {
        auto L = tt::randomLattice(3 + trial, 25, rng, [&](std::mt19937 &r) { return costs[pick(r)]; });
        const tt::TableKernel k{L.neighbours.data(), L.cost.data(), 1.0, 1.0};
        std::uniform_int_distribution<CellIndex> cell(0, static_cast<CellIndex>(L.neighbours.size() - 1));
        for (int i = 0; i < 5; ++i)
        {
            const CellIndex s = cell(rng), g = i == 0 ? s : cell(rng);
            const auto dist = tt::reference(L, s);
            ws.reserve(L.neighbours.size());
            const auto r = detail::bidirectionalSearch(k, tt::request(L, {s}, {g}, true), ws,
                                                       ompl::base::plannerNonTerminatingCondition());
            if (!std::isfinite(dist[g]))
            {
                EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
                continue;
            }
            ASSERT_EQ(r.outcome, detail::Outcome::FOUND);
            EXPECT_EQ(r.cost, dist[g]) << "trial " << trial << " start " << s << " goal " << g;
            EXPECT_EQ(tt::pathCost(L, r.path), dist[g]);
            if (s == g)
            {
                EXPECT_EQ(r.path.size(), 1u);
            }
        }
    }
}
