#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_SEARCH_REQUEST_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_SEARCH_REQUEST_H

// What the lattice search (search/GridSearch.h) is asked for and what it answers, in cells.

#include <terraplan/objectives/LatticeView.h>

#include <cstdint>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            using objectives::CellIndex;

            struct LandmarkHeuristic;  // search/Landmarks.h

            /** What a search asks for: start and goal cells of a width x height lattice. */
            struct SearchRequest
            {
                int width{0};
                int height{0};
                std::vector<CellIndex> starts;
                std::vector<CellIndex> goals;  ///< cells flagged GOAL
                bool useHeuristic{false};
                /** Per cell, an admissible and consistent lower bound of the cost to the goal
                    (a goal region's), used instead of the kernel's heuristic to the goal cells;
                    null: the kernel's. */
                const double *cellHeuristic{nullptr};
                double heuristicWeight{1.0};
                /** ALT landmarks (search/Landmarks.h) whose bound joins the heuristic (the max of
                    both), or null. */
                const LandmarkHeuristic *landmarks{nullptr};
                /** How far the heuristic may break consistency over one edge [cost]: h(a) - h(b)
                    <= edge(a, b) + this (the float rounding of landmark fields); the search
                    weakens the heuristic to make up for it (search/GridSearch.h). */
                double heuristicExcess{0.0};
                unsigned checkInterval{4096};  ///< expansions between termination checks
                /** Search both ways (search/Bidirectional.h; kernels with a positive least edge
                    cost only), ignoring the heuristic. */
                bool bidirectional{false};
            };

            enum class Outcome
            {
                FOUND,
                EXHAUSTED,
                TERMINATED
            };

            /** What a search found. */
            struct SearchResult
            {
                Outcome outcome{Outcome::EXHAUSTED};
                CellIndex goal{0};
                double cost{0.0};
                std::uint64_t expansions{0};
                /** The cells from a start to the goal when the search traced them itself
                    (bidirectional); empty: trace the flags (tracePath). */
                std::vector<CellIndex> path;
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
