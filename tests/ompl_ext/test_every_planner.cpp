// Every planner of the registry (what `plan --list-planners` prints), allocated as `plan` and
// `bench` allocate it, on a small road map and on small terrain: it returns a real status, does not
// crash the process, and any path it returns is valid segment by segment under the exact raster
// motion validator. Then an unreachable goal: the grid planners say so.
#include <terraplan/maps/TerrainRoads.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/objectives/WeightedSlopeObjective.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include <terraplan/ompl_ext/StatusReason.h>
#include <terraplan/state_spaces/RasterMotionValidator.h>
#include <terraplan/state_spaces/RasterProblem.h>
#include <terraplan/state_spaces/RasterStateSpace.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include <terraplan/state_spaces/TerrainSpaceInformation.h>
#include "tests/support/TestRasters.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <set>

namespace ob = ompl::base;
namespace mp = terraplan::maps;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;
using terraplan::test::mapFromArt;

namespace
{
    /** Planners that may end in CRASH on a solvable problem, and why: OMPL 1.5.2's LazyPRM (and
        LazyPRMstar, its subclass) throw "Could not find solution path" out of solve() when the
        start and goal share a component of its lazily built roadmap but edge checks removed
        every path between them (its disjoint sets are not updated on edge removal). The guard
        turns that into CRASH; there is no way around it short of patching OMPL. */
    const std::set<std::string> MAY_CRASH = {"LazyPRM", "LazyPRMstar"};

    /** Planners that always solve these small problems exactly in the time: ours (they finish in
        well under a millisecond, so this holds under ASan too). */
    const std::set<std::string> EXACT = {"GridDijkstra", "GridAStar", "GridAnyAngle", "NIACO"};

    /** Planners for vehicles (SE(2)) only: on these 2D problems they refuse with INVALID_START
        and say why (test_vehicle_planning.cpp runs them on a vehicle problem). */
    const std::set<std::string> VEHICLE_ONLY = {"LatticeSE2"};

    constexpr double TIME = 0.2;  // [s] per planner and problem

    /** 30 x 20 open roads (a few blocked cells) over a Gaussian hill whose flanks are steeper
        than the drivable grade (0.6). */
    struct Terrain
    {
        mp::RoadMapPtr roads;
        mp::ElevationMapPtr dem;
        ob::SpaceInformationPtr si;
        ob::OptimizationObjectivePtr opt;

        Terrain()
        {
            const int w = 30, h = 20;
            std::vector<float> z;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                {
                    const double dx = x + 0.5 - 15.0, dy = y + 0.5 - 10.0;
                    z.push_back(static_cast<float>(8.0 * std::exp(-(dx * dx + dy * dy) / 30.0)));
                }
            dem = std::make_shared<mp::ElevationMap>(w, h, std::move(z), 1.0, "hill");
            std::vector<std::string> art(h, std::string(w, '.'));
            art[3].replace(4, 3, "###");
            art[16].replace(22, 3, "###");
            roads = std::make_shared<mp::RoadMap>(mp::roadsWithElevation(*mapFromArt(art), *dem));
            to::SlopeParams p;
            p.kUp = 2.0;
            p.kDown = 0.5;
            p.maxGrade = 0.6;
            si = terraplan::state_spaces::makeTerrainSpaceInformation(roads, dem, p.maxGrade);
            opt = std::make_shared<to::WeightedSlopeObjective>(si, roads, dem, p);
        }
    };

    /** One planner on one problem: the status, and the path checks. */
    ob::PlannerStatus runOne(const std::string &name, const ob::SpaceInformationPtr &si,
                             const ob::ProblemDefinitionPtr &pdef, std::string &text)
    {
        auto planner = te::PlannerRegistry::instance().allocate(name, si);
        planner->setProblemDefinition(pdef);
        planner->setup();
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(TIME));
        text = te::statusText(*planner, status);
        if (pdef->getSolutionCount() > 0)
        {
            auto *path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            EXPECT_GE(path->getStateCount(), 2u) << name;
            EXPECT_TRUE(path->check()) << name << ": returned path fails PathGeometric::check()";
            // The exact validator (cells crossed, grades), segment by segment.
            const auto *exact =
                dynamic_cast<const terraplan::state_spaces::RasterMotionValidator *>(si->getMotionValidator().get());
            EXPECT_NE(exact, nullptr) << "the space's motion validator is not the exact raster one";
            for (std::size_t i = 1; exact && i < path->getStateCount(); ++i)
                EXPECT_TRUE(exact->checkMotion(path->getState(i - 1), path->getState(i)))
                    << name << ": segment " << i << " of " << path->getStateCount() - 1 << " is invalid";
        }
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            EXPECT_TRUE(pdef->hasExactSolution()) << name;
        }
        return status;
    }

    /** Every registry planner on a problem made fresh for each (\e make), with the checks common
        to all; prints the statuses. */
    template <class Make>
    void runEvery(const std::string &what, const ob::SpaceInformationPtr &si, Make &&make)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        const auto names = te::PlannerRegistry::instance().names();
        ASSERT_GE(names.size(), 30u);
        for (const auto &name : names)
        {
            std::string text;
            const ob::PlannerStatus status = runOne(name, si, make(), text);
            std::cout << what << "  " << name << ": " << text << std::endl;
            const auto type = static_cast<ob::PlannerStatus::StatusType>(status);
            if (VEHICLE_ONLY.count(name))
            {
                EXPECT_EQ(type, ob::PlannerStatus::INVALID_START) << name << ": " << text;
                continue;
            }
            EXPECT_NE(type, ob::PlannerStatus::UNKNOWN) << name;
            EXPECT_EQ(text.find("Unknown status"), std::string::npos) << name << ": " << text;
            // The problem is valid and solvable: no complaint about start, goal or goal type.
            EXPECT_NE(type, ob::PlannerStatus::INVALID_START) << name;
            EXPECT_NE(type, ob::PlannerStatus::INVALID_GOAL) << name;
            EXPECT_NE(type, ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE) << name;
            EXPECT_NE(type, ob::PlannerStatus::ABORT) << name << ": " << text;
            if (type == ob::PlannerStatus::CRASH)
            {
                EXPECT_TRUE(MAY_CRASH.count(name)) << name << ": " << text;
                EXPECT_GT(text.size(), std::string("Crashed: ").size()) << name << ": a crash without its reason";
            }
            if (EXACT.count(name))
            {
                EXPECT_EQ(type, ob::PlannerStatus::EXACT_SOLUTION) << name << ": " << text;
            }
        }
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    }
}  // namespace

TEST(EveryPlanner, SolvesOrSaysWhyOnARoadMap)
{
    const auto map = mapFromArt(terraplan::test::twoWallsArt());
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    const auto opt = std::make_shared<to::RoadCostObjective>(si, map, to::CostModel::EXACT);
    runEvery("road", si, [&] { return terraplan::state_spaces::makeRasterProblem(si, 1.5, 1.5, 38.5, 10.5, opt); });
}

TEST(EveryPlanner, SolvesOrSaysWhyOnTerrain)
{
    const Terrain t;
    runEvery("terrain", t.si,
             [&] { return terraplan::state_spaces::makeRasterProblem(t.si, 1.5, 1.5, 28.5, 18.5, t.opt); });
}

TEST(EveryPlanner, RasterSpacesProjectOntoPixels)
{
    // KPIECE1, BKPIECE1, LBKPIECE1, SBL, ... use the space's default projection: on a raster it is
    // (x, y) itself, in cells of 1/20 of the raster along each axis (at least one pixel).
    const auto road = terraplan::state_spaces::makeRoadSpaceInformation(mapFromArt(terraplan::test::twoWallsArt()));
    const Terrain t;
    for (const auto &si : {road, t.si})
    {
        const auto &space = si->getStateSpace();
        ASSERT_TRUE(space->hasDefaultProjection()) << space->getName();
        const auto proj = space->getDefaultProjection();
        ASSERT_EQ(proj->getDimension(), 2u);
        ob::State *s = space->allocState();
        s->as<terraplan::state_spaces::RasterStateSpace::StateType>()->values[0] = 12.25;
        s->as<terraplan::state_spaces::RasterStateSpace::StateType>()->values[1] = 3.75;
        Eigen::VectorXd v(2);
        proj->project(s, v);
        EXPECT_EQ(v[0], 12.25);
        EXPECT_EQ(v[1], 3.75);
        Eigen::VectorXi c(2);
        proj->computeCoordinates(s, c);
        space->freeState(s);
        const auto &cell = proj->getCellSizes();
        ASSERT_EQ(cell.size(), 2u);
        const auto *raster = space->as<terraplan::state_spaces::RasterStateSpace>();
        EXPECT_EQ(cell[0], std::max(1.0, raster->width() / 20.0)) << space->getName();
        EXPECT_EQ(cell[1], std::max(1.0, raster->height() / 20.0)) << space->getName();
        EXPECT_EQ(c[0], static_cast<int>(std::floor(12.25 / cell[0])));
        EXPECT_EQ(c[1], static_cast<int>(std::floor(3.75 / cell[1])));
    }
}

TEST(EveryPlanner, UnreachableGoalIsAbortedGoalUnreachable)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto map = mapFromArt({"....#....", "....#....", "....#...."});
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    const auto opt = std::make_shared<to::RoadCostObjective>(si, map, to::CostModel::EXACT);
    for (const std::string name : {"GridDijkstra", "GridAStar", "GridAnyAngle", "NIACO"})
    {
        std::string text;
        const auto status =
            runOne(name, si, terraplan::state_spaces::makeRasterProblem(si, 0.5, 1.5, 8.5, 1.5, opt), text);
        EXPECT_EQ(status, ob::PlannerStatus::ABORT) << name;
        EXPECT_EQ(text, "Aborted: goal unreachable") << name;
    }
    // A sampling planner cannot prove it: it runs out of time with at best an approximate path.
    std::string text;
    const auto status =
        runOne("RRTstar", si, terraplan::state_spaces::makeRasterProblem(si, 0.5, 1.5, 8.5, 1.5, opt), text);
    EXPECT_TRUE(status == ob::PlannerStatus::APPROXIMATE_SOLUTION || status == ob::PlannerStatus::TIMEOUT) << text;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}
