// makeTerrainSpaceInformation: the terrain's state space, validity checker and motion
// validator, wired and set up.
#include <terraplan/state_spaces/RoadValidityChecker.h>
#include <terraplan/state_spaces/TerrainMotionValidator.h>
#include <terraplan/state_spaces/TerrainSpaceInformation.h>
#include <terraplan/state_spaces/TerrainStateSpace.h>
#include "tests/support/TestTerrain.h"

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
namespace mp = terraplan::maps;
namespace ts = terraplan::state_spaces;
using terraplan::test::demOf;

TEST(TerrainSpaceInformation, WiresTheTerrainComponents)
{
    auto roads = std::make_shared<mp::RoadMap>(3, 2, std::vector<float>{1, mp::BLOCKED, 1, 1, 1, 1}, 2.0, "roads");
    const auto dem = demOf(3, 2, 2.0, [](double x, double y) { return x + y; });
    const auto si = ts::makeTerrainSpaceInformation(roads, dem, 0.8);
    EXPECT_TRUE(si->isSetup());
    const auto space = std::dynamic_pointer_cast<ts::TerrainStateSpace>(si->getStateSpace());
    ASSERT_NE(space, nullptr);
    EXPECT_EQ(space->dem(), dem);
    EXPECT_NE(std::dynamic_pointer_cast<ts::RoadValidityChecker>(si->getStateValidityChecker()), nullptr);
    const auto validator = std::dynamic_pointer_cast<ts::TerrainMotionValidator>(si->getMotionValidator());
    ASSERT_NE(validator, nullptr);
    EXPECT_EQ(validator->maxGrade(), 0.8);
    ob::ScopedState<> s(si);
    s[0] = 1.5;  // the blocked cell
    s[1] = 0.5;
    EXPECT_FALSE(si->isValid(s.get()));
    s[1] = 1.5;
    EXPECT_TRUE(si->isValid(s.get()));
}

TEST(TerrainSpaceInformation, RefusesRoadsAndDemOfDifferentSizes)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    auto roads = terraplan::test::openRoads(3, 2, 1.0);
    EXPECT_THROW(ts::makeTerrainSpaceInformation(roads, demOf(2, 3, 1.0, [](double, double) { return 0.0; })),
                 ompl::Exception);
    EXPECT_NO_THROW(ts::makeTerrainSpaceInformation(roads, demOf(3, 2, 1.0, [](double, double) { return 0.0; })));
}
