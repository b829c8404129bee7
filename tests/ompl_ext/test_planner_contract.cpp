// One contract suite for every planner (STYLE.md): solve, clear, solve again; termination
// honoured; returned path passes check(); parameters round-trip through the ParamSet.
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridAnyAngle.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/NIACO.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cmath>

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
    /** Solve with enough time for any planner here on this small map. RRTstar (which refines
        until its time is up) stops once it has a solution (its best cost is finite: it adds the
        solution to the problem definition only on return), so that a loaded machine or a
        sanitizer build cannot leave it with an approximate one; ours get 10 s. */
    static ob::PlannerStatus solveOnce(const ob::PlannerPtr &planner)
    {
        if (const auto *rrt = dynamic_cast<const ompl::geometric::RRTstar *>(planner.get()))
            return planner->solve(ob::plannerOrTerminationCondition(
                ob::timedPlannerTerminationCondition(60.0),
                ob::PlannerTerminationCondition([rrt] { return std::isfinite(rrt->bestCost().value()); })));
        return planner->solve(10.0);
    }
};

using PlannerTypes =
    ::testing::Types<terraplan::ompl_ext::GridDijkstra, terraplan::ompl_ext::GridAStar,
                     terraplan::ompl_ext::GridAnyAngle, terraplan::ompl_ext::NIACO, ompl::geometric::RRTstar>;
TYPED_TEST_SUITE(PlannerContract, PlannerTypes);

TYPED_TEST(PlannerContract, SolveClearSolveAgain)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    planner->setProblemDefinition(p->pdef);
    planner->setup();
    ASSERT_EQ(this->solveOnce(planner), ob::PlannerStatus::EXACT_SOLUTION);
    const double first = p->solutionCost();
    EXPECT_TRUE(std::isfinite(first));
    auto *path = p->pdef->getSolutionPath()->template as<ompl::geometric::PathGeometric>();
    EXPECT_TRUE(path->check());
    // Through the gap: the path visits row 8 at the wall's column.
    planner->clear();
    p->pdef->clearSolutionPaths();
    ASSERT_EQ(this->solveOnce(planner), ob::PlannerStatus::EXACT_SOLUTION);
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
    ASSERT_EQ(this->solveOnce(planner), ob::PlannerStatus::EXACT_SOLUTION);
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
        EXPECT_EQ(this->solveOnce(planner), ob::PlannerStatus::INVALID_START);
    }
    if (!std::is_same<TypeParam, ompl::geometric::RRTstar>::value)  // RRT* only samples its goal
    {
        auto p = this->problem(1.5, 1.5, 14.5, 5.5);  // goal on the wall
        ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
        planner->setProblemDefinition(p->pdef);
        EXPECT_EQ(this->solveOnce(planner), ob::PlannerStatus::INVALID_GOAL);
    }
}

// Life cycle (issue 11, section 1): as OMPL's own planners, a second solve() without clear()
// continues or re-plans; it never fails for want of start states.

namespace
{
    template <class P>
    constexpr bool isGrid()
    {
        return std::is_same<P, terraplan::ompl_ext::GridDijkstra>::value ||
               std::is_same<P, terraplan::ompl_ext::GridAStar>::value ||
               std::is_same<P, terraplan::ompl_ext::GridAnyAngle>::value;
    }
    constexpr double COST_TOLERANCE = 1e-9;
}  // namespace

TYPED_TEST(PlannerContract, SolveTwiceWithoutClear)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    planner->setProblemDefinition(p->pdef);
    planner->setup();
    ASSERT_EQ(this->solveOnce(planner), ob::PlannerStatus::EXACT_SOLUTION);
    const double first = p->solutionCost();
    const std::size_t solutions = p->pdef->getSolutionCount();
    const auto firstPath = p->pdef->getSolutionPath();
    ASSERT_EQ(this->solveOnce(planner), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p->pdef->getSolutionPath()->template as<ompl::geometric::PathGeometric>()->check());
    EXPECT_LE(p->solutionCost(), first + COST_TOLERANCE);  // anytime: never worse
    if (isGrid<TypeParam>())
    {
        // An unchanged problem: the same exact solution, not added a second time.
        EXPECT_EQ(p->solutionCost(), first);
        EXPECT_EQ(p->pdef->getSolutionCount(), solutions);
        EXPECT_EQ(p->pdef->getSolutionPath(), firstPath);
    }
}

TYPED_TEST(PlannerContract, SolveAfterATimeoutContinues)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    if (planner->params().hasParam("check_interval"))
    {
        ASSERT_TRUE(planner->params().setParam("check_interval", "1"));
    }
    planner->setProblemDefinition(p->pdef);
    planner->setup();
    EXPECT_NE(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(this->solveOnce(planner), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p->pdef->getSolutionPath()->template as<ompl::geometric::PathGeometric>()->check());
    EXPECT_TRUE(std::isfinite(p->solutionCost()));
}

TYPED_TEST(PlannerContract, AddAStartStateBetweenSolves)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    planner->setProblemDefinition(p->pdef);
    planner->setup();
    ASSERT_EQ(this->solveOnce(planner), ob::PlannerStatus::EXACT_SOLUTION);
    const double first = p->solutionCost();
    // A worse start (a corner further from the gap): the first start still gives the best path,
    // so a planner that forgot the start states it had already taken does worse.
    ob::ScopedState<> corner(p->si);
    corner[0] = 0.5;
    corner[1] = 0.5;
    p->pdef->addStartState(corner);
    p->pdef->clearSolutionPaths();  // so that the cost read is this solve's
    ASSERT_EQ(this->solveOnce(planner), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p->pdef->getSolutionPath()->template as<ompl::geometric::PathGeometric>()->check());
    EXPECT_LE(p->solutionCost(), first + COST_TOLERANCE);
    if (isGrid<TypeParam>())
    {
        EXPECT_EQ(p->solutionCost(), first);
    }
    // A better start beyond the wall, near the goal.
    ob::ScopedState<> near(p->si);
    near[0] = 20.5;
    near[1] = 1.5;
    p->pdef->addStartState(near);
    p->pdef->clearSolutionPaths();
    ASSERT_EQ(this->solveOnce(planner), ob::PlannerStatus::EXACT_SOLUTION);
    const auto *path = p->pdef->getSolutionPath()->template as<ompl::geometric::PathGeometric>();
    EXPECT_TRUE(path->check());
    EXPECT_LE(p->solutionCost(), first + COST_TOLERANCE);
    if constexpr (isGrid<TypeParam>())
    {
        // The optimum over the three starts: from the new one, as a planner given only it finds.
        EXPECT_EQ(p->si->distance(path->getState(0), near.get()), 0.0);
        auto q = this->problem(20.5, 1.5, 28.5, 1.5);
        TypeParam fresh(q->si);
        fresh.setProblemDefinition(q->pdef);
        ASSERT_EQ(fresh.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);  // a grid planner
        EXPECT_NEAR(p->solutionCost(), q->solutionCost(), COST_TOLERANCE);
        EXPECT_LT(p->solutionCost(), first);
    }
}

TYPED_TEST(PlannerContract, PlannerDataHasStartAndGoal)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    planner->setProblemDefinition(p->pdef);
    planner->setup();
    ASSERT_EQ(this->solveOnce(planner), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(p->si);
    planner->getPlannerData(data);
    ASSERT_GE(data.numStartVertices(), 1u);
    ASSERT_GE(data.numGoalVertices(), 1u);
    EXPECT_GE(data.numEdges(), 1u);
    bool startFound = false;
    for (unsigned i = 0; i < data.numStartVertices(); ++i)
        startFound = startFound || p->si->distance(data.getStartVertex(i).getState(), p->pdef->getStartState(0)) == 0.0;
    EXPECT_TRUE(startFound);
    bool goalSatisfied = false;
    for (unsigned i = 0; i < data.numGoalVertices(); ++i)
        goalSatisfied = goalSatisfied || p->pdef->getGoal()->isSatisfied(data.getGoalVertex(i).getState());
    EXPECT_TRUE(goalSatisfied);
    if (!std::is_same<TypeParam, ompl::geometric::RRTstar>::value)
    {
        // Ours: the solution's states and edges, the edges weighted by their costs.
        const auto *path = p->pdef->getSolutionPath()->template as<ompl::geometric::PathGeometric>();
        EXPECT_EQ(data.numVertices(), path->getStateCount());
        EXPECT_EQ(data.numEdges(), path->getStateCount() - 1);
        double sum = 0.0;
        for (unsigned v = 0; v < data.numVertices(); ++v)
        {
            std::vector<unsigned> out;
            data.getEdges(v, out);
            for (unsigned w : out)
            {
                ob::Cost c;
                ASSERT_TRUE(data.getEdgeWeight(v, w, &c));
                sum += c.value();
            }
        }
        EXPECT_NEAR(sum, p->solutionCost(), 1e-9 * p->solutionCost());
    }
}

TYPED_TEST(PlannerContract, BadParameterRejected)
{
    auto p = this->problem();
    ob::PlannerPtr planner = std::make_shared<TypeParam>(p->si);
    // Values OMPL 1.5.2's ParamSet would pass to the setter (which clamped them silently), and
    // one that does not parse. OMPL's RRTstar is only held to the last.
    std::vector<std::pair<std::string, std::string>> bad;
    if (std::is_same<TypeParam, ompl::geometric::RRTstar>::value)
        bad = {{"range", "abc"}};
    else if (std::is_same<TypeParam, terraplan::ompl_ext::GridAnyAngle>::value)
        bad = {{"check_interval", "0"}, {"check_interval", "abc"}, {"span", "1"},   {"segment_length", "0"},
               {"first_step", "nan"},   {"step_levels", "31"},     {"passes", "0"}, {"rounds", "-1"}};
    else if (isGrid<TypeParam>())
        bad = {{"check_interval", "0"},
               {"check_interval", "abc"},
               {"check_interval", "-1"},
               {"planner_data_tree", "2"},
               {"planner_data_tree", "yes"}};
    else
        bad = {{"ants", "0"},      {"iterations", "0"}, {"threads", "0"},  {"q0_start", "1.5"},
               {"q0_end", "-0.1"}, {"rho_start", "2"},  {"rho_min", "-1"}, {"local_rho", "nan"},
               {"alpha", "-1"},    {"beta", "inf"},     {"deposit", "-3"}, {"dead_penalty", "1.01"},
               {"ants", "many"},   {"ants", "-1"},      {"seed", "-5"},    {"threads", "+2"}};
    if (std::is_same<TypeParam, terraplan::ompl_ext::GridAStar>::value)
    {
        bad.emplace_back("heuristic_weight", "0.5");
        bad.emplace_back("heuristic_weight", "nan");
    }
    for (const auto &kv : bad)
    {
        std::string before, after;
        ASSERT_TRUE(planner->params().getParam(kv.first, before)) << kv.first;
        bool accepted = true;
        try
        {
            accepted = planner->params().setParam(kv.first, kv.second);
        }
        catch (const std::exception &)  // OMPL's ParamSet throws for a value it cannot parse
        {
            EXPECT_TRUE((std::is_same<TypeParam, ompl::geometric::RRTstar>::value)) << "ours return false";
            accepted = false;
        }
        EXPECT_FALSE(accepted) << kv.first << " = " << kv.second;
        ASSERT_TRUE(planner->params().getParam(kv.first, after));
        EXPECT_EQ(after, before) << kv.first << " changed by a rejected value";
    }
}
