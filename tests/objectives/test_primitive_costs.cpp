// The lattice's cost tables: referenceCells is pieceRoadCost's cut, and a table look-up gives
// VehicleRoadObjective::motionCost of the same two lattice states; sweptFree is the table side of
// the motion validator.
#include <terraplan/objectives/PrimitiveCosts.h>
#include <terraplan/objectives/VehicleCurveCost.h>
#include <terraplan/objectives/VehicleRoadObjective.h>
#include <terraplan/state_spaces/VehicleSpaceInformation.h>

#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>

using namespace terraplan;
using objectives::PrimitiveCostTable;
using state_spaces::VehicleSpace;

namespace
{
    constexpr double INF = std::numeric_limits<double>::infinity();

    const VehicleSpace &spaceOf(const ompl::base::SpaceInformationPtr &si)
    {
        return *state_spaces::vehicleSpaceOf(si->getStateSpace().get());
    }

    /** A random map with a free border band of \e band cells blocked at random inside. */
    maps::RoadMapPtr weightedMap(unsigned seed, int w, int h, maps::CellSize cell, double pBlocked)
    {
        std::mt19937 rng(seed);
        return test::randomMap(rng, w, h, pBlocked, true, cell);
    }
}  // namespace

TEST(PrimitiveCosts, ReferenceCellsAreTheCutOfCurveRoadCost)
{
    // Any curve of the space (not only lattice ones): metres add up to the length, and summing
    // metres x weight gives curveRoadCost.
    std::mt19937 rng(1616);
    for (int t = 0; t < 4; ++t)
    {
        const maps::CellSize cell = t % 2 == 0 ? maps::CellSize{0.5} : maps::CellSize{0.5, 0.7};
        auto v = state_spaces::carVehicle();
        v.reverse = t < 2;
        auto roads = weightedMap(50 + t, 60, 50, cell, 0.0);
        auto si = state_spaces::makeVehicleSpaceInformation(roads, v);
        const auto &space = spaceOf(si);
        std::uniform_real_distribution<double> X(8.0, 52.0), Y(8.0, 42.0), A(-M_PI, M_PI);
        ompl::base::ScopedState<> a(si), b(si);
        for (int i = 0; i < 200; ++i)
        {
            VehicleSpace::setPose(a.get(), X(rng), Y(rng), A(rng));
            VehicleSpace::setPose(b.get(), X(rng), Y(rng), A(rng));
            const auto curve = space.curve(a.get(), b.get());
            const auto cells = objectives::referenceCells(space.frame(), curve);
            double metres = 0.0, cost = 0.0;
            for (const auto &c : cells)
            {
                EXPECT_GE(c.metres, 0.0);
                metres += c.metres;
                const double w = roads->contains(c.cell.dx, c.cell.dy) ? roads->weight(c.cell.dx, c.cell.dy) : INF;
                cost += c.metres * w * (c.reverse ? v.reverseFactor : 1.0);
            }
            EXPECT_NEAR(metres, state_spaces::curveLength(curve), 1e-9 * metres);
            const double want = objectives::curveRoadCost(*roads, space.frame(), curve, v.reverseFactor);
            if (want == INF)
            {
                EXPECT_EQ(cost, INF);
            }
            else
            {
                EXPECT_NEAR(cost, want, 1e-10 * want);
            }
            // Consecutive cells are neighbours (8-connected) or the same cell in the other
            // direction: the cut misses no cell.
            for (std::size_t k = 1; k < cells.size(); ++k)
            {
                EXPECT_LE(std::abs(cells[k].cell.dx - cells[k - 1].cell.dx), 1);
                EXPECT_LE(std::abs(cells[k].cell.dy - cells[k - 1].cell.dy), 1);
            }
        }
    }
}

TEST(PrimitiveCosts, TableCostEqualsTheObjectivesMotionCostAtRandomCells)
{
    int finite = 0, infinite = 0;
    for (int t = 0; t < 8; ++t)
    {
        const maps::CellSize cell = t % 2 == 0 ? maps::CellSize{0.5} : maps::CellSize{0.5, 0.7};
        auto v = state_spaces::carVehicle();
        v.reverse = t % 4 < 2;  // Reeds-Shepp and Dubins
        state_spaces::PrimitiveOptions o;
        o.headings = t < 4 ? 16 : 72;
        auto roads = weightedMap(700 + t, 45, 40, cell, 0.03);
        auto si = state_spaces::makeVehicleSpaceInformation(roads, v);
        const auto objective = objectives::makeVehicleRoadObjective(si, roads);
        const auto primitives = state_spaces::makeMotionPrimitives(spaceOf(si), o);
        const PrimitiveCostTable table(roads, primitives, v.reverseFactor);
        EXPECT_EQ(table.width(), 45u);
        EXPECT_EQ(table.height(), 40u);
        std::mt19937 rng(31 + t);
        std::uniform_int_distribution<int> X(0, 44), Y(0, 39);
        ompl::base::ScopedState<> a(si), b(si);
        const int perPrimitive = o.headings == 16 ? 20 : 2;
        for (unsigned h = 0; h < primitives.headings(); ++h)
            for (unsigned k = 0; k < primitives.from(h).size(); ++k)
            {
                const auto &p = primitives.from(h)[k];
                for (int i = 0; i < perPrimitive; ++i)
                {
                    const int x = X(rng), y = Y(rng);
                    VehicleSpace::setPose(a.get(), x + 0.5, y + 0.5, primitives.headingYaw(h));
                    VehicleSpace::setPose(b.get(), x + p.end.dx + 0.5, y + p.end.dy + 0.5,
                                          primitives.headingYaw(p.toHeading));
                    const double want = objective->motionCost(a.get(), b.get()).value();
                    const double got = table.cost(roads->index(x, y), h, k);
                    if (want == INF)
                    {
                        ++infinite;
                        EXPECT_EQ(got, INF) << "primitive " << h << "/" << k << " at (" << x << ", " << y << ")";
                    }
                    else
                    {
                        ++finite;
                        EXPECT_NEAR(got, want, 1e-9 * want)
                            << "primitive " << h << "/" << k << " at (" << x << ", " << y << ")";
                    }
                }
            }
    }
    EXPECT_GT(finite, 1000);
    EXPECT_GT(infinite, 1000);
}

TEST(PrimitiveCosts, SweptFreeMeansTheMotionValidatorAccepts)
{
    long free = 0, accepted = 0, trials = 0;
    for (int t = 0; t < 4; ++t)
    {
        const maps::CellSize cell = t % 2 == 0 ? maps::CellSize{0.5} : maps::CellSize{0.5, 0.7};
        auto v = state_spaces::carVehicle();
        v.reverse = t < 2;
        auto roads = weightedMap(300 + t, 40, 36, cell, 0.01);
        auto si = state_spaces::makeVehicleSpaceInformation(roads, v);
        const auto primitives = state_spaces::makeMotionPrimitives(spaceOf(si));
        const PrimitiveCostTable table(roads, primitives, v.reverseFactor);
        ompl::base::ScopedState<> a(si), b(si);
        std::mt19937 rng(5 + t);
        std::uniform_int_distribution<int> X(0, 39), Y(0, 35);
        for (unsigned h = 0; h < primitives.headings(); ++h)
            for (unsigned k = 0; k < primitives.from(h).size(); ++k)
                for (int i = 0; i < 6; ++i)
                {
                    const auto &p = primitives.from(h)[k];
                    const int x = X(rng), y = Y(rng);
                    const bool tableFree = table.sweptFree(roads->index(x, y), h, k);
                    // The table's answer by hand: every swept cell inside and free.
                    bool byHand = true;
                    for (const auto &c : p.swept)
                        byHand = byHand && roads->contains(x + c.dx, y + c.dy) && roads->isFree(x + c.dx, y + c.dy);
                    EXPECT_EQ(tableFree, byHand);
                    VehicleSpace::setPose(a.get(), x + 0.5, y + 0.5, primitives.headingYaw(h));
                    VehicleSpace::setPose(b.get(), x + p.end.dx + 0.5, y + p.end.dy + 0.5,
                                          primitives.headingYaw(p.toHeading));
                    const bool ok = si->checkMotion(a.get(), b.get());
                    ++trials;
                    free += tableFree;
                    accepted += ok;
                    if (tableFree)
                    {
                        EXPECT_TRUE(ok) << "primitive " << h << "/" << k << " at (" << x << ", " << y << ")";
                        // A free sweep has a finite cost: the reference point is inside it.
                        EXPECT_LT(table.cost(roads->index(x, y), h, k), INF);
                    }
                }
    }
    EXPECT_GT(free, trials / 10);
    EXPECT_GE(accepted, free);
}

TEST(PrimitiveCosts, WeightsMinimumAndCellSizeChecks)
{
    auto roads = test::mapFromArt({"..3#", "5.#.", "...."}, maps::CellSize{0.5});
    auto v = state_spaces::carVehicle();
    auto si = state_spaces::makeVehicleSpaceInformation(
        std::make_shared<const maps::RoadMap>(40, 40, std::vector<float>(1600, 1.0f), maps::CellSize{0.5}, "open"), v);
    const auto primitives = state_spaces::makeMotionPrimitives(spaceOf(si));
    const PrimitiveCostTable table(roads, primitives, 2.0);
    EXPECT_EQ(table.weight(2), 3.0f);
    EXPECT_EQ(table.weight(3), maps::BLOCKED);
    EXPECT_EQ(table.minWeight(), 1.0);
    EXPECT_EQ(table.cell(), maps::CellSize{0.5});
    EXPECT_GT(table.bytes(), sizeof(PrimitiveCostTable));
    // Every primitive leaves a 4 x 3 map from its corner cell... or is off it: never a cost then.
    for (unsigned h = 0; h < primitives.headings(); ++h)
        for (unsigned k = 0; k < primitives.from(h).size(); ++k)
        {
            EXPECT_FALSE(table.sweptFree(0, h, k));  // a car does not fit in 2 x 1.5 m
            const auto &cells = table.cells(h, k);
            ASSERT_FALSE(cells.empty());
            EXPECT_EQ(cells.front().cell, (state_spaces::CellOffset{0, 0}));
        }
    auto other = test::mapFromArt({"....", "...."}, maps::CellSize{0.5, 0.6});
    EXPECT_THROW(PrimitiveCostTable(other, primitives, 2.0), ompl::Exception);
    EXPECT_THROW(PrimitiveCostTable(roads, primitives, 0.5), ompl::Exception);
}

TEST(PrimitiveCosts, Figures)
{
    // Not an assertion of size: the figures of docs/lattice.md.
    for (const unsigned K : {16u, 72u})
    {
        auto v = state_spaces::carVehicle();
        auto roads = weightedMap(9, 100, 100, maps::CellSize{0.5}, 0.0);
        auto si = state_spaces::makeVehicleSpaceInformation(roads, v);
        state_spaces::PrimitiveOptions o;
        o.headings = K;
        const auto primitives = state_spaces::makeMotionPrimitives(spaceOf(si), o);
        const PrimitiveCostTable table(roads, primitives, v.reverseFactor);
        std::size_t cells = 0;
        for (unsigned h = 0; h < K; ++h)
            for (unsigned k = 0; k < primitives.from(h).size(); ++k)
                cells += table.cells(h, k).size();
        std::cout << "car reeds-shepp K=" << K << " 0.5 m: cost tables " << table.bytes() / 1024.0
                  << " KiB, reference cells per primitive " << double(cells) / double(primitives.size()) << "\n";
        EXPECT_GT(cells, primitives.size());
    }
}
