// Cost fields (search/CostField.h) against a textbook binary-heap Dijkstra (SearchLattices.h):
// from the sources and to them (on the reversed lattice), asymmetric costs and asymmetric edge
// masks, one and several sources, the bucket queue (a stated least edge cost) and the binary heap
// (none), double and float storage, parent directions that add up to the costs, and a termination
// condition that stops it.
#include "tests/ompl_ext/search/SearchLattices.h"

#include <terraplan/ompl_ext/src/search/CostField.h>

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

    long offset(const tt::Lattice &L, int d)
    {
        return LATTICE_DY[d] * long(L.w) + LATTICE_DX[d];
    }

    /** The lattice with every edge a -> b turned into b -> a (same cost). */
    tt::Lattice reversed(const tt::Lattice &L)
    {
        tt::Lattice R{L.w, L.h, std::vector<std::uint8_t>(L.neighbours.size(), 0), std::vector<double>(L.cost.size())};
        for (std::size_t a = 0; a < L.neighbours.size(); ++a)
            for (int d = 0; d < 8; ++d)
                if (L.neighbours[a] & (1u << d))
                {
                    const std::size_t b = std::size_t(long(a) + offset(L, d));
                    const int o = detail::oppositeDirection(d);
                    R.neighbours[b] |= static_cast<std::uint8_t>(1u << o);
                    R.cost[8 * b + o] = L.cost[8 * a + d];
                }
        return R;
    }

    /** Drop about a quarter of the directed edges: the masks are no longer symmetric. */
    void dropDirectedEdges(tt::Lattice &L, std::mt19937 &rng)
    {
        std::bernoulli_distribution drop(0.25);
        for (auto &m : L.neighbours)
            for (int d = 0; d < 8; ++d)
                if ((m & (1u << d)) && drop(rng))
                    m = static_cast<std::uint8_t>(m & ~(1u << d));
    }

    /** The reference multi-source field: the least of the single-source references. */
    std::vector<double> referenceField(const tt::Lattice &L, const std::vector<CellIndex> &sources)
    {
        std::vector<double> best(L.neighbours.size(), std::numeric_limits<double>::infinity());
        for (CellIndex s : sources)
        {
            const auto d = tt::reference(L, s);
            for (std::size_t c = 0; c < best.size(); ++c)
                best[c] = std::min(best[c], d[c]);
        }
        return best;
    }

    /** The field of \e L in \e dir from \e sources matches the reference exactly (double) or
        as the largest float below it (float), and its parents add up to it. */
    template <class Value>
    void expectField(const tt::Lattice &L, const std::vector<CellIndex> &sources, detail::FieldDirection dir,
                     double bound)
    {
        const tt::TableKernel k{L.neighbours.data(), L.cost.data(), 0.0, bound};
        const bool back = dir == detail::FieldDirection::TO_SOURCES;
        const auto ref = referenceField(back ? reversed(L) : L, sources);
        std::vector<Value> cost(L.neighbours.size());
        std::vector<std::uint8_t> parent(L.neighbours.size());
        std::uint64_t expansions = 0;
        ASSERT_TRUE(detail::costField(k, L.w, L.h, sources, dir, cost.data(), parent.data(),
                                      ompl::base::plannerNonTerminatingCondition(), &expansions));
        std::uint64_t reached = 0;
        for (std::size_t c = 0; c < cost.size(); ++c)
        {
            SCOPED_TRACE(::testing::Message() << "cell " << c << " back " << back << " bound " << bound);
            if (!std::isfinite(ref[c]))
            {
                EXPECT_TRUE(std::isinf(cost[c]));
                EXPECT_EQ(parent[c], 0xFF);
                continue;
            }
            ++reached;
            EXPECT_EQ(cost[c], detail::roundDownTo<Value>(ref[c]));
            EXPECT_LE(static_cast<double>(cost[c]), ref[c]);
            // Follow the parents to a source, adding the edge costs in the field's direction.
            double sum = 0.0;
            std::size_t at = c;
            int steps = 0;
            while (parent[at] != 0xFF && steps <= int(cost.size()))
            {
                const int d = parent[at];
                if (back)
                {
                    // the next step towards the sources: the edge at -> next
                    ASSERT_TRUE(L.neighbours[at] & (1u << d));
                    sum += L.cost[8 * at + d];
                    at = std::size_t(long(at) + offset(L, d));
                }
                else
                {
                    // reached from the parent by direction d: the edge parent -> at
                    const std::size_t p = std::size_t(long(at) - offset(L, d));
                    ASSERT_TRUE(L.neighbours[p] & (1u << d));
                    sum += L.cost[8 * p + d];
                    at = p;
                }
                ++steps;
            }
            EXPECT_NE(std::find(sources.begin(), sources.end(), CellIndex(at)), sources.end());
            EXPECT_NEAR(sum, ref[c], 1e-9 * (1.0 + ref[c]));
        }
        EXPECT_EQ(expansions, reached);
    }
}  // namespace

TEST(CostField, BothDirectionsAsymmetricCostsAndMasks)
{
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(1.0, 4.0);
    std::uniform_int_distribution<int> count(1, 4);
    for (int trial = 0; trial < 16; ++trial)
    {
        auto L = tt::randomLattice(33, 27, rng, [&](std::mt19937 &r) { return u(r); });
        if (trial % 2)
            dropDirectedEdges(L, rng);
        std::uniform_int_distribution<CellIndex> cell(0, static_cast<CellIndex>(L.neighbours.size() - 1));
        std::vector<CellIndex> sources;
        for (int i = count(rng); i > 0; --i)
            sources.push_back(cell(rng));
        for (auto dir : {detail::FieldDirection::FROM_SOURCES, detail::FieldDirection::TO_SOURCES})
            for (double bound : {1.0, 0.0})
            {
                expectField<double>(L, sources, dir, bound);
                expectField<float>(L, sources, dir, bound);
            }
    }
}

TEST(CostField, FewDistinctCostsTies)
{
    std::mt19937 rng(32);
    const double costs[3] = {1.0, 1.5, 2.0};
    std::uniform_int_distribution<int> pick(0, 2);
    for (int trial = 0; trial < 8; ++trial)
    {
        auto L = tt::randomLattice(40, 20, rng, [&](std::mt19937 &r) { return costs[pick(r)]; });
        dropDirectedEdges(L, rng);
        const std::vector<CellIndex> sources{CellIndex(trial * 37), CellIndex(799 - trial)};
        for (auto dir : {detail::FieldDirection::FROM_SOURCES, detail::FieldDirection::TO_SOURCES})
            expectField<double>(L, sources, dir, 1.0);
    }
}

TEST(CostField, TerminationLeavesAPartialField)
{
    std::mt19937 rng(33);
    std::uniform_real_distribution<double> u(1.0, 2.0);
    tt::Lattice L = tt::randomLattice(200, 200, rng, [&](std::mt19937 &r) { return u(r); });
    // No blocked cells: every cell is reachable, far more than one termination check apart.
    for (int y = 0; y < L.h; ++y)
        for (int x = 0; x < L.w; ++x)
        {
            std::uint8_t m = 0;
            for (int d = 0; d < 8; ++d)
            {
                const int nx = x + LATTICE_DX[d], ny = y + LATTICE_DY[d];
                if (nx >= 0 && ny >= 0 && nx < L.w && ny < L.h)
                    m |= static_cast<std::uint8_t>(1u << d);
            }
            L.neighbours[std::size_t(y) * L.w + x] = m;
        }
    const tt::TableKernel k{L.neighbours.data(), L.cost.data(), 0.0, 1.0};
    std::vector<float> cost(L.neighbours.size());
    std::uint64_t expansions = 0;
    EXPECT_FALSE(detail::costField(k, L.w, L.h, {CellIndex(20100)}, detail::FieldDirection::TO_SOURCES, cost.data(),
                                   nullptr, ompl::base::PlannerTerminationCondition([] { return true; }), &expansions));
    EXPECT_EQ(expansions, 4096u);
    EXPECT_EQ(std::count_if(cost.begin(), cost.end(), [](float v) { return std::isfinite(v); }), 4096);
}

TEST(CostField, RoundDownIsTheLargestFloatBelow)
{
    std::mt19937 rng(34);
    std::uniform_real_distribution<double> u(0.0, 1e6);
    for (int i = 0; i < 10000; ++i)
    {
        const double v = u(rng);
        const float f = detail::roundDownTo<float>(v);
        EXPECT_LE(static_cast<double>(f), v);
        EXPECT_GT(static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity())), v);
    }
    EXPECT_EQ(detail::roundDownTo<float>(0.0), 0.0f);
    EXPECT_TRUE(std::isinf(detail::roundDownTo<float>(std::numeric_limits<double>::infinity())));
}
