#include <terraplan/objectives/VehiclePathScore.h>

#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/util/Exception.h>

terraplan::objectives::VehiclePathScore terraplan::objectives::scoreVehiclePath(
    const ompl::base::SpaceInformationPtr &si, const ompl::base::OptimizationObjectivePtr &objective,
    const ompl::geometric::PathGeometric &path)
{
    const state_spaces::VehicleSpace *space = si ? state_spaces::vehicleSpaceOf(si->getStateSpace().get()) : nullptr;
    if (!space)
        throw ompl::Exception("scoreVehiclePath", "the state space is not a vehicle space");
    if (!objective)
        throw ompl::Exception("scoreVehiclePath", "no objective");
    VehiclePathScore score;
    const std::size_t n = path.getStateCount();
    score.reverse.assign(n, false);
    if (n == 0)
        return score;
    score.cost = path.cost(objective).value();
    bool last = false;  // direction of the last piece driven so far
    bool driven = false;
    for (std::size_t i = 0; i + 1 < n; ++i)
    {
        const state_spaces::VehicleCurve curve = space->curve(path.getState(i), path.getState(i + 1));
        score.reverse[i] = curve.empty() ? last : curve.front().reverse;
        for (const auto &piece : curve)
        {
            if (driven && piece.reverse != last)
                ++score.cusps;
            last = piece.reverse;
            driven = true;
            score.length += piece.length;
        }
    }
    score.reverse[n - 1] = last;
    return score;
}
