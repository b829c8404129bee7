#ifndef TERRAPLAN_OBJECTIVES_WEIGHTED_SLOPE_OBJECTIVE_H
#define TERRAPLAN_OBJECTIVES_WEIGHTED_SLOPE_OBJECTIVE_H

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/LatticeView.h>
#include <terraplan/objectives/SlopeModel.h>

#include <ompl/base/OptimizationObjective.h>

#include <mutex>

namespace terraplan
{
    namespace objectives
    {
        OMPL_CLASS_FORWARD(WeightedSlopeObjective);

        /** \brief Road cost that feels the slope, for states of a TerrainStateSpace.

            A motion is cut into pieces at most one cell long along either axis
            (maps::forEachTerrainPiece); each piece, of grade g (bilinear z at its ends), costs
            its road line integral [weight x m] times slopeFactor(g) =
            (1 + k_up max(g,0) + k_down max(-g,0)) sqrt(1 + g^2). A piece steeper than max_grade
            makes the motion infinitely expensive (the TerrainMotionValidator rejects it).
            Lattice edges are single pieces, so the lattice view's costs equal motionCost
            exactly: GridDijkstra and GridAStar run on terrain unchanged. Not symmetric when
            k_up != k_down. Heuristic: w_min x distance (slope factor >= 1): admissible. */
        class WeightedSlopeObjective : public ompl::base::OptimizationObjective, public LatticeObjective
        {
        public:
            /** \brief Objective over \e roads (already restricted to DEM data:
                maps::roadsWithElevation) and \e dem of the same size. Throws std::invalid_argument
                for bad parameters or sizes. */
            WeightedSlopeObjective(const ompl::base::SpaceInformationPtr &si, maps::RoadMapPtr roads,
                                   maps::ElevationMapPtr dem, SlopeParams params);

            ompl::base::Cost stateCost(const ompl::base::State *s) const override;
            ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;
            ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1,
                                                 const ompl::base::State *s2) const override;
            bool isSymmetric() const override { return params_.kUp == params_.kDown; }
            LatticeViewPtr latticeView() const override;

            /** \brief The slope parameters. */
            const SlopeParams &params() const { return params_; }

        private:
            maps::RoadMapPtr roads_;
            maps::ElevationMapPtr dem_;
            SlopeParams params_;
            mutable std::once_flag latticeOnce_;
            mutable LatticeViewPtr lattice_;
        };

        /** \brief Cost of the straight motion in the weighted-slope model (see the class);
            infinite when a piece is steeper than max_grade, has no DEM data or crosses a blocked
            cell. */
        double weightedSlopeSegmentCost(const maps::RoadMap &roads, const maps::ElevationMap &dem,
                                        const SlopeParams &params, double x0, double y0, double x1, double y1);
    }  // namespace objectives
}  // namespace terraplan

#endif
