#ifndef TERRAPLAN_OBJECTIVES_VEHICLE_SLOPE_OBJECTIVE_H
#define TERRAPLAN_OBJECTIVES_VEHICLE_SLOPE_OBJECTIVE_H

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/SlopeModel.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/OptimizationObjective.h>

namespace terraplan
{
    namespace objectives
    {
        OMPL_CLASS_FORWARD(VehicleSlopeObjective);

        /** \brief Weighted-slope cost of a vehicle over a DEM, for states of a vehicle space.

            A motion s1 -> s2 costs curveSlopeCost along the reference point's curve: steps of at
            most one cell along either axis, each its exact road line integral x slopeFactor(g)
            [weight x m], g = dz / step length along the motion, reversing steps times the
            vehicle's reverse factor; +infinity through a blocked cell, over missing DEM data or
            on a step steeper than params.maxGrade (the vehicle's own grade limit is the motion
            validator's business). A straight curve costs what WeightedSlopeObjective gives on the
            same segment. Not symmetric.

            Heuristics as VehicleRoadObjective's (w_min x curve length, w_min x the distance to the
            goal region), the slope factor's minimum being 1 (at g = 0). No lattice view. */
        class VehicleSlopeObjective : public ompl::base::OptimizationObjective
        {
        public:
            /** \brief Objective over \e roads (already restricted to DEM data:
                maps::roadsWithElevation) and \e dem, both the raster of \e si's vehicle space.
                Throws std::invalid_argument for bad parameters or sizes, ompl::Exception when the
                space is not a vehicle space over that raster. */
            VehicleSlopeObjective(const ompl::base::SpaceInformationPtr &si, maps::RoadMapPtr roads,
                                  maps::ElevationMapPtr dem, SlopeParams params);

            /** \brief Zero: all cost comes from motions. */
            ompl::base::Cost stateCost(const ompl::base::State *s) const override;
            /** \brief Weighted-slope cost of the curve s1 -> s2 [weight x m]. */
            ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;
            /** \brief w_min x the curve length s1 -> s2 [m]: a lower bound on any path s1 -> s2. */
            ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1,
                                                 const ompl::base::State *s2) const override;
            /** \brief False (see the class). */
            bool isSymmetric() const override { return false; }

            /** \brief The slope parameters. */
            const SlopeParams &params() const { return params_; }
            /** \brief The vehicle space of the states. */
            const state_spaces::VehicleSpace &space() const { return *space_; }

        private:
            maps::RoadMapPtr roads_;
            maps::ElevationMapPtr dem_;
            SlopeParams params_;
            const state_spaces::VehicleSpace *space_;
        };

        /** \brief The weighted-slope objective of a vehicle (VehicleSlopeObjective's constructor). */
        VehicleSlopeObjectivePtr makeVehicleSlopeObjective(const ompl::base::SpaceInformationPtr &si,
                                                           maps::RoadMapPtr roads, maps::ElevationMapPtr dem,
                                                           SlopeParams params);
    }  // namespace objectives
}  // namespace terraplan

#endif
