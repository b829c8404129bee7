#ifndef TERRAPLAN_STATE_SPACES_VEHICLE_CURVE_H
#define TERRAPLAN_STATE_SPACES_VEHICLE_CURVE_H

#include <terraplan/maps/Types.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief A pose in the map's metric frame: X = x dx east [m], Y = -y dy north [m] (x, y
            continuous pixel coordinates of a north-up raster, whose rows grow southwards), yaw the
            heading [rad], 0 = east (+x), counter-clockwise (pi/2 = north, -y) as the map is seen. */
        struct Pose
        {
            double x{0.0};    ///< X [m]
            double y{0.0};    ///< Y [m]
            double yaw{0.0};  ///< heading [rad]
        };

        /** \brief The conversion between continuous pixel coordinates and the metric frame of
            Pose: X = x dx, Y = -y dy. Headings are the same number in both (the state's yaw is the
            heading on the map as seen, counter-clockwise from east). */
        struct MetricFrame
        {
            maps::CellSize cell;  ///< [m]

            /** \brief The metric pose of pixel (x, y) with heading \e yaw [rad]. */
            Pose toMetric(double x, double y, double yaw) const { return {x * cell.dx, -y * cell.dy, yaw}; }
            /** \brief The pixel x of a metric pose. */
            double pixelX(const Pose &p) const { return p.x / cell.dx; }
            /** \brief The pixel y of a metric pose. */
            double pixelY(const Pose &p) const { return -p.y / cell.dy; }
        };

        /** \brief One piece of a Dubins or Reeds-Shepp curve: a straight line or a circular arc of
            the reference point, driven forwards or backwards, in the metric frame. */
        struct CurvePiece
        {
            Pose start;           ///< where the piece begins
            double length{0.0};   ///< distance travelled [m], >= 0
            int turn{0};          ///< +1 left (counter-clockwise), -1 right, 0 straight
            bool reverse{false};  ///< driven backwards (the heading stays the body's heading)
            double radius{0.0};   ///< of the arc [m] (unused when straight)

            /** \brief The pose after travelling \e s [m] (0 <= s <= length) along the piece. */
            Pose at(double s) const
            {
                const double signedS = reverse ? -s : s;
                if (turn == 0)
                    return {start.x + signedS * std::cos(start.yaw), start.y + signedS * std::sin(start.yaw),
                            start.yaw};
                const double delta = turn * signedS / radius;
                const double r = turn * radius;
                return {start.x + r * (std::sin(start.yaw + delta) - std::sin(start.yaw)),
                        start.y + r * (std::cos(start.yaw) - std::cos(start.yaw + delta)), start.yaw + delta};
            }
            /** \brief The pose at the end of the piece. */
            Pose end() const { return at(length); }
            /** \brief Heading change per metre travelled [rad/m]: turn / radius, negated when
                reversing (0 on a straight). */
            double yawRate() const { return turn == 0 ? 0.0 : (reverse ? -turn : turn) / radius; }
        };

        /** \brief A vehicle's motion between two states: its pieces in order, each starting where
            the previous one ends. Pieces of zero length are left out. */
        using VehicleCurve = std::vector<CurvePiece>;

        /** \brief Total distance travelled [m]. */
        inline double curveLength(const VehicleCurve &curve)
        {
            double total = 0.0;
            for (const auto &piece : curve)
                total += piece.length;
            return total;
        }

        /** \brief The pose after travelling \e s [m] along the curve (clamped to its ends); a
            default Pose for an empty curve (which has no start: callers handle it). */
        Pose poseAlong(const VehicleCurve &curve, double s);

        /** \brief Cuts every piece of \e curve into steps spanning at most one cell along either
            axis, the terrain's unit of grade (maps::forEachTerrainPiece's rule): a straight piece
            into n = max(1, ceil(max(|ex|, |ey|))) equal steps (ex, ey its extent [cells]), so a
            straight curve is cut exactly as the 2D terrain objective cuts the same segment; an arc
            into n = max(1, ceil(length / min(dx, dy))) steps of equal length (a sub-arc is never
            wider along an axis than it is long). Calls visit(a, b, length, piece) with the step's
            end poses (metric), its length travelled [m] and its piece; a false return stops the
            walk, and the function then returns false. */
        template <class Visitor>
        bool forEachCurveStep(const VehicleCurve &curve, const MetricFrame &frame, Visitor &&visit)
        {
            const double side = std::min(frame.cell.dx, frame.cell.dy);
            for (const auto &piece : curve)
            {
                int n = 1;
                if (piece.turn == 0)
                {
                    const Pose e = piece.end();
                    const double ex = std::abs(e.x - piece.start.x) / frame.cell.dx;
                    const double ey = std::abs(e.y - piece.start.y) / frame.cell.dy;
                    n = std::max(1, static_cast<int>(std::ceil(std::max(ex, ey))));
                }
                else
                    n = std::max(1, static_cast<int>(std::ceil(piece.length / side)));
                const double step = piece.length / n;
                Pose a = piece.start;
                for (int i = 1; i <= n; ++i)
                {
                    const Pose b = piece.at(i == n ? piece.length : step * i);
                    if (!visit(a, b, step, piece))
                        return false;
                    a = b;
                }
            }
            return true;
        }
    }  // namespace state_spaces
}  // namespace terraplan

#endif
