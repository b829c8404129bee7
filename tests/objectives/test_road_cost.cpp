// Line integrals and paper chains with hand-computed answers.
#include <terraplan/objectives/RoadCost.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <cmath>

using terraplan::objectives::exactSegmentCost;
using terraplan::objectives::paperSegmentCost;
using terraplan::objectives::scorePath;
using terraplan::test::mapFromArt;

namespace
{
    const double SQRT2 = std::sqrt(2.0);
}

TEST(ExactSegmentCost, AxisAligned)
{
    const auto map = mapFromArt({"1234"}, 2.0);
    // centre of cell 0 to centre of cell 3: 0.5*1 + 2 + 3 + 0.5*4 = 7.5 cells of weight, x 2 m
    EXPECT_DOUBLE_EQ(exactSegmentCost(*map, 0.5, 0.5, 3.5, 0.5), 15.0);
    EXPECT_DOUBLE_EQ(exactSegmentCost(*map, 3.5, 0.5, 0.5, 0.5), 15.0);  // symmetric
    // ending on the border x = 2: 0.5*1 + 1*2 = 2.5, x 2 m
    EXPECT_DOUBLE_EQ(exactSegmentCost(*map, 0.5, 0.5, 2.0, 0.5), 5.0);
    // inside one cell
    EXPECT_DOUBLE_EQ(exactSegmentCost(*map, 1.1, 0.5, 1.6, 0.5), 0.5 * 2 * 2.0);
}

TEST(ExactSegmentCost, FortyFiveDegreesThroughCorners)
{
    const auto map = mapFromArt({"1##", "#5#", "##9"});
    // half the diagonal in (0,0) and (2,2), a whole one in (1,1); blocked side cells untouched
    EXPECT_NEAR(exactSegmentCost(*map, 0.5, 0.5, 2.5, 2.5), SQRT2 * (0.5 * 1 + 5 + 0.5 * 9), 1e-12);
    // lattice edge formula sqrt(2) (w(a) + w(b)) / 2
    EXPECT_NEAR(exactSegmentCost(*map, 0.5, 0.5, 1.5, 1.5), SQRT2 * (1 + 5) / 2, 1e-12);
}

TEST(ExactSegmentCost, LongShallowSegment)
{
    // 100 x 2 map: row 0 weight 1, row 1 weight 3. From (0.5, 0.5) to (100.5, 1.5) the segment
    // spends half its length in each row (it crosses y = 1 at t = 1/2). Cells beyond x = 100
    // are outside: use x1 = 99.5 instead: crosses y = 1 at x = 50.
    std::vector<std::string> rows = {std::string(100, '1'), std::string(100, '3')};
    const auto map = mapFromArt(rows);
    const double length = std::hypot(99.0, 1.0);
    EXPECT_NEAR(exactSegmentCost(*map, 0.5, 0.5, 99.5, 1.5), length * (0.5 * 1 + 0.5 * 3), 1e-9);
}

TEST(ExactSegmentCost, BlockedOrOutsideIsInfinite)
{
    const auto map = mapFromArt({"1#1"});
    EXPECT_TRUE(std::isinf(exactSegmentCost(*map, 0.5, 0.5, 2.5, 0.5)));
    EXPECT_TRUE(std::isinf(exactSegmentCost(*map, 0.5, 0.5, -0.5, 0.5)));
}

TEST(PaperSegmentCost, StepModel)
{
    const auto map = mapFromArt({"1234", "5678"});
    // orthogonal steps into 2, 3, 4; the start cell is not charged
    EXPECT_DOUBLE_EQ(paperSegmentCost(*map, 0.5, 0.5, 3.5, 0.5), 2 + 3 + 4);
    // asymmetric: back the other way charges 3, 2, 1
    EXPECT_DOUBLE_EQ(paperSegmentCost(*map, 3.5, 0.5, 0.5, 0.5), 3 + 2 + 1);
    // a corner pass is one diagonal step: 1.4 x w(6)
    EXPECT_DOUBLE_EQ(paperSegmentCost(*map, 0.5, 0.5, 1.5, 1.5), 1.4 * 6);
    // a segment ending on a border charges the cell its end point belongs to
    EXPECT_DOUBLE_EQ(paperSegmentCost(*map, 0.5, 0.5, 2.0, 0.5), 2 + 3);
    // ... and then the next segment does not charge it again
    EXPECT_DOUBLE_EQ(paperSegmentCost(*map, 2.0, 0.5, 2.5, 0.5), 0.0);
    // (0.5,0.5) -> (3.5,1.5) crosses y = 1 exactly at the corner x = 2: 2, then 1.4 x 7, then 8
    EXPECT_DOUBLE_EQ(paperSegmentCost(*map, 0.5, 0.5, 3.5, 1.5), 2 + 1.4 * 7 + 8);
    // (0.5,0.5) -> (3.5,1.3) misses the corner: a staircase of orthogonal steps 2, 3, 7, 8
    EXPECT_DOUBLE_EQ(paperSegmentCost(*map, 0.5, 0.5, 3.5, 1.3), 2 + 3 + 7 + 8);
}

TEST(ScorePath, BothModelsAndStartWeight)
{
    const auto map = mapFromArt({"1234", "5678"});
    const auto s = scorePath(*map, {{0.5, 0.5}, {2.5, 0.5}, {3.5, 1.5}});
    EXPECT_NEAR(s.exact, (0.5 + 2 + 1.5) + SQRT2 * (3 + 8) / 2, 1e-12);
    EXPECT_DOUBLE_EQ(s.paper, 2 + 3 + 1.4 * 8);
    EXPECT_EQ(s.cells, 4u);
    EXPECT_EQ(s.startWeight, 1.f);
}

TEST(ExactSegmentCost, RectangularCellsClosedForms)
{
    // Uniform weight 2 on 1 m x 2 m cells: w x hypot(dx (x1 - x0), dy (y1 - y0)).
    const terraplan::maps::CellSize cell(1.0, 2.0);
    const auto uniform = mapFromArt({"2222", "2222", "2222", "2222"}, cell);
    EXPECT_DOUBLE_EQ(exactSegmentCost(*uniform, 0.5, 0.5, 3.5, 0.5), 2 * 3.0);
    EXPECT_DOUBLE_EQ(exactSegmentCost(*uniform, 0.5, 0.5, 0.5, 3.5), 2 * 6.0);
    EXPECT_NEAR(exactSegmentCost(*uniform, 0.5, 0.5, 3.5, 2.5), 2 * std::hypot(3.0, 4.0), 1e-12);
    EXPECT_NEAR(exactSegmentCost(*uniform, 0.2, 3.9, 3.7, 0.1), 2 * std::hypot(3.5, 7.6), 1e-12);
    // Two weights, 1 west of x = 2 and 3 east of it: the segment (0.5, 0.5) -> (3.5, 2.5) spends
    // half its length on each side whatever the cell's shape.
    for (const terraplan::maps::CellSize c :
         {terraplan::maps::CellSize(1.0), cell, terraplan::maps::CellSize(0.59, 0.55)})
    {
        const auto two = mapFromArt({"1133", "1133", "1133"}, c);
        const double length = std::hypot(3.0 * c.dx, 2.0 * c.dy);
        EXPECT_NEAR(exactSegmentCost(*two, 0.5, 0.5, 3.5, 2.5), length * (0.5 * 1 + 0.5 * 3), 1e-12 * length);
        EXPECT_NEAR(exactSegmentCost(*two, 3.5, 2.5, 0.5, 0.5), length * (0.5 * 1 + 0.5 * 3), 1e-12 * length);
        // Along y inside column 3 (weight 3): 2 rows.
        EXPECT_NEAR(exactSegmentCost(*two, 3.5, 0.5, 3.5, 2.5), 3 * 2 * c.dy, 1e-12);
    }
    // The paper's chain stays unitless: a diagonal step costs 1.4 w whatever the cell.
    EXPECT_DOUBLE_EQ(paperSegmentCost(*uniform, 0.5, 0.5, 1.5, 1.5), 1.4 * 2);
}
