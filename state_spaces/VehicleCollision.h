#ifndef TERRAPLAN_STATE_SPACES_VEHICLE_COLLISION_H
#define TERRAPLAN_STATE_SPACES_VEHICLE_COLLISION_H

#include <terraplan/maps/RoadMap.h>
#include <terraplan/state_spaces/VehicleCurve.h>
#include <terraplan/state_spaces/VehicleModel.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief A road map's blocked cells as FCL geometry, built once per map and shared (read
            only, safe to query from several threads) by the vehicle validity checker and motion
            validator.

            Blocked cells are merged into axis-aligned boxes: each row's runs of blocked cells, a
            run extended downwards while the next row has exactly the same run. In the metric frame
            of MetricFrame a cell (c, r) is [c dx, (c+1) dx] x [-(r+1) dy, -r dy]; each box is an
            FCL box 1 m thick centred on z = 0, under FCL's dynamic AABB tree broadphase.

            Touching rule: a footprint collides with a blocked cell iff their overlap has a
            positive area; touching an edge or a corner does not collide. FCL's box-box test
            counts touching as contact, so every box is shrunk by SHRINK [m] on each side; an
            overlap thinner than SHRINK is therefore missed (far below any map's precision). The
            map's outside is blocked too, but is not FCL geometry: the footprint is convex and the
            map a rectangle, so the footprint is inside iff all its vertices are (touching the map
            edge is inside), and its distance to the edge is the smallest vertex-to-edge
            distance. */
        class BlockedGeometry
        {
        public:
            /** \brief How much each box is shrunk on each side [m] (the touching rule). */
            static constexpr double SHRINK = 1e-7;

            /** \brief The geometry of \e roads' blocked cells. */
            explicit BlockedGeometry(maps::RoadMapPtr roads);
            ~BlockedGeometry();
            BlockedGeometry(const BlockedGeometry &) = delete;
            BlockedGeometry &operator=(const BlockedGeometry &) = delete;

            /** \brief The map. */
            const maps::RoadMapPtr &roads() const { return roads_; }
            /** \brief Pixels to metres. */
            const MetricFrame &frame() const { return frame_; }
            /** \brief Number of FCL boxes (merged blocked cells). */
            std::size_t boxCount() const;
            /** \brief Wall-clock time the construction took [s] (reports, benchmarks). */
            double buildSeconds() const { return buildSeconds_; }

            /** \brief FCL's side (private; defined in the source). */
            struct Impl;
            /** \brief FCL's side, for the footprint queries of VehicleCollision. */
            const Impl &impl() const { return *impl_; }

        private:
            maps::RoadMapPtr roads_;
            MetricFrame frame_;
            std::unique_ptr<Impl> impl_;
            double buildSeconds_{0.0};
        };

        /** \brief What a footprint at one pose hits, for error messages ("the car's footprint at
            the start overlaps 3 blocked cells (by up to 0.42 m)"). Computed by exact plane
            geometry (separating axis theorem on the footprint polygon and each cell), not by
            FCL. */
        struct CollisionReport
        {
            bool leavesMap{false};  ///< some part of the footprint is outside the map
            double outside{0.0};    ///< how far the footprint reaches outside the map [m]
            int blockedCells{0};    ///< blocked cells the footprint overlaps with positive area
            /** \brief The largest penetration depth into one blocked cell [m]: the shortest
                translation that separates the footprint from that cell (exact for convex polygons:
                the smallest overlap over the edge normals of both). */
            double penetration{0.0};

            /** \brief Whether the pose is invalid. */
            bool collides() const { return leavesMap || blockedCells > 0; }
        };

        /** \brief The report as the end of an error sentence, e.g. "overlaps 3 blocked cells (by
            up to 0.42 m)", "leaves the map by 1.20 m", "leaves the map by 0.30 m and overlaps 1
            blocked cell (by less than 0.01 m)"; "collides with nothing" when it does not. Lengths
            to the centimetre. */
        std::string collisionText(const CollisionReport &report);

        /** \brief A vehicle's footprint against a map's BlockedGeometry: an FCL Box when the
            footprint is a rectangle (any rectangle, placed by a transform in the body frame), an
            FCL Convex prism otherwise. Every query builds its own FCL objects on the stack, so the
            queries are safe from several threads. Every query uses FCL's own GJK (GST_INDEP), not
            libccd: with libccd, a Convex footprint was reported colliding with a box 7 cm away (2
            of the brute-force test's 10,000 poses), a grid-aligned car's distance was wrong by
            more than 1e-6 m (1 of 4,000 degenerate poses), and libfcl's libccd code asserts (it
            aborts the process) on bad input; box-box collision is FCL's exact box-box test. */
        class VehicleCollision
        {
        public:
            /** \brief \e vehicle (not the point) against \e geometry. */
            VehicleCollision(std::shared_ptr<const BlockedGeometry> geometry, const VehicleModel &vehicle);
            ~VehicleCollision();

            /** \brief Whether the footprint at \e pose (metric frame) leaves the map or overlaps a
                blocked cell with positive area. */
            bool collides(const Pose &pose) const;
            /** \brief The distance [m] from the footprint at \e pose to the nearest blocked cell
                or the map's edge (FCL's distance to the boxes, corrected by SHRINK to within
                0.5 SHRINK); 0 when it collides. */
            double clearance(const Pose &pose) const;
            /** \brief What the footprint at \e pose hits (exact geometry). */
            CollisionReport report(const Pose &pose) const;

            /** \brief Exactly whether the footprint collides anywhere along the straight piece
                \e piece, in one FCL query: when the footprint is a box with a side along the body's
                x axis, the region it sweeps is that box stretched by the piece's length. Nothing
                for arcs and other footprints. */
            std::optional<bool> straightCollides(const CurvePiece &piece) const;
            /** \brief Whether the footprint is an FCL Box (a rectangle), else a Convex. */
            bool isBox() const;
            /** \brief The geometry checked against. */
            const std::shared_ptr<const BlockedGeometry> &geometry() const { return geometry_; }
            /** \brief The vehicle. */
            const VehicleModel &vehicle() const { return vehicle_; }

        private:
            struct Shape;
            /** \brief The smallest distance [m] of a footprint vertex to the map's edge, negative
                when a vertex is outside (its depth outside). */
            double edgeMargin(const Pose &pose) const;

            std::shared_ptr<const BlockedGeometry> geometry_;
            VehicleModel vehicle_;
            std::unique_ptr<Shape> shape_;
        };

        /** \brief The footprint's vertices at \e pose in the metric frame (counter-clockwise). */
        std::vector<BodyPoint> footprintAt(const VehicleModel &vehicle, const Pose &pose);
    }  // namespace state_spaces
}  // namespace terraplan

#endif
