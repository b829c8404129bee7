#ifndef TERRAPLAN_TESTS_SUPPORT_BRUTE_FORCE_H
#define TERRAPLAN_TESTS_SUPPORT_BRUTE_FORCE_H

// An independent reference: Bellman-Ford over the 8-connected lattice, with edge costs written
// straight from the cost definitions (not through the lattice view).

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/RoadCost.h>
#include <terraplan/objectives/SlopeModel.h>

#include <vector>

namespace terraplan
{
    namespace test
    {
        /** \brief Optimal lattice cost from cell (sx, sy) to (gx, gy), or +inf if unreachable. Edge
            lengths [m] from the map's cells: E-W dx, N-S dy, diagonal hypot(dx, dy). */
        double bellmanFord(const maps::RoadMap &map, objectives::CostModel model, int sx, int sy, int gx, int gy);

        /** \brief The same for the weighted-slope cost on terrain: edge = road line integral x
            (1 + k_up g+ + k_down g-) sqrt(1 + g^2), g = dz / run, edges steeper than max_grade
            and cells without data excluded; runs [m] from the DEM's cells. */
        double bellmanFordSlope(const maps::RoadMap &map, const maps::ElevationMap &dem,
                                const objectives::SlopeParams &params, int sx, int sy, int gx, int gy);

        /** \brief Per cell (index y * width + x), the optimal lattice cost from it to (gx, gy)
            (+inf if it cannot get there): what an admissible heuristic must never exceed. */
        std::vector<double> costsToGo(const maps::RoadMap &map, objectives::CostModel model, int gx, int gy);

        /** \brief The same for the weighted-slope cost (bellmanFordSlope's edges). */
        std::vector<double> costsToGoSlope(const maps::RoadMap &map, const maps::ElevationMap &dem,
                                           const objectives::SlopeParams &params, int gx, int gy);
    }  // namespace test
}  // namespace terraplan

#endif
