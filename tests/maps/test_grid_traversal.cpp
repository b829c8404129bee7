// Exact grid traversal against hand-computed cell sequences and lengths.
#include <terraplan/maps/GridTraversal.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using terraplan::maps::Step;
using terraplan::maps::traverseSegment;

namespace
{
    struct Visit
    {
        int x, y;
        double tIn, tOut;
        Step step;
    };

    std::vector<Visit> walk(double x0, double y0, double x1, double y1)
    {
        std::vector<Visit> out;
        traverseSegment(x0, y0, x1, y1,
                        [&](int x, int y, double a, double b, Step s)
                        {
                            out.push_back({x, y, a, b, s});
                            return true;
                        });
        return out;
    }

    void expectCells(const std::vector<Visit> &v, const std::vector<std::pair<int, int>> &cells)
    {
        ASSERT_EQ(v.size(), cells.size());
        for (std::size_t i = 0; i < cells.size(); ++i)
        {
            EXPECT_EQ(v[i].x, cells[i].first) << "cell " << i;
            EXPECT_EQ(v[i].y, cells[i].second) << "cell " << i;
        }
    }

    double totalFraction(const std::vector<Visit> &v)
    {
        double t = 0;
        for (const auto &s : v)
            t += s.tOut - s.tIn;
        return t;
    }
}  // namespace

TEST(GridTraversal, AxisAlignedBetweenCentres)
{
    const auto v = walk(0.5, 2.5, 3.5, 2.5);
    expectCells(v, {{0, 2}, {1, 2}, {2, 2}, {3, 2}});
    // Half a cell in the end cells, a whole one in between: fractions 1/6, 1/3, 1/3, 1/6.
    EXPECT_DOUBLE_EQ(v[0].tOut - v[0].tIn, 1.0 / 6);
    EXPECT_DOUBLE_EQ(v[1].tOut - v[1].tIn, 1.0 / 3);
    EXPECT_DOUBLE_EQ(v[3].tOut - v[3].tIn, 1.0 / 6);
    EXPECT_EQ(v[1].step, Step::ORTHOGONAL);
    EXPECT_EQ(v[0].step, Step::FIRST);
}

TEST(GridTraversal, NegativeDirectionAndVertical)
{
    expectCells(walk(3.5, 0.5, 1.5, 0.5), {{3, 0}, {2, 0}, {1, 0}});
    expectCells(walk(1.5, 3.5, 1.5, 0.5), {{1, 3}, {1, 2}, {1, 1}, {1, 0}});
}

TEST(GridTraversal, FortyFiveDegreesPassesCornersOnly)
{
    // Through the corners (1,1) and (2,2): the side cells are never entered.
    const auto v = walk(0.5, 0.5, 2.5, 2.5);
    expectCells(v, {{0, 0}, {1, 1}, {2, 2}});
    EXPECT_EQ(v[1].step, Step::DIAGONAL);
    EXPECT_EQ(v[2].step, Step::DIAGONAL);
    EXPECT_DOUBLE_EQ(v[0].tOut, 0.25);
    EXPECT_DOUBLE_EQ(v[1].tOut, 0.75);
    // Anti-diagonal too.
    expectCells(walk(2.5, 0.5, 0.5, 2.5), {{2, 0}, {1, 1}, {0, 2}});
}

TEST(GridTraversal, ExactCornerPassOnASteepLattice)
{
    // (0.5,0.5) -> (1.5,3.5) passes exactly through the corner (1, 2) at t = 1/2.
    const auto v = walk(0.5, 0.5, 1.5, 3.5);
    expectCells(v, {{0, 0}, {0, 1}, {1, 2}, {1, 3}});
    EXPECT_EQ(v[2].step, Step::DIAGONAL);
    EXPECT_DOUBLE_EQ(v[1].tOut, 0.5);
}

TEST(GridTraversal, LongShallowSegment)
{
    // From (0.5, 0.5) to (100.5, 1.5): y crosses 1 at t = 0.5, i.e. x = 50.5.
    const auto v = walk(0.5, 0.5, 100.5, 1.5);
    ASSERT_EQ(v.size(), 102u);  // 101 columns, plus the row change in column 50
    EXPECT_EQ(v[50].x, 50);
    EXPECT_EQ(v[50].y, 0);
    EXPECT_EQ(v[51].x, 50);
    EXPECT_EQ(v[51].y, 1);
    EXPECT_NEAR(totalFraction(v), 1.0, 1e-12);
    for (std::size_t i = 1; i < v.size(); ++i)
        EXPECT_EQ(v[i].step, Step::ORTHOGONAL);
}

TEST(GridTraversal, SegmentsEndingAndStartingOnBorders)
{
    // Ends on the border x = 3: cell 3 is not entered.
    expectCells(walk(0.5, 0.5, 3.0, 0.5), {{0, 0}, {1, 0}, {2, 0}});
    // Starts on the border x = 3 moving left: starts in cell 2.
    expectCells(walk(3.0, 0.5, 1.5, 0.5), {{2, 0}, {1, 0}});
    // Starts on x = 3 moving right: starts in cell 3.
    expectCells(walk(3.0, 0.5, 4.5, 0.5), {{3, 0}, {4, 0}});
    // Corner to corner along a diagonal: exactly the cells of the diagonal.
    expectCells(walk(1.0, 1.0, 3.0, 3.0), {{1, 1}, {2, 2}});
    expectCells(walk(3.0, 3.0, 1.0, 1.0), {{2, 2}, {1, 1}});
}

TEST(GridTraversal, RunsAlongABorderLineBelongToTheHigherCell)
{
    // y = 2 exactly: half-open cells put it in row 2.
    expectCells(walk(0.5, 2.0, 2.5, 2.0), {{0, 2}, {1, 2}, {2, 2}});
}

TEST(GridTraversal, ZeroLengthAndNonFinite)
{
    const auto v = walk(4.2, 7.9, 4.2, 7.9);
    expectCells(v, {{4, 7}});
    EXPECT_FALSE(traverseSegment(0.0, 0.0, NAN, 1.0, [](int, int, double, double, Step) { return true; }));
}

TEST(GridTraversal, StopsWhenTheVisitorSaysSo)
{
    int n = 0;
    EXPECT_FALSE(traverseSegment(0.5, 0.5, 9.5, 0.5, [&](int, int, double, double, Step) { return ++n < 3; }));
    EXPECT_EQ(n, 3);
}

TEST(GridTraversal, FractionsSumToOneOnRandomSegments)
{
    unsigned seed = 12345;
    auto next = [&]
    {
        seed = seed * 1103515245u + 12345u;
        return (seed >> 8) / double(1u << 24) * 50.0;
    };
    for (int i = 0; i < 500; ++i)
    {
        const double x0 = next(), y0 = next(), x1 = next(), y1 = next();
        const auto v = walk(x0, y0, x1, y1);
        ASSERT_FALSE(v.empty());
        EXPECT_NEAR(totalFraction(v), 1.0, 1e-9);
        EXPECT_EQ(v.front().x, int(std::floor(x0)));
        // Consecutive cells are 4- or 8-neighbours.
        for (std::size_t k = 1; k < v.size(); ++k)
        {
            EXPECT_LE(std::abs(v[k].x - v[k - 1].x), 1);
            EXPECT_LE(std::abs(v[k].y - v[k - 1].y), 1);
            EXPECT_DOUBLE_EQ(v[k].tIn, v[k - 1].tOut);
        }
    }
}
