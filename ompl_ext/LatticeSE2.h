#ifndef TERRAPLAN_OMPL_EXT_LATTICE_SE2_H
#define TERRAPLAN_OMPL_EXT_LATTICE_SE2_H

#include <terraplan/ompl_ext/StatusReason.h>

#include <ompl/base/Planner.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace lattice
            {
                struct Search;
            }
        }  // namespace detail

        /** \brief An SE(2) state-lattice planner for the vehicle problems (issue 16): A* over the
            lattice states (cell centre, heading index k of K) with the vehicle's motion primitives
            (state_spaces::MotionPrimitives: the space's own Dubins or Reeds-Shepp curves between
            lattice states), valid by table when their swept footprint cells are free, costed by
            table (objectives::PrimitiveCostTable, equal to VehicleRoadObjective::motionCost).

            Problems: a vehicle space (state_spaces::VehicleSpace) with the VehicleRoadObjective.
            Any other space is refused at setup() with one message, and solve() returns
            INVALID_START (as GridPlanner refuses SE(2)); any other objective (the terrain's
            VehicleSlopeObjective included) is refused the same way and solve() returns ABORT.

            Start and goal: states anywhere (GoalState or GoalStates). A start that is a lattice
            state (cell centre, lattice heading) is searched from; any other is joined by the
            space's curves to every lattice state whose cell centre lies within half the
            shot_radius, each costed exactly (motionCost) and checked (checkMotion) when it comes
            out of the open set. From
            every expanded state whose cell centre lies within shot_radius of a goal the planner
            tries the curve to the goal (analytic expansion), costed exactly and checked when it
            comes out of the open set; the search stops when a solution comes out of the open set,
            i.e. when its cost is <= the least f of the open set: optimal over the lattice plus
            these shots when heuristic_weight is 1.

            Heuristic h(s) = max(w_min x L(s), field(cell of s)), L the straight distance to the
            goal [m] (or, with curve_heuristic, the space's curve length): the first bounds any
            path's cost because no path s -> goal is shorter than either and every metre costs at
            least w_min (x the reverse factor >= 1 when reversing); the second is the 2D lower-bound
            field (ompl_ext/src/lattice/LowerBoundField.h), the cost of the relaxed problem without
            headings, seeded with every cell a final shot may start from at the radial lower bound
            of a curve from its centre to the goal (radialLowerBounds): every lattice path to a
            goal reaches such a cell and then pays at least that. Both are lower bounds, so is
            their maximum. States whose field is +inf are not queued.

            Life cycle as GridPlanner: solve() again without clear() returns the same solution (at
            once when the problem's start states, goal and the parameters are unchanged) and does
            not add it twice; the termination condition is checked every check_interval
            expansions; statusReason() says why a solve() aborted; getPlannerData() gives the
            solution and, with planner_data_tree, every closed state and the edge from its parent.

            Working memory: 7 bytes per lattice state (bytesPerState()), W x H x K states,
            allocated at the first solve(), plus the queue, the primitives, the cost table and the
            field (memoryBytes()). */
        class LatticeSE2 : public ompl::base::Planner, public StatusReason
        {
        public:
            /** \brief The planner for the problems of \e si. */
            explicit LatticeSE2(const ompl::base::SpaceInformationPtr &si);
            ~LatticeSE2() override;

            void setup() override;
            using ompl::base::Planner::solve;  // keep solve(double seconds) visible
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            void clear() override;
            void getPlannerData(ompl::base::PlannerData &data) const override;

            /** \brief Headings K of the lattice (4 to 360; 16 by default, 72 for fine work);
                throws ompl::Exception otherwise. Takes effect at the next setup(). */
            void setHeadings(unsigned k);
            /** \brief Headings K of the lattice. */
            unsigned getHeadings() const { return headings_; }
            /** \brief Multiplies the heuristic (1 to 1e6; 1: optimal over the lattice; > 1: weighted
                A*, within that factor of it); throws ompl::Exception outside that range (a larger
                weight would overflow the keys to +infinity). */
            void setHeuristicWeight(double w);
            /** \brief The heuristic's weight. */
            double getHeuristicWeight() const { return heuristicWeight_; }
            /** \brief Radius of the analytic shots [m] (>= 0; 0: automatic, 2 turning radii):
                lattice states this close to the goal try the curve to it, and an off-lattice start
                joins the lattice states this close to it. */
            void setShotRadius(double metres);
            /** \brief Radius of the analytic shots [m] (0: automatic). */
            double getShotRadius() const { return shotRadius_; }
            /** \brief The radius the planner uses [m] (automatic: 2 turning radii). */
            double shotRadiusUsed() const;
            /** \brief A primitives file to read instead of generating the primitives (empty:
                generate; state_spaces/MotionPrimitives.h documents the format). On a vehicle
                space the file is read at once, and a file that cannot be read or does not fit the
                space throws ompl::Exception with the reader's FILE:LINE message (so a bad file is
                refused when the parameter is set); it is read again at setup(). */
            void setPrimitivesFile(const std::string &file);
            /** \brief The primitives file (empty: generated). */
            const std::string &getPrimitivesFile() const { return primitivesFile_; }
            /** \brief Expansions between checks of the termination condition (>= 1). */
            void setCheckInterval(unsigned n);
            /** \brief Expansions between checks of the termination condition. */
            unsigned getCheckInterval() const { return checkInterval_; }
            /** \brief Whether the heuristic's length term is the space's curve length to the
                goal (Dubins or Reeds-Shepp: tighter near the goal, about 10 us per generated state)
                or the straight distance (false, the default: a few ns; the field dominates away
                from the goal). Both are lower bounds of any path's length. */
            void setCurveHeuristic(bool on) { curveHeuristic_ = on; }
            /** \brief Whether the heuristic uses the curve length. */
            bool getCurveHeuristic() const { return curveHeuristic_; }
            /** \brief Whether a primitive the table rejects only for a cell its footprint may
                merely graze (a blocked cell of its swept superset, MotionPrimitive::swept, but none
                of the cells it surely overlaps, lattice/SureCells.h) is asked to the oracle,
                checkMotion (true: the lattice is then exactly the oracle's; FCL calls cost ~10x
                the search on road maps), or rejected (false, the default: table look-ups only,
                valid by construction, possibly dearer than the oracle's lattice optimum). */
            void setExactValidity(bool on) { exactValidity_ = on; }
            /** \brief Whether grazing primitives are asked to the oracle. */
            bool getExactValidity() const { return exactValidity_; }
            /** \brief Whether getPlannerData() adds the search tree (closed states, parent edges). */
            void setPlannerDataTree(bool on) { plannerDataTree_ = on; }
            /** \brief Whether getPlannerData() adds the search tree. */
            bool getPlannerDataTree() const { return plannerDataTree_; }

            /** \brief Lattice states expanded by the last solve(). */
            std::uint64_t expansions() const { return expansions_.load(); }
            /** \brief Analytic shots costed by the last solve() (start joins and goal shots). */
            std::uint64_t shots() const { return shots_.load(); }
            /** \brief Grazing primitives the last solve() asked the oracle about (exact_validity). */
            std::uint64_t oracleChecks() const { return oracleChecks_.load(); }
            /** \brief The planner's own working memory [bytes]: state arrays, queue, primitives,
                cost table, field. */
            std::size_t memoryBytes() const { return memoryBytes_.load(); }
            /** \brief Bytes per lattice state of the search arrays (7). */
            static constexpr std::size_t bytesPerState() { return 7; }
            /** \brief Cost of the last solution (+inf when none). */
            double bestCost() const { return bestCost_.load(); }
            /** \brief Motion primitives in use after setup() (0 before). */
            std::size_t primitiveCount() const;
            /** \brief Why the last solve() aborted ("goal unreachable", or a refusal), else empty. */
            std::string statusReason() const override { return reason_; }
            /** \brief After setup(): why this planner cannot serve the problem (not a vehicle
                space, or not the VehicleRoadObjective), or empty. */
            std::string refusal() const;

        private:
            /** \brief Free the states of the planner data's search tree. */
            void freeTreeStates() const;

            unsigned headings_{16};
            double heuristicWeight_{1.0};
            double shotRadius_{0.0};
            std::string primitivesFile_;
            unsigned checkInterval_{4096};
            bool plannerDataTree_{false};
            bool exactValidity_{false};
            bool curveHeuristic_{false};
            std::unique_ptr<detail::lattice::Search> search_;
            std::atomic<std::uint64_t> expansions_{0};
            std::atomic<std::uint64_t> shots_{0};
            std::atomic<std::uint64_t> oracleChecks_{0};
            std::atomic<std::size_t> memoryBytes_{0};
            std::atomic<double> bestCost_{0.0};
            std::string reason_;
            mutable std::vector<ompl::base::State *> treeStates_;
        };
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
