#ifndef TERRAPLAN_STATE_SPACES_VEHICLE_MODEL_H
#define TERRAPLAN_STATE_SPACES_VEHICLE_MODEL_H

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief A point of the vehicle's body frame [m]: x forward, y to the left, origin at the
            reference point (the rear axle centre). */
        using BodyPoint = std::array<double, 2>;

        /** \brief A ground vehicle: its footprint, its minimum turning radius, whether and at what
            price it may reverse, and its terrain limits.

            The footprint is a convex polygon in the body frame, counter-clockwise, origin at the
            reference point: the point whose curve the state space, the cost and the path follow.
            The built-in \c point (an empty footprint, radius 0) is a point that turns on the spot:
            terraplan plans for it on the 2D raster spaces exactly as before vehicles existed. */
        struct VehicleModel
        {
            std::string name;                  ///< "car", "point" or the vehicle file's name
            std::vector<BodyPoint> footprint;  ///< convex, counter-clockwise [m]; empty for a point
            double turningRadius{0.0};         ///< minimum turning radius of the reference point [m]
            bool reverse{false};               ///< whether the vehicle may drive backwards
            double reverseFactor{1.0};         ///< cost factor of reversing pieces (>= 1)
            double maxGrade{std::numeric_limits<double>::infinity()};  ///< along the path [rise/run]
            double maxRoll{std::numeric_limits<double>::infinity()};   ///< across the path [rise/run]
            double length{0.0};  ///< of the bounding rectangle along x [m] (pictures, reports)
            double width{0.0};   ///< of the bounding rectangle along y [m]

            /** \brief Whether this is the point robot (no footprint, no turning radius). */
            bool isPoint() const { return footprint.empty() && turningRadius == 0.0; }
            /** \brief The largest distance [m] of a footprint vertex from the reference point. */
            double bodyRadius() const;
        };

        /** \brief A rectangle \e length x \e width [m] whose reference point (rear axle centre) is
            \e rearOverhang [m] in front of its rear edge, on its centre line. */
        std::vector<BodyPoint> rectangleFootprint(double length, double width, double rearOverhang);

        /** \brief The built-in \c car: 4.5 x 1.8 m, rear axle 1.0 m in front of the rear edge,
            turning radius 5 m, reverse allowed at cost factor 2. */
        VehicleModel carVehicle();
        /** \brief The built-in \c point: today's point robot. */
        VehicleModel pointVehicle();
        /** \brief The built-in of that name ("car", "point"), or nothing. */
        std::optional<VehicleModel> builtinVehicle(const std::string &name);

        /** \brief Empty when \e vehicle is usable, else what is wrong with it in one phrase (a
            non-finite or non-positive size or radius, a footprint that is not a convex
            counter-clockwise polygon of at least 3 vertices, a reverse factor below 1, a negative
            grade or roll limit). */
        std::string vehicleProblem(const VehicleModel &vehicle);
    }  // namespace state_spaces
}  // namespace terraplan

#endif
