#include <terraplan/objectives/RoadCost.h>

#include <terraplan/maps/GridTraversal.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace
{
    constexpr double INF = std::numeric_limits<double>::infinity();
    using terraplan::maps::RoadMap;

    /** Weight of a cell, BLOCKED outside the map. */
    double weightAt(const RoadMap &map, int x, int y)
    {
        return map.contains(x, y) ? double(map.weight(x, y)) : INF;
    }

    /** The half-open cell of a point (outside cells allowed). */
    void cellOfPoint(double x, double y, int &cx, int &cy)
    {
        cx = static_cast<int>(std::floor(x));
        cy = static_cast<int>(std::floor(y));
    }

    /** Cost of the step between two cells of a chain (adjacent, orthogonally or diagonally). */
    double stepCost(const RoadMap &map, int fromX, int fromY, int toX, int toY)
    {
        const bool diagonal = fromX != toX && fromY != toY;
        return (diagonal ? 1.4 : 1.0) * weightAt(map, toX, toY);
    }

    /** Walks the paper chain of a segment; calls onCell(x, y, stepCost) for every cell after the
        first. Returns false for a non-finite segment. */
    template <class F>
    bool paperChain(const RoadMap &map, double x0, double y0, double x1, double y1, F &&onCell)
    {
        int px = 0, py = 0;
        cellOfPoint(x0, y0, px, py);
        const bool ok = terraplan::maps::traverseSegment(x0, y0, x1, y1,
                                                         [&](int cx, int cy, double, double, terraplan::maps::Step)
                                                         {
                                                             if (cx != px || cy != py)
                                                             {
                                                                 onCell(cx, cy, stepCost(map, px, py, cx, cy));
                                                                 px = cx;
                                                                 py = cy;
                                                             }
                                                             return true;
                                                         });
        if (!ok)
            return false;
        int ex = 0, ey = 0;
        cellOfPoint(x1, y1, ex, ey);
        if (ex != px || ey != py)
            onCell(ex, ey, stepCost(map, px, py, ex, ey));
        return true;
    }
}  // namespace

std::string terraplan::objectives::toString(CostModel m)
{
    return m == CostModel::EXACT ? "exact" : "paper";
}

terraplan::objectives::CostModel terraplan::objectives::costModelFromString(const std::string &s)
{
    if (s == "exact")
        return CostModel::EXACT;
    if (s == "paper")
        return CostModel::PAPER;
    throw std::invalid_argument("unknown cost model '" + s + "' (expected exact or paper)");
}

double terraplan::objectives::exactSegmentCost(const RoadMap &map, double x0, double y0, double x1, double y1)
{
    double sum = 0.0;  // sum of w x fraction of the segment
    const bool ok = maps::traverseSegment(x0, y0, x1, y1,
                                          [&](int cx, int cy, double tIn, double tOut, maps::Step)
                                          {
                                              const double w = weightAt(map, cx, cy);
                                              if (w == INF)
                                              {
                                                  sum = INF;
                                                  return false;
                                              }
                                              sum += w * (tOut - tIn);
                                              return true;
                                          });
    if (!ok && sum != INF)
        return INF;
    // sum x the segment's length [m]: hypot(dx (x1 - x0), dy (y1 - y0)).
    return map.cell().scaledLength(sum, x1 - x0, y1 - y0);
}

double terraplan::objectives::paperSegmentCost(const RoadMap &map, double x0, double y0, double x1, double y1)
{
    int sx = 0, sy = 0;
    cellOfPoint(x0, y0, sx, sy);
    if (!map.contains(sx, sy) || !map.isFree(sx, sy))
        return INF;
    double sum = 0.0;
    if (!paperChain(map, x0, y0, x1, y1, [&](int, int, double c) { sum += c; }))
        return INF;
    return sum;
}

terraplan::objectives::PathScore terraplan::objectives::scorePath(const RoadMap &map,
                                                                  const std::vector<std::array<double, 2>> &points)
{
    PathScore score;
    if (points.empty())
        return score;
    int sx = 0, sy = 0;
    cellOfPoint(points[0][0], points[0][1], sx, sy);
    score.startWeight = static_cast<float>(weightAt(map, sx, sy));
    score.cells = 1;
    if (score.startWeight == maps::BLOCKED)
        score.exact = score.paper = INF;
    for (std::size_t i = 1; i < points.size(); ++i)
    {
        const auto &a = points[i - 1];
        const auto &b = points[i];
        score.exact += exactSegmentCost(map, a[0], a[1], b[0], b[1]);
        if (!paperChain(map, a[0], a[1], b[0], b[1],
                        [&](int, int, double c)
                        {
                            score.paper += c;
                            ++score.cells;
                        }))
            score.paper = INF;
    }
    return score;
}
