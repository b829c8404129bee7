#include <terraplan/objectives/VehicleCurveCost.h>

#include <terraplan/objectives/RoadCost.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace tss = terraplan::state_spaces;

namespace
{
    constexpr double INF = std::numeric_limits<double>::infinity();
    constexpr double TWO_PI = 2.0 * M_PI;

    /** Weight of the cell holding pixel point (x, y), +infinity outside the map or blocked. */
    double weightAtPoint(const terraplan::maps::RoadMap &roads, double x, double y)
    {
        const double fx = std::floor(x);
        const double fy = std::floor(y);
        if (!(fx >= 0.0 && fy >= 0.0 && fx < roads.width() && fy < roads.height()))
            return INF;
        return double(roads.weight(static_cast<int>(fx), static_cast<int>(fy)));
    }

    /** An arc as its circle: centre (cx, cy) [m], radius [m], the polar angle theta0 [rad] of its
        start on the circle, and sigma = +1 when the polar angle grows along the motion, else -1.
        The point u radians along the arc is centre + radius (cos, sin)(theta0 + sigma u). */
    struct Circle
    {
        double cx, cy, radius, theta0, sigma;
    };

    Circle circleOf(const tss::CurvePiece &piece)
    {
        // CurvePiece::at: X = X0 + r (sin(yaw) - sin(yaw0)), Y = Y0 + r (cos(yaw0) - cos(yaw)),
        // r = turn x radius: the centre is (X0 - r sin yaw0, Y0 + r cos yaw0) and the point is
        // centre + r (sin yaw, -cos yaw) = centre + radius (cos, sin)(yaw - turn pi / 2).
        const double r = piece.turn * piece.radius;
        const double yaw0 = piece.start.yaw;
        return {piece.start.x - r * std::sin(yaw0), piece.start.y + r * std::cos(yaw0), piece.radius,
                yaw0 - piece.turn * M_PI_2, double(piece.reverse ? -piece.turn : piece.turn)};
    }

    /** Adds to \e out every u in (0, span) where the arc's polar angle equals \e angle (mod 2 pi). */
    void addCrossings(const Circle &c, double angle, double span, std::vector<double> &out)
    {
        double u = std::fmod(c.sigma * (angle - c.theta0), TWO_PI);
        if (u < 0.0)
            u += TWO_PI;
        for (; u < span; u += TWO_PI)
            if (u > 0.0)
                out.push_back(u);
    }

    /** Exact road cost of an arc piece [weight x m] (see pieceRoadCost). */
    double arcRoadCost(const terraplan::maps::RoadMap &roads, const tss::MetricFrame &frame,
                       const tss::CurvePiece &piece)
    {
        const Circle c = circleOf(piece);
        const double span = piece.length / c.radius;  // [rad]
        const double dx = frame.cell.dx;
        const double dy = frame.cell.dy;

        // The arc's bounding box [m]: its ends and the circle's extreme points it passes.
        const tss::Pose end = piece.end();
        double xMin = std::min(piece.start.x, end.x), xMax = std::max(piece.start.x, end.x);
        double yMin = std::min(piece.start.y, end.y), yMax = std::max(piece.start.y, end.y);
        thread_local std::vector<double> cuts;  // crossing angles along the arc [rad], reused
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

        double sum = 0.0;  // sum of w x angle [weight x rad]
        double u0 = 0.0;
        for (const double u1 : cuts)
        {
            if (u1 - u0 < terraplan::objectives::ARC_SLIVER)
                continue;  // a corner pass or a repeated crossing: merged into the next sub-arc
            const double mid = c.theta0 + c.sigma * 0.5 * (u0 + u1);
            const double x = (c.cx + c.radius * std::cos(mid)) / dx;
            const double y = -(c.cy + c.radius * std::sin(mid)) / dy;
            const double w = weightAtPoint(roads, x, y);
            if (w == INF)
                return INF;
            sum += w * (u1 - u0);
            u0 = u1;
        }
        // A last sliver (the arc ending a few ulps past a line) is left out as the others.
        return sum * c.radius;
    }
}  // namespace

double terraplan::objectives::pieceRoadCost(const maps::RoadMap &roads, const tss::MetricFrame &frame,
                                            const tss::CurvePiece &piece)
{
    if (!(piece.length > 0.0))
        return piece.length == 0.0 ? 0.0 : INF;
    if (piece.turn == 0)
    {
        const tss::Pose end = piece.end();
        return exactSegmentCost(roads, frame.pixelX(piece.start), frame.pixelY(piece.start), frame.pixelX(end),
                                frame.pixelY(end));
    }
    return arcRoadCost(roads, frame, piece);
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
