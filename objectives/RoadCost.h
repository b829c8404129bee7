#ifndef TERRAPLAN_OBJECTIVES_ROAD_COST_H
#define TERRAPLAN_OBJECTIVES_ROAD_COST_H

#include <terraplan/maps/RoadMap.h>

#include <array>
#include <string>
#include <vector>

namespace terraplan
{
    namespace objectives
    {
        /** \brief The two ways a path over a road map is scored. */
        enum class CostModel
        {
            EXACT,  ///< line integral of the weight along the path [weight x m]
            PAPER   ///< the paper's step model over the chain of cells the path crosses [weight x steps]
        };

        /** \brief "exact" or "paper". */
        std::string toString(CostModel m);
        /** \brief Parse "exact" or "paper"; throws std::invalid_argument otherwise. */
        CostModel costModelFromString(const std::string &s);

        /** \brief Exact line integral of the weight along the segment [weight x m]:
            sum over crossed cells of w x length inside x cell size; infinite if it crosses a
            blocked cell or leaves the map. */
        double exactSegmentCost(const maps::RoadMap &map, double x0, double y0, double x1, double y1);

        /** \brief The paper's step model along the segment: the chain of cells is the start
            point's cell, the cells the segment crosses, then the end point's cell (consecutive
            repeats dropped); each step into a cell b costs w(b), times 1.4 when diagonal (an exact
            corner pass). The first cell is not charged, so costs add up along a path. Infinite
            on a blocked or outside cell. */
        double paperSegmentCost(const maps::RoadMap &map, double x0, double y0, double x1, double y1);

        /** \brief A path's score in both models. */
        struct PathScore
        {
            double exact{0.0};       ///< line integral [weight x m]
            double paper{0.0};       ///< paper step model (start cell not charged)
            std::size_t cells{0};    ///< cells in the path's chain, start cell included
            float startWeight{0.f};  ///< w(start cell): the paper's printed costs add it once
        };

        /** \brief Score a polyline of continuous pixel coordinates in both models. */
        PathScore scorePath(const maps::RoadMap &map, const std::vector<std::array<double, 2>> &points);
    }  // namespace objectives
}  // namespace terraplan

#endif
