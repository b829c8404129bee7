#include <terraplan/state_spaces/VehicleCollision.h>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace
{
    /** \brief Below this FCL distance [m] a pose is also put to the exact collision test. */
    constexpr double CONTACT_CHECK = 1e-5;

    using terraplan::state_spaces::BodyPoint;
    using terraplan::state_spaces::Pose;

    /** \brief A blocked rectangle of cells: columns [c0, c1), rows [r0, r1). */
    struct CellRect
    {
        int c0, c1, r0, r1;
    };

    /** \brief The blocked cells of \e roads merged into rectangles: each row's blocked runs, a
        run extended downwards while the next row has exactly the same run. */
    std::vector<CellRect> mergeBlocked(const terraplan::maps::RoadMap &roads)
    {
        std::vector<CellRect> done;
        std::vector<CellRect> open;  // rectangles whose last row is the previous row, by c0
        std::vector<CellRect> next;
        for (int r = 0; r < roads.height(); ++r)
        {
            next.clear();
            std::size_t k = 0;  // the first open rectangle not yet passed
            int c = 0;
            while (c < roads.width())
            {
                if (roads.isFree(c, r))
                {
                    ++c;
                    continue;
                }
                const int c0 = c;
                while (c < roads.width() && !roads.isFree(c, r))
                    ++c;
                while (k < open.size() && open[k].c0 < c0)
                    done.push_back(open[k++]);
                if (k < open.size() && open[k].c0 == c0 && open[k].c1 == c)
                {
                    CellRect grown = open[k++];
                    grown.r1 = r + 1;
                    next.push_back(grown);
                }
                else
                    next.push_back({c0, c, r, r + 1});
            }
            while (k < open.size())
                done.push_back(open[k++]);
            std::swap(open, next);
        }
        done.insert(done.end(), open.begin(), open.end());
        return done;
    }

    /** \brief The FCL transform of a planar pose (rotation about z by \e yaw). */
    fcl::Transform3d planar(double x, double y, double yaw)
    {
        fcl::Transform3d t = fcl::Transform3d::Identity();
        t.translation() = fcl::Vector3d(x, y, 0.0);
        t.linear() = fcl::AngleAxisd(yaw, fcl::Vector3d::UnitZ()).toRotationMatrix();
        return t;
    }

    /** \brief Whether the convex CCW polygon \e p is a rectangle; if so its side along its first
        edge (\e a), the other side (\e b), centre and the first edge's angle. */
    bool asRectangle(const std::vector<BodyPoint> &p, double &a, double &b, BodyPoint &centre, double &angle)
    {
        if (p.size() != 4)
            return false;
        double ex[4], ey[4];
        for (int i = 0; i < 4; ++i)
        {
            ex[i] = p[(i + 1) % 4][0] - p[i][0];
            ey[i] = p[(i + 1) % 4][1] - p[i][1];
        }
        a = std::hypot(ex[0], ey[0]);
        b = std::hypot(ex[1], ey[1]);
        const double tol = 1e-12 * std::max(a, b) * std::max(a, b);
        const bool rect = std::abs(ex[0] * ex[1] + ey[0] * ey[1]) <= tol && std::abs(ex[0] + ex[2]) <= 1e-12 * a &&
                          std::abs(ey[0] + ey[2]) <= 1e-12 * a && std::abs(ex[1] + ex[3]) <= 1e-12 * b &&
                          std::abs(ey[1] + ey[3]) <= 1e-12 * b;
        if (!rect)
            return false;
        centre = {(p[0][0] + p[1][0] + p[2][0] + p[3][0]) / 4.0, (p[0][1] + p[1][1] + p[2][1] + p[3][1]) / 4.0};
        angle = std::atan2(ey[0], ex[0]);
        return true;
    }

    /** \brief Per-query collision data: FCL's request and result live on the caller's stack. */
    struct CollideData
    {
        CollideData() { request.gjk_solver_type = fcl::GST_INDEP; }
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        bool hit{false};
    };

    bool collideCallback(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data)
    {
        auto *d = static_cast<CollideData *>(data);
        fcl::collide(o1, o2, d->request, d->result);
        if (d->result.isCollision())
            d->hit = true;
        return d->hit;
    }

    /** \brief Per-query distance data. */
    struct DistanceData
    {
        DistanceData() { request.gjk_solver_type = fcl::GST_INDEP; }
        fcl::DistanceRequestd request;
        double best{std::numeric_limits<double>::infinity()};
    };

    bool distanceCallback(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data, double &dist)
    {
        auto *d = static_cast<DistanceData *>(data);
        fcl::DistanceResultd result;
        const double here = fcl::distance(o1, o2, d->request, result);
        d->best = std::min(d->best, here);
        dist = d->best;
        return d->best <= 0.0;
    }

    /** \brief Penetration depth of convex CCW polygon \e p into the rectangle [x0, x1] x [y0, y1]
        (separating axis theorem: the smallest overlap over the axes and the polygon's edge
        normals); <= 0 when they are apart or only touch. */
    double penetrationIntoRect(const std::vector<BodyPoint> &p, double x0, double x1, double y0, double y1)
    {
        double depth = std::numeric_limits<double>::infinity();
        double pmin = p[0][0], pmax = p[0][0], qmin = p[0][1], qmax = p[0][1];
        for (const auto &v : p)
        {
            pmin = std::min(pmin, v[0]);
            pmax = std::max(pmax, v[0]);
            qmin = std::min(qmin, v[1]);
            qmax = std::max(qmax, v[1]);
        }
        depth = std::min({depth, pmax - x0, x1 - pmin, qmax - y0, y1 - qmin});
        if (depth <= 0.0)
            return depth;
        const std::size_t n = p.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto &a = p[i];
            const auto &b = p[(i + 1) % n];
            double nx = b[1] - a[1], ny = a[0] - b[0];  // outward normal of a CCW polygon
            const double len = std::hypot(nx, ny);
            nx /= len;
            ny /= len;
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const auto &v : p)
            {
                const double t = v[0] * nx + v[1] * ny;
                lo = std::min(lo, t);
                hi = std::max(hi, t);
            }
            const double c[4] = {x0 * nx + y0 * ny, x1 * nx + y0 * ny, x0 * nx + y1 * ny, x1 * nx + y1 * ny};
            const double rlo = std::min({c[0], c[1], c[2], c[3]});
            const double rhi = std::max({c[0], c[1], c[2], c[3]});
            depth = std::min({depth, hi - rlo, rhi - lo});
            if (depth <= 0.0)
                return depth;
        }
        return depth;
    }
}  // namespace

struct terraplan::state_spaces::BlockedGeometry::Impl
{
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
    fcl::DynamicAABBTreeCollisionManagerd manager;
};

terraplan::state_spaces::BlockedGeometry::BlockedGeometry(maps::RoadMapPtr roads)
    : roads_(std::move(roads)), frame_{roads_->cell()}, impl_(std::make_unique<Impl>())
{
    const auto start = std::chrono::steady_clock::now();
    const auto rects = mergeBlocked(*roads_);
    const double dx = frame_.cell.dx, dy = frame_.cell.dy;
    impl_->objects.reserve(rects.size());
    std::vector<fcl::CollisionObjectd *> raw;
    raw.reserve(rects.size());
    for (const auto &r : rects)
    {
        const double w = (r.c1 - r.c0) * dx - 2.0 * SHRINK;
        const double h = (r.r1 - r.r0) * dy - 2.0 * SHRINK;
        auto box = std::make_shared<fcl::Boxd>(w, h, 1.0);
        const double cx = 0.5 * (r.c0 + r.c1) * dx;
        const double cy = -0.5 * (r.r0 + r.r1) * dy;
        impl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(box, planar(cx, cy, 0.0)));
        raw.push_back(impl_->objects.back().get());
    }
    impl_->manager.registerObjects(raw);
    impl_->manager.setup();
    buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

terraplan::state_spaces::BlockedGeometry::~BlockedGeometry() = default;

std::size_t terraplan::state_spaces::BlockedGeometry::boxCount() const
{
    return impl_->objects.size();
}

std::vector<terraplan::state_spaces::BodyPoint> terraplan::state_spaces::footprintAt(const VehicleModel &vehicle,
                                                                                     const Pose &pose)
{
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    std::vector<BodyPoint> out;
    out.reserve(vehicle.footprint.size());
    for (const auto &v : vehicle.footprint)
        out.push_back({pose.x + c * v[0] - s * v[1], pose.y + s * v[0] + c * v[1]});
    return out;
}

/** \brief The footprint as FCL geometry and its placement in the body frame. Queries copy the
    prototype onto their own stack (FCL's CollisionObject constructor writes its geometry's local
    AABB, so one shared geometry would be written from several threads), referenced by a
    non-owning shared_ptr (the aliasing constructor: no allocation). */
struct terraplan::state_spaces::VehicleCollision::Shape
{
    std::optional<fcl::Boxd> box;
    std::optional<fcl::Convexd> convex;
    fcl::Transform3d local;  ///< body frame -> shape frame
    /** \brief For a box with a side along the body's x axis: that side [m], the other, and the
        box centre in the body frame (the straight sweep); along = 0 otherwise. */
    double along{0.0}, across{0.0};
    BodyPoint centre{};

    /** \brief f(object) with an FCL object of the footprint at \e pose. */
    template <class F>
    auto with(const Pose &pose, F &&f) const
    {
        const fcl::Transform3d tf = planar(pose.x, pose.y, pose.yaw) * local;
        if (box)
        {
            fcl::Boxd g(*box);
            fcl::CollisionObjectd o(std::shared_ptr<fcl::CollisionGeometryd>(std::shared_ptr<void>(), &g), tf);
            return f(o);
        }
        fcl::Convexd g(*convex);
        fcl::CollisionObjectd o(std::shared_ptr<fcl::CollisionGeometryd>(std::shared_ptr<void>(), &g), tf);
        return f(o);
    }
};

terraplan::state_spaces::VehicleCollision::VehicleCollision(std::shared_ptr<const BlockedGeometry> geometry,
                                                            const VehicleModel &vehicle)
    : geometry_(std::move(geometry)), vehicle_(vehicle), shape_(std::make_unique<Shape>())
{
    const std::string problem = vehicleProblem(vehicle_);
    if (!problem.empty() || vehicle_.footprint.size() < 3)
        throw ompl::Exception("VehicleCollision", "vehicle '" + vehicle_.name + "' has no usable footprint" +
                                                      (problem.empty() ? std::string() : ": " + problem));
    double a = 0.0, b = 0.0, angle = 0.0;
    BodyPoint centre{};
    if (asRectangle(vehicle_.footprint, a, b, centre, angle))
    {
        shape_->box.emplace(a, b, 1.0);
        shape_->local = planar(centre[0], centre[1], angle);
        const double s = std::abs(std::sin(angle)), c = std::abs(std::cos(angle));
        if (s <= 1e-12 || c <= 1e-12)
        {
            shape_->along = s <= 1e-12 ? a : b;
            shape_->across = s <= 1e-12 ? b : a;
            shape_->centre = centre;
        }
    }
    else
    {
        // A prism of the polygon between z = -0.5 and 0.5: top, bottom, then one quad per edge.
        const int n = static_cast<int>(vehicle_.footprint.size());
        auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
        for (const double z : {0.5, -0.5})
            for (const auto &v : vehicle_.footprint)
                vertices->emplace_back(v[0], v[1], z);
        auto faces = std::make_shared<std::vector<int>>();
        faces->push_back(n);
        for (int i = 0; i < n; ++i)
            faces->push_back(i);
        faces->push_back(n);
        for (int i = n - 1; i >= 0; --i)
            faces->push_back(n + i);
        for (int i = 0; i < n; ++i)
        {
            const int j = (i + 1) % n;
            faces->insert(faces->end(), {4, n + i, n + j, j, i});
        }
        shape_->convex.emplace(vertices, n + 2, faces);
        shape_->local = fcl::Transform3d::Identity();
    }
}

terraplan::state_spaces::VehicleCollision::~VehicleCollision() = default;

bool terraplan::state_spaces::VehicleCollision::isBox() const
{
    return shape_->box.has_value();
}

double terraplan::state_spaces::VehicleCollision::edgeMargin(const Pose &pose) const
{
    const double w = geometry_->roads()->width() * geometry_->frame().cell.dx;
    const double h = geometry_->roads()->height() * geometry_->frame().cell.dy;
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    double margin = std::numeric_limits<double>::infinity();
    for (const auto &v : vehicle_.footprint)
    {
        const double x = pose.x + c * v[0] - s * v[1];
        const double y = pose.y + s * v[0] + c * v[1];
        margin = std::min({margin, x, w - x, y + h, -y});
    }
    // std::min drops NaN: a pose of NaN (or infinite) coordinates is off the map.
    return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw)
               ? margin
               : -std::numeric_limits<double>::infinity();
}

bool terraplan::state_spaces::VehicleCollision::collides(const Pose &pose) const
{
    if (!(edgeMargin(pose) >= 0.0))  // also a NaN pose
        return true;
    return shape_->with(pose,
                        [&](fcl::CollisionObjectd &object)
                        {
                            CollideData data;
                            geometry_->impl().manager.collide(&object, &data, collideCallback);
                            return data.hit;
                        });
}

std::optional<bool> terraplan::state_spaces::VehicleCollision::straightCollides(const CurvePiece &piece) const
{
    if (piece.turn != 0 || shape_->along <= 0.0)
        return std::nullopt;
    // The region a box swept along its own axis covers is a box: the footprint stretched by the
    // piece's length. Convex, so it lies inside the map iff both end footprints do.
    if (!(edgeMargin(piece.start) >= 0.0) || !(edgeMargin(piece.end()) >= 0.0))
        return true;
    const double shift = (piece.reverse ? -0.5 : 0.5) * piece.length;
    const auto &p = piece.start;
    const fcl::Transform3d tf = planar(p.x, p.y, p.yaw) * planar(shape_->centre[0] + shift, shape_->centre[1], 0.0);
    fcl::Boxd swept(shape_->along + piece.length, shape_->across, 1.0);
    fcl::CollisionObjectd object(std::shared_ptr<fcl::CollisionGeometryd>(std::shared_ptr<void>(), &swept), tf);
    CollideData data;
    geometry_->impl().manager.collide(&object, &data, collideCallback);
    return data.hit;
}

double terraplan::state_spaces::VehicleCollision::clearance(const Pose &pose) const
{
    const double margin = edgeMargin(pose);
    if (!(margin >= 0.0))
        return 0.0;
    DistanceData data;
    shape_->with(pose,
                 [&](fcl::CollisionObjectd &object)
                 {
                     geometry_->impl().manager.distance(&object, &data, distanceCallback);
                     return 0;
                 });
    // FCL's GJK distance is accurate to about 1e-6 m: near contact, the exact box test decides.
    if (data.best <= CONTACT_CHECK && collides(pose))
        return 0.0;
    return std::min(margin, std::max(0.0, data.best - BlockedGeometry::SHRINK));
}

terraplan::state_spaces::CollisionReport terraplan::state_spaces::VehicleCollision::report(const Pose &pose) const
{
    CollisionReport out;
    const double margin = edgeMargin(pose);
    out.leavesMap = !(margin >= 0.0);
    out.outside = std::max(0.0, -margin);
    if (std::isinf(margin))  // not a pose
        return out;
    const auto poly = footprintAt(vehicle_, pose);
    const auto &roads = *geometry_->roads();
    const double dx = geometry_->frame().cell.dx, dy = geometry_->frame().cell.dy;
    double xmin = poly[0][0], xmax = xmin, ymin = poly[0][1], ymax = ymin;
    for (const auto &v : poly)
    {
        xmin = std::min(xmin, v[0]);
        xmax = std::max(xmax, v[0]);
        ymin = std::min(ymin, v[1]);
        ymax = std::max(ymax, v[1]);
    }
    // Columns c with [c dx, (c+1) dx] meeting [xmin, xmax]; rows r with [-(r+1) dy, -r dy] meeting
    // [ymin, ymax]; clamped to the map.
    const int c0 = std::max(0, static_cast<int>(std::floor(xmin / dx)));
    const int c1 = std::min(roads.width() - 1, static_cast<int>(std::floor(xmax / dx)));
    const int r0 = std::max(0, static_cast<int>(std::floor(-ymax / dy)));
    const int r1 = std::min(roads.height() - 1, static_cast<int>(std::floor(-ymin / dy)));
    for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c)
        {
            if (roads.isFree(c, r))
                continue;
            const double depth = penetrationIntoRect(poly, c * dx, (c + 1) * dx, -(r + 1) * dy, -r * dy);
            if (depth > 0.0)
            {
                ++out.blockedCells;
                out.penetration = std::max(out.penetration, depth);
            }
        }
    return out;
}

std::string terraplan::state_spaces::collisionText(const CollisionReport &report)
{
    auto metres = [](double m)
    {
        if (m < 0.005)
            return std::string("less than 0.01 m");
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2f m", m);
        return std::string(buf);
    };
    std::string out;
    if (report.leavesMap)
        out = "leaves the map by " + metres(report.outside);
    if (report.blockedCells > 0)
    {
        if (!out.empty())
            out += " and ";
        out += "overlaps " + std::to_string(report.blockedCells) +
               (report.blockedCells == 1 ? " blocked cell" : " blocked cells") +
               (report.penetration < 0.005 ? std::string(" (by less than 0.01 m)")
                                           : " (by up to " + metres(report.penetration) + ")");
    }
    return out.empty() ? "collides with nothing" : out;
}
