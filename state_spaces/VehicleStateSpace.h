#ifndef TERRAPLAN_STATE_SPACES_VEHICLE_STATE_SPACE_H
#define TERRAPLAN_STATE_SPACES_VEHICLE_STATE_SPACE_H

#include <terraplan/maps/Types.h>
#include <terraplan/state_spaces/VehicleCurve.h>
#include <terraplan/state_spaces/VehicleModel.h>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <memory>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief What every vehicle state space of terraplan answers, whichever OMPL curve space
            it is: the vehicle, the raster's size and metric frame, and the curve between two
            states as pieces (which the motion validator sweeps and the objectives integrate).

            States are OMPL SE(2) states (ompl::base::SE2StateSpace::StateType): x, y in continuous
            pixel coordinates of the raster (x = column, y = row, as the 2D spaces), yaw = the
            heading [rad] as the map is seen: 0 = east (+x), counter-clockwise, pi/2 = north (-y).
            The curves are computed in metres (MetricFrame), so a turning radius is a circle on the
            ground even when the cells are not square. */
        class VehicleSpace
        {
        public:
            VehicleSpace(VehicleModel vehicle, int width, int height, maps::CellSize cell);
            virtual ~VehicleSpace() = default;

            /** \brief The vehicle the curves are made for. */
            const VehicleModel &vehicle() const { return vehicle_; }
            /** \brief Columns of the raster. */
            int width() const { return width_; }
            /** \brief Rows of the raster. */
            int height() const { return height_; }
            /** \brief Pixels to metres and back. */
            const MetricFrame &frame() const { return frame_; }

            /** \brief The shortest curve of this space (Dubins or Reeds-Shepp) from \e from to
                \e to, as pieces in the metric frame. */
            virtual VehicleCurve curve(const ompl::base::State *from, const ompl::base::State *to) const = 0;
            /** \brief Its length [m]. */
            virtual double curveLengthBetween(const ompl::base::State *from, const ompl::base::State *to) const = 0;

            /** \brief The metric pose of a state. */
            Pose metricPose(const ompl::base::State *state) const;
            /** \brief Set a state from pixel coordinates and a heading [rad] (normalised into
                [-pi, pi), as OMPL's SO2 space bounds it). */
            static void setPose(ompl::base::State *state, double x, double y, double yaw);
            /** \brief Set a state from a metric pose. */
            void setMetricPose(ompl::base::State *state, const Pose &pose) const;

            /** \brief getMaximumExtent() of both spaces [distance units]. */
            double maximumCurveExtent() const;

        protected:
            /** \brief Distance units of the OMPL space: metres / min(dx, dy), i.e. about pixels, so
                planner ranges derived from the bounds (pixels) keep their meaning. */
            double distanceUnit() const { return distanceUnit_; }

        private:
            VehicleModel vehicle_;
            int width_;
            int height_;
            MetricFrame frame_;
            double distanceUnit_;
        };

        /** \brief Forward-only vehicles: OMPL's Dubins space over the raster (bounds [0, width] x
            [0, height] pixels), curves in metres with the vehicle's turning radius. Distance is
            the Dubins length [m] / min(dx, dy). Dubins curves are directed: a planner that
            grows a tree from the goal must check its motions towards the goal (as RRTConnect
            does); plan and bench check every returned path. */
        class DubinsVehicleSpace : public ompl::base::DubinsStateSpace, public VehicleSpace
        {
        public:
            DubinsVehicleSpace(const VehicleModel &vehicle, int width, int height, maps::CellSize cell);

            double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;
            void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                             ompl::base::State *state) const override;
            void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t, bool &firstTime,
                             DubinsPath &path, ompl::base::State *state) const override;
            void registerProjections() override;
            /** \brief An upper bound of distance(): the map's diagonal plus 4 pi turning radii
                (every shortest curve is shorter), in distance units. */
            double getMaximumExtent() const override;
            void sanityChecks() const override;

            VehicleCurve curve(const ompl::base::State *from, const ompl::base::State *to) const override;
            double curveLengthBetween(const ompl::base::State *from, const ompl::base::State *to) const override;
        };

        /** \brief Vehicles that may reverse: OMPL's Reeds-Shepp space over the raster, as
            DubinsVehicleSpace. The curve from b to a is the curve from a to b driven backwards
            (computed from the lexicographically smaller state), so a motion checked in one
            direction by a bidirectional planner (RRTConnect, BKPIECE1, ...) is the motion the
            path drives; its cost still depends on the direction (reversing pieces swap). */
        class ReedsSheppVehicleSpace : public ompl::base::ReedsSheppStateSpace, public VehicleSpace
        {
        public:
            ReedsSheppVehicleSpace(const VehicleModel &vehicle, int width, int height, maps::CellSize cell);

            double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;
            void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                             ompl::base::State *state) const override;
            void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t, bool &firstTime,
                             ReedsSheppPath &path, ompl::base::State *state) const override;
            void registerProjections() override;
            /** \brief An upper bound of distance(): the map's diagonal plus 4 pi turning radii
                (every shortest curve is shorter), in distance units. */
            double getMaximumExtent() const override;
            void sanityChecks() const override;

            VehicleCurve curve(const ompl::base::State *from, const ompl::base::State *to) const override;
            double curveLengthBetween(const ompl::base::State *from, const ompl::base::State *to) const override;
        };

        /** \brief The vehicle's space over a width x height raster of \e cell: Reeds-Shepp when it
            may reverse, else Dubins. The vehicle must not be the point (vehicleProblem() empty). */
        ompl::base::StateSpacePtr makeVehicleStateSpace(const VehicleModel &vehicle, int width, int height,
                                                        maps::CellSize cell);

        /** \brief The VehicleSpace side of \e space, or nullptr when it is not a vehicle space. */
        const VehicleSpace *vehicleSpaceOf(const ompl::base::StateSpace *space);
    }  // namespace state_spaces
}  // namespace terraplan

#endif
