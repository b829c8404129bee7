#include "tests/support/BruteForce.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
    /** Bellman-Ford over the 8-connected lattice of free cells with edge(x, y, nx, ny) (inf = no
        edge): per cell the least cost from (sx, sy), or with \e toSource the least cost to it. */
    template <class Edge>
    std::vector<double> relaxAll(const terraplan::maps::RoadMap &map, int sx, int sy, Edge &&edgeCost,
                                 bool toSource = false)
    {
        const double inf = std::numeric_limits<double>::infinity();
        const int w = map.width(), h = map.height();
        std::vector<double> dist(map.size(), inf);
        dist[map.index(sx, sy)] = 0.0;
        // Relax every edge until nothing changes (at most |V| - 1 rounds).
        for (std::size_t round = 0; round < map.size(); ++round)
        {
            bool changed = false;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                {
                    if (!map.isFree(x, y) || dist[map.index(x, y)] == inf)
                        continue;
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx)
                        {
                            if (dx == 0 && dy == 0)
                                continue;
                            const int nx = x + dx, ny = y + dy;
                            if (!map.contains(nx, ny) || !map.isFree(nx, ny))
                                continue;
                            const double edge = toSource ? edgeCost(nx, ny, x, y) : edgeCost(x, y, nx, ny);
                            if (std::isinf(edge))
                                continue;
                            const double cand = dist[map.index(x, y)] + edge;
                            if (cand < dist[map.index(nx, ny)] - 1e-12 * cand)
                            {
                                dist[map.index(nx, ny)] = cand;
                                changed = true;
                            }
                        }
                }
            if (!changed)
                break;
        }
        return dist;
    }

    /** Length [m] of the lattice step (x, y) -> (nx, ny) on cells dx x dy, from its definition. */
    double stepLength(const terraplan::maps::CellSize &cell, int x, int y, int nx, int ny)
    {
        const double ex = (nx - x) * cell.dx, ey = (ny - y) * cell.dy;
        return std::sqrt(ex * ex + ey * ey);
    }

    /** The edge cost of \e model between neighbours, from the cost definitions. */
    double roadEdge(const terraplan::maps::RoadMap &map, terraplan::objectives::CostModel model, int x, int y, int nx,
                    int ny)
    {
        const bool diagonal = nx != x && ny != y;
        const double wa = map.weight(x, y), wb = map.weight(nx, ny);
        return model == terraplan::objectives::CostModel::EXACT ? stepLength(map.cell(), x, y, nx, ny) * (wa + wb) / 2
                                                                : (diagonal ? 1.4 : 1.0) * wb;
    }

    /** The weighted-slope edge cost between neighbours (inf: no edge), from the cost definitions;
        the run is measured with the DEM's cells. */
    double slopeEdge(const terraplan::maps::RoadMap &map, const terraplan::maps::ElevationMap &dem,
                     const terraplan::objectives::SlopeParams &p, int x, int y, int nx, int ny)
    {
        if (!dem.hasData(x, y) || !dem.hasData(nx, ny))
            return std::numeric_limits<double>::infinity();
        const double run = stepLength(dem.cell(), x, y, nx, ny);
        const double g = (double(dem.z(nx, ny)) - double(dem.z(x, y))) / run;
        if (std::abs(g) > p.maxGrade)
            return std::numeric_limits<double>::infinity();
        const double road = run * (double(map.weight(x, y)) + double(map.weight(nx, ny))) / 2;
        return road * (1 + p.kUp * std::max(g, 0.0) + p.kDown * std::max(-g, 0.0)) * std::sqrt(1 + g * g);
    }
}  // namespace

double terraplan::test::bellmanFord(const maps::RoadMap &map, objectives::CostModel model, int sx, int sy, int gx,
                                    int gy)
{
    return relaxAll(map, sx, sy,
                    [&](int x, int y, int nx, int ny)
                    { return roadEdge(map, model, x, y, nx, ny); })[map.index(gx, gy)];
}

double terraplan::test::bellmanFordSlope(const maps::RoadMap &map, const maps::ElevationMap &dem,
                                         const objectives::SlopeParams &p, int sx, int sy, int gx, int gy)
{
    return relaxAll(map, sx, sy,
                    [&](int x, int y, int nx, int ny)
                    { return slopeEdge(map, dem, p, x, y, nx, ny); })[map.index(gx, gy)];
}

std::vector<double> terraplan::test::costsToGo(const maps::RoadMap &map, objectives::CostModel model, int gx, int gy)
{
    return relaxAll(
        map, gx, gy, [&](int x, int y, int nx, int ny) { return roadEdge(map, model, x, y, nx, ny); }, true);
}

std::vector<double> terraplan::test::costsToGoSlope(const maps::RoadMap &map, const maps::ElevationMap &dem,
                                                    const objectives::SlopeParams &p, int gx, int gy)
{
    return relaxAll(
        map, gx, gy, [&](int x, int y, int nx, int ny) { return slopeEdge(map, dem, p, x, y, nx, ny); }, true);
}
