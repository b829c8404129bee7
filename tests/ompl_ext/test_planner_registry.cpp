#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace te = terraplan::ompl_ext;

TEST(PlannerRegistry, HasOursAndOmplsPlanners)
{
    const auto &r = te::PlannerRegistry::instance();
    for (const char *n : {"GridDijkstra", "GridAStar", "RRT", "RRTConnect", "RRTstar", "InformedRRTstar", "BITstar",
                          "PRM", "PRMstar", "LazyPRMstar", "FMT"})
        EXPECT_TRUE(r.has(n)) << n;
    const auto map = terraplan::test::mapFromArt({"...."});
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    for (const auto &n : r.names())
        EXPECT_EQ(r.allocate(n, si)->getName(), n);  // registry names are OMPL's own names
}

TEST(PlannerRegistry, OwnPlannersAreTerraplansUntilUserCodeReplacesThem)
{
    auto &r = te::PlannerRegistry::instance();
    for (const char *n : {"GridDijkstra", "GridAStar", "GridAnyAngle", "NIACO", "LatticeSE2"})
        EXPECT_TRUE(r.isOwn(n)) << n;
    for (const char *n : {"RRTstar", "BITstar", "PRMstar", "NoSuchPlanner"})
        EXPECT_FALSE(r.isOwn(n)) << n;
    // A user's planner under one of our names is the user's (bench isolates it).
    r.add("MyGridPlanner", [](const ompl::base::SpaceInformationPtr &si)
          { return te::PlannerRegistry::instance().allocate("GridDijkstra", si); });
    EXPECT_FALSE(r.isOwn("MyGridPlanner"));
    r.remove("MyGridPlanner");
    // Replacing one of ours (in a child process: the registry is this test program's too).
    EXPECT_EXIT(
        {
            r.add("GridAnyAngle", [](const ompl::base::SpaceInformationPtr &si)
                  { return std::make_shared<terraplan::ompl_ext::GridDijkstra>(si); });
            std::_Exit(r.isOwn("GridAnyAngle") ? 1 : 0);
        },
        ::testing::ExitedWithCode(0), "");
    EXPECT_TRUE(r.isOwn("GridAnyAngle"));
}

TEST(PlannerRegistry, UnknownPlannerListsValidNames)
{
    const auto map = terraplan::test::mapFromArt({"...."});
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    try
    {
        te::PlannerRegistry::instance().allocate("RRTstarr", si);
        FAIL();
    }
    catch (const te::RegistryError &e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("RRTstarr"), std::string::npos);
        EXPECT_NE(m.find("GridAStar, "), std::string::npos) << m;
    }
}

TEST(PlannerRegistry, SettingsGoThroughTheParamSet)
{
    const auto map = terraplan::test::mapFromArt({"...."});
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    auto rrt = te::PlannerRegistry::instance().allocate("RRTstar", si);
    EXPECT_EQ(te::applySettings(*rrt, {"RRTstar.range=5", "goal_bias=0.1"}), 2u);
    // A setting for another planner is refused, not skipped (see test_guarded_planner.cpp).
    EXPECT_THROW(te::applySettings(*rrt, {"GridAStar.heuristic_weight=3"}), te::RegistryError);
    std::string v;
    rrt->params().getParam("range", v);
    EXPECT_EQ(std::stod(v), 5.0);
    try
    {
        te::applySettings(*rrt, {"RRTstar.rnage=5"});
        FAIL();
    }
    catch (const te::RegistryError &e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("rnage"), std::string::npos);
        EXPECT_NE(m.find("range"), std::string::npos) << m;  // lists the valid parameters
    }
    EXPECT_THROW(te::applySettings(*rrt, {"range"}), te::RegistryError);
    auto astar = te::PlannerRegistry::instance().allocate("GridAStar", si);
    EXPECT_THROW(te::applySettings(*astar, {"check_interval=abc"}), te::RegistryError);
}

TEST(PlannerRegistry, OutOfRangeSettingsAreRejectedWithTheReason)
{
    // What `terraplan plan --set` turns into exit code 2 and one error line.
    const auto map = terraplan::test::mapFromArt({"...."});
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    const std::vector<std::pair<std::string, std::string>> cases = {{"GridAStar", "GridAStar.heuristic_weight=0.5"},
                                                                    {"GridAStar", "GridAStar.heuristic_weight=1e308"},
                                                                    {"GridDijkstra", "check_interval=0"},
                                                                    {"NIACO", "NIACO.q0_start=1.5"}};
    for (const auto &c : cases)
    {
        auto planner = te::PlannerRegistry::instance().allocate(c.first, si);
        try
        {
            te::applySettings(*planner, {c.second});
            ADD_FAILURE() << c.second << " accepted";
        }
        catch (const te::RegistryError &e)
        {
            const std::string m = e.what();
            EXPECT_NE(m.find("rejected"), std::string::npos) << m;
            EXPECT_NE(m.find("must be"), std::string::npos) << m;  // says why
        }
    }
    // In range: accepted.
    auto astar = te::PlannerRegistry::instance().allocate("GridAStar", si);
    EXPECT_EQ(te::applySettings(*astar, {"heuristic_weight=1", "check_interval=1", "planner_data_tree=1"}), 3u);
}
