#include <terraplan/maps/Clearance.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

TEST(Clearance, DistanceToBlockedCellsAndMapEdge)
{
    const auto map =
        terraplan::test::mapFromArt({".......", ".......", ".......", "...#...", ".......", ".......", "......."}, 2.0);
    const auto c = terraplan::maps::clearanceMap(*map);
    auto at = [&](int x, int y) { return c[map->index(x, y)]; };
    EXPECT_FLOAT_EQ(at(3, 3), 0.f);                  // blocked
    EXPECT_NEAR(at(3, 2), (1.0 - 0.5) * 2.0, 1e-3);  // next to the block: half a cell [m]
    EXPECT_NEAR(at(0, 0), (1.0 - 0.5) * 2.0, 1e-3);  // next to the map edge
    EXPECT_NEAR(at(2, 2), (std::sqrt(2.0) - 0.5) * 2.0, 1e-2);
    EXPECT_NEAR(at(1, 3), (2.0 - 0.5) * 2.0, 1e-3);  // 2 cells from both the edge and the block
}
