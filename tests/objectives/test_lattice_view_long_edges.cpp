// The long edges of the 16- and 32-connected lattices (objectives/LatticeView.h: longEdges,
// WideLineIntegralKernelT, wideKernel): their tables against the exact traversal, their costs
// against exactSegmentCost on random maps, and knight moves in closed form on uniform maps.
#include <terraplan/maps/GridTraversal.h>
#include <terraplan/objectives/LatticeView.h>
#include <terraplan/objectives/RoadCost.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>

namespace mp = terraplan::maps;
namespace to = terraplan::objectives;

namespace
{
    /** The wide kernel of the exact road cost over \e map, connectivity \e n (the variant's
        alternative for the map's weights). */
    template <class F>
    void withWideKernel(const mp::RoadMapPtr &map, int n, F &&f)
    {
        const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
        const auto opt = std::make_shared<to::RoadCostObjective>(si, map, to::CostModel::EXACT);
        const auto view = opt->latticeView();
        const to::WideKernel k = to::wideKernel(*view, n);
        ASSERT_FALSE(std::holds_alternative<std::monostate>(k));
        std::visit(
            [&](const auto &kernel)
            {
                if constexpr (!std::is_same_v<std::decay_t<decltype(kernel)>, std::monostate>)
                    f(kernel);
            },
            k);
    }
}  // namespace

TEST(LongEdges, TablesAreTheTraversalFromACentre)
{
    const auto table = to::longEdges(mp::CellSize{1.0, 1.0});
    ASSERT_EQ(table.size(), 24u);
    for (int d = 8; d < to::MAX_DIRECTIONS; ++d)
    {
        const to::LongEdge &e = table[static_cast<std::size_t>(d - 8)];
        const int ex = to::WIDE_DX[d], ey = to::WIDE_DY[d];
        // The directions: knights first, then the (3, 1) and (3, 2) families, each once.
        const int ax = std::abs(ex), ay = std::abs(ey);
        if (d < 16)
            EXPECT_TRUE((ax == 2 && ay == 1) || (ax == 1 && ay == 2)) << d;
        else
            EXPECT_TRUE((ax == 3 && (ay == 1 || ay == 2)) || (ay == 3 && (ax == 1 || ax == 2))) << d;
        // Cells crossed: 1 + |dx| + |dy| borders crossed, minus one per corner pass (odd, odd:
        // the midpoint is a corner), so (2, 1): 4 cells, (3, 1): 4, (3, 2): 6.
        const int expected = 1 + ax + ay - ((ax % 2 == 1 && ay % 2 == 1) ? 1 : 0);
        EXPECT_EQ(e.count, expected) << d;
        double sum = 0.0;
        for (int i = 0; i < e.count; ++i)
            sum += e.frac[i];
        EXPECT_NEAR(sum, 1.0, 1e-15) << d;
        EXPECT_EQ(e.ox[0], 0);
        EXPECT_EQ(e.oy[0], 0);
        EXPECT_EQ(e.ox[e.count - 1], ex);
        EXPECT_EQ(e.oy[e.count - 1], ey);
        EXPECT_DOUBLE_EQ(e.lengthA * e.lengthB, std::hypot(ex, ey));
    }
    // (3, 1) passes through the corner at (2, 1): it never enters (1, 1) nor (2, 0).
    const to::LongEdge &e31 = table[static_cast<std::size_t>(16 - 8)];
    ASSERT_EQ(to::WIDE_DX[16], 3);
    ASSERT_EQ(to::WIDE_DY[16], 1);
    std::set<std::pair<int, int>> crossed;
    for (int i = 0; i < e31.count; ++i)
        crossed.insert({e31.ox[i], e31.oy[i]});
    EXPECT_EQ(crossed, (std::set<std::pair<int, int>>{{0, 0}, {1, 0}, {2, 1}, {3, 1}}));
}

TEST(LongEdges, KernelEqualsExactSegmentCostOnRandomMaps)
{
    std::mt19937 rng(515);
    const mp::CellSize cells[] = {{1.0, 1.0}, {1.0, 2.0}, {2.5, 0.4}, {0.59, 0.55}};
    int finite = 0, infinite = 0;
    for (int trial = 0; trial < 40; ++trial)
    {
        const int w = std::uniform_int_distribution<int>(1, 9)(rng);
        const int h = std::uniform_int_distribution<int>(1, 9)(rng);
        const auto map = terraplan::test::randomMap(rng, w, h, 0.25, trial % 2 == 0, cells[trial % 4]);
        for (int n : {16, 32})
            withWideKernel(map, n,
                           [&](const auto &k)
                           {
                               for (int y = 0; y < h; ++y)
                                   for (int x = 0; x < w; ++x)
                                   {
                                       const auto c = map->index(x, y);
                                       const unsigned m = k.edges(c);
                                       for (int d = 0; d < to::MAX_DIRECTIONS; ++d)
                                       {
                                           const int nx = x + to::WIDE_DX[d], ny = y + to::WIDE_DY[d];
                                           const double exact =
                                               to::exactSegmentCost(*map, x + 0.5, y + 0.5, nx + 0.5, ny + 0.5);
                                           if (d >= n)
                                           {
                                               EXPECT_FALSE(m & (1u << d)) << d;
                                               continue;
                                           }
                                           // No edge bit, or an infinite cost: exactly the invalid segments.
                                           const bool has = (m >> d) & 1u;
                                           if (!has)
                                           {
                                               EXPECT_TRUE(std::isinf(exact)) << x << "," << y << " d " << d;
                                               ++infinite;
                                               continue;
                                           }
                                           const double got = k.edge(c, map->index(nx, ny), d);
                                           if (std::isinf(exact))
                                           {
                                               EXPECT_TRUE(std::isinf(got)) << x << "," << y << " d " << d;
                                               ++infinite;
                                           }
                                           else
                                           {
                                               // The same sums in the same order: equal to the last bit.
                                               EXPECT_EQ(got, exact) << x << "," << y << " d " << d;
                                               ++finite;
                                           }
                                       }
                                   }
                           });
    }
    EXPECT_GT(finite, 1000);
    EXPECT_GT(infinite, 1000);
}

TEST(LongEdges, KnightAndLongMovesInClosedFormOnUniformMaps)
{
    // Weight 3 everywhere, cells 2 x 0.5 m: a move (ex, ey) costs 3 hypot(2 ex, 0.5 ey).
    const mp::CellSize cell{2.0, 0.5};
    const auto map = std::make_shared<mp::RoadMap>(9, 9, std::vector<float>(81, 3.f), cell);
    withWideKernel(
        map, 32,
        [&](const auto &k)
        {
            const auto c = map->index(4, 4);
            EXPECT_EQ(k.edges(c), 0xFFFFFFFFu);
            for (int d = 0; d < to::MAX_DIRECTIONS; ++d)
            {
                const int ex = to::WIDE_DX[d], ey = to::WIDE_DY[d];
                EXPECT_NEAR(k.edge(c, map->index(4 + ex, 4 + ey), d), 3.0 * std::hypot(2.0 * ex, 0.5 * ey), 1e-12) << d;
            }
            // The heuristic: w_min x Euclid, a hair under (never over) the straight cost.
            const double straight = 3.0 * std::hypot(2.0 * 3, 0.5 * 2);
            EXPECT_LE(k.heuristic(1, 2, 4, 4), straight);
            EXPECT_NEAR(k.heuristic(1, 2, 4, 4), straight, 1e-9);
            EXPECT_DOUBLE_EQ(k.minEdgeCost(), 3.0 * 0.5);
        });
    // Near the border only the long edges that stay on the map.
    withWideKernel(map, 16,
                   [&](const auto &k)
                   {
                       const unsigned m = k.edges(map->index(0, 0));
                       for (int d = 0; d < 16; ++d)
                           EXPECT_EQ(((m >> d) & 1u) != 0, to::WIDE_DX[d] >= 0 && to::WIDE_DY[d] >= 0) << d;
                   });
}

TEST(LongEdges, OnlyTheExactRoadCostHasThem)
{
    const auto map = terraplan::test::mapFromArt({"....", "....", "...."});
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    const auto paper = std::make_shared<to::RoadCostObjective>(si, map, to::CostModel::PAPER);
    EXPECT_TRUE(std::holds_alternative<std::monostate>(to::wideKernel(*paper->latticeView(), 16)));
    const auto exact = std::make_shared<to::RoadCostObjective>(si, map, to::CostModel::EXACT);
    EXPECT_TRUE(std::holds_alternative<std::monostate>(to::wideKernel(*exact->latticeView(), 8)));
    EXPECT_FALSE(std::holds_alternative<std::monostate>(to::wideKernel(*exact->latticeView(), 32)));
}
