// ElevationMap: the DEM in memory, z at cell centres, bilinear in between, NaN for no data.
#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/MapError.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mp = terraplan::maps;

TEST(ElevationMap, BilinearExactAtCentres)
{
    mp::ElevationMap dem(2, 2, {0.f, 10.f, 20.f, 30.f}, 1.0);
    EXPECT_DOUBLE_EQ(dem.at(0.5, 0.5), 0.0);
    EXPECT_DOUBLE_EQ(dem.at(1.5, 1.5), 30.0);
    EXPECT_DOUBLE_EQ(dem.at(1.0, 0.5), 5.0);
    EXPECT_DOUBLE_EQ(dem.at(1.0, 1.0), 15.0);
    EXPECT_DOUBLE_EQ(dem.at(0.1, 0.5), 0.0);  // clamped at the edge
    mp::ElevationMap holes(2, 1, {5.f, NAN}, 1.0);
    EXPECT_DOUBLE_EQ(holes.at(0.5, 0.5), 5.0);  // a NaN neighbour with zero weight does not leak in
    EXPECT_TRUE(std::isnan(holes.at(1.0, 0.5)));
    EXPECT_THROW(mp::ElevationMap(1, 1, {NAN}, 1.0), mp::MapError);
}

TEST(ElevationMap, BilinearReproducesAPlaneBetweenCentres)
{
    // z = 0.5 c + 0.25 r at the centre of cell (c, r): between the centres the bilinear
    // elevation is the plane itself, z(x, y) = 0.5 (x - 0.5) + 0.25 (y - 0.5).
    std::vector<float> z;
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 7; ++c)
            z.push_back(0.5f * c + 0.25f * r);
    const mp::ElevationMap dem(7, 5, z, 1.0);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 100; ++i)
    {
        const double x = 0.5 + 6 * u(rng), y = 0.5 + 4 * u(rng);
        EXPECT_NEAR(dem.at(x, y), 0.5 * (x - 0.5) + 0.25 * (y - 0.5), 1e-12) << x << "," << y;
    }
    EXPECT_EQ(dem.minZ(), 0.f);
    EXPECT_EQ(dem.maxZ(), 4.f);
}
