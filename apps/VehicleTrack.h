#ifndef TERRAPLAN_APPS_VEHICLE_TRACK_H
#define TERRAPLAN_APPS_VEHICLE_TRACK_H

#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/geometric/PathGeometric.h>

#include <array>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief One state of a vehicle path as plan writes it: pixel position, heading [deg]
            (0 = east, counter-clockwise as the map is seen, in (-180, 180]) and the direction of
            the motion that leaves it (the last state: of the motion that arrives). */
        struct VehiclePathState
        {
            double x{0.0}, y{0.0};     ///< continuous pixel coordinates
            double headingDegrees{0};  ///< [deg]
            bool reverse{false};       ///< the motion leaving the state begins backwards
        };

        /** \brief A sample of the driven curve: pixel position, heading [rad] and whether the
            vehicle is reversing there. */
        struct TrackSample
        {
            std::array<double, 2> point{};  ///< continuous pixel coordinates
            double yaw{0.0};                ///< [rad]
            bool reverse{false};            ///< on a reversing piece (of the step that ends here)
        };

        /** \brief The states of \e path (SE(2) states of \e space) with their headings and
            directions (VehiclePathState). A motion between two states may change direction at
            a cusp inside it (Reeds-Shepp): the state says how the motion begins; the driven
            curve (vehicleTrack) has every piece. */
        std::vector<VehiclePathState> vehiclePathStates(const state_spaces::VehicleSpace &space,
                                                        const ompl::geometric::PathGeometric &path);

        /** \brief The curve the reference point drives along \e path, sampled every \e step [m] at
            most along each piece (and at every piece's ends, so cusps and the states are
            samples): the geometry of the vector path files and of the pictures. */
        std::vector<TrackSample> vehicleTrack(const state_spaces::VehicleSpace &space,
                                              const ompl::geometric::PathGeometric &path, double step = 0.5);

        /** \brief The points of \e track. */
        std::vector<std::array<double, 2>> trackPoints(const std::vector<TrackSample> &track);

        /** \brief The footprint of \e vehicle at pixel (x, y) with heading \e yaw [rad], its
            vertices in continuous pixel coordinates (\e frame: metres to pixels). */
        std::vector<std::array<double, 2>> footprintOutline(const state_spaces::VehicleModel &vehicle,
                                                            const state_spaces::MetricFrame &frame, double x, double y,
                                                            double yaw);
    }  // namespace apps
}  // namespace terraplan

#endif
