#include <terraplan/state_spaces/RasterStateSpace.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include <terraplan/state_spaces/RoadValidityChecker.h>
#include "tests/support/TestRasters.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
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

TEST(RoadValidityChecker, FreeCellsAndClearance)
{
    const auto map = terraplan::test::mapFromArt({".....", ".#...", "....."}, 0.5);
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    ob::ScopedState<> s(si);
    s[0] = 1.5;
    s[1] = 1.5;
    EXPECT_FALSE(si->isValid(s.get()));
    s[0] = 3.5;
    EXPECT_TRUE(si->isValid(s.get()));
    // (3,1): its centre is 1.5 cells from the top and bottom edges and from the block -> 0.75 m
    EXPECT_NEAR(si->getStateValidityChecker()->clearance(s.get()), 0.75, 1e-6);
    double d = -1;
    EXPECT_TRUE(si->getStateValidityChecker()->isValid(s.get(), d));
    EXPECT_NEAR(d, 0.75, 1e-6);
    s[0] = 5.0;  // on the right edge: outside
    EXPECT_FALSE(si->isValid(s.get()));
    s[0] = -1.0;
    EXPECT_FALSE(si->isValid(s.get()));
}
