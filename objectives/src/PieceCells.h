#ifndef TERRAPLAN_OBJECTIVES_SRC_PIECE_CELLS_H
#define TERRAPLAN_OBJECTIVES_SRC_PIECE_CELLS_H

// Private to objectives: the one cutting of a curve piece of the reference point into the cells
// it crosses, shared by pieceRoadCost (VehicleCurveCost.cpp) and referenceCells
// (PrimitiveCosts.cpp), so that the lattice's cost tables and the objective add the same parts.

#include <terraplan/maps/GridTraversal.h>
#include <terraplan/objectives/VehicleCurveCost.h>
#include <terraplan/state_spaces/VehicleCurve.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace terraplan
{
    namespace objectives
    {
        namespace detail
        {
            /** \brief How the amounts of forEachPieceCell become metres: a straight's amounts are
                fractions of its pixel displacement (px, py), an arc's are angles [rad] of its
                radius. */
            struct PieceScale
            {
                bool straight{true};  ///< fractions of (px, py), else angles
                double px{0.0};       ///< pixel displacement of a straight [cells]
                double py{0.0};       ///< pixel displacement of a straight [cells]
                double radius{0.0};   ///< of an arc [m]

                /** \brief \e sum (of amounts, possibly weighted) in metres (x weight): for a
                    straight, CellSize::scaledLength as exactSegmentCost scales (the same digits),
                    for an arc, sum x radius. */
                double metres(const maps::CellSize &cell, double sum) const
                {
                    return straight ? cell.scaledLength(sum, px, py) : sum * radius;
                }
            };

            /** \brief An arc as its circle: centre (cx, cy) [m], radius [m], the polar angle
                theta0 [rad] of its start on the circle, and sigma = +1 when the polar angle grows
                along the motion, else -1. The point u radians along the arc is centre + radius
                (cos, sin)(theta0 + sigma u). */
            struct Circle
            {
                double cx, cy, radius, theta0, sigma;
            };

            /** \brief The circle of an arc piece. */
            inline Circle circleOf(const state_spaces::CurvePiece &piece)
            {
                // CurvePiece::at: X = X0 + r (sin(yaw) - sin(yaw0)), Y = Y0 + r (cos(yaw0) -
                // cos(yaw)), r = turn x radius: the centre is (X0 - r sin yaw0, Y0 + r cos yaw0)
                // and the point is centre + r (sin yaw, -cos yaw) = centre + radius (cos,
                // sin)(yaw - turn pi / 2).
                const double r = piece.turn * piece.radius;
                const double yaw0 = piece.start.yaw;
                return {piece.start.x - r * std::sin(yaw0), piece.start.y + r * std::cos(yaw0), piece.radius,
                        yaw0 - piece.turn * M_PI_2, double(piece.reverse ? -piece.turn : piece.turn)};
            }

            /** \brief Adds to \e out every u in (0, span) where the arc's polar angle equals
                \e angle (mod 2 pi). */
            inline void addCrossings(const Circle &c, double angle, double span, std::vector<double> &out)
            {
                double u = std::fmod(c.sigma * (angle - c.theta0), 2.0 * M_PI);
                if (u < 0.0)
                    u += 2.0 * M_PI;
                for (; u < span; u += 2.0 * M_PI)
                    if (u > 0.0)
                        out.push_back(u);
            }

            /** \brief The angles [rad] along an arc piece where its circle crosses the grid lines
                X = k dx and Y = -k dy (acos / asin), sorted, then the arc's span; \e cuts is
                overwritten. */
            inline void arcCuts(const state_spaces::MetricFrame &frame, const state_spaces::CurvePiece &piece,
                                const Circle &c, std::vector<double> &cuts)
            {
                const double span = piece.length / c.radius;  // [rad]
                const double dx = frame.cell.dx;
                const double dy = frame.cell.dy;
                // The arc's bounding box [m]: its ends and the circle's extreme points it passes.
                const state_spaces::Pose end = piece.end();
                double xMin = std::min(piece.start.x, end.x), xMax = std::max(piece.start.x, end.x);
                double yMin = std::min(piece.start.y, end.y), yMax = std::max(piece.start.y, end.y);
                for (int q = 0; q < 4; ++q)
                {
                    cuts.clear();
                    addCrossings(c, q * M_PI_2, span, cuts);
                    if (cuts.empty())
                        continue;
                    if (q == 0)
                        xMax = c.cx + c.radius;
                    else if (q == 1)
                        yMax = c.cy + c.radius;
                    else if (q == 2)
                        xMin = c.cx - c.radius;
                    else
                        yMin = c.cy - c.radius;
                }
                cuts.clear();
                // Vertical grid lines X = k dx: cos(theta) = (k dx - cx) / radius.
                for (double k = std::ceil(xMin / dx), last = std::floor(xMax / dx); k <= last; k += 1.0)
                {
                    const double a = std::acos(std::clamp((k * dx - c.cx) / c.radius, -1.0, 1.0));
                    addCrossings(c, a, span, cuts);
                    addCrossings(c, -a, span, cuts);
                }
                // Horizontal grid lines Y = -k dy: sin(theta) = (-k dy - cy) / radius.
                for (double k = std::ceil(-yMax / dy), last = std::floor(-yMin / dy); k <= last; k += 1.0)
                {
                    const double b = std::asin(std::clamp((-k * dy - c.cy) / c.radius, -1.0, 1.0));
                    addCrossings(c, b, span, cuts);
                    addCrossings(c, M_PI - b, span, cuts);
                }
                cuts.push_back(span);
                std::sort(cuts.begin(), cuts.end());
            }

            /** \brief The cell of a pixel coordinate (clamped far outside any map first, so the
                conversion to int is defined). */
            inline int cellOf(double v)
            {
                if (std::isnan(v))
                    return std::numeric_limits<int>::min();
                return static_cast<int>(std::floor(std::clamp(v, -1e9, 1e9)));
            }

            /** \brief Cuts \e piece (length > 0) into the cells its reference point crosses, in
                order, calling visit(cx, cy, amount) for each part (amount: a fraction of a
                straight, an angle [rad] of an arc; \e scale turns amounts into metres). A
                straight is maps::traverseSegment between its ends in pixel coordinates (the cut
                of exactSegmentCost), parts shorter than SEGMENT_SLIVER merged into the next one
                (and a last one left out); an arc is cut where its circle crosses the grid lines, each
                sub-arc's cell found from its midpoint; sub-arcs shorter than ARC_SLIVER are merged
                into the next one (and a last sliver is left out). Cells may be outside any map.
                Returns false when visit stopped the walk or the piece is not finite. */
            template <class Visit>
            bool forEachPieceCell(const state_spaces::MetricFrame &frame, const state_spaces::CurvePiece &piece,
                                  PieceScale &scale, Visit &&visit)
            {
                if (piece.turn == 0)
                {
                    const state_spaces::Pose end = piece.end();
                    const double x0 = frame.pixelX(piece.start), y0 = frame.pixelY(piece.start);
                    const double x1 = frame.pixelX(end), y1 = frame.pixelY(end);
                    scale = {true, x1 - x0, y1 - y0, 0.0};
                    // A part shorter than SEGMENT_SLIVER [m] is merged into the next one: a
                    // straight between cell centres through a corner (a diagonal lattice step)
                    // passes it a few ulps off, on a side that changes with the position on the
                    // map, and must enter neither side cell.
                    const double sliver = SEGMENT_SLIVER / piece.length;  // as a fraction
                    double carry = 0.0;
                    return maps::traverseSegment(x0, y0, x1, y1,
                                                 [&](int cx, int cy, double tIn, double tOut, maps::Step)
                                                 {
                                                     if (tOut - tIn < sliver)
                                                     {
                                                         carry += tOut - tIn;
                                                         return true;
                                                     }
                                                     const double amount = tOut - tIn + carry;
                                                     carry = 0.0;
                                                     return visit(cx, cy, amount);
                                                 });
                }
                const Circle c = circleOf(piece);
                scale = {false, 0.0, 0.0, c.radius};
                thread_local std::vector<double> cuts;  // crossing angles along the arc [rad], reused
                arcCuts(frame, piece, c, cuts);
                double u0 = 0.0;
                for (const double u1 : cuts)
                {
                    if (u1 - u0 < ARC_SLIVER)
                        continue;  // a corner pass or a repeated crossing: merged into the next sub-arc
                    const double mid = c.theta0 + c.sigma * 0.5 * (u0 + u1);
                    const double x = (c.cx + c.radius * std::cos(mid)) / frame.cell.dx;
                    const double y = -(c.cy + c.radius * std::sin(mid)) / frame.cell.dy;
                    if (!visit(cellOf(x), cellOf(y), u1 - u0))
                        return false;
                    u0 = u1;
                }
                return true;
            }
        }  // namespace detail
    }      // namespace objectives
}  // namespace terraplan

#endif
