#include "apps/MapInput.h"

#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>

#include <stdexcept>

terraplan::maps::RoadMapPtr terraplan::apps::loadMap(const MapInput &in)
{
    if (in.map.empty() && in.mask.empty())
        throw std::invalid_argument("give --map FILE (weights) or --mask FILE (road mask), or both");
    if (!in.map.empty())
    {
        if (in.weight || !in.weights.empty())
            throw std::invalid_argument("--weight and --weights go with --mask alone, not with --map");
        auto map = !in.legend.empty()
                       ? maps::loadColourMap(in.map, maps::Legend::byName(in.legend), in.cellSize, in.limits)
                       : maps::loadWeightRaster(in.map, in.noData, in.cellSize, in.limits);
        // --map gives the weights, --mask (if any) the road cells.
        return std::make_shared<maps::RoadMap>(in.mask.empty() ? std::move(map)
                                                               : maps::applyMask(map, in.mask, in.limits));
    }
    if (!in.legend.empty())
        throw std::invalid_argument("--legend goes with --map, not --mask");
    if (in.weight && !in.weights.empty())
        throw std::invalid_argument("give --weight W or --weights FILE with --mask, not both");
    if (!in.weights.empty())
        return std::make_shared<maps::RoadMap>(
            maps::loadMaskMap(in.mask, in.weights, in.noData, in.cellSize, in.limits));
    return std::make_shared<maps::RoadMap>(maps::loadMaskMap(in.mask, in.weight.value_or(1.f), in.cellSize, in.limits));
}
