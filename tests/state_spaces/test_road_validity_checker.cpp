// RoadValidityChecker: a state is valid iff it lies inside the map on a free cell; clearance [m].
#include <terraplan/state_spaces/RoadSpace.h>
#include <terraplan/state_spaces/RoadValidityChecker.h>
#include <terraplan/maps/Clearance.h>
#include "tests/support/TestRasters.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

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

TEST(RoadValidityChecker, LazyClearanceEqualsTheEagerMapFromAnyThread)
{
    // Computed at the first query (grid planners never ask), once, even when threads race.
    std::mt19937 rng(9);
    const auto map = terraplan::test::randomMap(rng, 37, 23, 0.3, false);
    const auto eager = terraplan::maps::clearanceMap(*map);
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    const auto checker = si->getStateValidityChecker();
    std::vector<std::vector<double>> seen(4, std::vector<double>(map->size(), -1.0));
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back(
            [&, t]
            {
                ob::ScopedState<> s(si);
                for (int y = 0; y < map->height(); ++y)
                    for (int x = 0; x < map->width(); ++x)
                    {
                        s[0] = x + 0.5;
                        s[1] = y + 0.5;
                        seen[t][map->index(x, y)] = checker->clearance(s.get());
                    }
            });
    for (auto &t : threads)
        t.join();
    for (int t = 0; t < 4; ++t)
        for (std::size_t i = 0; i < map->size(); ++i)
            EXPECT_EQ(seen[t][i], map->isFreeAt(i) ? double(eager[i]) : 0.0) << i;
}
