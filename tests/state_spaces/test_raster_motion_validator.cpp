// The exact motion validator against OMPL's sampling one on one-pixel-wide diagonal roads.
#include <terraplan/state_spaces/RasterMotionValidator.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include "tests/support/TestRasters.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;

namespace
{
    /** An n x n map whose only road is the one-pixel-wide main diagonal. */
    terraplan::maps::RoadMapPtr diagonalRoad(int n)
    {
        std::vector<std::string> rows(n, std::string(n, '#'));
        for (int i = 0; i < n; ++i)
            rows[i][i] = '.';
        return terraplan::test::mapFromArt(rows);
    }

    bool motion(const ob::SpaceInformationPtr &si, const ob::MotionValidator &mv, double x0, double y0, double x1,
                double y1)
    {
        ob::ScopedState<> a(si), b(si);
        a[0] = x0;
        a[1] = y0;
        b[0] = x1;
        b[1] = y1;
        return mv.checkMotion(a.get(), b.get());
    }
}  // namespace

TEST(RasterMotionValidator, DiagonalRoadCornerPassesAreValid)
{
    const auto map = diagonalRoad(64);
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    const auto &mv = *si->getMotionValidator();
    EXPECT_TRUE(motion(si, mv, 0.5, 0.5, 63.5, 63.5));  // along the road, through corners only
    EXPECT_TRUE(motion(si, mv, 10.5, 10.5, 11.5, 11.5));
    EXPECT_FALSE(motion(si, mv, 0.5, 0.5, 2.5, 1.5));  // off the road
}

TEST(RasterMotionValidator, CatchesWhatSamplingMisses)
{
    // Slightly off the diagonal: the segment clips blocked cells next to the road in short
    // pieces. OMPL's DiscreteMotionValidator (samples at 1% of the space extent) misses some.
    const auto map = diagonalRoad(64);
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    ob::DiscreteMotionValidator sampling(si);
    const auto &exact = *si->getMotionValidator();
    int missedBySampling = 0, tested = 0;
    for (int k = 1; k <= 40; ++k)
    {
        const double y1 = 63.5 - 0.02 * k;  // ends in the goal cell, tilted a little
        const bool e = motion(si, exact, 0.5, 0.5, 63.5, y1);
        const bool s = motion(si, sampling, 0.5, 0.5, 63.5, y1);
        EXPECT_FALSE(e) << "y1 = " << y1;  // it crosses blocked cells: never valid
        missedBySampling += s ? 1 : 0;
        ++tested;
    }
    EXPECT_GT(missedBySampling, 0) << "sampling caught all " << tested << " (test lost its point)";
}

TEST(RasterMotionValidator, LastValidStateIsValidAndBeforeTheBlock)
{
    const auto map = terraplan::test::mapFromArt({".....#...."});
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    ob::ScopedState<> a(si), b(si), last(si);
    a[0] = 0.5;
    a[1] = 0.5;
    b[0] = 9.5;
    b[1] = 0.5;
    std::pair<ob::State *, double> lv{last.get(), 0.0};
    EXPECT_FALSE(si->getMotionValidator()->checkMotion(a.get(), b.get(), lv));
    EXPECT_TRUE(si->isValid(last.get()));
    EXPECT_NEAR(lv.second, 4.5 / 9.0, 1e-6);  // the block starts at x = 5
    EXPECT_LT(last[0], 5.0);
}

TEST(RasterMotionValidator, LeavingTheMapIsInvalid)
{
    const auto map = terraplan::test::mapFromArt({"....", "...."});
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    EXPECT_FALSE(motion(si, *si->getMotionValidator(), 0.5, 0.5, 0.5, 2.5));
    EXPECT_TRUE(motion(si, *si->getMotionValidator(), 0.5, 0.5, 3.5, 1.5));
}
