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
                unsigned checkInterval{4096};  ///< expansions between termination checks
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
            };
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
