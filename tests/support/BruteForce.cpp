#include "tests/support/BruteForce.h"

#include <cmath>
#include <limits>
#include <vector>

namespace
{
    /** Bellman-Ford over the 8-connected lattice of free cells with edge(x, y, nx, ny) (inf = no edge). */
    template <class Edge>
    double relaxAll(const terraplan::maps::RoadMap &map, int sx, int sy, int gx, int gy, Edge &&edgeCost)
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
                            const double edge = edgeCost(x, y, nx, ny);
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
        return dist[map.index(gx, gy)];
    }
}  // namespace

double terraplan::test::bellmanFord(const maps::RoadMap &map, objectives::CostModel model, int sx, int sy, int gx,
                                    int gy)
{
    return relaxAll(map, sx, sy, gx, gy,
                    [&](int x, int y, int nx, int ny)
                    {
                        const bool diagonal = nx != x && ny != y;
                        const double wa = map.weight(x, y), wb = map.weight(nx, ny);
                        return model == objectives::CostModel::EXACT
                                   ? (diagonal ? std::sqrt(2.0) : 1.0) * (wa + wb) / 2 * map.cellSize()
                                   : (diagonal ? 1.4 : 1.0) * wb;
                    });
}

double terraplan::test::bellmanFordSlope(const maps::RoadMap &map, const maps::ElevationMap &dem,
                                         const objectives::SlopeParams &p, int sx, int sy, int gx, int gy)
{
    return relaxAll(map, sx, sy, gx, gy,
                    [&](int x, int y, int nx, int ny)
                    {
                        if (!dem.hasData(x, y) || !dem.hasData(nx, ny))
                            return std::numeric_limits<double>::infinity();
                        const double run = (nx != x && ny != y ? std::sqrt(2.0) : 1.0) * map.cellSize();
                        const double g = (double(dem.z(nx, ny)) - double(dem.z(x, y))) / run;
                        if (std::abs(g) > p.maxGrade)
                            return std::numeric_limits<double>::infinity();
                        const double road = run * (double(map.weight(x, y)) + double(map.weight(nx, ny))) / 2;
                        return road * (1 + p.kUp * std::max(g, 0.0) + p.kDown * std::max(-g, 0.0)) *
                               std::sqrt(1 + g * g);
                    });
}
