#ifndef TERRAPLAN_OMPL_EXT_GRID_ANY_ANGLE_H
#define TERRAPLAN_OMPL_EXT_GRID_ANY_ANGLE_H

#include <terraplan/ompl_ext/StatusReason.h>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

namespace terraplan
{
    namespace ompl_ext
    {
        class GridDijkstra;

        OMPL_CLASS_FORWARD(GridAnyAngle);

        /** \brief Any-angle paths on the 2D lattice problems of GridDijkstra (road and terrain
            objectives), with exact costs: the 8-connected lattice optimum (GridDijkstra's search,
            run on a private copy of the problem), then refined in its neighbourhood by exact
            string pulling and vertex relaxation (detail::anyangle::refine): every segment of the
            refined path is costed by the objective's motionCost (the exact line integral) and
            checked by the space's motion validator (the exact traversal), so its cost compares
            with RRT*'s. The cheaper of the two is returned: never dearer than the lattice optimum.

            The paper's step model (objectives::CostModel::PAPER) is defined over 8-connected
            steps: there the planner returns the lattice optimum unrefined.

            Life cycle as GridPlanner's: solve() may be called again without clear(); it plans
            from every valid start state of the problem; an unchanged problem gives the same
            solution, not added twice. Properties: expansions (the lattice search's), segment
            evaluations (the refinement's cost calls), working memory bytes (the search's arrays and
            the refinement's polyline). Parameters: check_interval (as GridPlanner's), span,
            segment_length, first_step, step_levels, passes, rounds (see the setters). */
        class GridAnyAngle : public ompl::base::Planner, public StatusReason
        {
        public:
            /** \brief An any-angle planner for \e si. */
            explicit GridAnyAngle(const ompl::base::SpaceInformationPtr &si);
            ~GridAnyAngle() override;

            void setup() override;
            using ompl::base::Planner::solve;  // keep solve(double seconds) visible
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            void clear() override;
            void getPlannerData(ompl::base::PlannerData &data) const override;

            /** \brief Expansions between checks of the termination condition in the lattice
                search (>= 1; throws ompl::Exception for 0). */
            void setCheckInterval(unsigned n);
            /** \brief Expansions between checks of the termination condition. */
            unsigned getCheckInterval() const;
            /** \brief String pulling: the most vertices one shortcut skips (>= 2) [vertices]. */
            void setSpan(unsigned n);
            /** \brief String pulling: the most vertices one shortcut skips. */
            unsigned getSpan() const { return span_; }
            /** \brief Relaxation: segments are split to at most this length (> 0, <= 1000) [cells]. */
            void setSegmentLength(double cells);
            /** \brief Relaxation: the longest segment a vertex moves on [cells]. */
            double getSegmentLength() const { return segmentLength_; }
            /** \brief Relaxation: the first move step (> 0, <= 64) [cells]. */
            void setFirstStep(double cells);
            /** \brief Relaxation: the first move step [cells]. */
            double getFirstStep() const { return firstStep_; }
            /** \brief Relaxation: move steps first_step, half that, ..., this many (0: no
                relaxation, <= 30). */
            void setStepLevels(unsigned n);
            /** \brief Relaxation: the number of move steps. */
            unsigned getStepLevels() const { return stepLevels_; }
            /** \brief Relaxation: most passes over the path per step (>= 1). */
            void setPasses(unsigned n);
            /** \brief Relaxation: most passes over the path per step. */
            unsigned getPasses() const { return passes_; }
            /** \brief Rounds of pulling, splitting and relaxation (0: the lattice optimum only). */
            void setRounds(unsigned n);
            /** \brief Rounds of pulling, splitting and relaxation. */
            unsigned getRounds() const { return rounds_; }

            /** \brief Cells expanded by the last solve()'s lattice search. */
            std::uint64_t expansions() const { return expansions_.load(); }
            /** \brief Segment costs the last solve()'s refinement evaluated. */
            std::uint64_t segmentEvaluations() const { return evaluations_.load(); }
            /** \brief The planner's working memory in bytes (search arrays, queue, polyline). */
            std::size_t memoryBytes() const { return memoryBytes_.load(); }
            /** \brief The cost of the last solve()'s lattice optimum (NaN before one). */
            double latticeCost() const { return latticeCost_; }
            /** \brief Why the last solve() ended without a solution (the lattice search's reason,
                e.g. "goal unreachable"), or a refusal; empty otherwise. */
            std::string statusReason() const override { return reason_; }

        private:
            /** \brief The private problem the lattice search solves: \e pdef_'s start states, goal
                and objective (rebuilt for a new problem, start states added as \e pdef_ gains them). */
            void syncLatticeProblem();

            std::shared_ptr<GridDijkstra> lattice_;
            ompl::base::ProblemDefinitionPtr latticePdef_;
            const ompl::base::ProblemDefinition *mirrored_{nullptr};  ///< the problem latticePdef_ copies
            unsigned mirroredStarts_{0};                              ///< its start states copied so far
            unsigned span_{64};
            double segmentLength_{4.0};
            double firstStep_{2.0};
            unsigned stepLevels_{6};
            unsigned passes_{8};
            unsigned rounds_{1};
            std::atomic<std::uint64_t> expansions_{0};
            std::atomic<std::uint64_t> evaluations_{0};
            std::atomic<std::size_t> memoryBytes_{0};
            double latticeCost_;
            std::string reason_;
            ompl::geometric::PathGeometricPtr lastPath_;                 ///< the last solution
            const ompl::base::ProblemDefinition *lastProblem_{nullptr};  ///< the problem it solves
        };
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
