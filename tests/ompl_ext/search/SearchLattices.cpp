#include "tests/ompl_ext/search/SearchLattices.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <queue>

namespace tt = terraplan::tests;
using terraplan::objectives::LATTICE_DX;
using terraplan::objectives::LATTICE_DY;

double tt::TableKernel::heuristic(int x, int y, int gx, int gy) const
{
    return least * std::max(std::abs(x - gx), std::abs(y - gy));
}

std::vector<double> tt::reference(const Lattice &L, CellIndex start)
{
    std::vector<double> dist(L.neighbours.size(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, CellIndex>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    dist[start] = 0.0;
    pq.push({0.0, start});
    while (!pq.empty())
    {
        const auto [g, c] = pq.top();
        pq.pop();
        if (g > dist[c])
            continue;
        for (int d = 0; d < 8; ++d)
            if (L.neighbours[c] & (1u << d))
            {
                const CellIndex n = static_cast<CellIndex>(long(c) + LATTICE_DY[d] * long(L.w) + LATTICE_DX[d]);
                const double ng = g + L.cost[8 * std::size_t(c) + d];
                if (ng < dist[n])
                {
                    dist[n] = ng;
                    pq.push({ng, n});
                }
            }
    }
    return dist;
}

double tt::pathCost(const Lattice &L, const std::vector<CellIndex> &path)
{
    double sum = 0.0;
    for (std::size_t k = 1; k < path.size(); ++k)
    {
        const long step = long(path[k]) - long(path[k - 1]);
        int d = 0;
        while (d < 8 && LATTICE_DY[d] * long(L.w) + LATTICE_DX[d] != step)
            ++d;
        EXPECT_LT(d, 8) << "cells " << path[k - 1] << " and " << path[k] << " are not neighbours";
        if (d == 8)
            return std::numeric_limits<double>::quiet_NaN();
        sum += L.cost[8 * std::size_t(path[k - 1]) + d];
    }
    return sum;
}

terraplan::ompl_ext::detail::SearchRequest tt::request(const Lattice &L, std::vector<CellIndex> starts,
                                                       std::vector<CellIndex> goals, bool informed)
{
    detail::SearchRequest q;
    q.width = L.w;
    q.height = L.h;
    q.starts = std::move(starts);
    q.goals = std::move(goals);
    q.useHeuristic = informed;
    return q;
}

void tt::expectExact(const Lattice &L, std::mt19937 &rng, double least, double bound, int goals, long fixedStart)
{
    const TableKernel kernel{L.neighbours.data(), L.cost.data(), least, bound};
    std::uniform_int_distribution<CellIndex> cell(0, static_cast<CellIndex>(L.neighbours.size() - 1));
    const CellIndex start = fixedStart >= 0 ? static_cast<CellIndex>(fixedStart) : cell(rng);
    const auto dist = reference(L, start);
    detail::Workspace ws;
    for (int i = 0; i < goals; ++i)
    {
        const CellIndex goal = cell(rng);
        for (bool informed : {false, true})
        {
            ws.reserve(L.neighbours.size());
            const auto r = detail::search(kernel, request(L, {start}, {goal}, informed), ws,
                                          ompl::base::plannerNonTerminatingCondition());
            SCOPED_TRACE(::testing::Message()
                         << "start " << start << " goal " << goal << " A* " << informed << " bound " << bound);
            if (!std::isfinite(dist[goal]))
            {
                EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
                continue;
            }
            ASSERT_EQ(r.outcome, detail::Outcome::FOUND);
            EXPECT_EQ(r.cost, dist[goal]);
            const auto path = detail::tracePath(ws, L.w, r.goal);
            ASSERT_EQ(path.front(), start);
            EXPECT_EQ(pathCost(L, path), r.cost);
        }
    }
}

void tt::expectCheapestGoal(const Lattice &L, std::mt19937 &rng, double least, double bound, int side, int searches)
{
    const TableKernel kernel{L.neighbours.data(), L.cost.data(), least, bound};
    std::uniform_int_distribution<int> x(0, L.w - side), y(0, L.h - side);
    detail::Workspace ws;
    for (int i = 0; i < searches; ++i)
    {
        const CellIndex start = static_cast<CellIndex>(y(rng) * L.w + x(rng));
        const auto dist = reference(L, start);
        const int gx = x(rng), gy = y(rng);
        std::vector<CellIndex> goals;
        double best = std::numeric_limits<double>::infinity();
        for (int dy = 0; dy < side; ++dy)
            for (int dx = 0; dx < side; ++dx)
            {
                goals.push_back(static_cast<CellIndex>((gy + dy) * L.w + gx + dx));
                best = std::min(best, dist[goals.back()]);
            }
        for (bool informed : {false, true})
        {
            ws.reserve(L.neighbours.size());
            const auto r = detail::search(kernel, request(L, {start}, goals, informed), ws,
                                          ompl::base::plannerNonTerminatingCondition());
            SCOPED_TRACE(::testing::Message() << "start " << start << " goals at " << gx << "," << gy << " A* "
                                              << informed << " bound " << bound);
            if (!std::isfinite(best))
            {
                EXPECT_EQ(r.outcome, detail::Outcome::EXHAUSTED);
                continue;
            }
            ASSERT_EQ(r.outcome, detail::Outcome::FOUND);
            EXPECT_EQ(r.cost, best);
            EXPECT_EQ(dist[r.goal], best);
            const auto path = detail::tracePath(ws, L.w, r.goal);
            EXPECT_EQ(path.front(), start);
            EXPECT_EQ(path.back(), r.goal);
        }
    }
}
