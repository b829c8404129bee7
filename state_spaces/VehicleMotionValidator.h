#ifndef TERRAPLAN_STATE_SPACES_VEHICLE_MOTION_VALIDATOR_H
#define TERRAPLAN_STATE_SPACES_VEHICLE_MOTION_VALIDATOR_H

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/state_spaces/VehicleCollision.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/MotionValidator.h>

#include <memory>
#include <utility>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief The exact motion check of a vehicle: the motion is the space's curve
            (VehicleSpace::curve: straights and arcs, each a screw motion about a vertical axis),
            swept against the map's BlockedGeometry by conservative advancement; with a DEM, also
            the vehicle's grade and roll limits.

            Straight pieces of a footprint that is a box with a side along the body's x axis
            (the car) are decided exactly in one FCL query: the region they sweep is the box
            stretched by the piece's length (VehicleCollision::straightCollides). Arcs, and
            straights of other footprints, are swept as below.

            Why not FCL's continuous collision: FCL 0.7's continuousCollide supports the Box-Box
            pair with CCDM_SCREW (a screw between two poses is exactly our straight or arc piece),
            but on the car crossing a 0.5 m wall on a 20 m straight its conservative advancement
            reports no collision at all, and its naive solver a time of contact of 0.017 instead
            of 0.325 (bench/fcl_ccd_probe prints these cases); it is not used.

            The sweep's bound: along a piece of yaw rate k [rad/m] (0 on a straight), a body point
            at distance r <= R from the reference point (R = VehicleModel::bodyRadius()) moves at
            most (1 + |k| r) <= (1 + |k| R) metres per metre the reference point travels. At a pose
            with clearance d (FCL distance to the nearest blocked box or the map edge), the next
            d / (1 + |k| R) metres of the piece are therefore collision free, and the sweep
            advances by that much, by at least FLOOR [m]. A collision is declared only where the
            footprint collides at a checked pose, so the only motions it can accept wrongly graze
            a blocked cell for less than FLOOR of travel (with less than about FLOOR (1 + |k| R)
            of penetration). No resolution is left to tune. Before sweeping, the plain checkMotion
            tests the footprint every half vehicle width along the curve (exact collision tests,
            about 2 us each), which rejects most invalid motions sooner: a pose found colliding
            there is one the sweep would reach too (unless it grazes for less than FLOOR).

            Terrain (when a DEM is given): the curve is cut by forEachCurveStep (steps at most one
            cell along either axis); a step is invalid when its grade |z(b) - z(a)| / length
            exceeds the vehicle's maxGrade, or when the roll at either end exceeds maxRoll. z is
            the DEM's bilinear elevation at the reference point (ElevationMap::at); the roll at a
            pose is |z(p + h n) - z(p - h n)| / (2 h) with n the body's left axis and h = half the
            smaller cell side: the bilinear DEM's slope across the heading, exact on planes. A NaN
            elevation makes the step invalid. Safe to call from several threads. */
        class VehicleMotionValidator : public ompl::base::MotionValidator
        {
        public:
            /** \brief The smallest advance of the sweep [m]. */
            static constexpr double FLOOR = 1e-4;
            /** \brief How close [m] the lastValid pose is put to a contact (bisection). */
            static constexpr double REFINE = 1e-6;

            /** \brief Validator for \e si's vehicle space against \e geometry (shared with the
                validity checker); \e dem (may be null) on the map's grid for the terrain
                limits. */
            VehicleMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                   std::shared_ptr<const BlockedGeometry> geometry,
                                   maps::ElevationMapPtr dem = nullptr);

            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
            /** \brief As the other overload; on failure \e lastValid gets the last pose along the
                curve known valid (within REFINE of the contact, or the start of the first step
                over a terrain limit) and its fraction of the curve's length. */
            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                             std::pair<ompl::base::State *, double> &lastValid) const override;

            /** \brief A negative number when the whole of \e curve is valid, else the arc length
                [m] of the last pose known valid before the first invalid one (the last swept pose
                before the collision, or the start of the first step over a terrain limit). With
                \e refine, the last valid pose before a collision is refined by bisection to within
                REFINE of the contact (the lastValid overload of checkMotion); without it, it is the
                last swept pose. */
            double lastValidLength(const VehicleCurve &curve, bool refine = true) const;

            /** \brief The footprint against the map. */
            const VehicleCollision &collision() const { return collision_; }

        private:
            /** \brief As lastValidLength, for the collision sweep only. */
            double sweep(const VehicleCurve &curve, bool refine) const;
            /** \brief Whether the footprint collides at one of the poses every sampleStep_ along
                the curve (from its end backwards): a quick rejection before the sweep. */
            bool collidesOnSamples(const VehicleCurve &curve) const;
            /** \brief As lastValidLength, for the terrain limits only. */
            double terrain(const VehicleCurve &curve) const;

            const VehicleSpace *space_;
            VehicleCollision collision_;
            maps::ElevationMapPtr dem_;
            double sampleStep_{1.0};  ///< quick rejection step [m]: half the vehicle's width
        };
    }  // namespace state_spaces
}  // namespace terraplan

#endif
