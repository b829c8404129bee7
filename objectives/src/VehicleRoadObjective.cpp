#include <terraplan/objectives/VehicleRoadObjective.h>

#include <terraplan/objectives/VehicleCurveCost.h>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <string>

namespace tss = terraplan::state_spaces;

const tss::VehicleSpace &terraplan::objectives::detail::checkedVehicleSpace(const ompl::base::SpaceInformationPtr &si,
                                                                            int width, int height,
                                                                            const maps::CellSize &cell, const char *who)
{
    const tss::VehicleSpace *space = si ? tss::vehicleSpaceOf(si->getStateSpace().get()) : nullptr;
    if (!space)
        throw ompl::Exception(who, "the state space is not a vehicle space (Dubins or Reeds-Shepp over the raster)");
    if (space->width() != width || space->height() != height || space->frame().cell != cell)
        throw ompl::Exception(who, "the map (" + std::to_string(width) + " x " + std::to_string(height) +
                                       " cells) is not the raster of the vehicle space (" +
                                       std::to_string(space->width()) + " x " + std::to_string(space->height()) +
                                       " cells, or another cell size)");
    return *space;
}

ompl::base::Cost terraplan::objectives::detail::vehicleCostToGo(const ompl::base::OptimizationObjective &objective,
                                                                const tss::VehicleSpace &space, double perMetre,
                                                                const ompl::base::State *s,
                                                                const ompl::base::Goal *goal)
{
    const auto *region = dynamic_cast<const ompl::base::GoalRegion *>(goal);
    if (!region)
        return objective.identityCost();
    // distanceGoal is in the space's units (metres / min(dx, dy)) for GoalState and GoalStates,
    // and reaching the region means coming within the threshold of it: by the triangle
    // inequality of the shortest-curve length, the path is at least (distanceGoal - threshold)
    // units long. A region measuring in pixels is covered too: a pixel is at least min(dx, dy) m.
    const double units = std::max(0.0, region->distanceGoal(s) - region->getThreshold());
    const maps::CellSize &cell = space.frame().cell;
    return ompl::base::Cost(perMetre * units * std::min(cell.dx, cell.dy));
}

terraplan::objectives::VehicleRoadObjective::VehicleRoadObjective(const ompl::base::SpaceInformationPtr &si,
                                                                  maps::RoadMapPtr roads)
    : ompl::base::OptimizationObjective(si), roads_(std::move(roads)), space_(nullptr)
{
    if (!roads_)
        throw ompl::Exception("VehicleRoadObjective", "no road map");
    space_ =
        &detail::checkedVehicleSpace(si, roads_->width(), roads_->height(), roads_->cell(), "VehicleRoadObjective");
    description_ = "Vehicle road cost (exact line integral along the curve)";
    setCostToGoHeuristic([this](const ompl::base::State *s, const ompl::base::Goal *goal)
                         { return detail::vehicleCostToGo(*this, *space_, roads_->minWeight(), s, goal); });
}

ompl::base::Cost terraplan::objectives::VehicleRoadObjective::stateCost(const ompl::base::State *) const
{
    return identityCost();
}

ompl::base::Cost terraplan::objectives::VehicleRoadObjective::motionCost(const ompl::base::State *s1,
                                                                         const ompl::base::State *s2) const
{
    return ompl::base::Cost(
        curveRoadCost(*roads_, space_->frame(), space_->curve(s1, s2), space_->vehicle().reverseFactor));
}

ompl::base::Cost terraplan::objectives::VehicleRoadObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                                                  const ompl::base::State *s2) const
{
    return ompl::base::Cost(roads_->minWeight() * space_->curveLengthBetween(s1, s2));
}

terraplan::objectives::VehicleRoadObjectivePtr terraplan::objectives::makeVehicleRoadObjective(
    const ompl::base::SpaceInformationPtr &si, maps::RoadMapPtr roads)
{
    return std::make_shared<VehicleRoadObjective>(si, std::move(roads));
}
