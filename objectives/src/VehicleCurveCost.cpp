#include <terraplan/objectives/VehicleCurveCost.h>

#include <terraplan/objectives/RoadCost.h>

#include "PieceCells.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace tss = terraplan::state_spaces;

namespace
{
    constexpr double INF = std::numeric_limits<double>::infinity();

    /** Weight of cell (cx, cy), +infinity outside the map or blocked. */
    double weightOfCell(const terraplan::maps::RoadMap &roads, int cx, int cy)
    {
        return roads.contains(cx, cy) ? double(roads.weight(cx, cy)) : INF;
    }
}  // namespace

double terraplan::objectives::pieceRoadCost(const maps::RoadMap &roads, const tss::MetricFrame &frame,
                                            const tss::CurvePiece &piece)
{
    if (!(piece.length > 0.0))
        return piece.length == 0.0 ? 0.0 : INF;
    // The one cut shared with referenceCells (detail::forEachPieceCell); a straight is summed
    // and scaled as exactSegmentCost does, so both give the same digits on the same segment.
    detail::PieceScale scale;
    double sum = 0.0;  // sum of w x amount (fraction of a straight, angle of an arc)
    const bool whole = detail::forEachPieceCell(frame, piece, scale,
                                                [&](int cx, int cy, double amount)
                                                {
                                                    const double w = weightOfCell(roads, cx, cy);
                                                    if (w == INF)
                                                        return false;
                                                    sum += w * amount;
                                                    return true;
                                                });
    return whole ? scale.metres(frame.cell, sum) : INF;
}

double terraplan::objectives::curveRoadCost(const maps::RoadMap &roads, const tss::MetricFrame &frame,
                                            const tss::VehicleCurve &curve, double reverseFactor)
{
    double total = 0.0;
    for (const auto &piece : curve)
    {
        total += pieceRoadCost(roads, frame, piece) * (piece.reverse ? reverseFactor : 1.0);
        if (total == INF)
            return INF;
    }
    return total;
}

double terraplan::objectives::curveSlopeCost(const maps::RoadMap &roads, const maps::ElevationMap &dem,
                                             const SlopeParams &params, const tss::MetricFrame &frame,
                                             const tss::VehicleCurve &curve, double reverseFactor)
{
    double total = 0.0;
    const bool whole = tss::forEachCurveStep(
        curve, frame,
        [&](const tss::Pose &a, const tss::Pose &b, double length, const tss::CurvePiece &piece)
        {
            const double xa = frame.pixelX(a), ya = frame.pixelY(a);
            const double xb = frame.pixelX(b), yb = frame.pixelY(b);
            const double dz = dem.at(xb, yb) - dem.at(xa, ya);
            const double g = length > 0.0 ? dz / length : (std::isnan(dz) ? dz : 0.0);
            if (!(std::abs(g) <= params.maxGrade))
                return false;  // too steep, or no data
            double road = 0.0;
            if (piece.turn == 0)
                road = exactSegmentCost(roads, xa, ya, xb, yb);
            else
            {
                tss::CurvePiece step = piece;
                step.start = a;
                step.length = length;
                road = pieceRoadCost(roads, frame, step);
            }
            total += road * slopeFactor(g, params.kUp, params.kDown) * (piece.reverse ? reverseFactor : 1.0);
            return total != INF;
        });
    return whole ? total : INF;
}
