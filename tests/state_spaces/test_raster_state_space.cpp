// RasterStateSpace: continuous pixel coordinates, cell (c, r) covers [c, c+1) x [r, r+1).
#include <terraplan/state_spaces/RasterStateSpace.h>

#include <ompl/util/Exception.h>

#include <gtest/gtest.h>

using terraplan::state_spaces::RasterStateSpace;

TEST(RasterStateSpace, BoundsAndCellConversion)
{
    RasterStateSpace space(10, 4);
    EXPECT_EQ(space.getBounds().high[0], 10.0);
    EXPECT_EQ(space.getBounds().high[1], 4.0);
    terraplan::maps::Cell c;
    EXPECT_TRUE(space.cellOf(9.99, 3.0, c));
    EXPECT_EQ(c.x, 9);
    EXPECT_EQ(c.y, 3);
    EXPECT_FALSE(space.cellOf(10.0, 1.0, c));  // [0, width): the right edge is outside
    EXPECT_FALSE(space.cellOf(-0.01, 1.0, c));
    auto *s = space.allocState();
    space.setToCellCentre(s, {2, 3});
    EXPECT_EQ(s->as<RasterStateSpace::StateType>()->values[0], 2.5);
    EXPECT_EQ(s->as<RasterStateSpace::StateType>()->values[1], 3.5);
    space.freeState(s);
    EXPECT_THROW(RasterStateSpace(0, 3), ompl::Exception);
}
