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
            whose distance includes the elevation change: sqrt(dx^2 + dy^2 + (dz / cell size)^2)
            [cells]. It is a metric (the Euclidean distance of the points lifted onto the
            terrain surface), so nearest-neighbour structures stay correct. */
        class TerrainStateSpace : public RasterStateSpace
        {
        public:
            /** \brief The space over a DEM's grid. */
            explicit TerrainStateSpace(maps::ElevationMapPtr dem);

            /** \brief Elevation of a state [m] (NaN where the DEM has no data). */
            double elevation(const ompl::base::State *state) const;
            /** \brief Distance including the elevation change [cells]. */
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
