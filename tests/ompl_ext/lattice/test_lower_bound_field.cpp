// The 2D lower-bound field of LatticeSE2 (ompl_ext/src/lattice/LowerBoundField.h): equal to a
// Bellman-Ford over the same relaxed graph on random maps and move sets, the bound, the seeds
// (also with values), the tight cells (every marked cell checked against a brute-force distance on
// dense points), and the radial lower bounds of the final shot (against exact line integrals).
#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/RoadCost.h>
#include <terraplan/ompl_ext/src/lattice/LowerBoundField.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{
    namespace tl = terraplan::ompl_ext::detail::lattice;
    constexpr double INF = std::numeric_limits<double>::infinity();

    struct RandomMap
    {
        int w, h;
        std::vector<float> weight;  // +inf blocked
    };

    RandomMap randomMap(std::mt19937 &rng, double blocked)
    {
        std::uniform_int_distribution<int> size(6, 16);
        RandomMap m{size(rng), size(rng), {}};
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const float classes[] = {1.f, 1.5f, 2.5f, 7.f};
        std::uniform_int_distribution<int> pick(0, 3);
        for (int i = 0; i < m.w * m.h; ++i)
            m.weight.push_back(u(rng) < blocked ? std::numeric_limits<float>::infinity() : classes[pick(rng)]);
        return m;
    }

    /** Random moves: ends within 3 cells, cells a random subset of the box between the ends, the
        end cell always among them and the start cell usually; some displacements repeated with
        other cells and costs (the grouping). */
    std::vector<tl::RelaxedMove> randomMoves(std::mt19937 &rng)
    {
        std::uniform_int_distribution<int> count(3, 14), off(-3, 3);
        std::uniform_real_distribution<double> metres(0.3, 5.0), u(0.0, 1.0);
        std::vector<tl::RelaxedMove> moves;
        const int n = count(rng);
        for (int i = 0; i < n; ++i)
        {
            tl::RelaxedMove m;
            if (i > 0 && u(rng) < 0.3)
            {
                m.dx = moves[i - 1].dx;
                m.dy = moves[i - 1].dy;
            }
            else
            {
                m.dx = off(rng);
                m.dy = off(rng);
            }
            m.weightedMetres = metres(rng);
            if (u(rng) < 0.9)
                m.cells.push_back({0, 0});
            m.cells.push_back({m.dx, m.dy});
            for (int y = std::min(0, m.dy); y <= std::max(0, m.dy); ++y)
                for (int x = std::min(0, m.dx) - 1; x <= std::max(0, m.dx) + 1; ++x)
                    if (u(rng) < 0.3)
                        m.cells.push_back({x, y});
            if (u(rng) < 0.2)
                m.cells.push_back(m.cells.front());  // a cell visited twice
            moves.push_back(m);
        }
        return moves;
    }

    /** Bellman-Ford over the relaxed graph, written from its definition: an edge v -> v + d per
        move out of a free cell v whose cells are all inside and free, costing weightedMetres x
        their least weight. */
    std::vector<double> bellmanFord(const RandomMap &m, const std::vector<tl::RelaxedMove> &moves,
                                    const std::vector<std::pair<std::uint32_t, double>> &seeds)
    {
        struct Edge
        {
            int from, to;
            double cost;
        };
        std::vector<Edge> edges;
        for (int y = 0; y < m.h; ++y)
            for (int x = 0; x < m.w; ++x)
                for (const auto &mv : moves)
                {
                    if (std::isinf(m.weight[y * m.w + x]))
                        continue;  // no edge out of a blocked cell (a primitive's curve starts in it)
                    const int tx = x + mv.dx, ty = y + mv.dy;
                    if (tx < 0 || ty < 0 || tx >= m.w || ty >= m.h)
                        continue;
                    double least = INF;
                    bool ok = true;
                    for (const auto &c : mv.cells)
                    {
                        const int cx = x + c[0], cy = y + c[1];
                        if (cx < 0 || cy < 0 || cx >= m.w || cy >= m.h || std::isinf(m.weight[cy * m.w + cx]))
                        {
                            ok = false;
                            break;
                        }
                        least = std::min(least, double(m.weight[cy * m.w + cx]));
                    }
                    if (ok)
                        edges.push_back({y * m.w + x, ty * m.w + tx, mv.weightedMetres * least});
                }
        std::vector<double> d(m.w * m.h, INF);
        for (const auto &[s, v] : seeds)
            d[s] = std::min(d[s], v);
        for (int round = 0; round < m.w * m.h; ++round)
        {
            bool changed = false;
            for (const Edge &e : edges)
                if (d[e.to] + e.cost < d[e.from])
                {
                    d[e.from] = d[e.to] + e.cost;
                    changed = true;
                }
            if (!changed)
                break;
        }
        return d;
    }

    tl::LowerBoundField fieldOf(const RandomMap &m, const std::vector<tl::RelaxedMove> &moves)
    {
        return tl::LowerBoundField(
            m.w, m.h, [&m](std::uint32_t c) { return m.weight[c]; }, moves);
    }

    void expectNear(double field, double truth, const char *what, int trial, int cell)
    {
        if (std::isinf(truth))
            EXPECT_TRUE(std::isinf(field)) << what << " trial " << trial << " cell " << cell << ": " << field;
        else
            EXPECT_NEAR(field, truth, 1e-9 * std::max(1.0, truth)) << what << " trial " << trial << " cell " << cell;
    }
}  // namespace

TEST(LowerBoundField, EqualsBellmanFordOnRandomMapsAndMoves)
{
    std::mt19937 rng(1601);
    for (int trial = 0; trial < 200; ++trial)
    {
        const RandomMap m = randomMap(rng, trial % 2 ? 0.25 : 0.1);
        const auto moves = randomMoves(rng);
        std::uniform_int_distribution<int> cell(0, m.w * m.h - 1), nSeeds(1, 3);
        std::vector<std::uint32_t> seeds;
        for (int i = nSeeds(rng); i > 0; --i)
            seeds.push_back(cell(rng));
        std::vector<std::pair<std::uint32_t, double>> zero;
        for (auto c : seeds)
            zero.emplace_back(c, 0.0);
        const auto truth = bellmanFord(m, moves, zero);
        auto field = fieldOf(m, moves);
        field.compute(seeds, INF);
        for (int c = 0; c < m.w * m.h; ++c)
            expectNear(field.at(c), truth[c], "unbounded", trial, c);
        for (auto s : seeds)
            EXPECT_EQ(field.at(s), 0.0);
        // The bound: a quantile of the finite values, so that some cells are cut off.
        std::vector<double> finite;
        for (double v : truth)
            if (std::isfinite(v))
                finite.push_back(v);
        std::sort(finite.begin(), finite.end());
        const double bound = finite[finite.size() / 2];
        field.compute(seeds, bound);
        for (int c = 0; c < m.w * m.h; ++c)
            expectNear(field.at(c), std::min(truth[c], bound), "bounded", trial, c);
        if (::testing::Test::HasFailure())
            return;
    }
}

TEST(LowerBoundField, SeedsAreZeroAndComputeStartsAfresh)
{
    RandomMap m{5, 1, {1.f, 1.f, 2.f, 1.f, 1.f}};
    tl::RelaxedMove east{1, 0, 1.0, {{0, 0}, {1, 0}}};
    tl::RelaxedMove west{-1, 0, 1.0, {{0, 0}, {-1, 0}}};
    auto field = fieldOf(m, {east, west});
    field.compute({4}, INF);
    EXPECT_DOUBLE_EQ(field.at(4), 0.0);
    EXPECT_DOUBLE_EQ(field.at(3), 1.0);
    EXPECT_DOUBLE_EQ(field.at(2), 2.0);
    EXPECT_DOUBLE_EQ(field.at(1), 3.0);  // min(1, 2) x 1 + 2
    EXPECT_DOUBLE_EQ(field.at(0), 4.0);
    field.compute({0}, INF);
    EXPECT_DOUBLE_EQ(field.at(0), 0.0);
    EXPECT_DOUBLE_EQ(field.at(4), 4.0);
    field.compute({0}, 2.5);
    EXPECT_DOUBLE_EQ(field.at(2), 2.0);
    EXPECT_DOUBLE_EQ(field.at(3), 2.5);
    EXPECT_DOUBLE_EQ(field.at(4), 2.5);
    EXPECT_THROW(field.compute({5}, INF), std::invalid_argument);
    EXPECT_EQ(field.groups(), 2u);
    EXPECT_GT(field.bytes(), 5 * (sizeof(float) + sizeof(double)));
}

TEST(LowerBoundField, BlockedCellsCutEdgesAndTheMapEdgeToo)
{
    // 0 1 X 3: no edge into or through the blocked cell; the long move east (2 cells) crosses it.
    const float X = std::numeric_limits<float>::infinity();
    RandomMap m{4, 1, {1.f, 1.f, X, 1.f}};
    tl::RelaxedMove jump{2, 0, 2.0, {{0, 0}, {2, 0}}};             // skips cell 1 of its path
    tl::RelaxedMove through{2, 0, 2.0, {{0, 0}, {1, 0}, {2, 0}}};  // crosses it
    auto a = fieldOf(m, {jump});
    a.compute({3}, INF);
    EXPECT_DOUBLE_EQ(a.at(1), 2.0);
    EXPECT_TRUE(std::isinf(a.at(0)));
    auto b = fieldOf(m, {through});
    b.compute({3}, INF);
    EXPECT_TRUE(std::isinf(b.at(1)));
    // A move whose cells leave the map has no edge (the start cell 0 cannot reach 1 via (-1, 0)).
    tl::RelaxedMove wide{1, 0, 1.0, {{-1, 0}, {0, 0}, {1, 0}}};
    auto c = fieldOf(m, {wide});
    c.compute({1}, INF);
    EXPECT_TRUE(std::isinf(c.at(0)));
}

TEST(LowerBoundField, RefusesBadMovesAndWeights)
{
    RandomMap m{3, 3, std::vector<float>(9, 1.f)};
    EXPECT_THROW(fieldOf(m, {tl::RelaxedMove{1, 0, -1.0, {{0, 0}}}}), std::invalid_argument);
    EXPECT_THROW(fieldOf(m, {tl::RelaxedMove{1, 0, INF, {{0, 0}}}}), std::invalid_argument);
    EXPECT_THROW(fieldOf(m, {tl::RelaxedMove{1, 0, 1.0, {}}}), std::invalid_argument);
    m.weight[4] = std::nanf("");
    EXPECT_THROW(fieldOf(m, {tl::RelaxedMove{1, 0, 1.0, {{0, 0}}}}), std::invalid_argument);
}

TEST(LowerBoundField, ReferenceRadiusOfTheCar)
{
    EXPECT_NEAR(tl::referenceRadius(terraplan::state_spaces::carVehicle()), 0.9, 1e-12);
    EXPECT_EQ(tl::referenceRadius(terraplan::state_spaces::pointVehicle()), 0.0);
}

namespace
{
    /** Distance [m] from the point (px, py) [m] to the nearest blocked cell or the outside. */
    double bruteDistance(const RandomMap &m, double dx, double dy, double px, double py)
    {
        double best = std::min({px, py, m.w * dx - px, m.h * dy - py});
        for (int y = 0; y < m.h; ++y)
            for (int x = 0; x < m.w; ++x)
                if (std::isinf(m.weight[y * m.w + x]))
                {
                    const double ex = std::max({x * dx - px, 0.0, px - (x + 1) * dx});
                    const double ey = std::max({y * dy - py, 0.0, py - (y + 1) * dy});
                    best = std::min(best, std::hypot(ex, ey));
                }
        return best;
    }
}  // namespace

TEST(LowerBoundField, TightCellsHoldNoPointFarEnoughFromBlockedCells)
{
    // Every cell marked tight: all of its points (a dense 41 x 41 sample) are nearer than the
    // radius to a blocked cell or the outside. Cells whose centre is far enough are never marked.
    std::mt19937 rng(1602);
    int marked = 0, kept = 0;
    for (int trial = 0; trial < 20; ++trial)
    {
        const RandomMap m = randomMap(rng, 0.08);
        const double dx = 0.5, dy = trial % 2 ? 0.7 : 0.5;
        const double radius = trial % 3 == 0 ? 0.9 : 0.6;
        auto field = fieldOf(m, {tl::RelaxedMove{1, 0, 1.0, {{0, 0}, {1, 0}}}});
        field.blockTightCells({dx, dy}, radius, 1 + trial % 3);
        for (int y = 0; y < m.h; ++y)
            for (int x = 0; x < m.w; ++x)
            {
                const int c = y * m.w + x;
                if (std::isinf(m.weight[c]))
                {
                    EXPECT_TRUE(std::isinf(field.weight(c)));
                    continue;
                }
                const double centre = bruteDistance(m, dx, dy, (x + 0.5) * dx, (y + 0.5) * dy);
                if (!std::isinf(field.weight(c)))
                {
                    EXPECT_EQ(field.weight(c), m.weight[c]);
                    ++kept;
                    continue;
                }
                ++marked;
                EXPECT_LT(centre, radius);
                double best = 0.0;
                for (int j = 0; j <= 40; ++j)
                    for (int i = 0; i <= 40; ++i)
                        best = std::max(best, bruteDistance(m, dx, dy, (x + i / 40.0) * dx, (y + j / 40.0) * dy));
                EXPECT_LT(best, radius) << "trial " << trial << " cell (" << x << ", " << y << ")";
            }
    }
    EXPECT_GT(marked, 100);
    EXPECT_GT(kept, 100);
}

TEST(LowerBoundField, TightCellsCloseARoadNarrowerThanTheCar)
{
    // A 3-cell road (1.5 m) of 0.5 m cells: the car's 0.9 m disc fits nowhere; a 4-cell road
    // (2.0 m) keeps its two middle rows but for the first and last column (0.5 m from the map's
    // edge at most).
    const float X = std::numeric_limits<float>::infinity();
    for (int rows : {3, 4})
    {
        RandomMap m{20, rows + 2, {}};
        for (int y = 0; y < rows + 2; ++y)
            for (int x = 0; x < 20; ++x)
                m.weight.push_back(y == 0 || y == rows + 1 ? X : 1.f);
        auto field = fieldOf(m, {tl::RelaxedMove{1, 0, 1.0, {{0, 0}, {1, 0}}}});
        field.blockTightCells({0.5, 0.5}, 0.9, 2);
        int free = 0;
        for (int c = 0; c < 20 * (rows + 2); ++c)
            free += !std::isinf(field.weight(c));
        EXPECT_EQ(free, rows == 3 ? 0 : 2 * (20 - 2)) << rows << " rows";
    }
}

TEST(LowerBoundField, SeedValuesEqualBellmanFordFromThem)
{
    std::mt19937 rng(1604);
    std::uniform_real_distribution<double> value(0.0, 20.0);
    for (int trial = 0; trial < 100; ++trial)
    {
        const RandomMap m = randomMap(rng, 0.15);
        const auto moves = randomMoves(rng);
        std::uniform_int_distribution<int> cell(0, m.w * m.h - 1), nSeeds(1, 6);
        std::vector<std::pair<std::uint32_t, double>> seeds;
        for (int i = nSeeds(rng); i > 0; --i)
            seeds.emplace_back(cell(rng), i == 1 ? INF : value(rng));        // +inf: no seed
        seeds.push_back({seeds.front().first, seeds.front().second + 1.0});  // twice: the smaller counts
        const auto truth = bellmanFord(m, moves, seeds);
        auto field = fieldOf(m, moves);
        field.computeFrom(seeds, INF);
        for (int c = 0; c < m.w * m.h; ++c)
            expectNear(field.at(c), truth[c], "seed values", trial, c);
        if (::testing::Test::HasFailure())
            return;
    }
    RandomMap m{3, 1, {1.f, 1.f, 1.f}};
    auto field = fieldOf(m, {tl::RelaxedMove{1, 0, 1.0, {{0, 0}, {1, 0}}}});
    EXPECT_THROW(field.computeFrom(std::vector<std::pair<std::uint32_t, double>>{{0, -1.0}}, INF),
                 std::invalid_argument);
    EXPECT_THROW(field.computeFrom(std::vector<std::pair<std::uint32_t, double>>{{0, std::nan("")}}, INF),
                 std::invalid_argument);
}

namespace
{
    terraplan::maps::RoadMap roadMapOf(const RandomMap &m, terraplan::maps::CellSize cell)
    {
        std::vector<float> w(m.weight);
        for (float &v : w)
            if (std::isinf(v))
                v = terraplan::maps::BLOCKED;
        return terraplan::maps::RoadMap(m.w, m.h, std::move(w), cell, "random");
    }
}  // namespace

TEST(LowerBoundField, RadialBoundsExactOnOneWeight)
{
    RandomMap m{20, 14, std::vector<float>(20 * 14, 2.5f)};
    auto field = fieldOf(m, {tl::RelaxedMove{1, 0, 1.0, {{0, 0}, {1, 0}}}});
    const terraplan::maps::CellSize cell{0.5, 0.7};
    std::vector<std::uint32_t> cells;
    for (std::uint32_t c = 0; c < 20 * 14; ++c)
        cells.push_back(c);
    const double gx = 7.3, gy = 5.9;
    const auto b = tl::radialLowerBounds(field, 20, cell, gx, gy, cells);
    ASSERT_EQ(b.size(), cells.size());
    for (std::uint32_t c = 0; c < cells.size(); ++c)
    {
        const double d = std::hypot((c % 20 + 0.5 - gx) * cell.dx, (c / 20 + 0.5 - gy) * cell.dy);
        EXPECT_NEAR(b[c], 2.5 * d, 1e-9) << c;
    }
}

TEST(LowerBoundField, RadialBoundsBelowEveryValidPolyline)
{
    // Random maps: the bound at each cell centre <= the exact line integral of straight lines and
    // of two-segment polylines (through a random point) from that centre to the goal that cross
    // only free cells; +inf beyond a closed ring of blocked cells.
    std::mt19937 rng(1605);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int compared = 0, tight = 0;
    for (int trial = 0; trial < 30; ++trial)
    {
        const RandomMap m = randomMap(rng, 0.15);
        const terraplan::maps::CellSize cell{0.5, trial % 2 ? 0.7 : 0.5};
        const auto roads = roadMapOf(m, cell);
        auto field = fieldOf(m, {tl::RelaxedMove{1, 0, 1.0, {{0, 0}, {1, 0}}}});
        const double gx = u(rng) * m.w, gy = u(rng) * m.h;
        if (std::isinf(m.weight[static_cast<int>(gy) * m.w + static_cast<int>(gx)]))
            continue;
        std::vector<std::uint32_t> cells;
        for (std::uint32_t c = 0; c < m.weight.size(); ++c)
            if (!std::isinf(m.weight[c]))
                cells.push_back(c);
        const auto b = tl::radialLowerBounds(field, m.w, cell, gx, gy, cells);
        for (std::size_t i = 0; i < cells.size(); ++i)
        {
            const double cx = cells[i] % m.w + 0.5, cy = cells[i] / m.w + 0.5;
            const double line = terraplan::objectives::exactSegmentCost(roads, cx, cy, gx, gy);
            if (std::isfinite(line))
            {
                ++compared;
                EXPECT_LE(b[i], line * (1 + 1e-9) + 1e-12) << "trial " << trial << " cell " << cells[i];
                tight += b[i] > 0.5 * line;
            }
            for (int k = 0; k < 5; ++k)
            {
                const double mx = u(rng) * m.w, my = u(rng) * m.h;
                const double poly = terraplan::objectives::exactSegmentCost(roads, cx, cy, mx, my) +
                                    terraplan::objectives::exactSegmentCost(roads, mx, my, gx, gy);
                if (std::isfinite(poly))
                {
                    ++compared;
                    EXPECT_LE(b[i], poly * (1 + 1e-9) + 1e-12) << "trial " << trial << " cell " << cells[i];
                }
            }
        }
        if (::testing::Test::HasFailure())
            return;
    }
    EXPECT_GT(compared, 1000);
    EXPECT_GT(tight, 100);  // not vacuous: often above half the straight line's cost

    // A ring of blocked cells around the goal's cell: +inf outside, finite inside.
    const float X = std::numeric_limits<float>::infinity();
    RandomMap ring{9, 9, std::vector<float>(81, 1.f)};
    for (int i = 2; i <= 6; ++i)
        for (int c : {2 * 9 + i, 6 * 9 + i, i * 9 + 2, i * 9 + 6})
            ring.weight[c] = X;
    auto field = fieldOf(ring, {tl::RelaxedMove{1, 0, 1.0, {{0, 0}, {1, 0}}}});
    const auto b = tl::radialLowerBounds(field, 9, {0.5, 0.5}, 4.5, 4.5, {4 * 9 + 4, 4 * 9 + 5, 0, 8 * 9 + 8});
    EXPECT_DOUBLE_EQ(b[0], 0.0);
    EXPECT_DOUBLE_EQ(b[1], 0.5);
    EXPECT_TRUE(std::isinf(b[2]));
    EXPECT_TRUE(std::isinf(b[3]));
}
