#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include "tests/support/BruteForce.h"
#include "tests/support/TestRasters.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ob = ompl::base;
namespace to = terraplan::objectives;

namespace
{
    struct Fixture
    {
        terraplan::maps::RoadMapPtr map;
        ob::SpaceInformationPtr si;
        Fixture(unsigned seed, bool continuous, terraplan::maps::CellSize cell = 1.0)
        {
            std::mt19937 rng(seed);
            map = terraplan::test::randomMap(rng, 12, 9, 0.25, continuous, cell);
            si = terraplan::state_spaces::makeRoadSpaceInformation(map);
        }
    };

    double latticeEdge(const to::LatticeView &view, to::CellIndex a, to::CellIndex b, int d)
    {
        return std::visit([&](const auto &k) { return k.edge(a, b, d); }, view.kernel());
    }

    double latticeHeuristic(const to::LatticeView &view, int x, int y, int gx, int gy)
    {
        return std::visit([&](const auto &k) { return k.heuristic(x, y, gx, gy); }, view.kernel());
    }

    /** Square, taller than wide, wider than tall, and a geographic DEM's pixel near 21.5 deg S. */
    const terraplan::maps::CellSize CELLS[] = {{1.0, 1.0}, {1.0, 2.0}, {2.5, 0.5}, {0.59, 0.55}};
}  // namespace

TEST(RoadCostObjective, LatticeEdgesEqualMotionCostBetweenCentres)
{
    for (auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
        for (unsigned seed = 1; seed <= 8; ++seed)
        {
            Fixture f(seed, true, CELLS[seed % 4]);
            to::RoadCostObjective opt(f.si, f.map, model);
            const auto view = opt.latticeView();
            ob::ScopedState<> a(f.si), b(f.si);
            for (int y = 0; y < f.map->height(); ++y)
                for (int x = 0; x < f.map->width(); ++x)
                {
                    const auto c = f.map->index(x, y);
                    for (int d = 0; d < 8; ++d)
                    {
                        const int nx = x + to::LATTICE_DX[d], ny = y + to::LATTICE_DY[d];
                        const bool inside = f.map->contains(nx, ny);
                        a[0] = x + 0.5;
                        a[1] = y + 0.5;
                        b[0] = nx + 0.5;
                        b[1] = ny + 0.5;
                        const bool valid = f.map->isFree(x, y) && inside && f.si->checkMotion(a.get(), b.get());
                        EXPECT_EQ(bool(view->neighbours()[c] & (1u << d)), valid) << x << "," << y << " d" << d;
                        if (!valid)
                            continue;
                        const double lattice = latticeEdge(*view, c, f.map->index(nx, ny), d);
                        EXPECT_NEAR(lattice, opt.motionCost(a.get(), b.get()).value(), 1e-9 * lattice);
                    }
                }
        }
}

TEST(RoadCostObjective, LatticeFreeFlagsFollowTheClassTableWhateverItsShape)
{
    // The loaders' shape (class 0 blocked, then the free classes, the rest blocked) takes a
    // comparison; a blocked class among the free ones, or a free class 0, takes the table.
    // Either way the masks and free flags are the ones the map's own isFree gives.
    const float B = terraplan::maps::BLOCKED;
    const std::vector<std::vector<float>> tables{
        {B, 1.f, 100.f}, {B, 1.f, B, 2.f}, {3.f, B, 1.f}, {B}, std::vector<float>(255, 5.f)};
    std::mt19937 rng(31);
    for (std::size_t t = 0; t < tables.size(); ++t)
    {
        const int w = 67, h = 9;  // odd width: free flags off the 64-cell words
        std::vector<std::uint8_t> classes(static_cast<std::size_t>(w) * h);
        std::uniform_int_distribution<int> pick(0, static_cast<int>(tables[t].size()) - 1);
        for (auto &c : classes)
            c = static_cast<std::uint8_t>(pick(rng));
        classes[0] = static_cast<std::uint8_t>(tables[t].size() - 1);  // ensure one free cell where the table has one
        if (tables[t].size() == 1)
            continue;  // no free cell: the map refuses it
        auto map = std::make_shared<terraplan::maps::RoadMap>(w, h, classes, tables[t]);
        ASSERT_NE(map->weightClasses(), nullptr);
        auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
        to::RoadCostObjective opt(si, map, to::CostModel::EXACT);
        const auto view = opt.latticeView();
        std::vector<std::uint8_t> free(classes.size());
        for (std::size_t i = 0; i < free.size(); ++i)
            free[i] = map->isFreeAt(i) ? 1 : 0;
        const auto expected = to::latticeEdges(w, h, free);
        for (std::size_t i = 0; i < free.size(); ++i)
        {
            ASSERT_EQ(view->isFree(i), free[i] != 0) << "table " << t << ", cell " << i;
            ASSERT_EQ(view->neighbours()[i], expected[i]) << "table " << t << ", cell " << i;
        }
    }
}

TEST(RoadCostObjective, HeuristicsAreAdmissible)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(0.0, 12.0), uy(0.0, 9.0);
    for (auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
        for (const auto &cell : CELLS)
        {
            Fixture f(3, true, cell);
            auto opt = std::make_shared<to::RoadCostObjective>(f.si, f.map, model);
            ob::ScopedState<> a(f.si), b(f.si);
            for (int i = 0; i < 2000; ++i)
            {
                a[0] = ux(rng);
                a[1] = uy(rng);
                b[0] = ux(rng);
                b[1] = uy(rng);
                const double cost = opt->motionCost(a.get(), b.get()).value();
                EXPECT_LE(opt->motionCostHeuristic(a.get(), b.get()).value(), cost + 1e-9);
                ob::GoalState goal(f.si);
                goal.setState(b);
                EXPECT_LE(opt->costToGo(a.get(), &goal).value(), cost + 1e-9);
            }
        }
}

TEST(RoadCostObjective, SymmetryAndDescription)
{
    Fixture f(1, false);
    EXPECT_TRUE(to::RoadCostObjective(f.si, f.map, to::CostModel::EXACT).isSymmetric());
    EXPECT_FALSE(to::RoadCostObjective(f.si, f.map, to::CostModel::PAPER).isSymmetric());
    EXPECT_EQ(to::costModelFromString("paper"), to::CostModel::PAPER);
    EXPECT_THROW(to::costModelFromString("fast"), std::invalid_argument);
}

TEST(RoadCostObjective, LatticeHeuristicIsAdmissibleAndConsistentOnRectangularCells)
{
    // Never above the brute-force cost-to-go, never dropping by more than an edge's cost, and
    // exact on a uniform map (octile over dx, dy is the lattice distance there).
    int compared = 0;
    for (auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
        for (unsigned seed = 1; seed <= 12; ++seed)
        {
            const auto &cell = CELLS[seed % 4];
            Fixture f(seed, seed % 2 == 0, cell);
            to::RoadCostObjective opt(f.si, f.map, model);
            const auto view = opt.latticeView();
            const int w = f.map->width(), h = f.map->height();
            std::mt19937 rng(seed);
            for (int goal = 0; goal < 3; ++goal)
            {
                const int gx = std::uniform_int_distribution<int>(0, w - 1)(rng);
                const int gy = std::uniform_int_distribution<int>(0, h - 1)(rng);
                if (!f.map->isFree(gx, gy))
                    continue;
                const auto toGo = terraplan::test::costsToGo(*f.map, model, gx, gy);
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x)
                    {
                        const auto c = f.map->index(x, y);
                        const double hc = latticeHeuristic(*view, x, y, gx, gy);
                        if (std::isfinite(toGo[c]))
                        {
                            EXPECT_LE(hc, toGo[c] * (1 + 1e-12)) << x << "," << y << " seed " << seed;
                            ++compared;
                        }
                        for (int d = 0; d < 8; ++d)
                            if (view->neighbours()[c] & (1u << d))
                            {
                                const int nx = x + to::LATTICE_DX[d], ny = y + to::LATTICE_DY[d];
                                EXPECT_LE(hc, latticeEdge(*view, c, f.map->index(nx, ny), d) +
                                                  latticeHeuristic(*view, nx, ny, gx, gy) + 1e-12 * hc);
                            }
                    }
            }
        }
    EXPECT_GT(compared, 1000);
    // A uniform map: the heuristic is the cost-to-go itself.
    for (const auto &cell : CELLS)
    {
        const auto map = std::make_shared<terraplan::maps::RoadMap>(9, 6, std::vector<float>(54, 2.f), cell);
        const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
        to::RoadCostObjective opt(si, map, to::CostModel::EXACT);
        const auto toGo = terraplan::test::costsToGo(*map, to::CostModel::EXACT, 7, 1);
        for (int y = 0; y < 6; ++y)
            for (int x = 0; x < 9; ++x)
                EXPECT_NEAR(latticeHeuristic(*opt.latticeView(), x, y, 7, 1), toGo[map->index(x, y)],
                            1e-12 * toGo[map->index(x, y)]);
    }
}

TEST(RoadCostObjective, RectangularCellsScaleEachAxis)
{
    // 1 m x 2 m cells of weight 3: a step east costs 3 m of weight, north 6, a diagonal 3 sqrt(5).
    const auto map = std::make_shared<terraplan::maps::RoadMap>(4, 4, std::vector<float>(16, 3.f),
                                                                terraplan::maps::CellSize(1.0, 2.0));
    const auto si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    to::RoadCostObjective opt(si, map, to::CostModel::EXACT);
    ob::ScopedState<> a(si), b(si);
    a[0] = 0.5;
    a[1] = 0.5;
    const auto cost = [&](double x, double y)
    {
        b[0] = x;
        b[1] = y;
        return opt.motionCost(a.get(), b.get()).value();
    };
    EXPECT_DOUBLE_EQ(cost(1.5, 0.5), 3.0);
    EXPECT_DOUBLE_EQ(cost(0.5, 1.5), 6.0);
    EXPECT_NEAR(cost(1.5, 1.5), 3.0 * std::sqrt(5.0), 1e-12);
    EXPECT_NEAR(cost(3.5, 2.5), 3.0 * std::hypot(3.0, 4.0), 1e-12);
    // The heuristics: w_min x the length in metres, and for a goal region min(dx, dy) per pixel.
    b[0] = 3.5;
    b[1] = 2.5;
    EXPECT_NEAR(opt.motionCostHeuristic(a.get(), b.get()).value(), 15.0, 1e-12);
    ob::GoalState goal(si);
    goal.setState(b);
    EXPECT_NEAR(opt.costToGo(a.get(), &goal).value(), 3.0 * std::hypot(3.0, 2.0) * 1.0, 1e-12);
    // The paper's step model stays unitless: 1 and 1.4 per step.
    to::RoadCostObjective paper(si, map, to::CostModel::PAPER);
    b[0] = 1.5;
    b[1] = 1.5;
    EXPECT_DOUBLE_EQ(paper.motionCost(a.get(), b.get()).value(), 1.4 * 3.0);
    b[1] = 0.5;
    EXPECT_DOUBLE_EQ(paper.motionCost(a.get(), b.get()).value(), 3.0);
}
