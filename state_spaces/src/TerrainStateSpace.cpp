#include <terraplan/state_spaces/TerrainStateSpace.h>

#include <algorithm>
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

namespace
{
    /** The unit of the space's distances [m]: the shorter side of a cell. */
    double unitOf(const terraplan::maps::CellSize &cell)
    {
        return std::min(cell.dx, cell.dy);
    }
}  // namespace

double terraplan::state_spaces::TerrainStateSpace::distance(const ompl::base::State *a,
                                                            const ompl::base::State *b) const
{
    const auto *p = a->as<StateType>();
    const auto *q = b->as<StateType>();
    // Each axis in units of the shorter cell side u = min(dx, dy): x by dx / u, y by dy / u, z by
    // 1 / u. On a square cell dx / u = dy / u = 1 exactly, so square maps keep every digit.
    const maps::CellSize &cell = dem_->cell();
    const double u = unitOf(cell);
    const double dx = (q->values[0] - p->values[0]) * (cell.dx / u);
    const double dy = (q->values[1] - p->values[1]) * (cell.dy / u);
    double dz = (elevation(b) - elevation(a)) / u;
    if (std::isnan(dz))
        dz = 0.0;  // no data: the planar part still orders neighbours sensibly
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double terraplan::state_spaces::TerrainStateSpace::getMaximumExtent() const
{
    const maps::CellSize &cell = dem_->cell();
    const double u = unitOf(cell);
    const double dx = double(width()) * (cell.dx / u);
    const double dy = double(height()) * (cell.dy / u);
    const double dz = (double(dem_->maxZ()) - double(dem_->minZ())) / u;
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}
