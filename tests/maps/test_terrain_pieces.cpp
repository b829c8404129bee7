// forEachTerrainPiece: a motion cut into n = max(1, ceil(max(|dx|, |dy|))) equal pieces, each at
// most one cell along either axis, with the grade of each from the bilinear z at its ends.
#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/TerrainPieces.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace mp = terraplan::maps;

namespace
{
    struct Piece
    {
        double xa, ya, xb, yb, grade;
    };

    /** Every piece of the motion, in order. */
    std::vector<Piece> piecesOf(const mp::ElevationMap &dem, double x0, double y0, double x1, double y1)
    {
        std::vector<Piece> out;
        mp::forEachTerrainPiece(dem, x0, y0, x1, y1,
                                [&](double xa, double ya, double xb, double yb, double g)
                                {
                                    out.push_back({xa, ya, xb, yb, g});
                                    return true;
                                });
        return out;
    }

    /** z = h[row] on every cell of the row: the grade changes along y only. */
    mp::ElevationMap rows(const std::vector<float> &h, int width, double cell)
    {
        std::vector<float> z;
        for (const float v : h)
            for (int x = 0; x < width; ++x)
                z.push_back(v);
        return mp::ElevationMap(width, static_cast<int>(h.size()), z, cell);
    }
}  // namespace

TEST(TerrainPieces, SpanAtMostOneCellAlongX)
{
    // Plane z = 3 x [m], 2 m cells: grade 1.5 everywhere along x.
    std::vector<float> z;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x)
            z.push_back(3.f * (x + 0.5f));
    mp::ElevationMap dem(8, 4, z, 2.0);
    int pieces = 0;
    mp::forEachTerrainPiece(dem, 0.5, 0.5, 6.5, 2.5,
                            [&](double xa, double, double xb, double, double g)
                            {
                                ++pieces;
                                EXPECT_LE(std::abs(xb - xa), 1.0 + 1e-12);
                                // run per piece = hypot(6, 2) / 6 x 2 m; rise = 3 x 1 = 3 m per piece
                                EXPECT_NEAR(g, 3.0 / (std::hypot(6.0, 2.0) / 6 * 2.0), 1e-12);
                                return true;
                            });
    EXPECT_EQ(pieces, 6);
    // A diagonal lattice edge is one piece.
    pieces = 0;
    mp::forEachTerrainPiece(dem, 0.5, 0.5, 1.5, 1.5, [&](double, double, double, double, double) { return ++pieces; });
    EXPECT_EQ(pieces, 1);
}

TEST(TerrainPieces, SpanAtMostOneCellAlongY)
{
    // Rows at heights 0, 2, 1, 4 on 0.5 m cells; the motion (0.5,0.5) -> (1.5,3.5) is 3 pieces
    // (|dy| = 3), each ending on a row of centres: grades (h[i+1] - h[i]) / run per piece.
    const std::vector<float> h{0, 2, 1, 4};
    const auto dem = rows(h, 2, 0.5);
    const auto p = piecesOf(dem, 0.5, 0.5, 1.5, 3.5);
    ASSERT_EQ(p.size(), 3u);
    const double run = std::hypot(1.0, 3.0) / 3 * 0.5;  // [m]
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_LE(std::abs(p[i].xb - p[i].xa), 1.0 + 1e-12);
        EXPECT_NEAR(p[i].yb - p[i].ya, 1.0, 1e-12);
        EXPECT_NEAR(p[i].grade, (h[i + 1] - h[i]) / run, 1e-12) << i;
    }
}

TEST(TerrainPieces, PiecesChainFromStartToEnd)
{
    // Backwards and fractional: (7.3, 3.9) -> (0.2, 1.1), |dx| = 7.1 -> 8 equal pieces that join
    // end to start, the last ending exactly on the goal.
    const auto dem = rows({0, 1, 2, 3, 4}, 8, 1.0);
    const auto p = piecesOf(dem, 7.3, 3.9, 0.2, 1.1);
    ASSERT_EQ(p.size(), 8u);
    EXPECT_EQ(p.front().xa, 7.3);
    EXPECT_EQ(p.front().ya, 3.9);
    EXPECT_EQ(p.back().xb, 0.2);
    EXPECT_EQ(p.back().yb, 1.1);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_NEAR(p[i].xb - p[i].xa, -7.1 / 8, 1e-12);
        EXPECT_NEAR(p[i].yb - p[i].ya, -2.8 / 8, 1e-12);
        if (i > 0)
        {
            EXPECT_EQ(p[i].xa, p[i - 1].xb);
            EXPECT_EQ(p[i].ya, p[i - 1].yb);
        }
    }
}

TEST(TerrainPieces, ShortAndZeroLengthMotionsAreOnePiece)
{
    const auto dem = rows({0, 1}, 2, 1.0);
    auto p = piecesOf(dem, 0.5, 0.5, 0.8, 0.9);  // well under a cell: one piece
    ASSERT_EQ(p.size(), 1u);
    EXPECT_NEAR(p[0].grade, dem.at(0.8, 0.9) / std::hypot(0.3, 0.4), 1e-12);
    p = piecesOf(dem, 0.5, 1.5, 0.5, 1.5);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].grade, 0.0);  // no run, no grade
}

TEST(TerrainPieces, NoDataGivesANanGrade)
{
    const mp::ElevationMap dem(3, 1, {0.f, 1.f, NAN}, 1.0);
    const auto p = piecesOf(dem, 0.5, 0.5, 2.5, 0.5);
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[0].grade, 1.0);
    EXPECT_TRUE(std::isnan(p[1].grade));
    const auto still = piecesOf(dem, 2.5, 0.5, 2.5, 0.5);  // zero length on no data
    ASSERT_EQ(still.size(), 1u);
    EXPECT_TRUE(std::isnan(still[0].grade));
}

TEST(TerrainPieces, TheVisitorStopsTheWalk)
{
    const auto dem = rows({0, 0}, 10, 1.0);
    int seen = 0;
    EXPECT_FALSE(mp::forEachTerrainPiece(dem, 0.5, 0.5, 9.5, 0.5,
                                         [&](double, double, double, double, double) { return ++seen < 3; }));
    EXPECT_EQ(seen, 3);
    EXPECT_TRUE(
        mp::forEachTerrainPiece(dem, 0.5, 0.5, 9.5, 0.5, [](double, double, double, double, double) { return true; }));
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(
        mp::forEachTerrainPiece(dem, 0.5, 0.5, inf, 0.5, [](double, double, double, double, double) { return true; }));
}

TEST(TerrainPieces, RunsInMetresOnRectangularCells)
{
    // 1 m x 2 m cells. z = 0.5 X (X [m] east): grade 0.5 along x, 0 along y, and along a
    // diagonal 0.5 dx / hypot(dx, dy). z = 0.25 Y: grade 0.25 along y (the run of a row is 2 m).
    const mp::CellSize cell(1.0, 2.0);
    const int w = 8, h = 6;
    std::vector<float> zx, zy;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
            zx.push_back(0.5f * (x + 0.5f) * 1.f);
            zy.push_back(0.25f * (y + 0.5f) * 2.f);
        }
    const mp::ElevationMap demX(w, h, zx, cell), demY(w, h, zy, cell);
    const auto grades = [](const mp::ElevationMap &dem, double x0, double y0, double x1, double y1)
    {
        std::vector<double> g;
        for (const auto &p : piecesOf(dem, x0, y0, x1, y1))
            g.push_back(p.grade);
        return g;
    };
    for (double g : grades(demX, 0.5, 0.5, 6.5, 0.5))
        EXPECT_NEAR(g, 0.5, 1e-12);
    for (double g : grades(demX, 0.5, 0.5, 0.5, 5.5))
        EXPECT_NEAR(g, 0.0, 1e-12);
    for (double g : grades(demX, 0.5, 0.5, 4.5, 4.5))
        EXPECT_NEAR(g, 0.5 / std::sqrt(5.0), 1e-12);
    for (double g : grades(demY, 0.5, 0.5, 0.5, 5.5))
        EXPECT_NEAR(g, 0.25, 1e-12);
    for (double g : grades(demY, 6.5, 5.5, 6.5, 0.5))
        EXPECT_NEAR(g, -0.25, 1e-12);
    for (double g : grades(demY, 0.5, 0.5, 6.5, 0.5))
        EXPECT_NEAR(g, 0.0, 1e-12);
    // A free-angle motion: n = ceil(max(|dx|, |dy|)) pieces in cells, each run hypot(dx ex, dy ey) / n.
    const auto pieces = piecesOf(demY, 0.5, 0.5, 3.5, 5.0);
    ASSERT_EQ(pieces.size(), 5u);
    const double run = std::hypot(3.0 * cell.dx, 4.5 * cell.dy) / 5, rise = 0.25 * 4.5 * cell.dy / 5;
    for (const auto &p : pieces)
        EXPECT_NEAR(p.grade, rise / run, 1e-12);
}
