// The exact anisotropic distance transform (maps/DistanceTransform.h): the 1-D lower envelope and
// the distance from each cell centre to the nearest point of a blocked cell or of the outside,
// both against brute force, with cells of every shape.
#include <terraplan/maps/DistanceTransform.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace mp = terraplan::maps;

namespace
{
    constexpr double INF = std::numeric_limits<double>::infinity();

    /** Distance [m] from the centre of cell (x, y) to the nearest point of cell (bx, by), which
        may lie outside the grid, straight from the definition. */
    double toCell(int x, int y, int bx, int by, const mp::CellSize &cell)
    {
        const double ax = std::max(0.0, std::abs(x - bx) - 0.5) * cell.dx;
        const double ay = std::max(0.0, std::abs(y - by) - 0.5) * cell.dy;
        return std::sqrt(ax * ax + ay * ay);
    }

    /** Brute force: the least toCell over the blocked cells and the ring of cells just outside
        the grid (the outside's nearest points all lie in that ring). */
    std::vector<double> bruteForce(int w, int h, const std::vector<std::uint8_t> &blocked, const mp::CellSize &cell)
    {
        std::vector<double> out(blocked.size(), INF);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
            {
                double best = INF;
                for (int by = -1; by <= h; ++by)
                    for (int bx = -1; bx <= w; ++bx)
                    {
                        const bool outside = bx < 0 || by < 0 || bx >= w || by >= h;
                        if (outside || blocked[std::size_t(by) * w + bx])
                            best = std::min(best, toCell(x, y, bx, by, cell));
                    }
                out[std::size_t(y) * w + x] = best;
            }
        return out;
    }
}  // namespace

TEST(DistanceTransform, LowerEnvelopeIsTheMinimumOfItsParabolas)
{
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    mp::LowerEnvelope envelope;  // reused, as the raster transform reuses it
    for (int trial = 0; trial < 300; ++trial)
    {
        const int n = std::uniform_int_distribution<int>(1, 25)(rng);
        const double scale = 0.05 + 10 * u(rng);
        std::vector<double> f(n);
        for (double &v : f)
            v = u(rng) < 0.25 ? INF : 40 * u(rng) * u(rng);
        envelope.build(f.data(), n, scale);
        // Increasing positions, some outside the sites' range, some between sites.
        double t = -3.0 + u(rng);
        for (int i = 0; i < 40; ++i, t += 0.8 * u(rng))
        {
            double expected = INF;
            for (int p = 0; p < n; ++p)
                expected = std::min(expected, scale * (t - p) * (t - p) + f[p]);
            const double got = envelope.at(t);
            if (std::isinf(expected))
                EXPECT_TRUE(std::isinf(got)) << "trial " << trial;
            else
                EXPECT_NEAR(got, expected, 1e-9 * std::max(1.0, expected)) << "trial " << trial << " t " << t;
        }
        envelope.rewind();
        EXPECT_EQ(envelope.at(0.0), envelope.at(0.0));  // after rewind, from the start again
    }
}

TEST(DistanceTransform, ClosedFormsOnRectangularCells)
{
    // One blocked cell in the middle of 9 x 9 cells of 1 m x 2 m.
    const int w = 9, h = 9;
    std::vector<std::uint8_t> blocked(w * h, 0);
    blocked[4 * w + 4] = 1;
    const mp::CellSize cell(1.0, 2.0);
    const auto d = mp::distanceToBlocked(w, h, blocked, cell);
    auto at = [&](int x, int y) { return double(d[std::size_t(y) * w + x]); };
    EXPECT_EQ(at(4, 4), 0.0);
    EXPECT_NEAR(at(5, 4), 0.5, 1e-6);                   // half a cell across x: dx / 2
    EXPECT_NEAR(at(4, 5), 1.0, 1e-6);                   // half a cell across y: dy / 2
    EXPECT_NEAR(at(5, 5), std::hypot(0.5, 1.0), 1e-6);  // to the corner
    EXPECT_NEAR(at(6, 4), 1.5, 1e-6);                   // 1.5 cells along x
    EXPECT_NEAR(at(4, 2), 3.0, 1e-6);                   // 1.5 cells along y = 3 m; the edge is 2.5 cells
    EXPECT_NEAR(at(0, 4), 0.5, 1e-6);                   // next to the outside along x
    EXPECT_NEAR(at(4, 0), 1.0, 1e-6);                   // next to the outside along y
    EXPECT_NEAR(at(2, 4), std::min(1.5, 2.5), 1e-6);    // block 1.5 cells away, edge 2.5
    // Nothing blocked: only the outside.
    std::fill(blocked.begin(), blocked.end(), 0);
    const auto e = mp::distanceToBlocked(w, h, blocked, cell);
    EXPECT_NEAR(e[4 * w + 4], std::min(4.5 * 1.0, 4.5 * 2.0), 1e-6);
    EXPECT_NEAR(e[1 * w + 4], 1.5 * 2.0, 1e-6);
}

TEST(DistanceTransform, EqualsBruteForceOnRandomGridsOfEveryCellShape)
{
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const mp::CellSize cells[] = {{1.0, 1.0}, {1.0, 2.0}, {2.0, 1.0}, {0.59, 0.55}, {30.0, 0.5}, {0.25, 7.0}};
    int checked = 0;
    for (int trial = 0; trial < 240; ++trial)
    {
        const int w = std::uniform_int_distribution<int>(1, 17)(rng);
        const int h = std::uniform_int_distribution<int>(1, 17)(rng);
        const double p = trial % 4 == 0 ? 0.0 : 0.4 * u(rng);
        std::vector<std::uint8_t> blocked(std::size_t(w) * h);
        for (auto &b : blocked)
            b = u(rng) < p;
        const mp::CellSize &cell = cells[trial % 6];
        const auto got = mp::distanceToBlocked(w, h, blocked, cell);
        const auto expected = bruteForce(w, h, blocked, cell);
        ASSERT_EQ(got.size(), expected.size());
        for (std::size_t i = 0; i < got.size(); ++i)
        {
            EXPECT_NEAR(got[i], expected[i], 1e-6 * std::max(1.0, expected[i]))
                << "trial " << trial << " cell " << i % w << "," << i / w << " of " << w << " x " << h << ", "
                << cell.dx << " x " << cell.dy << " m";
            EXPECT_EQ(got[i] == 0.f, blocked[i] != 0);  // 0 exactly on blocked cells only
            ++checked;
        }
    }
    EXPECT_GT(checked, 10000);
}

TEST(DistanceTransform, RefusesFlagsOfAnotherSizeAndBadCells)
{
    EXPECT_THROW(mp::distanceToBlocked(3, 2, std::vector<std::uint8_t>(5), 1.0), std::invalid_argument);
    EXPECT_THROW(mp::distanceToBlocked(3, 2, std::vector<std::uint8_t>(6), mp::CellSize(1.0, 0.0)),
                 std::invalid_argument);
}
