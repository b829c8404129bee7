#ifndef TERRAPLAN_OMPL_EXT_COST_TO_GO_FIELD_H
#define TERRAPLAN_OMPL_EXT_COST_TO_GO_FIELD_H

#include <terraplan/objectives/LatticeView.h>

#include <ompl/base/Cost.h>
#include <ompl/base/Goal.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            struct LatticeCells;
        }

        /** \brief The lattice cost-to-go of every cell to one goal cell: one backward Dijkstra
            over the 8-connected lattice of an objective's lattice view (objectives::LatticeObjective),
            the same lattice and exact edge costs GridDijkstra and GridAStar search. Many starts
            with one goal (the rescue scenario: many vehicles, one destination) are then answered
            by following the field's next-step directions, each path of the planners' optimal
            cost (the same lattice optimum; the sum may differ from a forward search's in the last
            bits, the edges being added in the other order).

            The search (search/CostField.h, FieldDirection::TO_SOURCES) runs from the goal over
            the lattice's edges taken backwards, each costing what the forward edge costs, so
            asymmetric objectives (the paper's step model, which charges the cell entered; the
            weighted slope with k_up != k_down) get their true cost-to-go.

            Memory: 9 bytes per cell (the exact double cost and the flag byte with the next-step
            direction), kept as long as the field. */
        class CostToGoField
        {
        public:
            /** \brief The field to the cell of \e goal (a state of \e si's 2D space). Throws
                ompl::Exception when the space is not the lattice's, the objective has no lattice
                view of the space's cells, or the goal is outside the cells or
                on a blocked cell. Stopped by \e ptc, the field is incomplete (complete() false):
                cells not reached keep a lower bound (the greatest closed cost minus the least edge cost). */
            CostToGoField(
                const ompl::base::SpaceInformationPtr &si, const ompl::base::OptimizationObjectivePtr &objective,
                const ompl::base::State *goal,
                const ompl::base::PlannerTerminationCondition &ptc = ompl::base::plannerNonTerminatingCondition());
            /** \brief The field to the goal cell \e goalCell (linear index y * width + x). */
            CostToGoField(
                const ompl::base::SpaceInformationPtr &si, const ompl::base::OptimizationObjectivePtr &objective,
                objectives::CellIndex goalCell,
                const ompl::base::PlannerTerminationCondition &ptc = ompl::base::plannerNonTerminatingCondition());
            ~CostToGoField();
            CostToGoField(const CostToGoField &) = delete;
            CostToGoField &operator=(const CostToGoField &) = delete;

            /** \brief Whether the search reached every cell connected to the goal. */
            bool complete() const { return complete_; }
            /** \brief The goal cell. */
            objectives::CellIndex goalCell() const { return goal_; }
            /** \brief Cells along x. */
            int width() const;
            /** \brief Cells along y. */
            int height() const;

            /** \brief The lattice optimum from cell \e c to the goal cell's centre [the objective's
                cost]: exact for cells the search closed, +infinity for cells from which the goal
                cannot be reached; in an incomplete field a lower bound for the cells not reached. */
            double cost(objectives::CellIndex c) const;
            /** \brief cost() of the cell holding \e s; +infinity outside the cells. */
            double cost(const ompl::base::State *s) const;
            /** \brief Whether cost(c) is the exact lattice optimum (the cell was closed). */
            bool exact(objectives::CellIndex c) const;

            /** \brief The optimal cells from \e start to the goal cell (both included), following
                the next-step directions; empty when cost(start) is not exact and finite. */
            std::vector<objectives::CellIndex> cellPath(objectives::CellIndex start) const;
            /** \brief The path from the state \e start through the cell centres to \e goal (the
                goal cell's centre if null), built as GridPlanner builds its paths (the exact
                endpoints when they are off their cells' centres, collinear runs merged); null
                when the start's cell has no exact finite cost. */
            ompl::geometric::PathGeometricPtr path(const ompl::base::State *start,
                                                   const ompl::base::State *goal = nullptr) const;

            /** \brief A cost-to-go for \e s in the form of
                ompl::base::OptimizationObjective::setCostToGoHeuristic (the goal is the field's;
                \e goal is not read): max(cost(cell of s), the objective's own costToGo(s, goal)).
                Admissible for every path that leaves \e s through its cell's centre along
                lattice edges (the lattice planners' paths): cost(c) is the least such cost from
                the centre of c and the first motion costs >= 0; the objective's bound is
                admissible by itself. It is exact at cell centres. It is not a lower bound of an
                any-angle path (those can be some per cent cheaper than the lattice optimum). */
            ompl::base::Cost costToGo(const ompl::base::State *s, const ompl::base::Goal *goal) const;

            /** \brief Cells the backward search expanded. */
            std::uint64_t expansions() const { return expansions_; }
            /** \brief The field's own memory [bytes]. */
            std::size_t memoryBytes() const;

        private:
            void compute(objectives::CellIndex goalCell, const ompl::base::PlannerTerminationCondition &ptc);

            ompl::base::SpaceInformationPtr si_;
            ompl::base::OptimizationObjectivePtr objective_;
            objectives::LatticeViewPtr view_;
            std::unique_ptr<detail::LatticeCells> cells_;
            objectives::CellIndex goal_{0};
            std::vector<double> cost_;              ///< per cell [objective's cost]
            std::unique_ptr<std::uint8_t[]> next_;  ///< per cell: the direction of its next step (0xFF: none)
            double radius_{0.0};                    ///< incomplete: the lower bound of the cells not closed
            bool complete_{false};
            std::uint64_t expansions_{0};
        };

        /** \brief The field's costToGo() as a function for
            ompl::base::OptimizationObjective::setCostToGoHeuristic (it keeps the field alive). */
        std::function<ompl::base::Cost(const ompl::base::State *, const ompl::base::Goal *)> costToGoHeuristic(
            const std::shared_ptr<const CostToGoField> &field);
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
