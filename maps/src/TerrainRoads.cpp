#include <terraplan/maps/TerrainRoads.h>

#include <terraplan/maps/MapError.h>

terraplan::maps::RoadMap terraplan::maps::roadsWithElevation(const RoadMap &roads, const ElevationMap &dem)
{
    if (roads.width() != dem.width() || roads.height() != dem.height())
        throw MapError(dem.source(), "DEM is " + std::to_string(dem.width()) + " x " + std::to_string(dem.height()) +
                                         " cells but road map " + roads.source() + " is " +
                                         std::to_string(roads.width()) + " x " + std::to_string(roads.height()));
    std::vector<float> w = roads.weights();
    for (std::size_t i = 0; i < w.size(); ++i)
        if (std::isnan(dem.values()[i]))
            w[i] = BLOCKED;
    // On terrain the DEM's cell size rules: grades and lengths must agree.
    RoadMap out(roads.width(), roads.height(), std::move(w), dem.cell(), roads.source());
    out.setGeoReference(roads.geoReference());
    return out;
}
