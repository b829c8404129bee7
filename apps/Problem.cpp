#include "apps/Problem.h"

#include "apps/Phase.h"
#include "maps/TerrainRoads.h"
#include "objectives/RoadCostObjective.h"
#include "objectives/WeightedSlopeObjective.h"
#include "state_spaces/RoadSpace.h"
#include "state_spaces/TerrainSpace.h"

#include <stdexcept>

namespace
{
    /** The files a map input names, for messages. */
    std::string filesOf(const terraplan::apps::MapInput &in)
    {
        std::string files;
        for (const auto *f : {&in.map, &in.mask, &in.weights})
            if (!f->empty())
                files += (files.empty() ? "" : " + ") + *f;
        return files;
    }
}  // namespace

terraplan::apps::Problem terraplan::apps::buildProblem(const ProblemSpec &spec)
{
    Problem p;
    const Phase loading("loading the road map " + filesOf(spec.map));
    auto roads = loadMap(spec.map);
    if (spec.dem.empty())
    {
        p.model = spec.cost.empty() ? "exact" : spec.cost;
        if (p.model == "slope")
            throw std::invalid_argument("--cost slope needs a DEM (--dem FILE)");
        p.roads = roads;
        p.si = state_spaces::makeRoadSpaceInformation(p.roads);
        p.objective =
            std::make_shared<objectives::RoadCostObjective>(p.si, p.roads, objectives::costModelFromString(p.model));
        return p;
    }
    p.model = spec.cost.empty() ? "slope" : spec.cost;
    if (p.model != "slope")
        throw std::invalid_argument("with --dem the cost is 'slope' (got --cost " + p.model +
                                    "); the paper's '3D' cost is a legend on its grey raster: see the README");
    spec.slope.check();
    maps::DemOptions demOptions = spec.demOptions;
    demOptions.cellSize = spec.map.cellSize;
    demOptions.limits = spec.map.limits;
    const Phase loadingDem("loading the DEM " + spec.dem);
    const auto dem = maps::loadElevationMap(spec.dem, demOptions);
    auto aligned = std::make_shared<maps::ElevationMap>(maps::alignToRoads(dem, *roads, &p.note));
    p.dem = aligned;
    p.roads = std::make_shared<maps::RoadMap>(maps::roadsWithElevation(*roads, *aligned));
    p.si = state_spaces::makeTerrainSpaceInformation(p.roads, p.dem, spec.slope.maxGrade);
    p.objective = std::make_shared<objectives::WeightedSlopeObjective>(p.si, p.roads, p.dem, spec.slope);
    return p;
}

terraplan::objectives::PathScore terraplan::apps::Problem::score(const std::vector<std::array<double, 2>> &points) const
{
    auto s = objectives::scorePath(*roads, points);
    if (dem)
    {
        const auto &params = static_cast<const objectives::WeightedSlopeObjective &>(*objective).params();
        s.exact = 0.0;
        for (std::size_t i = 1; i < points.size(); ++i)
            s.exact += objectives::weightedSlopeSegmentCost(*roads, *dem, params, points[i - 1][0], points[i - 1][1],
                                                            points[i][0], points[i][1]);
    }
    return s;
}

std::string terraplan::apps::Problem::costDescription() const
{
    return dem ? "weighted slope [weight x m]" : "exact line integral [weight x m]";
}
