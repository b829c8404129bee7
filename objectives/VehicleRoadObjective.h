#ifndef TERRAPLAN_OBJECTIVES_VEHICLE_ROAD_OBJECTIVE_H
#define TERRAPLAN_OBJECTIVES_VEHICLE_ROAD_OBJECTIVE_H

#include <terraplan/maps/RoadMap.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/OptimizationObjective.h>

namespace terraplan
{
    namespace objectives
    {
        OMPL_CLASS_FORWARD(VehicleRoadObjective);

        /** \brief Road cost of a vehicle, for states of a vehicle space (state_spaces::VehicleSpace:
            Dubins or Reeds-Shepp over the raster).

            A motion s1 -> s2 costs the exact line integral of the cell weight along the reference
            point's curve (VehicleSpace::curve) [weight x m], reversing pieces times the vehicle's
            reverse factor (curveRoadCost); +infinity through a blocked cell. Not symmetric (Dubins
            curves are not, and reversing a curve swaps its forward and reverse pieces).

            Heuristics: motionCostHeuristic = w_min x the curve length s1 -> s2 [m] (the shortest
            curve of the space, so no path between them is shorter, and every metre costs at least
            w_min); the cost-to-go of a goal region = w_min x min(dx, dy) x max(0, distanceGoal -
            threshold), which for a GoalState is w_min x (curve length to the goal state [m] - the
            threshold in metres): admissible, so informed planners (Informed RRT*, BIT*) may prune
            with it. No lattice view: the grid planners plan for points only. */
        class VehicleRoadObjective : public ompl::base::OptimizationObjective
        {
        public:
            /** \brief Objective over \e roads (the raster the SE(2) space of \e si covers). Throws
                ompl::Exception when \e si's space is not a vehicle space, \e roads is null or its
                size or cell differs from the space's. */
            VehicleRoadObjective(const ompl::base::SpaceInformationPtr &si, maps::RoadMapPtr roads);

            /** \brief Zero: all cost comes from motions. */
            ompl::base::Cost stateCost(const ompl::base::State *s) const override;
            /** \brief Road cost of the curve s1 -> s2 [weight x m]. */
            ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;
            /** \brief w_min x the curve length s1 -> s2 [m]: a lower bound on any path s1 -> s2. */
            ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1,
                                                 const ompl::base::State *s2) const override;
            /** \brief False (see the class). */
            bool isSymmetric() const override { return false; }

            /** \brief The scored map. */
            const maps::RoadMapPtr &roads() const { return roads_; }
            /** \brief The vehicle space of the states. */
            const state_spaces::VehicleSpace &space() const { return *space_; }

        private:
            maps::RoadMapPtr roads_;
            const state_spaces::VehicleSpace *space_;
        };

        /** \brief The road objective of a vehicle (VehicleRoadObjective's constructor). */
        VehicleRoadObjectivePtr makeVehicleRoadObjective(const ompl::base::SpaceInformationPtr &si,
                                                         maps::RoadMapPtr roads);

        namespace detail
        {
            /** \brief The VehicleSpace of \e si, checked against a raster of \e width x \e height
                cells of \e cell [m]; throws ompl::Exception naming \e who otherwise. */
            const state_spaces::VehicleSpace &checkedVehicleSpace(const ompl::base::SpaceInformationPtr &si, int width,
                                                                  int height, const maps::CellSize &cell,
                                                                  const char *who);

            /** \brief The admissible cost-to-go of \e goal for an objective whose every metre costs
                at least \e perMetre: perMetre x min(dx, dy) x max(0, distanceGoal(s) - threshold)
                for a GoalRegion (the vehicle space's distance is metres / min(dx, dy)); identity
                for any other goal. */
            ompl::base::Cost vehicleCostToGo(const ompl::base::OptimizationObjective &objective,
                                             const state_spaces::VehicleSpace &space, double perMetre,
                                             const ompl::base::State *s, const ompl::base::Goal *goal);
        }  // namespace detail
    }      // namespace objectives
}  // namespace terraplan

#endif
