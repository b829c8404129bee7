#include <terraplan/state_spaces/VehicleValidityChecker.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

namespace
{
    const terraplan::state_spaces::VehicleSpace *requireVehicleSpace(const ompl::base::SpaceInformationPtr &si)
    {
        const auto *space = terraplan::state_spaces::vehicleSpaceOf(si->getStateSpace().get());
        if (space == nullptr)
            throw ompl::Exception("VehicleValidityChecker", "the state space is not a vehicle space");
        return space;
    }
}  // namespace

terraplan::state_spaces::VehicleValidityChecker::VehicleValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                                        std::shared_ptr<const BlockedGeometry> geometry)
    : ompl::base::StateValidityChecker(si),
      space_(requireVehicleSpace(si)),
      collision_(std::move(geometry), space_->vehicle())
{
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
}

bool terraplan::state_spaces::VehicleValidityChecker::isValid(const ompl::base::State *state) const
{
    return !collision_.collides(space_->metricPose(state));
}

bool terraplan::state_spaces::VehicleValidityChecker::isValid(const ompl::base::State *state, double &dist) const
{
    dist = clearance(state);
    return dist > 0.0 || isValid(state);
}

double terraplan::state_spaces::VehicleValidityChecker::clearance(const ompl::base::State *state) const
{
    return collision_.clearance(space_->metricPose(state));
}

terraplan::state_spaces::CollisionReport terraplan::state_spaces::VehicleValidityChecker::collisionReport(
    const ompl::base::State *state) const
{
    return collision_.report(space_->metricPose(state));
}

const terraplan::state_spaces::VehicleValidityChecker *terraplan::state_spaces::vehicleValidityCheckerOf(
    const ompl::base::SpaceInformation &si)
{
    return dynamic_cast<const VehicleValidityChecker *>(si.getStateValidityChecker().get());
}
