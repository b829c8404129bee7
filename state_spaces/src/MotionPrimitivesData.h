#ifndef TERRAPLAN_STATE_SPACES_SRC_MOTION_PRIMITIVES_DATA_H
#define TERRAPLAN_STATE_SPACES_SRC_MOTION_PRIMITIVES_DATA_H

// Private to state_spaces: the data behind MotionPrimitives, shared by the generation
// (MotionPrimitives.cpp) and the primitives file (PrimitiveFile.cpp).

#include <terraplan/state_spaces/MotionPrimitives.h>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief What a MotionPrimitives holds. */
        struct MotionPrimitives::Data
        {
            maps::CellSize cell;                                ///< [m]
            VehicleModel vehicle;                               ///< made for
            HeadingScheme scheme{HeadingScheme::CELL_VECTORS};  ///< of the headings
            std::vector<double> yaws;                           ///< one per heading [rad]
            std::vector<std::vector<MotionPrimitive>> from;     ///< per start heading
            int reach{0};                                       ///< [cells]
            double seconds{0.0};                                ///< generation time [s]
        };

        namespace detail
        {
            /** \brief Fills length, reverse and swept of every primitive (curves set) and reach. */
            void finishPrimitives(MotionPrimitives::Data &data, double sweepStep);
            /** \brief The space's curve from cell (0,0)'s centre at \e yawFrom to \e end's centre
                at \e yawTo. */
            VehicleCurve latticeCurve(const VehicleSpace &space, double yawFrom, CellOffset end, double yawTo);
            /** \brief Whether \e curve ends on \e end's centre at \e yawTo (1e-6 m, 1e-6 rad). */
            bool curveEndsAt(const MetricFrame &frame, const VehicleCurve &curve, CellOffset end, double yawTo);
        }  // namespace detail
    }      // namespace state_spaces
}  // namespace terraplan

#endif
