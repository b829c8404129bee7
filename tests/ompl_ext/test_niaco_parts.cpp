// NIACO's parts on their own (ompl_ext/src/niaco/): the goal-side hop flood, the pheromone
// updates, the schedules, the random streams, x^e, an ant's walk and the corridor kernel,
// each against the formulas of docs/niaco.md on tiny hand-checked lattices.
#include <terraplan/ompl_ext/src/niaco/Colony.h>
#include <terraplan/ompl_ext/src/niaco/HopFlood.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/state_spaces/RasterProblem.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace ob = ompl::base;
namespace dn = terraplan::ompl_ext::detail::niaco;
namespace dt = terraplan::ompl_ext::detail;
namespace to = terraplan::objectives;

using terraplan::test::exactProblem;

namespace
{
    const ob::PlannerTerminationCondition NEVER([] { return false; });

    /** The workspace of a flood from \e goals over \e view. */
    dn::Workspace flooded(const to::LatticeView &view, std::vector<to::CellIndex> goals)
    {
        dn::Workspace ws;
        ws.flags.assign(static_cast<std::size_t>(view.width()) * view.height(), 0);
        ws.goals = std::move(goals);
        EXPECT_TRUE(dn::floodHops(view.neighbours(), view.width(), view.height(), ws, NEVER));
        return ws;
    }
}  // namespace

TEST(NiacoHopFlood, CountsLatticeStepsToTheGoalAndSkipsWalledOffCells)
{
    // Row 0: a corridor cut by a wall; row 1 blocked. Goal: cell 4.
    auto map = terraplan::test::mapFromArt({"..#..", "#####"});
    const auto p = exactProblem(map, 0.5, 0.5, 4.5, 0.5);
    const auto view = p.opt->latticeView();
    const dn::Workspace ws = flooded(*view, {4});
    const std::vector<std::uint32_t> expected{dn::NO_HOP, dn::NO_HOP, dn::NO_HOP, 1, 0};
    for (int c = 0; c < 5; ++c)
    {
        EXPECT_EQ(ws.hop[c], expected[c]) << "cell " << c;
        EXPECT_EQ(bool(ws.flags[c] & dn::REACHABLE), expected[c] != dn::NO_HOP) << "cell " << c;
    }
    EXPECT_EQ(ws.queue.size(), 2u);  // n_reach
}

TEST(NiacoHopFlood, DiagonalsAreOneHop)
{
    auto map = terraplan::test::mapFromArt({".....", ".....", "....."});
    const auto p = exactProblem(map, 0.5, 0.5, 4.5, 2.5);
    const auto view = p.opt->latticeView();
    const dn::Workspace ws = flooded(*view, {7});  // (2, 1), the centre
    for (int c = 0; c < 15; ++c)
    {
        const int dx = std::abs(c % 5 - 2), dy = std::abs(c / 5 - 1);
        EXPECT_EQ(ws.hop[c], std::uint32_t(std::max(dx, dy))) << "cell " << c;  // Chebyshev distance
    }
    EXPECT_EQ(ws.queue.size(), 15u);
}

TEST(NiacoHopFlood, StopsWhenTheConditionFires)
{
    auto map = terraplan::test::mapFromArt({"....."});
    const auto p = exactProblem(map, 0.5, 0.5, 4.5, 0.5);
    const auto view = p.opt->latticeView();
    dn::Workspace ws;
    ws.flags.assign(5, 0);
    ws.goals = {4};
    EXPECT_FALSE(dn::floodHops(view->neighbours(), 5, 1, ws, ob::PlannerTerminationCondition([] { return true; })));
}

TEST(NiacoPheromone, LocalUpdateEvaporationPenaltyAndDepositInThatOrder)
{
    dn::Workspace ws;
    ws.tau = {1.0f, 3.0f, 2.0f, 5.0f, 1.0f};
    ws.ants.resize(1);
    ws.ants[0].path = {0, 1, 2};  // moves into 1 and 2
    ws.ants[0].dead = {3};
    ws.best = {0, 2, 4};  // deposit on 2 and 4
    const dn::PheromoneUpdate u{0.1, 0.5, 0.25, 2.0};
    dn::updatePheromone(ws, u);
    const float xi = 0.1f, keep = 0.5f, add = 1.0f;  // add = rho dtau
    const float t1 = std::max(1.0f, keep * ((1.0f - xi) * 3.0f + xi));
    const float t2 = std::max(1.0f, keep * ((1.0f - xi) * 2.0f + xi)) + add;
    const float t3 = std::max(dn::TAU_DEAD_MIN, 0.25f * std::max(1.0f, keep * 5.0f));
    EXPECT_EQ(ws.tau[0], 1.0f);  // the start: no move into it, at the floor
    EXPECT_EQ(ws.tau[1], t1);
    EXPECT_EQ(ws.tau[2], t2);
    EXPECT_EQ(ws.tau[3], t3);  // below tau0 after the penalty
    EXPECT_EQ(ws.tau[4], 1.0f + add);
}

TEST(NiacoSettings, SchedulesRunFromTheirStartToTheirEnd)
{
    dn::Settings s;
    s.iterations = 5;
    s.q0Start = 0.9;
    s.q0End = 0.5;
    EXPECT_DOUBLE_EQ(s.q0(s.scheduleTime(0)), 0.9);
    EXPECT_DOUBLE_EQ(s.q0(s.scheduleTime(2)), 0.7);
    EXPECT_DOUBLE_EQ(s.q0(s.scheduleTime(4)), 0.5);
    EXPECT_DOUBLE_EQ(s.q0(s.scheduleTime(40)), 0.5);  // a resumed colony stays at the end
    s.deposit = 4.0;
    EXPECT_DOUBLE_EQ(s.dtau(0.0, 30.0, 20.0), 6.0);                // Q C_greedy / C_best
    EXPECT_DOUBLE_EQ(s.dtau(4.0, 30.0, 20.0), 6.0 * (1.0 - 0.4));  // (1 - t / (2T))
    s.rhoMin = 0.2;
    EXPECT_DOUBLE_EQ(s.nextRho(1.0), 0.95);
    EXPECT_DOUBLE_EQ(s.nextRho(0.21), 0.2);
    s.stepCap = 0;
    EXPECT_EQ(s.cap(5), 1015u);
    s.stepCap = 77;
    EXPECT_EQ(s.cap(5), 77u);
    dn::Settings one;
    one.iterations = 1;
    EXPECT_DOUBLE_EQ(one.q0(one.scheduleTime(0)), one.q0Start);
}

TEST(NiacoRandom, OneStreamPerIterationAndAnt)
{
    dn::SplitMix a(42, 3, 1), b(42, 3, 1), otherAnt(42, 3, 2), otherIteration(42, 4, 1);
    const std::uint64_t first = a.next();
    EXPECT_EQ(first, b.next());
    EXPECT_NE(first, otherAnt.next());
    EXPECT_NE(first, otherIteration.next());
    for (int i = 0; i < 1000; ++i)
    {
        const double u = a.uniform();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
    }
}

TEST(NiacoPower, MatchesStdPow)
{
    for (double e : {0.0, 1.0, 2.0, 3.0, 7.0, 16.0, 0.5, 2.5, 17.0})
    {
        const dn::Power pw(e);
        for (double x : {0.0, 0.3, 1.0, 1.7, 4.0})
            EXPECT_NEAR(pw(x), std::pow(x, e), 1e-12 * std::max(1.0, std::pow(x, e))) << x << "^" << e;
    }
}

TEST(NiacoWalker, AnAntReachesTheGoalOnALoopFreeChainOfNeighbours)
{
    // A comb: the straight line to the goal runs into the teeth's pockets.
    auto map = terraplan::test::mapFromArt({".......", ".#.#.#.", ".#.#.#.", "......."});
    const auto p = exactProblem(map, 0.5, 1.5, 6.5, 1.5);
    const auto view = p.opt->latticeView();
    dn::Workspace ws = flooded(*view, {13});  // (6, 1)
    ws.flags[13] |= dn::GOAL;
    ws.tau.assign(28, 1.0f);
    dn::Worker worker;
    worker.stamp.assign(28, 0u);
    const std::vector<std::pair<int, int>> goalXY{{6, 1}};
    std::visit(
        [&](const auto &kernel)
        {
            using Kernel = std::decay_t<decltype(kernel)>;
            const dn::Walker<Kernel> walker(kernel, ws.flags.data(), ws.tau.data(), ws.hop.data(), 7, goalXY, 2.0, 3.0);
            std::atomic<bool> stop{false};
            for (std::uint64_t k = 0; k < 20; ++k)
            {
                dn::Ant ant;
                walker.walk(worker, ant, 7, 0.5, dn::SplitMix(1, 0, k), 1000, NEVER, stop);
                ASSERT_TRUE(ant.reached) << "ant " << k;
                EXPECT_EQ(ant.path.front(), 7u);
                EXPECT_EQ(ant.path.back(), 13u);
                EXPECT_EQ(std::set<to::CellIndex>(ant.path.begin(), ant.path.end()).size(), ant.path.size());
                double cost = 0.0;
                for (std::size_t i = 1; i < ant.path.size(); ++i)
                {
                    const int d = dt::directionOf(ant.path[i - 1], ant.path[i], 7);
                    ASSERT_GE(d, 0);
                    ASSERT_TRUE(kernel.edges(ant.path[i - 1]) & (1u << d));
                    cost += kernel.edge(ant.path[i - 1], ant.path[i], d);
                }
                EXPECT_EQ(ant.cost, cost);
            }
        },
        view->kernel());
}

TEST(NiacoCorridor, KeepsOnlyTheEdgesIntoStampedCells)
{
    auto map = terraplan::test::mapFromArt({"...", "...", "..."});
    const auto p = exactProblem(map, 0.5, 0.5, 2.5, 2.5);
    const auto view = p.opt->latticeView();
    std::vector<std::uint32_t> stamp(9, 0u);
    stamp[1] = stamp[5] = 3;
    stamp[2] = 2;  // an older generation
    int offset[8];
    for (int d = 0; d < 8; ++d)
        offset[d] = static_cast<int>(dt::latticeOffset(d, 3));
    std::visit(
        [&](const auto &kernel)
        {
            using Kernel = std::decay_t<decltype(kernel)>;
            const dn::CorridorKernel<Kernel> corridor{kernel, stamp.data(), 3, offset};
            const std::uint8_t m = corridor.edges(4);  // the centre
            for (int d = 0; d < 8; ++d)
            {
                const to::CellIndex nb = dt::latticeStep(4, d, 3);
                EXPECT_EQ(bool(m & (1u << d)), nb == 1 || nb == 5) << "direction " << d;
            }
            EXPECT_EQ(corridor.edge(4, 5, 0), kernel.edge(4, 5, 0));
        },
        view->kernel());
}
