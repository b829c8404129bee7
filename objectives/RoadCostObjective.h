#ifndef TERRAPLAN_OBJECTIVES_ROAD_COST_OBJECTIVE_H
#define TERRAPLAN_OBJECTIVES_ROAD_COST_OBJECTIVE_H

#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/LatticeView.h>
#include <terraplan/objectives/RoadCost.h>

#include <ompl/base/OptimizationObjective.h>

#include <mutex>

namespace terraplan
{
    namespace objectives
    {
        OMPL_CLASS_FORWARD(RoadCostObjective);

        /** \brief Road cost over a weighted road map, for states of a RasterStateSpace.

            EXACT: a motion costs the line integral of the cell weight along it [weight x m]
            (exactSegmentCost); symmetric. PAPER: the paper's step model over the chain of cells
            the motion crosses (paperSegmentCost); not symmetric (a step charges the cell it
            enters). Both come with admissible heuristics (w_min x distance) and a lattice view
            whose edge costs equal motionCost between cell centres exactly, so grid planners and
            sampling planners optimise the same thing. */
        class RoadCostObjective : public ompl::base::OptimizationObjective, public LatticeObjective
        {
        public:
            /** \brief Objective of \e model over \e map. */
            RoadCostObjective(const ompl::base::SpaceInformationPtr &si, maps::RoadMapPtr map,
                              CostModel model = CostModel::EXACT);

            /** \brief Zero: all cost comes from motions. */
            ompl::base::Cost stateCost(const ompl::base::State *s) const override;
            /** \brief Cost of the straight motion s1 -> s2 in the objective's model. */
            ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;
            /** \brief Admissible lower bound on motionCost (and on any path s1 -> s2). */
            ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1,
                                                 const ompl::base::State *s2) const override;
            /** \brief True for EXACT, false for PAPER. */
            bool isSymmetric() const override { return model_ == CostModel::EXACT; }

            /** \brief The lattice view (built on first use, then shared). */
            LatticeViewPtr latticeView() const override;

            /** \brief The scored map. */
            const maps::RoadMapPtr &map() const { return map_; }
            /** \brief The cost model. */
            CostModel model() const { return model_; }

        private:
            /** \brief Admissible cost-to-go to a goal region (w_min x goal distance). */
            ompl::base::Cost goalHeuristic(const ompl::base::State *s, const ompl::base::Goal *goal) const;

            maps::RoadMapPtr map_;
            CostModel model_;
            mutable std::once_flag latticeOnce_;
            mutable LatticeViewPtr lattice_;
        };
    }  // namespace objectives
}  // namespace terraplan

#endif
