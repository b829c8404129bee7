#ifndef TERRAPLAN_STATE_SPACES_VEHICLE_VALIDITY_CHECKER_H
#define TERRAPLAN_STATE_SPACES_VEHICLE_VALIDITY_CHECKER_H

#include <terraplan/state_spaces/VehicleCollision.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/StateValidityChecker.h>

#include <memory>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief A vehicle state is valid iff its whole footprint lies inside the map and overlaps
            no blocked cell with positive area (touching an edge or a corner is allowed; see
            BlockedGeometry). Clearance is FCL's distance [m] from the footprint to the nearest
            blocked cell or the map's edge, so benchmark clearance figures mean the vehicle's body,
            not its reference point. Safe to call from several threads. */
        class VehicleValidityChecker : public ompl::base::StateValidityChecker
        {
        public:
            /** \brief Checker for the states of \e si's vehicle space (a VehicleSpace) against
                \e geometry, shared with the motion validator. */
            VehicleValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                   std::shared_ptr<const BlockedGeometry> geometry);

            /** \brief Footprint inside the map and on free cells only. */
            bool isValid(const ompl::base::State *state) const override;
            /** \brief isValid() and the clearance [m]. */
            bool isValid(const ompl::base::State *state, double &dist) const override;
            /** \brief Distance [m] from the footprint to the nearest blocked cell or the map edge
                (0 when invalid). */
            double clearance(const ompl::base::State *state) const override;

            /** \brief What the footprint at \e state hits, for error messages (exact geometry;
                see CollisionReport). */
            CollisionReport collisionReport(const ompl::base::State *state) const;

            /** \brief The footprint against the map. */
            const VehicleCollision &collision() const { return collision_; }

        private:
            const VehicleSpace *space_;
            VehicleCollision collision_;
        };

        /** \brief The VehicleValidityChecker of \e si (for its collisionReport), or nullptr when
            its checker is another. */
        const VehicleValidityChecker *vehicleValidityCheckerOf(const ompl::base::SpaceInformation &si);
    }  // namespace state_spaces
}  // namespace terraplan

#endif
