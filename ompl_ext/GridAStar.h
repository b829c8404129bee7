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
            of minimum cost paths, IEEE Trans. Systems Science and Cybernetics 4(2), 100-107, 1968.
            A. V. Goldberg, C. Harrelson, Computing the shortest path: A* search meets graph
            theory, SODA 2005 (ALT landmarks). */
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

            /** \brief ALT landmarks (0 = off, default; at most 64; throws ompl::Exception
                otherwise): the heuristic becomes the max of the octile bound and the landmark
                bounds (the 2 best at the start, per query), still exact. Their cost fields (one
                per landmark with symmetric edge costs, two otherwise; 4 bytes per cell each) are
                computed in setup() and kept across solve() and clear() while the objective's
                lattice view and the count stay the same; chosen by farthest-point selection from
                the cell nearest the lattice's centre (search/Landmarks.h). Their time and memory:
                planner properties "landmark preprocessing time REAL", "landmark memory bytes
                INTEGER", apart from the query's. */
            void setLandmarks(int n);
            /** \brief ALT landmarks asked for (0 = off). */
            int getLandmarks() const { return landmarks_; }

            /** \brief With weight 1, no landmarks and few goal cells (not a goal region): search
                both ways from the starts and the goals (bidirectional Dijkstra, exact, the
                heuristic unused; search/Bidirectional.h) instead of A*. Default false: on the
                paper's queries it expands 0.7-1.35x GridDijkstra's cells at 26 bytes per cell. */
            void setBidirectional(bool on) { bidirectional_ = on; }
            /** \brief Whether A* of weight 1 without landmarks searches both ways. */
            bool getBidirectional() const { return bidirectional_; }
        };
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
