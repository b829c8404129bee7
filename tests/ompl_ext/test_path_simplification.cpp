// simplifyWithObjective: path simplification that never raises the cost under the objective,
// against OMPL's own PathSimplifier (length only, as SimpleSetup makes it, or given the objective).
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/PathSimplification.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cmath>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace to = terraplan::objectives;
using terraplan::test::mapFromArt;
using terraplan::test::PlanningProblem;

namespace
{
    /** A weight-1 road around a dear (weight 9) but drivable field: the cheapest path from the
        left edge to the right edge follows the road; the straight line crosses the field. */
    std::vector<std::string> roadAroundAField()
    {
        std::vector<std::string> art(11, "." + std::string(28, '9') + ".");
        art.front() = art.back() = std::string(30, '.');
        return art;
    }

    /** The optimal lattice path of \e p (GridAStar), as a fresh copy. */
    og::PathGeometric optimalPath(const PlanningProblem &p)
    {
        terraplan::ompl_ext::GridAStar planner(p.si);
        planner.setProblemDefinition(p.pdef);
        EXPECT_EQ(planner.solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
        return *p.pdef->getSolutionPath()->as<og::PathGeometric>();
    }
}  // namespace

TEST(PathSimplification, LengthSimplifierRaisesTheCostTheObjectiveAwareOneDoesNot)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(3);
    const PlanningProblem p(mapFromArt(roadAroundAField()), to::CostModel::EXACT, 0.5, 5.5, 29.5, 5.5);
    const og::PathGeometric planned = optimalPath(p);
    const double plannedCost = planned.cost(p.opt).value();
    ASSERT_LT(plannedCost, 50.0) << "the planner should follow the road";

    // OMPL's default, as SimpleSetup::simplifySolution() (and so Benchmark) runs it: by length.
    og::PathGeometric byLength(planned);
    og::PathSimplifier(p.si, p.pdef->getGoal()).simplifyMax(byLength);
    EXPECT_GT(byLength.cost(p.opt).value(), 2.0 * plannedCost) << "shortened across the field";

    // The pitfall: given the objective, simplifyMax() still cuts across (reduceVertices() joins
    // any two vertices a valid motion joins, whatever it costs).
    og::PathGeometric withObjective(planned);
    og::PathSimplifier(p.si, p.pdef->getGoal(), p.opt).simplifyMax(withObjective);
    EXPECT_GT(withObjective.cost(p.opt).value(), plannedCost);

    og::PathGeometric ours(planned);
    const auto r = terraplan::ompl_ext::simplifyWithObjective(ours, p.opt, ob::plannerNonTerminatingCondition(),
                                                              p.pdef->getGoal());
    EXPECT_DOUBLE_EQ(r.costBefore, plannedCost);
    EXPECT_LE(r.costAfter, r.costBefore);
    EXPECT_LE(ours.cost(p.opt).value(), plannedCost);
    EXPECT_DOUBLE_EQ(ours.cost(p.opt).value(), r.costAfter);
    EXPECT_TRUE(ours.check());
    EXPECT_EQ(p.si->distance(ours.getState(0), planned.getState(0)), 0.0);
    EXPECT_EQ(p.si->distance(ours.getState(ours.getStateCount() - 1), planned.getState(planned.getStateCount() - 1)),
              0.0);
}

TEST(PathSimplification, LowersTheCostWhenAStraighterPathIsCheaper)
{
    // On a uniform map the lattice path (diagonal, then straight) is longer than the straight
    // line, which simplification finds.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(3);
    const PlanningProblem p(mapFromArt(std::vector<std::string>(5, "..........")), to::CostModel::EXACT, 0.5, 0.5, 9.5,
                            3.5);
    og::PathGeometric path = optimalPath(p);
    const double planned = path.cost(p.opt).value();
    EXPECT_NEAR(planned, 3.0 * std::sqrt(2.0) + 6.0, 1e-9);
    const auto r = terraplan::ompl_ext::simplifyWithObjective(path, p.opt, ob::plannerNonTerminatingCondition(),
                                                              p.pdef->getGoal());
    EXPECT_TRUE(r.changed);
    EXPECT_NEAR(r.costAfter, std::sqrt(81.0 + 9.0), 1e-9);
    EXPECT_EQ(path.getStateCount(), 2u);
}

TEST(PathSimplification, KeepsThePathWhenNothingIsCheaper)
{
    // A straight path on a uniform map is already optimal: nothing changes.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const PlanningProblem p(mapFromArt({"..........", ".........."}), to::CostModel::EXACT, 0.5, 0.5, 9.5, 0.5);
    og::PathGeometric two(p.si, p.pdef->getStartState(0), p.pdef->getGoal()->as<ob::GoalState>()->getState());
    const auto r =
        terraplan::ompl_ext::simplifyWithObjective(two, p.opt, ob::plannerNonTerminatingCondition(), p.pdef->getGoal());
    EXPECT_FALSE(r.changed);
    EXPECT_EQ(r.costAfter, r.costBefore);
    EXPECT_EQ(two.getStateCount(), 2u);
}

TEST(PathSimplification, AnExpiredConditionLeavesThePathAsItWas)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const PlanningProblem p(mapFromArt(roadAroundAField()), to::CostModel::EXACT, 0.5, 5.5, 29.5, 5.5);
    const og::PathGeometric planned = optimalPath(p);
    og::PathGeometric path(planned);
    const auto r = terraplan::ompl_ext::simplifyWithObjective(
        path, p.opt, ob::PlannerTerminationCondition([] { return true; }), p.pdef->getGoal());
    EXPECT_FALSE(r.changed);
    EXPECT_EQ(path.getStateCount(), planned.getStateCount());
}
