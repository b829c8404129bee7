// clearanceMap: the distance [m] from each cell centre to the nearest point of a blocked cell or
// of the map's outside, on square and rectangular cells.
#include <terraplan/maps/Clearance.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

TEST(Clearance, DistanceToBlockedCellsAndMapEdge)
{
    const auto map =
        terraplan::test::mapFromArt({".......", ".......", ".......", "...#...", ".......", ".......", "......."}, 2.0);
    const auto c = terraplan::maps::clearanceMap(*map);
    auto at = [&](int x, int y) { return c[map->index(x, y)]; };
    EXPECT_FLOAT_EQ(at(3, 3), 0.f);                  // blocked
    EXPECT_NEAR(at(3, 2), (1.0 - 0.5) * 2.0, 1e-5);  // next to the block: half a cell [m]
    EXPECT_NEAR(at(0, 0), (1.0 - 0.5) * 2.0, 1e-5);  // next to the map edge
    // Diagonal to the block: the nearest point is its corner, half a diagonal away. (Before
    // issue 13 this read sqrt(2) - 1/2 cells: the distance between centres minus half a cell.)
    EXPECT_NEAR(at(2, 2), std::sqrt(0.5) * 2.0, 1e-5);
    EXPECT_NEAR(at(1, 3), (2.0 - 0.5) * 2.0, 1e-5);  // 2 cells from both the edge and the block
}

TEST(Clearance, RectangularCellsInMetres)
{
    // 1 m along x, 2 m along y: the block is 0.5 m east-west of its neighbours, 1 m north-south.
    const auto map =
        terraplan::test::mapFromArt({".......", ".......", ".......", "...#...", ".......", ".......", "......."},
                                    terraplan::maps::CellSize(1.0, 2.0));
    const auto c = terraplan::maps::clearanceMap(*map);
    auto at = [&](int x, int y) { return double(c[map->index(x, y)]); };
    EXPECT_NEAR(at(4, 3), 0.5, 1e-6);
    EXPECT_NEAR(at(3, 4), 1.0, 1e-6);
    EXPECT_NEAR(at(4, 4), std::hypot(0.5, 1.0), 1e-6);
    EXPECT_NEAR(at(3, 1), std::min(1.5 * 2.0, 3.5 * 1.0), 1e-6);  // the block 1.5 rows up, the west edge 3.5 columns
    EXPECT_NEAR(at(3, 0), 1.0, 1e-6);                             // half a row from the top edge
}

TEST(Clearance, RandomMapsAgainstBruteForce)
{
    std::mt19937 rng(5);
    for (int trial = 0; trial < 30; ++trial)
    {
        const terraplan::maps::CellSize cell =
            trial % 2 ? terraplan::maps::CellSize(0.6, 0.55) : terraplan::maps::CellSize(3.0, 1.0);
        const auto map = terraplan::test::randomMap(rng, 6 + trial % 7, 5 + trial % 5, 0.25, false, cell);
        const auto c = terraplan::maps::clearanceMap(*map);
        for (int y = 0; y < map->height(); ++y)
            for (int x = 0; x < map->width(); ++x)
            {
                double best = std::numeric_limits<double>::infinity();
                for (int by = -1; by <= map->height(); ++by)
                    for (int bx = -1; bx <= map->width(); ++bx)
                        if (!map->contains(bx, by) || !map->isFree(bx, by))
                            best = std::min(best, std::hypot(std::max(0.0, std::abs(x - bx) - 0.5) * cell.dx,
                                                             std::max(0.0, std::abs(y - by) - 0.5) * cell.dy));
                EXPECT_NEAR(c[map->index(x, y)], best, 1e-5 * std::max(1.0, best)) << "trial " << trial;
            }
    }
}
