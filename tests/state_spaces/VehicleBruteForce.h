// Brute-force footprint geometry for the vehicle collision tests, in plain C++ and independent of
// the library's code: Sutherland-Hodgman clipping for overlaps (positive area collides; touching
// does not), exact segment distances for clearance, and random maps of blocked rectangles.
#ifndef TERRAPLAN_TESTS_VEHICLE_BRUTE_FORCE_H
#define TERRAPLAN_TESTS_VEHICLE_BRUTE_FORCE_H

#include <terraplan/maps/RoadMap.h>
#include <terraplan/state_spaces/VehicleCurve.h>
#include <terraplan/state_spaces/VehicleModel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

namespace vbf
{
    using Point = std::array<double, 2>;
    using Poly = std::vector<Point>;
    using terraplan::state_spaces::Pose;

    /** The footprint's vertices at a metric pose. */
    inline Poly footprint(const terraplan::state_spaces::VehicleModel &v, const Pose &p)
    {
        Poly out;
        for (const auto &b : v.footprint)
        {
            const double c = std::cos(p.yaw), s = std::sin(p.yaw);
            out.push_back({p.x + b[0] * c - b[1] * s, p.y + b[0] * s + b[1] * c});
        }
        return out;
    }

    /** Area of the part of convex polygon \e p inside [x0, x1] x [y0, y1] (Sutherland-Hodgman). */
    inline double clippedArea(Poly p, double x0, double x1, double y0, double y1)
    {
        auto clip = [&](int axis, double bound, bool keepBelow)
        {
            Poly out;
            const std::size_t n = p.size();
            for (std::size_t i = 0; i < n; ++i)
            {
                const Point &a = p[i], &b = p[(i + 1) % n];
                const bool ina = keepBelow ? a[axis] <= bound : a[axis] >= bound;
                const bool inb = keepBelow ? b[axis] <= bound : b[axis] >= bound;
                if (ina)
                    out.push_back(a);
                if (ina != inb)
                {
                    const double t = (bound - a[axis]) / (b[axis] - a[axis]);
                    out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
                }
            }
            p = out;
        };
        clip(0, x0, false);
        if (!p.empty())
            clip(0, x1, true);
        if (!p.empty())
            clip(1, y0, false);
        if (!p.empty())
            clip(1, y1, true);
        double area = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i)
            area += p[i][0] * p[(i + 1) % p.size()][1] - p[(i + 1) % p.size()][0] * p[i][1];
        return 0.5 * std::abs(area);
    }

    /** Overlaps below this area [m^2] count as touching (clipping round-off). */
    constexpr double AREA_EPS = 1e-12;

    /** Whether some vertex is outside the map [0, W dx] x [-H dy, 0]. */
    inline bool leavesMap(const terraplan::maps::RoadMap &m, const Poly &poly)
    {
        const double w = m.width() * m.cell().dx, h = m.height() * m.cell().dy;
        for (const auto &v : poly)
            if (v[0] < 0.0 || v[0] > w || v[1] > 0.0 || v[1] < -h)
                return true;
        return false;
    }

    /** Blocked cells the polygon overlaps with positive area. */
    inline int overlappedCells(const terraplan::maps::RoadMap &m, const Poly &poly)
    {
        const double dx = m.cell().dx, dy = m.cell().dy;
        double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
        for (const auto &v : poly)
        {
            xmin = std::min(xmin, v[0]);
            xmax = std::max(xmax, v[0]);
            ymin = std::min(ymin, v[1]);
            ymax = std::max(ymax, v[1]);
        }
        int count = 0;
        for (int r = std::max(0, int(std::floor(-ymax / dy)) - 1);
             r <= std::min(m.height() - 1, int(std::floor(-ymin / dy)) + 1); ++r)
            for (int c = std::max(0, int(std::floor(xmin / dx)) - 1);
                 c <= std::min(m.width() - 1, int(std::floor(xmax / dx)) + 1); ++c)
                if (!m.isFree(c, r) && clippedArea(poly, c * dx, (c + 1) * dx, -(r + 1) * dy, -r * dy) > AREA_EPS)
                    ++count;
        return count;
    }

    /** The brute-force validity rule: leaves the map, or overlaps a blocked cell. */
    inline bool collides(const terraplan::maps::RoadMap &m, const terraplan::state_spaces::VehicleModel &v,
                         const Pose &p)
    {
        const Poly poly = footprint(v, p);
        return leavesMap(m, poly) || overlappedCells(m, poly) > 0;
    }

    inline double pointSegment(const Point &p, const Point &a, const Point &b)
    {
        const double ux = b[0] - a[0], uy = b[1] - a[1];
        const double t = std::clamp(((p[0] - a[0]) * ux + (p[1] - a[1]) * uy) / (ux * ux + uy * uy), 0.0, 1.0);
        return std::hypot(p[0] - a[0] - t * ux, p[1] - a[1] - t * uy);
    }

    /** Exact distance between two disjoint convex polygons: the smallest vertex-to-edge distance
        either way. */
    inline double polygonDistance(const Poly &p, const Poly &q)
    {
        double d = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 2; ++k)
        {
            const Poly &a = k == 0 ? p : q;
            const Poly &b = k == 0 ? q : p;
            for (const auto &v : a)
                for (std::size_t i = 0; i < b.size(); ++i)
                    d = std::min(d, pointSegment(v, b[i], b[(i + 1) % b.size()]));
        }
        return d;
    }

    /** Exact clearance of a collision-free footprint: to every blocked cell and the map edge. */
    inline double clearance(const terraplan::maps::RoadMap &m, const terraplan::state_spaces::VehicleModel &v,
                            const Pose &p)
    {
        const Poly poly = footprint(v, p);
        const double dx = m.cell().dx, dy = m.cell().dy;
        const double w = m.width() * dx, h = m.height() * dy;
        double d = std::numeric_limits<double>::infinity();
        for (const auto &q : poly)
            d = std::min({d, q[0], w - q[0], q[1] + h, -q[1]});
        for (int r = 0; r < m.height(); ++r)
            for (int c = 0; c < m.width(); ++c)
                if (!m.isFree(c, r))
                {
                    const Poly cell{{c * dx, -(r + 1) * dy},
                                    {(c + 1) * dx, -(r + 1) * dy},
                                    {(c + 1) * dx, -r * dy},
                                    {c * dx, -r * dy}};
                    d = std::min(d, polygonDistance(poly, cell));
                }
        return d;
    }

    /** A width x height map whose blocked cells are random rectangles (1 to \e maxSide cells a
        side) until \e fraction of the cells are blocked. */
    inline terraplan::maps::RoadMapPtr randomMap(int width, int height, double fraction, int maxSide,
                                                 terraplan::maps::CellSize cell, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::vector<float> w(static_cast<std::size_t>(width) * height, 1.0f);
        std::size_t blocked = 0;
        std::uniform_int_distribution<int> side(1, maxSide), cx(0, width - 1), cy(0, height - 1);
        while (blocked < fraction * w.size())
        {
            const int x0 = cx(rng), y0 = cy(rng), sw = side(rng), sh = side(rng);
            for (int y = y0; y < std::min(height, y0 + sh); ++y)
                for (int x = x0; x < std::min(width, x0 + sw); ++x)
                {
                    auto &v = w[static_cast<std::size_t>(y) * width + x];
                    if (v != terraplan::maps::BLOCKED)
                    {
                        v = terraplan::maps::BLOCKED;
                        ++blocked;
                    }
                }
        }
        return std::make_shared<const terraplan::maps::RoadMap>(width, height, std::move(w), cell, "random");
    }

    /** A convex pentagon that is no rectangle (a pointed bonnet), to exercise FCL's Convex. */
    inline terraplan::state_spaces::VehicleModel pentagonVehicle()
    {
        auto v = terraplan::state_spaces::carVehicle();
        v.name = "pentagon";
        v.footprint = {{-0.8, -0.7}, {2.2, -0.7}, {3.0, 0.0}, {2.2, 0.7}, {-0.8, 0.7}};
        v.length = 3.8;
        v.width = 1.4;
        return v;
    }

    /** A rectangle rotated and offset in the body frame, to exercise the Box's local transform. */
    inline terraplan::state_spaces::VehicleModel skewedBoxVehicle()
    {
        auto v = terraplan::state_spaces::carVehicle();
        v.name = "skewed";
        const double a = 0.3, c = std::cos(a), s = std::sin(a);
        const double pts[4][2] = {{-0.5, -0.6}, {2.5, -0.6}, {2.5, 0.9}, {-0.5, 0.9}};
        v.footprint.clear();
        for (const auto &p : pts)
            v.footprint.push_back({0.4 + p[0] * c - p[1] * s, -0.2 + p[0] * s + p[1] * c});
        return v;
    }
}  // namespace vbf

#endif
