#include <terraplan/maps/RoadMap.h>

#include <terraplan/maps/MapError.h>

#include <cmath>
#include <sstream>

terraplan::maps::RoadMap::RoadMap(int width, int height, std::vector<float> weights, CellSize cellSize,
                                  std::string source)
    : width_(width), height_(height), weights_(std::move(weights)), cellSize_(cellSize), source_(std::move(source))
{
    if (width <= 0 || height <= 0)
        throw MapError(source_, "empty map (" + std::to_string(width) + " x " + std::to_string(height) + " cells)");
    if (static_cast<std::size_t>(width) * static_cast<std::size_t>(height) != weights_.size())
        throw MapError(source_, "map of " + std::to_string(width) + " x " + std::to_string(height) + " cells has " +
                                    std::to_string(weights_.size()) + " weights");
    if (!cellSize.isValid())
        throw MapError(source_, "cell size must be finite and > 0, got " + std::to_string(cellSize.dx) + " x " +
                                    std::to_string(cellSize.dy) + " m");
    for (std::size_t i = 0; i < weights_.size(); ++i)
    {
        const float w = weights_[i];
        if (w == BLOCKED)
            continue;
        if (!(w > 0.f) || !std::isfinite(w))
        {
            std::ostringstream msg;
            msg << "weight at pixel (" << i % width << ", " << i / width << ") is " << w
                << "; weights must be finite and > 0";
            throw MapError(source_, msg.str());
        }
        ++freeCount_;
        minWeight_ = std::min(minWeight_, w);
        maxWeight_ = std::max(maxWeight_, w);
    }
    if (freeCount_ == 0)
        throw MapError(source_, "every cell is blocked");
}
