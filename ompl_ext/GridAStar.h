#ifndef TERRAPLAN_OMPL_EXT_GRID_A_STAR_H
#define TERRAPLAN_OMPL_EXT_GRID_A_STAR_H

#include <terraplan/ompl_ext/GridPlanner.h>

namespace terraplan
{
    namespace ompl_ext
    {
        OMPL_CLASS_FORWARD(GridAStar);

        /** \brief A* on the 8-connected lattice of the space's cells, guided by the objective's
            admissible, consistent heuristic (w_min x octile distance): the same cost as
            GridDijkstra with fewer expansions. heuristic_weight > 1 gives weighted A* (cost at
            most that factor above the optimum). See GridPlanner.

            P. E. Hart, N. J. Nilsson, B. Raphael, A formal basis for the heuristic determination
            of minimum cost paths, IEEE Trans. Systems Science and Cybernetics 4(2), 100-107, 1968. */
        class GridAStar : public GridPlanner
        {
        public:
            /** \brief An A* planner for \e si. */
            explicit GridAStar(const ompl::base::SpaceInformationPtr &si);

            /** \brief Heuristic weight (1 = optimal; finite, >= 1: throws ompl::Exception otherwise,
                and setParam() returns false). */
            void setHeuristicWeight(double w);
            /** \brief Heuristic weight (1 = optimal). */
            double getHeuristicWeight() const { return heuristicWeight_; }
        };
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
