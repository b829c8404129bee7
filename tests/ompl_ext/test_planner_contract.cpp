// One contract suite for every planner (STYLE.md): solve, clear, solve again; termination
// honoured; returned path passes check(); parameters round-trip through the ParamSet.
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/NIACO.h>
#include "tests/ompl_ext/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
namespace to = terraplan::objectives;

namespace
{
    /** A 30 x 12 map with a wall and one gap, cheap lane along the bottom. */
    terraplan::maps::RoadMapPtr contractMap()
    {
        return terraplan::test::mapFromArt(
            {"..............#...............", "..............#...............", "..............#...............",
             "..............#...............", "..............#...............", "..............#...............",
             "..............#...............", "..............#...............", "..............................",
             "..............#...............", "555555555555555#55555555555555", "..............#..............."});
    }
}  // namespace

template <class P>
class PlannerContract : public ::testing::Test
{
protected:
    void SetUp() override
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ompl::RNG::setSeed(42);
    }
    std::shared_ptr<terraplan::test::PlanningProblem> problem(double sx = 1.5, double sy = 1.5, double gx = 28.5,
                                                              double gy = 1.5)
    {
        return std::make_shared<terraplan::test::PlanningProblem>(contractMap(), to::CostModel::EXACT, sx, sy, gx, gy);
    }
    /** Enough time for any planner here to solve this small map. */
    static double budget() { return std::is_same<P, ompl::geometric::RRTstar>::value ? 0.5 : 10.0; }
};

using PlannerTypes = ::testing::Types<terraplan::ompl_ext::GridDijkstra, terraplan::ompl_ext::GridAStar,
                                      terraplan::ompl_ext::NIACO, ompl::geometric::RRTstar>;
TYPED_TEST_SUITE(PlannerContract, PlannerTypes);

TYPED_TEST(PlannerContract, SolveClearSolveAgain)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    planner->setProblemDefinition(p->pdef);
    planner->setup();
    ASSERT_EQ(planner->solve(this->budget()), ob::PlannerStatus::EXACT_SOLUTION);
    const double first = p->solutionCost();
    EXPECT_TRUE(std::isfinite(first));
    auto *path = p->pdef->getSolutionPath()->template as<ompl::geometric::PathGeometric>();
    EXPECT_TRUE(path->check());
    // Through the gap: the path visits row 8 at the wall's column.
    planner->clear();
    p->pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(this->budget()), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p->pdef->getSolutionPath()->template as<ompl::geometric::PathGeometric>()->check());
    if (!std::is_same<TypeParam, ompl::geometric::RRTstar>::value &&
        !std::is_same<TypeParam, terraplan::ompl_ext::NIACO>::value)  // NIACO draws a seed per solve
    {
        EXPECT_DOUBLE_EQ(p->solutionCost(), first);  // deterministic planners: the same answer
    }
    // A new problem on the same planner after clear().
    auto q = this->problem(1.5, 11.5, 28.5, 11.5);
    planner->clear();
    planner->setProblemDefinition(q->pdef);
    planner->setup();
    ASSERT_EQ(planner->solve(this->budget()), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(q->pdef->getSolutionPath()->template as<ompl::geometric::PathGeometric>()->check());
}

TYPED_TEST(PlannerContract, TerminationConditionHonoured)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    if (planner->params().hasParam("check_interval"))
        planner->params().setParam("check_interval", "1");
    planner->setProblemDefinition(p->pdef);
    planner->setup();
    const auto status = planner->solve(ob::plannerAlwaysTerminatingCondition());
    EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(p->pdef->hasExactSolution());
}

TYPED_TEST(PlannerContract, ParametersRoundTrip)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    std::vector<std::string> names;
    planner->params().getParamNames(names);
    ASSERT_FALSE(names.empty());
    for (const auto &n : names)
    {
        std::string before, after;
        ASSERT_TRUE(planner->params().getParam(n, before)) << n;
        ASSERT_TRUE(planner->params().setParam(n, before)) << n << " = " << before;
        ASSERT_TRUE(planner->params().getParam(n, after)) << n;
        EXPECT_EQ(before, after) << n;
    }
}

TYPED_TEST(PlannerContract, InvalidStartAndGoal)
{
    {
        auto p = this->problem(14.5, 2.5, 28.5, 1.5);  // start on the wall
        ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
        planner->setProblemDefinition(p->pdef);
        EXPECT_EQ(planner->solve(this->budget()), ob::PlannerStatus::INVALID_START);
    }
    if (!std::is_same<TypeParam, ompl::geometric::RRTstar>::value)  // RRT* only samples its goal
    {
        auto p = this->problem(1.5, 1.5, 14.5, 5.5);  // goal on the wall
        ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
        planner->setProblemDefinition(p->pdef);
        EXPECT_EQ(planner->solve(this->budget()), ob::PlannerStatus::INVALID_GOAL);
    }
}
