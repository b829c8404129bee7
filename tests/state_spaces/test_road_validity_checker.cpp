// RoadValidityChecker: a state is valid iff it lies inside the map on a free cell; clearance [m].
#include <terraplan/state_spaces/RoadSpace.h>
#include <terraplan/state_spaces/RoadValidityChecker.h>
#include "tests/support/TestRasters.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;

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
