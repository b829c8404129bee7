#include <terraplan/state_spaces/RasterProjection.h>

#include <terraplan/state_spaces/RasterStateSpace.h>

#include <algorithm>

namespace
{
    /** Projection cells per raster axis: OMPL's magic::PROJECTION_DIMENSION_SPLITS. */
    constexpr double SPLITS = 20.0;
}  // namespace

terraplan::state_spaces::RasterProjection::RasterProjection(const RasterStateSpace *space)
    : RasterProjection(space, space->width(), space->height())
{
}

terraplan::state_spaces::RasterProjection::RasterProjection(const ompl::base::StateSpace *space, int width, int height)
    : ompl::base::ProjectionEvaluator(space), width_(width), height_(height)
{
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(0, width_);
    bounds.setHigh(1, height_);
    setBounds(bounds);
}

void terraplan::state_spaces::RasterProjection::project(const ompl::base::State *state,
                                                        Eigen::Ref<Eigen::VectorXd> projection) const
{
    projection(0) = *space_->getValueAddressAtIndex(state, 0);
    projection(1) = *space_->getValueAddressAtIndex(state, 1);
}

void terraplan::state_spaces::RasterProjection::defaultCellSizes()
{
    cellSizes_ = {std::max(1.0, width_ / SPLITS), std::max(1.0, height_ / SPLITS)};
}
