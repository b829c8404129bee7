#include <terraplan/state_spaces/TerrainMotionValidator.h>

#include <terraplan/maps/TerrainPieces.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include <cmath>

terraplan::state_spaces::TerrainMotionValidator::TerrainMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                                        maps::RoadMapPtr roads,
                                                                        maps::ElevationMapPtr dem, double maxGrade)
    : RasterMotionValidator(si, std::move(roads)), dem_(std::move(dem)), maxGrade_(maxGrade)
{
    if (!dem_)
        throw ompl::Exception("TerrainMotionValidator", "no DEM");
    if (!(maxGrade_ > 0.0))
        throw ompl::Exception("TerrainMotionValidator", "max grade must be > 0 (rise/run)");
}

double terraplan::state_spaces::TerrainMotionValidator::firstTooSteep(const ompl::base::State *s1,
                                                                      const ompl::base::State *s2) const
{
    const auto *a = s1->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    const auto *b = s2->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double len2 = dx * dx + dy * dy;
    double at = 1.0;
    maps::forEachTerrainPiece(*dem_, a[0], a[1], b[0], b[1],
                              [&](double xa, double ya, double, double, double g)
                              {
                                  if (!(std::abs(g) <= maxGrade_))  // NaN (no data) fails too
                                  {
                                      at = len2 > 0.0 ? ((xa - a[0]) * dx + (ya - a[1]) * dy) / len2 : 0.0;
                                      return false;
                                  }
                                  return true;
                              });
    return at;
}

bool terraplan::state_spaces::TerrainMotionValidator::checkMotion(const ompl::base::State *s1,
                                                                  const ompl::base::State *s2) const
{
    if (!RasterMotionValidator::checkMotion(s1, s2))
        return false;
    if (firstTooSteep(s1, s2) >= 1.0)
        return true;
    --valid_;  // the base counted it valid
    ++invalid_;
    return false;
}

bool terraplan::state_spaces::TerrainMotionValidator::checkMotion(
    const ompl::base::State *s1, const ompl::base::State *s2, std::pair<ompl::base::State *, double> &lastValid) const
{
    const double steep = firstTooSteep(s1, s2);
    const bool rasterOk = RasterMotionValidator::checkMotion(s1, s2, lastValid);
    if (steep >= 1.0)
        return rasterOk;
    if (rasterOk)
    {
        --valid_;
        ++invalid_;
        lastValid.second = 1.0;
    }
    if (steep < lastValid.second)
    {
        // The last valid point is the start of the first too-steep piece (its start is valid:
        // every earlier piece passed, and the raster check passed up to there).
        lastValid.second = steep;
        if (lastValid.first)
            si_->getStateSpace()->interpolate(s1, s2, steep, lastValid.first);
    }
    return false;
}
