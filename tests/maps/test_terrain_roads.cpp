// roadsWithElevation: the road map restricted to the cells where the DEM has data, on the DEM's
// cell size.
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/TerrainRoads.h>

#include <gtest/gtest.h>

#include <cmath>

namespace mp = terraplan::maps;

TEST(TerrainRoads, CellsWithoutDataAreBlocked)
{
    const mp::RoadMap roads(3, 2, {1, 2, mp::BLOCKED, 4, 5, 6}, 1.0, "roads.png");
    const mp::ElevationMap dem(3, 2, {0, NAN, 0, 0, 0, NAN}, 2.5, "dem.tif");
    const auto out = mp::roadsWithElevation(roads, dem);
    ASSERT_EQ(out.width(), 3);
    ASSERT_EQ(out.height(), 2);
    const float expected[6] = {1, mp::BLOCKED, mp::BLOCKED, 4, 5, mp::BLOCKED};
    for (int i = 0; i < 6; ++i)
        EXPECT_EQ(out.weightVector()[i], expected[i]) << i;
    EXPECT_EQ(out.cell(), terraplan::maps::CellSize(2.5));  // grades and lengths use the DEM's cell size
    EXPECT_EQ(out.source(), "roads.png");
}

TEST(TerrainRoads, DifferentSizesAreAnError)
{
    const mp::RoadMap roads(4, 2, std::vector<float>(8, 1.f), 1.0, "roads.png");
    const mp::ElevationMap dem(2, 4, std::vector<float>(8, 0.f), 1.0, "dem.tif");
    try
    {
        mp::roadsWithElevation(roads, dem);
        ADD_FAILURE() << "no error";
    }
    catch (const mp::MapError &e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("dem.tif"), std::string::npos) << msg;
        EXPECT_NE(msg.find("2 x 4"), std::string::npos) << msg;
        EXPECT_NE(msg.find("roads.png is 4 x 2"), std::string::npos) << msg;
    }
}
