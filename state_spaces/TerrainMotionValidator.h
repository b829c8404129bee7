#ifndef TERRAPLAN_STATE_SPACES_TERRAIN_MOTION_VALIDATOR_H
#define TERRAPLAN_STATE_SPACES_TERRAIN_MOTION_VALIDATOR_H

#include <terraplan/maps/ElevationMap.h>
#include <terraplan/state_spaces/RasterMotionValidator.h>

namespace terraplan
{
    namespace state_spaces
    {
        /** \brief The exact raster motion check plus the terrain's grade limit: a motion is valid
            iff RasterMotionValidator accepts it and every piece of it (maps::forEachTerrainPiece:
            pieces at most one cell along either axis, bilinear z at their ends) has
            |grade| <= max_grade [rise/run]. */
        class TerrainMotionValidator : public RasterMotionValidator
        {
        public:
            /** \brief Validator over roads restricted to DEM data (maps::roadsWithElevation). */
            TerrainMotionValidator(const ompl::base::SpaceInformationPtr &si, maps::RoadMapPtr roads,
                                   maps::ElevationMapPtr dem, double maxGrade);

            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                             std::pair<ompl::base::State *, double> &lastValid) const override;

            /** \brief The grade limit [rise/run]. */
            double maxGrade() const { return maxGrade_; }

        private:
            /** \brief Fraction of the motion where the first too-steep piece starts, or 1. */
            double firstTooSteep(const ompl::base::State *s1, const ompl::base::State *s2) const;

            maps::ElevationMapPtr dem_;
            double maxGrade_;
        };
    }  // namespace state_spaces
}  // namespace terraplan

#endif
