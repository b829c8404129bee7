#include <terraplan/state_spaces/TerrainStateSpace.h>

#include <cmath>

terraplan::state_spaces::TerrainStateSpace::TerrainStateSpace(maps::ElevationMapPtr dem)
    : RasterStateSpace(dem->width(), dem->height()), dem_(std::move(dem))
{
    setName("Terrain" + getName());
}

double terraplan::state_spaces::TerrainStateSpace::elevation(const ompl::base::State *state) const
{
    const auto *s = state->as<StateType>();
    return dem_->at(s->values[0], s->values[1]);
}

double terraplan::state_spaces::TerrainStateSpace::distance(const ompl::base::State *a,
                                                            const ompl::base::State *b) const
{
    const auto *p = a->as<StateType>();
    const auto *q = b->as<StateType>();
    const double dx = q->values[0] - p->values[0];
    const double dy = q->values[1] - p->values[1];
    double dz = (elevation(b) - elevation(a)) / dem_->cellSize();
    if (std::isnan(dz))
        dz = 0.0;  // no data: the planar part still orders neighbours sensibly
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double terraplan::state_spaces::TerrainStateSpace::getMaximumExtent() const
{
    const double dz = (double(dem_->maxZ()) - double(dem_->minZ())) / dem_->cellSize();
    return std::sqrt(double(width()) * width() + double(height()) * height() + dz * dz);
}
