// plannerFigures(), the one reading of a solve()'s memory, expansions and best cost that `plan`
// prints and the benchmark glue records: the planner's own report where it has one (through the
// registry's GuardedPlanner), the heap growth it is given otherwise.
#include <terraplan/ompl_ext/GridPlanner.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/NIACO.h>
#include <terraplan/ompl_ext/PlannerFigures.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace ob = ompl::base;
namespace to = terraplan::objectives;
namespace te = terraplan::ompl_ext;
using terraplan::test::mapFromArt;
using terraplan::test::PlanningProblem;

namespace
{
    PlanningProblem problem()
    {
        return PlanningProblem(mapFromArt({"..........", ".####.###.", "...2......", "..........", ".9.......1"}),
                               to::CostModel::EXACT, 0.5, 0.5, 9.5, 4.5);
    }

    /** A planner from the registry (so wrapped in a GuardedPlanner), solved on \e p. */
    ob::PlannerPtr solved(const std::string &type, const PlanningProblem &p, const std::vector<std::string> &settings,
                          double seconds)
    {
        auto planner = te::PlannerRegistry::instance().allocate(type, p.si);
        te::applySettings(*planner, settings);
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        planner->solve(ob::timedPlannerTerminationCondition(seconds));
        return planner;
    }
}  // namespace

TEST(PlannerFigures, GridPlannerReportsItsOwnMemoryAndExpansions)
{
    const auto p = problem();
    const auto planner = solved("GridAStar", p, {}, 10.0);
    ASSERT_NE(dynamic_cast<const te::GuardedPlanner *>(planner.get()), nullptr);
    const auto *grid = te::plannerAs<te::GridPlanner>(*planner);
    ASSERT_NE(grid, nullptr);
    // The heap growth given is ignored: the planner's own figure wins.
    const auto f = te::plannerFigures(*planner, 1000, 999999);
    EXPECT_TRUE(f.memoryReported);
    EXPECT_EQ(f.memoryBytes, grid->memoryBytes());
    EXPECT_GT(f.memoryBytes, 0u);
    ASSERT_TRUE(f.expansions.has_value());
    EXPECT_EQ(*f.expansions, grid->expansions());
    EXPECT_GT(*f.expansions, 0u);
    EXPECT_FALSE(f.iterations.has_value());
    EXPECT_FALSE(f.ants.has_value());
    ASSERT_TRUE(f.bestCost.has_value());
    EXPECT_DOUBLE_EQ(*f.bestCost, p.solutionCost());
}

TEST(PlannerFigures, NiacoReportsItsOwnMemoryNotTheHeapGrowth)
{
    const auto p = problem();
    const auto planner = solved("NIACO", p, {"seed=5", "iterations=4"}, 60.0);
    const auto *niaco = te::plannerAs<te::NIACO>(*planner);
    ASSERT_NE(niaco, nullptr);
    const auto f = te::plannerFigures(*planner, 0, niaco->memoryBytes() + 12345);
    EXPECT_TRUE(f.memoryReported);
    EXPECT_EQ(f.memoryBytes, niaco->memoryBytes());
    EXPECT_GT(f.memoryBytes, 0u);
    EXPECT_FALSE(f.expansions.has_value());
    ASSERT_TRUE(f.iterations.has_value());
    EXPECT_EQ(*f.iterations, 4u);
    ASSERT_TRUE(f.ants.has_value());
    EXPECT_EQ(*f.ants, niaco->antsWalked());
    ASSERT_TRUE(f.bestCost.has_value());
    EXPECT_DOUBLE_EQ(*f.bestCost, niaco->bestCost());
    EXPECT_DOUBLE_EQ(*f.bestCost, p.solutionCost());
}

TEST(PlannerFigures, OtherPlannersGetTheirHeapGrowth)
{
    const auto p = problem();
    const auto planner = solved("RRTConnect", p, {}, 5.0);
    ASSERT_TRUE(p.pdef->hasExactSolution());
    const auto f = te::plannerFigures(*planner, 1000, 5096);
    EXPECT_FALSE(f.memoryReported);
    EXPECT_EQ(f.memoryBytes, 4096u);
    EXPECT_FALSE(f.expansions.has_value());
    EXPECT_FALSE(f.iterations.has_value());
    ASSERT_TRUE(f.bestCost.has_value());
    EXPECT_DOUBLE_EQ(*f.bestCost, p.solutionCost());
    // A heap that shrank during solve() is no negative memory.
    EXPECT_EQ(te::plannerFigures(*planner, 5096, 1000).memoryBytes, 0u);
}

TEST(PlannerFigures, NoSolutionNoBestCost)
{
    // The goal is walled off: the grid search exhausts and adds no solution.
    const auto p =
        PlanningProblem(mapFromArt({"...#..", "...#..", "...#.."}), to::CostModel::EXACT, 0.5, 0.5, 5.5, 2.5);
    const auto planner = solved("GridDijkstra", p, {}, 10.0);
    const auto f = te::plannerFigures(*planner, 0, 0);
    EXPECT_FALSE(f.bestCost.has_value());
    EXPECT_TRUE(f.memoryReported);
    ASSERT_TRUE(f.expansions.has_value());
    EXPECT_GT(*f.expansions, 0u);
}

TEST(PlannerFigures, HeapInUseSeesAnAllocation)
{
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer replaces malloc: glibc's mallinfo2 does not see its blocks";
#endif
    // Small blocks: glibc serves large ones by mmap, outside the heap mallinfo2 counts.
    const std::size_t before = te::heapInUse();
    std::vector<std::unique_ptr<char[]>> blocks;
    for (int i = 0; i < 10000; ++i)
        blocks.push_back(std::make_unique<char[]>(64));
    EXPECT_GE(te::heapInUse(), before + 10000 * 64);
}
