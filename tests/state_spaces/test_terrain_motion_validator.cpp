// TerrainMotionValidator: the exact raster check plus the grade limit, piece by piece.
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/TerrainRoads.h>
#include <terraplan/objectives/WeightedSlopeObjective.h>
#include <terraplan/state_spaces/TerrainMotionValidator.h>
#include "tests/support/TestRasters.h"
#include "tests/support/TestTerrain.h"

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace ob = ompl::base;
namespace mp = terraplan::maps;
namespace to = terraplan::objectives;
using terraplan::state_spaces::TerrainMotionValidator;
using terraplan::test::demOf;
using terraplan::test::openRoads;
using terraplan::test::Terrain;

namespace
{
    const double INF = std::numeric_limits<double>::infinity();

    to::SlopeParams maxGrade(double g)
    {
        to::SlopeParams p;
        p.maxGrade = g;
        return p;
    }

    /** Whether the terrain's SpaceInformation accepts the straight motion (x0, y0) -> (x1, y1). */
    bool accepts(const Terrain &t, double x0, double y0, double x1, double y1)
    {
        ob::ScopedState<> a(t.si), b(t.si);
        a[0] = x0;
        a[1] = y0;
        b[0] = x1;
        b[1] = y1;
        return t.si->checkMotion(a.get(), b.get());
    }
}  // namespace

TEST(TerrainMotionValidator, IsWhatTheTerrainSpaceUses)
{
    const Terrain t(openRoads(3, 3, 1.0), demOf(3, 3, 1.0, [](double, double) { return 0.0; }), maxGrade(0.7));
    const auto *v = dynamic_cast<const TerrainMotionValidator *>(t.si->getMotionValidator().get());
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(v->maxGrade(), 0.7);
}

TEST(TerrainMotionValidator, RejectsCrossingARidgeSteeperThanMaxGrade)
{
    // A ridge 6 m high across column 10 (grade 6 in one 1 m cell), except a low pass at rows 0-2.
    const int w = 21, h = 12;
    auto dem = demOf(w, h, 1.0, [](double x, double y) { return (x > 10 && x < 11 && y > 2) ? 6.0 : 0.0; });
    const Terrain limited(openRoads(w, h, 1.0), dem, maxGrade(1.0));
    EXPECT_FALSE(accepts(limited, 0.5, 8.5, 20.5, 8.5));
    EXPECT_FALSE(accepts(limited, 20.5, 8.5, 0.5, 8.5));
    EXPECT_TRUE(accepts(limited, 0.5, 0.5, 20.5, 0.5));  // through the pass
    EXPECT_TRUE(accepts(limited, 0.5, 8.5, 9.5, 8.5));   // up to the foot of the ridge
    const Terrain unlimited(openRoads(w, h, 1.0), dem, maxGrade(INF));
    EXPECT_TRUE(accepts(unlimited, 0.5, 8.5, 20.5, 8.5));
}

TEST(TerrainMotionValidator, MaxGradeItselfIsAllowed)
{
    // z = X / 2 on 1 m cells: grade exactly 0.5 along x, 0.5 / sqrt(2) along a diagonal.
    const auto plane = demOf(6, 3, 1.0, [](double x, double) { return x / 2; });
    const Terrain atLimit(openRoads(6, 3, 1.0), plane, maxGrade(0.5));
    const Terrain below(openRoads(6, 3, 1.0), plane, maxGrade(0.499));
    EXPECT_TRUE(accepts(atLimit, 0.5, 1.5, 5.5, 1.5));
    EXPECT_TRUE(accepts(atLimit, 5.5, 1.5, 0.5, 1.5));  // down is limited the same
    EXPECT_FALSE(accepts(below, 0.5, 1.5, 5.5, 1.5));
    EXPECT_FALSE(accepts(below, 5.5, 1.5, 0.5, 1.5));
    EXPECT_TRUE(accepts(below, 0.5, 0.5, 2.5, 2.5));  // diagonally the grade is 0.354
    EXPECT_TRUE(accepts(below, 2.5, 0.5, 2.5, 2.5));  // across the slope it is 0
}

TEST(TerrainMotionValidator, LastValidIsWhereTheFirstTooSteepPieceStarts)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    // Flat for columns 0-4, a 10 m step up to columns 5-9. The motion 0.5 -> 9.5 is 9 pieces;
    // the fifth (4.5 -> 5.5) is too steep: the last valid point is x = 4.5, fraction 4 / 9.
    const Terrain t(openRoads(10, 1, 1.0), demOf(10, 1, 1.0, [](double x, double) { return x > 5 ? 10.0 : 0.0; }),
                    maxGrade(1.0));
    const auto &validator = t.si->getMotionValidator();
    ob::ScopedState<> a(t.si), b(t.si), last(t.si);
    a[0] = 0.5;
    a[1] = 0.5;
    b[0] = 9.5;
    b[1] = 0.5;
    std::pair<ob::State *, double> lastValid{last.get(), -1.0};
    EXPECT_FALSE(validator->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_NEAR(lastValid.second, 4.0 / 9.0, 1e-12);
    EXPECT_NEAR(last[0], 4.5, 1e-12);
    EXPECT_NEAR(last[1], 0.5, 1e-12);
    // Within the flat part (and the flat top) motions are valid.
    EXPECT_TRUE(validator->checkMotion(a.get(), last.get()));
    EXPECT_TRUE(accepts(t, 5.5, 0.5, 9.5, 0.5));
    // A blocked cell before the step: the raster's last valid point, earlier, wins.
    auto roads = std::make_shared<mp::RoadMap>(10, 1, std::vector<float>{1, 1, mp::BLOCKED, 1, 1, 1, 1, 1, 1, 1}, 1.0,
                                               "blocked");
    const Terrain blocked(roads, t.dem, maxGrade(1.0));
    lastValid = {last.get(), -1.0};
    EXPECT_FALSE(blocked.si->getMotionValidator()->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_LE(lastValid.second, 1.5 / 9.0 + 1e-12);  // x = 2 is where cell 2 starts
    EXPECT_LE(last[0], 2.0 + 1e-12);
}

TEST(TerrainMotionValidator, CountsARejectedMotionOnceAsInvalid)
{
    const Terrain t(openRoads(10, 1, 1.0), demOf(10, 1, 1.0, [](double x, double) { return x > 5 ? 10.0 : 0.0; }),
                    maxGrade(1.0));
    const auto &validator = t.si->getMotionValidator();
    validator->resetMotionCounter();
    EXPECT_FALSE(accepts(t, 0.5, 0.5, 9.5, 0.5));  // free cells, too steep
    EXPECT_EQ(validator->getValidMotionCount(), 0u);
    EXPECT_EQ(validator->getInvalidMotionCount(), 1u);
    EXPECT_TRUE(accepts(t, 0.5, 0.5, 3.5, 0.5));
    EXPECT_EQ(validator->getValidMotionCount(), 1u);
    EXPECT_EQ(validator->getInvalidMotionCount(), 1u);
}

TEST(TerrainMotionValidator, AgreesWithTheWeightedSlopeCost)
{
    // A motion is valid exactly when the weighted-slope cost of it is finite: both cut it into
    // the same pieces and refuse blocked cells, cells without data and too-steep pieces.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int valid = 0, invalid = 0;
    for (int trial = 0; trial < 20; ++trial)
    {
        const int w = 9, h = 7;
        auto roads = terraplan::test::randomMap(rng, w, h, 0.15, trial % 2 == 0);
        std::vector<float> z(std::size_t(w) * h);
        for (auto &v : z)
            v = u(rng) < 0.05 ? NAN : static_cast<float>(2.0 * u(rng));
        z[0] = 0.f;
        to::SlopeParams p = maxGrade(0.4 + u(rng));
        std::unique_ptr<Terrain> t;
        try
        {
            t = std::make_unique<Terrain>(roads, std::make_shared<mp::ElevationMap>(w, h, z, 1.5, "random"), p);
        }
        catch (const mp::MapError &)
        {
            continue;  // no road cell with data
        }
        for (int i = 0; i < 50; ++i)
        {
            const double x0 = w * u(rng), y0 = h * u(rng), x1 = w * u(rng), y1 = h * u(rng);
            if (!t->roads->isFree(static_cast<int>(x0), static_cast<int>(y0)))
                continue;  // motions start from valid states
            const double c = to::weightedSlopeSegmentCost(*t->roads, *t->dem, p, x0, y0, x1, y1);
            const bool ok = accepts(*t, x0, y0, x1, y1);
            EXPECT_EQ(ok, std::isfinite(c)) << x0 << "," << y0 << " -> " << x1 << "," << y1 << " trial " << trial;
            ++(ok ? valid : invalid);
        }
    }
    EXPECT_GT(valid, 50);
    EXPECT_GT(invalid, 50);
}

TEST(TerrainMotionValidator, RefusesABadLimitOrNoDem)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const Terrain t(openRoads(3, 3, 1.0), demOf(3, 3, 1.0, [](double, double) { return 0.0; }), maxGrade(1.0));
    for (const double g : {0.0, -1.0, double(NAN)})
        EXPECT_THROW(TerrainMotionValidator(t.si, t.roads, t.dem, g), ompl::Exception) << g;
    EXPECT_THROW(TerrainMotionValidator(t.si, t.roads, nullptr, 1.0), ompl::Exception);
    EXPECT_NO_THROW(TerrainMotionValidator(t.si, t.roads, t.dem, INF));
}
