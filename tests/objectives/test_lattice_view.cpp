// The lattice the objectives offer grid planners (objectives/LatticeView.h): the direction
// table, octile distances, and edges that are exactly the motions the exact validator accepts.
#include <terraplan/objectives/LatticeView.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include "tests/support/TestRasters.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

namespace ob = ompl::base;
namespace to = terraplan::objectives;

TEST(LatticeView, EightDistinctDirectionsOrthogonalFirst)
{
    std::set<std::pair<int, int>> seen;
    for (int d = 0; d < 8; ++d)
    {
        const int dx = to::LATTICE_DX[d], dy = to::LATTICE_DY[d];
        EXPECT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx != 0 || dy != 0)) << d;
        EXPECT_EQ(to::isDiagonal(d), dx != 0 && dy != 0) << d;
        EXPECT_EQ(to::isDiagonal(d), d >= 4) << d;
        seen.insert({dx, dy});
    }
    EXPECT_EQ(seen.size(), 8u);
    // E, W, S, N (x = column, y = row down).
    EXPECT_EQ(std::make_pair(to::LATTICE_DX[0], to::LATTICE_DY[0]), std::make_pair(1, 0));
    EXPECT_EQ(std::make_pair(to::LATTICE_DX[3], to::LATTICE_DY[3]), std::make_pair(0, -1));
}

TEST(LatticeView, OctileIsTheCheapestEightConnectedWalk)
{
    // From (0, 0) to (5, 2) with orthogonal 1 and diagonal 1.5: 2 diagonals + 3 orthogonals.
    EXPECT_DOUBLE_EQ(to::octile(0, 0, 5, 2, 1.0, 1.5), 3 * 1.0 + 2 * 1.5);
    EXPECT_DOUBLE_EQ(to::octile(5, 2, 0, 0, 1.0, 1.5), 3 * 1.0 + 2 * 1.5);
    EXPECT_DOUBLE_EQ(to::octile(3, 1, 3, 7, 2.0, 3.0), 6 * 2.0);
    EXPECT_DOUBLE_EQ(to::octile(1, 1, 4, 4, 1.0, std::sqrt(2.0)), 3 * std::sqrt(2.0));
    EXPECT_EQ(to::octile(2, 2, 2, 2, 1.0, 1.4), 0.0);
}

TEST(LatticeView, EdgesAreTheExactMotionsBetweenCentres)
{
    // An edge between two cells exists iff the straight motion between their centres is valid
    // under the exact raster check (a diagonal through a corner touches neither side cell).
    std::mt19937 rng(23);
    for (int trial = 0; trial < 10; ++trial)
    {
        const int w = 9, h = 7;
        const auto map = terraplan::test::randomMap(rng, w, h, 0.35, false);
        const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
        std::vector<std::uint8_t> free(map->size());
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                free[map->index(x, y)] = map->isFree(x, y);
        const auto edges = to::latticeEdges(w, h, free);
        ob::ScopedState<> a(si), b(si);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int d = 0; d < 8; ++d)
                {
                    const int nx = x + to::LATTICE_DX[d], ny = y + to::LATTICE_DY[d];
                    const bool edge = (edges[map->index(x, y)] >> d) & 1u;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h || !map->isFree(x, y))
                    {
                        EXPECT_FALSE(edge) << x << "," << y << " direction " << d;
                        continue;
                    }
                    a[0] = x + 0.5;
                    a[1] = y + 0.5;
                    b[0] = nx + 0.5;
                    b[1] = ny + 0.5;
                    EXPECT_EQ(edge, si->checkMotion(a.get(), b.get())) << x << "," << y << " direction " << d;
                }
    }
}

TEST(LatticeView, OnePassEdgesEqualTheFreeArrayEdges)
{
    // Odd sizes, a row and a column alone included: the rolling three rows agree with the
    // edges built from a whole free array, and the free flags with it.
    std::mt19937 rng(21);
    for (const auto &size : std::vector<std::pair<int, int>>{{1, 1}, {1, 9}, {9, 1}, {37, 23}, {64, 65}})
    {
        const int w = size.first, h = size.second;
        std::vector<std::uint8_t> free(static_cast<std::size_t>(w) * h);
        std::bernoulli_distribution open(0.7);
        for (auto &f : free)
            f = open(rng) ? 1 : 0;
        const auto expected = to::latticeEdges(w, h, free);
        to::CellBits bits;
        const auto edges = to::latticeEdgesByRows(
            w, h,
            [&](int y, std::uint8_t *row)
            { std::copy(free.begin() + std::size_t(y) * w, free.begin() + std::size_t(y + 1) * w, row); },
            bits);
        EXPECT_EQ(edges, expected) << w << " x " << h;
        for (std::size_t i = 0; i < free.size(); ++i)
            EXPECT_EQ(bits[i], free[i] != 0) << i;
    }
}

TEST(LatticeView, ThreadedEdgesEqualTheSingleThreadedOnes)
{
    // Odd widths (row starts off the 64-cell words of free flags), splits into 2, 3 and 7
    // ranges, more ranges than rows: masks and free flags identical to one thread's, bit for bit.
    std::mt19937 rng(22);
    for (const auto &size :
         std::vector<std::pair<int, int>>{{1, 1}, {3, 2}, {37, 23}, {129, 131}, {65, 200}, {64, 129}})
        for (const int threads : {2, 3, 7})
        {
            const int w = size.first, h = size.second;
            std::vector<std::uint8_t> free(static_cast<std::size_t>(w) * h);
            std::bernoulli_distribution open(0.7);
            for (auto &f : free)
                f = open(rng) ? 1 : 0;
            const auto freeRow = [&](int y, std::uint8_t *row)
            { std::copy(free.begin() + std::size_t(y) * w, free.begin() + std::size_t(y + 1) * w, row); };
            to::CellBits one, many;
            const auto expected = to::latticeEdgesByRows(w, h, freeRow, one, 1);
            const auto edges = to::latticeEdgesByRows(w, h, freeRow, many, threads);
            EXPECT_EQ(edges, expected) << w << " x " << h << ", " << threads << " threads";
            EXPECT_EQ(expected, to::latticeEdges(w, h, free)) << w << " x " << h;
            for (std::size_t i = 0; i < free.size(); ++i)
                ASSERT_EQ(many[i], one[i]) << w << " x " << h << ", " << threads << " threads, cell " << i;
        }
}

TEST(LatticeView, RowSplitsStartOnWholeWordsOfFreeFlags)
{
    namespace td = terraplan::objectives::detail;
    // 129 columns: only rows divisible by 64 start on a multiple of 64 cells.
    EXPECT_EQ(td::latticeRowSplits(129, 131, 2), (std::vector<int>{0, 64, 131}));
    EXPECT_EQ(td::latticeRowSplits(129, 131, 3), (std::vector<int>{0, 64, 131}));
    // 96 columns: every second row; 64 columns: every row.
    EXPECT_EQ(td::latticeRowSplits(96, 10, 2), (std::vector<int>{0, 4, 10}));
    EXPECT_EQ(td::latticeRowSplits(64, 9, 3), (std::vector<int>{0, 3, 6, 9}));
    // Too few rows to split: one range.
    EXPECT_EQ(td::latticeRowSplits(129, 63, 2), (std::vector<int>{0, 63}));
    EXPECT_EQ(td::latticeRowSplits(5, 5, 1), (std::vector<int>{0, 5}));
    for (const int w : {1001, 8192, 19456})
    {
        const auto s = td::latticeRowSplits(w, 999, 7);
        EXPECT_EQ(s.front(), 0);
        EXPECT_EQ(s.back(), 999);
        for (std::size_t k = 0; k + 1 < s.size(); ++k)
        {
            EXPECT_LT(s[k], s[k + 1]) << w;
            EXPECT_EQ(static_cast<long long>(s[k]) * w % 64, 0) << w;
        }
    }
}
