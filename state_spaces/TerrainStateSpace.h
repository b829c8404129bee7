#ifndef TERRAPLAN_STATE_SPACES_TERRAIN_STATE_SPACE_H
#define TERRAPLAN_STATE_SPACES_TERRAIN_STATE_SPACE_H

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/state_spaces/RasterStateSpace.h>

namespace terraplan
{
    namespace state_spaces
    {
        OMPL_CLASS_FORWARD(TerrainStateSpace);

        /** \brief A RasterStateSpace whose states know their elevation (the DEM's bilinear z) and
            whose distance is the Euclidean distance [m] of the points lifted onto the terrain,
            divided by the shorter cell side u = min(dx, dy): sqrt((X dx)^2 + (Y dy)^2 + Z^2) / u
            for a displacement of (X, Y) cells climbing Z [m]. On square cells it is
            sqrt(X^2 + Y^2 + (Z / side)^2) [cells], as it always was (so OMPL's ranges, which
            are fractions of the extent, keep their meaning in cells). It is a metric, so
            nearest-neighbour structures stay correct, and distance x u is a lower bound of any
            path's length over the terrain [m] (what the goal-region heuristics use). */
        class TerrainStateSpace : public RasterStateSpace
        {
        public:
            /** \brief The space over a DEM's grid. */
            explicit TerrainStateSpace(maps::ElevationMapPtr dem);

            /** \brief Elevation of a state [m] (NaN where the DEM has no data). */
            double elevation(const ompl::base::State *state) const;
            /** \brief Distance including the elevation change [units of min(dx, dy)]. */
            double distance(const ompl::base::State *a, const ompl::base::State *b) const override;
            /** \brief Largest distance between two states of the space. */
            double getMaximumExtent() const override;
            /** \brief The DEM. */
            const maps::ElevationMapPtr &dem() const { return dem_; }

        private:
            maps::ElevationMapPtr dem_;
        };
    }  // namespace state_spaces
}  // namespace terraplan

#endif
