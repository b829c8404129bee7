#include <terraplan/state_spaces/RasterStateSpace.h>

#include <terraplan/state_spaces/RasterProjection.h>

#include <ompl/util/Exception.h>

terraplan::state_spaces::RasterStateSpace::RasterStateSpace(int width, int height)
    : ompl::base::RealVectorStateSpace(2), width_(width), height_(height)
{
    if (width <= 0 || height <= 0)
        throw ompl::Exception("RasterStateSpace", "raster must have at least one cell");
    setName("Raster" + getName());
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(0, 0.0);
    bounds.setHigh(0, width);
    bounds.setLow(1, 0.0);
    bounds.setHigh(1, height);
    setBounds(bounds);
    setDimensionName(0, "x");
    setDimensionName(1, "y");
}

void terraplan::state_spaces::RasterStateSpace::registerProjections()
{
    registerDefaultProjection(std::make_shared<RasterProjection>(this));
}
