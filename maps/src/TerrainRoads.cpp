#include <terraplan/maps/TerrainRoads.h>

#include <terraplan/maps/MapError.h>

terraplan::maps::RoadMap terraplan::maps::roadsWithElevation(const RoadMap &roads, const ElevationMap &dem)
{
    if (roads.width() != dem.width() || roads.height() != dem.height())
        throw MapError(dem.source(), "DEM is " + std::to_string(dem.width()) + " x " + std::to_string(dem.height()) +
                                         " cells but road map " + roads.source() + " is " +
                                         std::to_string(roads.width()) + " x " + std::to_string(roads.height()));
    const auto &z = dem.values();
    // On terrain the DEM's cell size rules: grades and lengths must agree.
    RoadMap out = roads.withBlocked([&](std::size_t i) { return std::isnan(z[i]); }, dem.cell(), roads.source());
    out.setGeoReference(roads.geoReference());
    return out;
}
