// What GridPlanner and NIACO share around their searches (ompl_ext/src/LatticeGeometry.h,
// LatticeProblem.h): the lattice's index maths, whether an objective's lattice view fits the
// space's cells, and adding a cell path to the problem definition once.
#include <terraplan/ompl_ext/src/LatticeGeometry.h>
#include <terraplan/ompl_ext/src/LatticeProblem.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/state_spaces/RasterProblem.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
namespace dt = terraplan::ompl_ext::detail;
namespace to = terraplan::objectives;

using terraplan::test::exactProblem;

TEST(LatticeGeometry, EveryDirectionStepsToItsNeighbourAndBack)
{
    const int width = 7;
    const to::CellIndex c = 3 * width + 4;  // (4, 3)
    for (int d = 0; d < 8; ++d)
    {
        const to::CellIndex nb = dt::latticeStep(c, d, width);
        EXPECT_EQ(dt::cellX(nb, width), 4 + to::LATTICE_DX[d]) << "direction " << d;
        EXPECT_EQ(dt::cellY(nb, width), 3 + to::LATTICE_DY[d]) << "direction " << d;
        EXPECT_EQ(dt::directionOf(c, nb, width), d);
        EXPECT_EQ(static_cast<long>(nb) - static_cast<long>(c), dt::latticeOffset(d, width));
    }
    EXPECT_EQ(dt::directionOf(c, c, width), -1);  // no step
}

class LatticeProblemTest : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }

    const terraplan::test::PlanningProblem p =
        exactProblem(terraplan::test::mapFromArt({".....", ".....", "....."}), 0.5, 1.5, 4.5, 1.5);
    dt::LatticeCells cells() const
    {
        dt::LatticeCells c;
        EXPECT_TRUE(dt::latticeCellsOf(p.si, "test", c));
        return c;
    }
};

TEST_F(LatticeProblemTest, ALatticeObjectiveOnItsOwnSpaceMatches)
{
    to::LatticeViewPtr view;
    EXPECT_EQ(dt::matchLatticeView(p.pdef, cells(), view), dt::LatticeFit::MATCH);
    ASSERT_TRUE(view);
    EXPECT_EQ(view->width(), 5);
    EXPECT_EQ(view->height(), 3);
}

TEST_F(LatticeProblemTest, CellsOffTheOriginDoNotMatch)
{
    dt::LatticeCells shifted = cells();
    shifted.lowX = 1.0;
    to::LatticeViewPtr view = p.opt->latticeView();  // reset when it does not fit
    EXPECT_EQ(dt::matchLatticeView(p.pdef, shifted, view), dt::LatticeFit::MISMATCH);
    EXPECT_FALSE(view);
    dt::LatticeCells wider = cells();
    wider.width = 6;
    EXPECT_EQ(dt::matchLatticeView(p.pdef, wider, view), dt::LatticeFit::MISMATCH);
}

TEST_F(LatticeProblemTest, AnObjectiveWithoutALatticeViewHasNone)
{
    to::LatticeViewPtr view;
    p.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(p.si));
    EXPECT_EQ(dt::matchLatticeView(p.pdef, cells(), view), dt::LatticeFit::NONE);
    EXPECT_EQ(dt::matchLatticeView(nullptr, cells(), view), dt::LatticeFit::NONE);
    EXPECT_FALSE(view);
}

TEST_F(LatticeProblemTest, AddsTheCellPathAsAnOptimizedSolution)
{
    const dt::LatticeCells c = cells();
    const auto goals = dt::goalCells(p.si, p.pdef->getGoal().get(), c, nullptr);
    ASSERT_EQ(goals.size(), 1u);
    const std::vector<to::CellIndex> row{5, 6, 7, 8, 9};  // the middle row, left to right
    const auto sol = dt::addLatticeSolution(p.si, *p.pdef, c, row, p.pdef->getStartState(0), goals, "Mine");
    ASSERT_TRUE(sol.path);
    EXPECT_EQ(sol.path->getStateCount(), 2u);  // collinear centres merged
    EXPECT_DOUBLE_EQ(sol.cost.value(), 4.0);   // weight 1, 4 cells of 1 m from centre to centre
    EXPECT_DOUBLE_EQ(p.pdef->getSolutionPath()->cost(p.opt).value(), 4.0);
    const auto solutions = p.pdef->getSolutions();
    ASSERT_EQ(solutions.size(), 1u);
    EXPECT_EQ(solutions[0].plannerName_, "Mine");
    EXPECT_EQ(solutions[0].opt_, p.pdef->getOptimizationObjective());
    EXPECT_DOUBLE_EQ(solutions[0].cost_.value(), 4.0);
    EXPECT_TRUE(dt::holdsSolution(*p.pdef, sol.path));
    p.pdef->clearSolutionPaths();
    EXPECT_FALSE(dt::holdsSolution(*p.pdef, sol.path));
    EXPECT_FALSE(dt::holdsSolution(*p.pdef, nullptr));
}
