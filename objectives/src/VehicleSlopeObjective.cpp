#include <terraplan/objectives/VehicleSlopeObjective.h>

#include <terraplan/objectives/VehicleCurveCost.h>
#include <terraplan/objectives/VehicleRoadObjective.h>

#include <stdexcept>

terraplan::objectives::VehicleSlopeObjective::VehicleSlopeObjective(const ompl::base::SpaceInformationPtr &si,
                                                                    maps::RoadMapPtr roads, maps::ElevationMapPtr dem,
                                                                    SlopeParams params)
    : ompl::base::OptimizationObjective(si),
      roads_(std::move(roads)),
      dem_(std::move(dem)),
      params_(params),
      space_(nullptr)
{
    params_.check();
    if (!roads_ || !dem_ || roads_->width() != dem_->width() || roads_->height() != dem_->height())
        throw std::invalid_argument("VehicleSlopeObjective: road map and DEM must exist and have the same size");
    if (roads_->cell() != dem_->cell())
        throw std::invalid_argument("VehicleSlopeObjective: road map and DEM must have the same cell size");
    space_ =
        &detail::checkedVehicleSpace(si, roads_->width(), roads_->height(), roads_->cell(), "VehicleSlopeObjective");
    description_ = "Vehicle weighted slope (road line integral x slope factor along the curve)";
    // Every step costs at least w_min x its length: the slope factor is >= 1.
    setCostToGoHeuristic([this](const ompl::base::State *s, const ompl::base::Goal *goal)
                         { return detail::vehicleCostToGo(*this, *space_, roads_->minWeight(), s, goal); });
}

ompl::base::Cost terraplan::objectives::VehicleSlopeObjective::stateCost(const ompl::base::State *) const
{
    return identityCost();
}

ompl::base::Cost terraplan::objectives::VehicleSlopeObjective::motionCost(const ompl::base::State *s1,
                                                                          const ompl::base::State *s2) const
{
    return ompl::base::Cost(curveSlopeCost(*roads_, *dem_, params_, space_->frame(), space_->curve(s1, s2),
                                           space_->vehicle().reverseFactor));
}

ompl::base::Cost terraplan::objectives::VehicleSlopeObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                                                   const ompl::base::State *s2) const
{
    return ompl::base::Cost(roads_->minWeight() * space_->curveLengthBetween(s1, s2));
}

terraplan::objectives::VehicleSlopeObjectivePtr terraplan::objectives::makeVehicleSlopeObjective(
    const ompl::base::SpaceInformationPtr &si, maps::RoadMapPtr roads, maps::ElevationMapPtr dem, SlopeParams params)
{
    return std::make_shared<VehicleSlopeObjective>(si, std::move(roads), std::move(dem), params);
}
