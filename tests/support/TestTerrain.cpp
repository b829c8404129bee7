#include "tests/support/TestTerrain.h"

#include <terraplan/maps/TerrainRoads.h>
#include <terraplan/state_spaces/TerrainSpaceInformation.h>

terraplan::maps::RoadMapPtr terraplan::test::openRoads(int w, int h, maps::CellSize cell)
{
    return std::make_shared<maps::RoadMap>(w, h, std::vector<float>(std::size_t(w) * h, 1.f), cell, "open");
}

terraplan::test::Terrain::Terrain(const maps::RoadMapPtr &r, maps::ElevationMapPtr d, const objectives::SlopeParams &p)
    : dem(std::move(d))
{
    roads = std::make_shared<maps::RoadMap>(maps::roadsWithElevation(*r, *dem));
    si = state_spaces::makeTerrainSpaceInformation(roads, dem, p.maxGrade);
    opt = std::make_shared<objectives::WeightedSlopeObjective>(si, roads, dem, p);
}
