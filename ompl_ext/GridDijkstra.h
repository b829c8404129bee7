#ifndef TERRAPLAN_OMPL_EXT_GRID_DIJKSTRA_H
#define TERRAPLAN_OMPL_EXT_GRID_DIJKSTRA_H

#include <terraplan/ompl_ext/GridPlanner.h>

namespace terraplan
{
    namespace ompl_ext
    {
        OMPL_CLASS_FORWARD(GridDijkstra);

        /** \brief Dijkstra's algorithm on the 8-connected lattice of the space's cells, with the
            objective's exact edge costs: the optimal lattice path. See GridPlanner.

            E. W. Dijkstra, A note on two problems in connexion with graphs, Numerische
            Mathematik 1, 269-271, 1959. */
        class GridDijkstra : public GridPlanner
        {
        public:
            /** \brief A Dijkstra planner for \e si. */
            explicit GridDijkstra(const ompl::base::SpaceInformationPtr &si);
        };
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
