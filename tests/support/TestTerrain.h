#ifndef TERRAPLAN_TESTS_SUPPORT_TEST_TERRAIN_H
#define TERRAPLAN_TESTS_SUPPORT_TEST_TERRAIN_H

// Analytic terrains for the tests: a DEM sampled from z(x, y) [m] at the cell centres, and a
// terrain problem (roads restricted to DEM data, its SpaceInformation and the weighted-slope
// objective) wired as a user wires it.

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/WeightedSlopeObjective.h>

#include <ompl/base/SpaceInformation.h>

#include <limits>
#include <memory>
#include <vector>

namespace terraplan
{
    namespace test
    {
        /** \brief A w x h road map of weight 1 everywhere, \e cell m cells. */
        maps::RoadMapPtr openRoads(int w, int h, maps::CellSize cell);

        /** \brief A w x h DEM of \e cell m cells (dx x dy) holding z(X, Y) at each cell centre,
            where X, Y are the centre's coordinates in metres ((c + 0.5) dx, (r + 0.5) dy). */
        template <class Z>
        maps::ElevationMapPtr demOf(int w, int h, maps::CellSize cell, Z &&z)
        {
            std::vector<float> v;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    v.push_back(static_cast<float>(z((x + 0.5) * cell.dx, (y + 0.5) * cell.dy)));
            return std::make_shared<maps::ElevationMap>(w, h, std::move(v), cell, "dem");
        }

        /** \brief A terrain problem: \e roads restricted to the DEM's data, the terrain
            SpaceInformation with the parameters' max grade, and the weighted-slope objective. */
        /** Slope parameters k_up, k_down and max_grade. */
        inline objectives::SlopeParams slopeParams(double kUp, double kDown,
                                                   double maxGrade = std::numeric_limits<double>::infinity())
        {
            objectives::SlopeParams p;
            p.kUp = kUp;
            p.kDown = kDown;
            p.maxGrade = maxGrade;
            return p;
        }

        struct Terrain
        {
            maps::RoadMapPtr roads;
            maps::ElevationMapPtr dem;
            ompl::base::SpaceInformationPtr si;
            std::shared_ptr<objectives::WeightedSlopeObjective> opt;

            Terrain(const maps::RoadMapPtr &r, maps::ElevationMapPtr d, const objectives::SlopeParams &p);
        };
    }  // namespace test
}  // namespace terraplan

#endif
