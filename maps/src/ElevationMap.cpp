#include <terraplan/maps/ElevationMap.h>

#include <terraplan/maps/MapError.h>

#include <algorithm>
#include <limits>

terraplan::maps::ElevationMap::ElevationMap(int width, int height, std::vector<float> z, CellSize cellSize,
                                            std::string source)
    : width_(width), height_(height), z_(std::move(z)), cellSize_(cellSize), source_(std::move(source))
{
    if (width <= 0 || height <= 0)
        throw MapError(source_, "empty DEM");
    if (static_cast<std::size_t>(width) * static_cast<std::size_t>(height) != z_.size())
        throw MapError(source_, "DEM of " + std::to_string(width) + " x " + std::to_string(height) + " cells has " +
                                    std::to_string(z_.size()) + " values");
    if (!cellSize.isValid())
        throw MapError(source_, "DEM cell size must be finite and > 0 [m]");
    minZ_ = std::numeric_limits<float>::infinity();
    maxZ_ = -minZ_;
    for (float &v : z_)
    {
        if (!std::isfinite(v))
        {
            v = std::numeric_limits<float>::quiet_NaN();  // +-inf is no data too
            continue;
        }
        minZ_ = std::min(minZ_, v);
        maxZ_ = std::max(maxZ_, v);
    }
    if (minZ_ > maxZ_)
        throw MapError(source_, "DEM has no valid elevation (every cell is nodata)");
}

double terraplan::maps::ElevationMap::at(double x, double y) const
{
    // Centres are at c + 0.5: shift so that centres sit on integers, clamp to the outermost.
    const double u = std::clamp(x - 0.5, 0.0, double(width_ - 1));
    const double v = std::clamp(y - 0.5, 0.0, double(height_ - 1));
    const int x0 = std::min(static_cast<int>(u), width_ - 1);
    const int y0 = std::min(static_cast<int>(v), height_ - 1);
    const int x1 = std::min(x0 + 1, width_ - 1);
    const int y1 = std::min(y0 + 1, height_ - 1);
    const double fx = u - x0;
    const double fy = v - y0;
    // Exact at centres: a weight of zero never lets a neighbour's NaN in.
    auto term = [&](int cx, int cy, double w) { return w == 0.0 ? 0.0 : w * double(z(cx, cy)); };
    return term(x0, y0, (1 - fx) * (1 - fy)) + term(x1, y0, fx * (1 - fy)) + term(x0, y1, (1 - fx) * fy) +
           term(x1, y1, fx * fy);
}
