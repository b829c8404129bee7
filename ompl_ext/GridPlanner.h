#ifndef TERRAPLAN_OMPL_EXT_GRID_PLANNER_H
#define TERRAPLAN_OMPL_EXT_GRID_PLANNER_H

#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/StatusReason.h>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <atomic>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            struct Workspace;
            struct LatticeCells;
            struct SearchResult;
            struct LandmarkSet;
        }  // namespace detail

        /** \brief Shared machinery of GridDijkstra and GridAStar: optimal search of the
            8-connected lattice of a 2D RealVectorStateSpace's unit cells (cell (x, y) at the state
            (low + x + 0.5, low + y + 0.5)).

            In setup() the planner asks the optimization objective for its lattice view
            (objectives::LatticeObjective): flat edge masks and an inlined exact edge cost. An
            objective without one is searched through OMPL calls on lattice states instead
            (isValid, checkMotion, motionCost): slow but general. Goals given as states
            (GoalState, GoalStates) are their cells; any other goal region is every free cell
            whose centre satisfies it; A* guides a search to such a region (a GoalRegion) by
            min edge cost per unit length x max(0, distanceGoal - threshold), admissible and
            consistent because distanceGoal is the Euclidean distance to the region.

            Life cycle (as OMPL's planners): solve() may be called again without clear(); it
            searches again from every valid start state of the problem definition (those of the
            earlier solves and any added since), returns the same solution on an unchanged problem
            and does not add it to the problem definition a second time. getPlannerData() gives
            the start and goal vertices and the solution's states and edges (weights: their
            costs); with planner_data_tree also every closed cell's centre and the edge from its
            parent (the search tree, for visualisation).

            Working memory: 5 bytes per cell (a flag byte with the parent direction, and a float
            upper bound of the best queued cost; exact costs stay doubles in the queue) plus the
            queue, kept between solves and reported by memoryBytes(); with connectivity 16 or 32
            a sixth byte per cell holds the parent direction.

            Parameter connectivity (8, 16, 32): the lattice's neighbourhood (setConnectivity()). */
        class GridPlanner : public ompl::base::Planner, public StatusReason
        {
        public:
            ~GridPlanner() override;

            void setup() override;
            using ompl::base::Planner::solve;  // keep solve(double seconds) visible
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            void clear() override;
            void getPlannerData(ompl::base::PlannerData &data) const override;

            /** \brief Expansions between checks of the termination condition (>= 1; throws
                ompl::Exception for 0, and setParam() returns false). */
            void setCheckInterval(unsigned n);
            /** \brief Expansions between checks of the termination condition. */
            unsigned getCheckInterval() const { return checkInterval_; }
            /** \brief The lattice's connectivity: 8 (default: the 8 neighbours), 16 (also the 8
                knight moves (+-2, +-1), (+-1, +-2)) or 32 (also (+-3, +-1), (+-1, +-3), (+-3, +-2),
                (+-2, +-3)). A long edge costs the objective's exact cost of its segment (the line
                integral over every cell it crosses) and is valid iff all those cells are free.
                Throws ompl::Exception for any other value (and setParam() returns false). The
                paper's step model defines no cost for long edges: solve() then aborts and says
                why (statusReason()). */
            void setConnectivity(int n);
            /** \brief The lattice's connectivity (8, 16 or 32). */
            int getConnectivity() const { return connectivity_; }
            /** \brief Whether getPlannerData() adds the search tree (closed cells, parent edges;
                their states belong to the planner until the next solve() or clear(), as an OMPL
                planner's tree does). */
            void setPlannerDataTree(bool on) { plannerDataTree_ = on; }
            /** \brief Whether getPlannerData() adds the search tree. */
            bool getPlannerDataTree() const { return plannerDataTree_; }

            /** \brief Cells expanded by the last solve(). */
            std::uint64_t expansions() const { return expansions_.load(); }
            /** \brief The planner's own working memory in bytes (search arrays and queue). */
            std::size_t memoryBytes() const { return memoryBytes_.load(); }
            /** \brief Time spent computing the current ALT landmark fields [s] (0: none). */
            double landmarkSeconds() const { return landmarkSeconds_.load(); }
            /** \brief Bytes the current ALT landmark fields hold (0: none). */
            std::size_t landmarkBytes() const { return landmarkBytes_.load(); }
            /** \brief Whether setup() found a lattice view (false: OMPL-call fallback). */
            bool usesLatticeView() const { return static_cast<bool>(lattice_); }
            /** \brief "goal unreachable" after a solve() that exhausted the search (status ABORT). */
            std::string statusReason() const override { return reason_; }

            /** \brief After setup(): why the connectivity cannot serve the objective's lattice
                (the paper's step model with more than 8 directions), or empty; solve() then
                returns ABORT with this reason. */
            std::string connectivityRefusal() const;

        protected:
            /** \brief A grid planner called \e name; A* when \e useHeuristic. */
            GridPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name, bool useHeuristic);

            /** \brief Multiplies the heuristic (1: optimal; > 1: weighted A*, bounded suboptimal). */
            double heuristicWeight_{1.0};
            /** \brief ALT landmarks asked for (0: none; GridAStar's "landmarks" parameter). */
            int landmarks_{0};
            /** \brief Whether A* of weight 1 without landmarks searches both ways instead
                (GridAStar's "bidirectional" parameter, search/Bidirectional.h). */
            bool bidirectional_{true};
            /** \brief Compute the landmark fields of the current lattice view unless held already
                (same view, same count); false if \e ptc stopped it. */
            bool ensureLandmarks(const ompl::base::PlannerTerminationCondition &ptc);

        private:
            /** \brief Cells of a query and the states they came from (detail::Endpoint). */
            using Endpoints = std::vector<std::pair<objectives::CellIndex, const ompl::base::State *>>;

            /** \brief Free the states of the planner data's search tree. */
            void freeTreeStates() const;
            /** \brief Search the lattice (the objective's view, else OMPL calls) from \e starts to \e goals. */
            detail::SearchResult search(const Endpoints &starts, const Endpoints &goals,
                                        const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief When \e wanted, the per-cell heuristic to a goal region of many cells (regionH_
                scaled by the least cost per unit length), or null without one; otherwise frees it. */
            const double *regionHeuristic(bool wanted);
            /** \brief Add the path of \e cells to the problem definition, unless it is the last
                solution, still held there. */
            ompl::base::PlannerStatus addSolution(std::vector<objectives::CellIndex> cells, const Endpoints &starts,
                                                  const Endpoints &goals);
            /** \brief Planner data: every closed cell's centre and the edge from its parent. */
            void addSearchTree(ompl::base::PlannerData &data) const;

            bool useHeuristic_;
            unsigned checkInterval_{4096};
            int connectivity_{8};  ///< 8, 16 or 32 lattice directions
            bool plannerDataTree_{false};
            std::unique_ptr<detail::LatticeCells> cells_;  ///< the space's unit cells
            objectives::LatticeViewPtr lattice_;
            std::unique_ptr<detail::Workspace> ws_;
            std::atomic<std::uint64_t> expansions_{0};
            std::atomic<std::size_t> memoryBytes_{0};
            std::string reason_;           ///< why the last solve() aborted
            std::vector<double> regionH_;  ///< per cell: distance to a goal region (A* on a GoalRegion)
            bool searched_{false};         ///< whether ws_ holds the flags of the last search
            std::vector<objectives::CellIndex> lastCells_;               ///< cells of the last solution
            const ompl::base::State *lastStart_{nullptr};                ///< its start state
            ompl::geometric::PathGeometricPtr lastPath_;                 ///< the last solution
            const ompl::base::ProblemDefinition *lastProblem_{nullptr};  ///< the problem it solves
            mutable std::vector<ompl::base::State *> treeStates_;        ///< planner data's tree, per closed cell
            std::shared_ptr<detail::LandmarkSet> landmarkSet_;  ///< ALT fields, kept across solve() and clear()
            objectives::LatticeViewPtr landmarkView_;           ///< the view they were computed on
            int landmarkCount_{0};                              ///< the count asked for then
            std::atomic<double> landmarkSeconds_{0.0};
            std::atomic<std::size_t> landmarkBytes_{0};
        };
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
