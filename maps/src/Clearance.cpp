#include <terraplan/maps/Clearance.h>

#include <terraplan/maps/DistanceTransform.h>

std::vector<float> terraplan::maps::clearanceMap(const RoadMap &map)
{
    std::vector<std::uint8_t> blocked(map.size());
    for (std::size_t i = 0; i < blocked.size(); ++i)
        blocked[i] = !map.isFreeAt(static_cast<CellIndex>(i));
    return distanceToBlocked(map.width(), map.height(), blocked, map.cell());
}
