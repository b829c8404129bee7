#ifndef TERRAPLAN_OMPL_EXT_SRC_LATTICE_PROBLEM_H
#define TERRAPLAN_OMPL_EXT_SRC_LATTICE_PROBLEM_H

// The OMPL side that GridPlanner and NIACO share around their searches: in setup(), whether the
// space is the 2D lattice they search (a vehicle's SE(2) space is not) and whether the objective's
// lattice view fits the space's cells; after a search, adding the cell path to the
// problem definition as a solution (once).

#include <terraplan/ompl_ext/src/LatticeQuery.h>

#include <ompl/base/Cost.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

#include <string>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** How the problem's optimization objective offers a lattice view of the space's cells. */
            enum class LatticeFit
            {
                NONE,      ///< no objective, or not an objectives::LatticeObjective
                MISMATCH,  ///< a LatticeObjective without a view, or one of another size or origin
                MATCH      ///< a view of exactly the cells (origin 0, 0)
            };

            /** Empty when \e si's space is one the lattice planners search (a 2D
                RealVectorStateSpace, such as RasterStateSpace); else why \e planner refuses it, one
                line: "GridDijkstra plans for a point robot on the 2D lattice; ..." naming the space
                (for a vehicle's SE(2) space: the vehicle, and the planners to use instead). */
            std::string latticeRefusal(const ompl::base::SpaceInformationPtr &si, const std::string &planner);

            /** The lattice view of \e pdef's objective when it fits \e cells (else \e view is reset). */
            LatticeFit matchLatticeView(const ompl::base::ProblemDefinitionPtr &pdef, const LatticeCells &cells,
                                        objectives::LatticeViewPtr &view);

            /** A solution added by addLatticeSolution(). */
            struct LatticeSolution
            {
                ompl::geometric::PathGeometricPtr path;
                ompl::base::Cost cost;  ///< under the problem's objective
            };

            /** Adds the path of the cell sequence \e cellPath (see latticePath()) to \e pdef as
                \e planner's solution, optimized for its objective. Every segment is checked with
                checkMotion first: lattice edges are valid by construction, checking the few segments
                of the answer is cheap, proves it, and makes the benchmark's "valid segment fraction"
                report the truth; an invalid one is logged as an error. */
            LatticeSolution addLatticeSolution(const ompl::base::SpaceInformationPtr &si,
                                               ompl::base::ProblemDefinition &pdef, const LatticeCells &cells,
                                               const std::vector<CellIndex> &cellPath,
                                               const ompl::base::State *startState, const std::vector<Endpoint> &goals,
                                               const std::string &planner);

            /** Whether \e pdef still holds \e path (a solution added earlier) among its solutions. */
            bool holdsSolution(const ompl::base::ProblemDefinition &pdef,
                               const ompl::geometric::PathGeometricPtr &path);
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
