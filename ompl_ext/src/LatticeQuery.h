#ifndef TERRAPLAN_OMPL_EXT_SRC_LATTICE_QUERY_H
#define TERRAPLAN_OMPL_EXT_SRC_LATTICE_QUERY_H

// What every lattice planner (GridDijkstra, GridAStar, NIACO) does around its search: the cells
// of the space, the start and goal cells of a query, and the OMPL path of a cell sequence.

#include <terraplan/objectives/LatticeView.h>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <string>
#include <utility>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            using objectives::CellIndex;

            /** The unit cells of a 2D RealVectorStateSpace: cell (x, y) is centred at
                (low + x + 0.5, low + y + 0.5); linear index y * width + x. */
            struct LatticeCells
            {
                double lowX{0.0}, lowY{0.0};
                int width{0}, height{0};

                std::size_t size() const { return static_cast<std::size_t>(width) * height; }
                /** The cell holding a state, or false when it is outside the cells. */
                bool cellOf(const ompl::base::State *s, CellIndex &c) const;
                /** Put a state at a cell's centre. */
                void centre(CellIndex c, ompl::base::State *s) const;
            };

            /** The cells of the space; false (with an OMPL_ERROR naming \e planner) unless it is a
                2D RealVectorStateSpace holding at least one unit cell. */
            bool latticeCellsOf(const ompl::base::SpaceInformationPtr &si, const std::string &planner,
                                LatticeCells &cells);

            /** A query's cell and the state it came from (null for goal-region cells). */
            using Endpoint = std::pair<CellIndex, const ompl::base::State *>;

            /** Every valid start state of \e pdef inside the cells on a free cell (\e lattice may be
                null: then every cell counts as free); warns about the others. All of them at every
                call, not only those PlannerInputStates has not handed out yet: a second solve()
                re-plans from the start states of the first and any added since. */
            std::vector<Endpoint> startCells(const ompl::base::SpaceInformationPtr &si,
                                             const ompl::base::ProblemDefinition &pdef, const LatticeCells &cells,
                                             const objectives::LatticeView *lattice, const std::string &planner);

            /** Goals given as states (GoalState, GoalStates) are their cells; any other goal is
                every free cell whose centre is valid and satisfies it. For a GoalRegion that is
                not a set of states, \e regionDistance (if given) receives per cell
                max(0, distanceGoal(centre) - threshold): a lower bound of the Euclidean distance
                from the centre to any state satisfying the goal [state-space units]; left empty
                for other goals. */
            std::vector<Endpoint> goalCells(const ompl::base::SpaceInformationPtr &si, const ompl::base::Goal *goal,
                                            const LatticeCells &cells, const objectives::LatticeView *lattice,
                                            std::vector<double> *regionDistance = nullptr);

            /** Whether \e goal is given as states (GoalState, GoalStates). */
            bool goalIsStates(const ompl::base::Goal *goal);

            /** The log line of a goal without goal cells: states outside the lattice or blocked,
                or a region in which no free cell's centre lies. */
            std::string noGoalMessage(const ompl::base::Goal *goal);

            /** The path of a cell sequence: the actual start state when it is off its cell's centre,
                the centres (collinear runs merged: the same cells are crossed either way), the
                actual goal state of the last cell when it is off-centre. Never fewer than two
                states (a zero-length motion when start and goal share a cell). */
            ompl::geometric::PathGeometricPtr latticePath(const ompl::base::SpaceInformationPtr &si,
                                                          const LatticeCells &cells, const std::vector<CellIndex> &path,
                                                          const ompl::base::State *startState,
                                                          const std::vector<Endpoint> &goals);

            /** Goals beyond this many cells are searched without a heuristic (a min over all of
                them per push would cost more than it saves). */
            constexpr std::size_t MAX_HEURISTIC_GOALS = 16;
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
