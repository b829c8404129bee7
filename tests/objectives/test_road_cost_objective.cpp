#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include "tests/support/TestRasters.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

#include <gtest/gtest.h>

#include <random>

namespace ob = ompl::base;
namespace to = terraplan::objectives;

namespace
{
    struct Fixture
    {
        terraplan::maps::RoadMapPtr map;
        ob::SpaceInformationPtr si;
        Fixture(unsigned seed, bool continuous)
        {
            std::mt19937 rng(seed);
            map = terraplan::test::randomMap(rng, 12, 9, 0.25, continuous);
            si = terraplan::state_spaces::makeRoadSpaceInformation(map);
        }
    };

    double latticeEdge(const to::LatticeView &view, to::CellIndex a, to::CellIndex b, int d)
    {
        return std::visit([&](const auto &k) { return k.edge(a, b, d); }, view.kernel());
    }
}  // namespace

TEST(RoadCostObjective, LatticeEdgesEqualMotionCostBetweenCentres)
{
    for (auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
        for (unsigned seed = 1; seed <= 5; ++seed)
        {
            Fixture f(seed, true);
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

TEST(RoadCostObjective, HeuristicsAreAdmissible)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(0.0, 12.0), uy(0.0, 9.0);
    for (auto model : {to::CostModel::EXACT, to::CostModel::PAPER})
    {
        Fixture f(3, true);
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
