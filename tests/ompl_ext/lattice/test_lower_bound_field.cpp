// The 2D lower-bound field of LatticeSE2 (ompl_ext/src/lattice/LowerBoundField.h): equal to a
// Bellman-Ford over the same relaxed graph on random maps and move sets, the bound, the seeds,
// and the tight cells (every marked cell checked against a brute-force distance on dense points).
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
                                    const std::vector<std::uint32_t> &seeds)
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
        for (auto s : seeds)
            d[s] = 0.0;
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
        const auto truth = bellmanFord(m, moves, seeds);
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
