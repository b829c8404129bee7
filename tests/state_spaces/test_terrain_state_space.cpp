// TerrainStateSpace: elevation is the DEM's bilinear z, and the distance is the Euclidean
// distance of the points lifted onto the terrain, sqrt(dx^2 + dy^2 + (dz / cell size)^2) [cells].
#include <terraplan/state_spaces/TerrainStateSpace.h>
#include "tests/support/TestTerrain.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ob = ompl::base;
namespace mp = terraplan::maps;
using terraplan::state_spaces::TerrainStateSpace;
using terraplan::test::demOf;

namespace
{
    /** A state of \e space at (x, y). */
    ob::ScopedState<> at(const ob::StateSpacePtr &space, double x, double y)
    {
        ob::ScopedState<> s(space);
        s[0] = x;
        s[1] = y;
        return s;
    }

    /** A rough terrain without holes: a sine field plus noise, 2 m cells. */
    mp::ElevationMapPtr rough(std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        return demOf(12, 9, 2.0, [&](double x, double y) { return 5 * std::sin(x / 5) * std::cos(y / 7) + u(rng); });
    }
}  // namespace

TEST(TerrainStateSpace, DistanceIncludesTheClimb)
{
    // Grade 0.2 along x on 2 m cells: 10 cells along x climb 10 x 2 m x 0.2 = 4 m = 2 cells.
    const double a = 0.2, cell = 2.0;
    auto space = std::make_shared<TerrainStateSpace>(demOf(12, 1, cell, [&](double x, double) { return a * x; }));
    space->setup();
    const auto s = at(space, 0.5, 0.5), g = at(space, 10.5, 0.5);
    EXPECT_NEAR(space->distance(s.get(), g.get()), std::hypot(10.0, 10 * a), 1e-6);
    EXPECT_NEAR(space->distance(g.get(), s.get()), std::hypot(10.0, 10 * a), 1e-6);
    // Across the slope nothing is climbed.
    auto wide = std::make_shared<TerrainStateSpace>(demOf(4, 6, cell, [&](double x, double) { return a * x; }));
    EXPECT_NEAR(wide->distance(at(wide, 1.5, 0.5).get(), at(wide, 1.5, 5.5).get()), 5.0, 1e-12);
}

TEST(TerrainStateSpace, ElevationIsTheBilinearDem)
{
    std::mt19937 rng(21);
    const auto dem = rough(rng);
    auto space = std::make_shared<TerrainStateSpace>(dem);
    EXPECT_EQ(space->width(), 12);
    EXPECT_EQ(space->height(), 9);
    EXPECT_EQ(space->getName().rfind("Terrain", 0), 0u) << space->getName();
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 100; ++i)
    {
        const double x = 12 * u(rng), y = 9 * u(rng);
        EXPECT_EQ(space->elevation(at(space, x, y).get()), dem->at(x, y));
    }
    EXPECT_EQ(space->elevation(at(space, 3.5, 4.5).get()), double(dem->z(3, 4)));  // exact at centres
}

TEST(TerrainStateSpace, IsAMetric)
{
    std::mt19937 rng(8);
    auto space = std::make_shared<TerrainStateSpace>(rough(rng));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 200; ++i)
    {
        const auto a = at(space, 12 * u(rng), 9 * u(rng));
        const auto b = at(space, 12 * u(rng), 9 * u(rng));
        const auto c = at(space, 12 * u(rng), 9 * u(rng));
        const double ab = space->distance(a.get(), b.get());
        EXPECT_EQ(space->distance(a.get(), a.get()), 0.0);
        EXPECT_EQ(space->distance(b.get(), a.get()), ab);
        EXPECT_GE(ab, std::hypot(b[0] - a[0], b[1] - a[1]));  // never shorter than the plan view
        EXPECT_LE(space->distance(a.get(), c.get()), ab + space->distance(b.get(), c.get()) + 1e-12);
        EXPECT_LE(ab, space->getMaximumExtent());
    }
}

TEST(TerrainStateSpace, NoDataLeavesThePlanarDistance)
{
    auto dem = std::make_shared<mp::ElevationMap>(3, 1, std::vector<float>{0.f, 50.f, NAN}, 1.0, "hole");
    auto space = std::make_shared<TerrainStateSpace>(dem);
    EXPECT_TRUE(std::isnan(space->elevation(at(space, 2.5, 0.5).get())));
    EXPECT_EQ(space->distance(at(space, 0.5, 0.5).get(), at(space, 2.5, 0.5).get()), 2.0);
    EXPECT_NEAR(space->distance(at(space, 0.5, 0.5).get(), at(space, 1.5, 0.5).get()), std::hypot(1.0, 50.0), 1e-12);
}

TEST(TerrainStateSpace, MaximumExtentCountsTheRelief)
{
    // Relief 6 m on 2 m cells is 3 cells: extent sqrt(4^2 + 3^2 + 3^2).
    auto dem =
        std::make_shared<mp::ElevationMap>(4, 3, std::vector<float>{0, 1, 2, 3, 1, 2, 3, 4, 2, 3, 4, 6}, 2.0, "steps");
    auto space = std::make_shared<TerrainStateSpace>(dem);
    EXPECT_NEAR(space->getMaximumExtent(), std::sqrt(16.0 + 9.0 + 9.0), 1e-12);
    EXPECT_LE(space->distance(at(space, 0.5, 0.5).get(), at(space, 3.5, 2.5).get()), space->getMaximumExtent());
}

TEST(TerrainStateSpace, RectangularCellsInUnitsOfTheShorterSide)
{
    // 1 m x 2 m cells, u = 1 m: a row is 2 units, a column 1, a metre of climb 1.
    const mp::CellSize cell(1.0, 2.0);
    const double a = 0.25;
    auto space = std::make_shared<TerrainStateSpace>(demOf(8, 6, cell, [&](double, double y) { return a * y; }));
    space->setup();
    const auto s = at(space, 0.5, 0.5);
    EXPECT_NEAR(space->distance(s.get(), at(space, 6.5, 0.5).get()), 6.0, 1e-12);  // flat along x
    // 5 rows north: 10 m of run, 2.5 m of climb.
    EXPECT_NEAR(space->distance(s.get(), at(space, 0.5, 5.5).get()), std::hypot(10.0, 2.5), 1e-6);
    EXPECT_NEAR(space->distance(s.get(), at(space, 3.5, 4.5).get()), std::sqrt(9.0 + 64.0 + 4.0), 1e-6);
    // The extent: 8 m x 12 m, relief 0.25 x (5.5 - 0.5) x 2 m.
    EXPECT_NEAR(space->getMaximumExtent(), std::sqrt(64.0 + 144.0 + 2.5 * 2.5), 1e-6);
    // Units of the shorter side whichever it is: 3 m x 0.5 m cells, u = 0.5 m.
    auto wide =
        std::make_shared<TerrainStateSpace>(demOf(4, 4, mp::CellSize(3.0, 0.5), [](double, double) { return 7.0; }));
    EXPECT_NEAR(wide->distance(at(wide, 0.5, 0.5).get(), at(wide, 1.5, 1.5).get()), std::hypot(3.0, 0.5) / 0.5, 1e-12);
}
