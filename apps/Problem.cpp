#include "apps/Problem.h"

#include "apps/Phase.h"
#include "apps/PointText.h"
#include "apps/VehicleProblem.h"
#include "apps/WarpInput.h"
#include <terraplan/maps/GdalMessages.h>
#include <terraplan/maps/TerrainRoads.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/objectives/WeightedSlopeObjective.h>
#include <terraplan/state_spaces/RoadSpace.h>
#include <terraplan/state_spaces/TerrainSpaceInformation.h>

#include <cmath>
#include <memory>
#include <new>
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

    /** The GDAL messages kept while the maps loaded (see maps::routeGdalMessages), as one text. */
    std::string gdalNotes()
    {
        std::string text;
        for (const auto &m : terraplan::maps::takeGdalMessages())
            text += (text.empty() ? "" : "; ") + m;
        return text;
    }

    terraplan::apps::Problem loadProblem(const terraplan::apps::ProblemSpec &spec)
    {
        using namespace terraplan;
        using namespace terraplan::apps;
        Problem p;
        p.vehicle = spec.vehicle;
        const Phase loading("loading the road map " + filesOf(spec.map));
        auto roads = loadMap(spec.map);
        if (spec.dem.empty())
        {
            p.model = spec.cost.empty() ? "exact" : spec.cost;
            if (p.model == "slope")
                throw std::invalid_argument("--cost slope needs a DEM (--dem FILE)");
            p.roads = roads;
            if (p.forVehicle())
            {
                wireVehicleProblem(p, p.model, spec.slope);
                return p;
            }
            p.si = state_spaces::makeRoadSpaceInformation(p.roads);
            p.objective = std::make_shared<objectives::RoadCostObjective>(p.si, p.roads,
                                                                          objectives::costModelFromString(p.model));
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
        p.givenRoads = roads;
        p.roads = std::make_shared<maps::RoadMap>(maps::roadsWithElevation(*roads, *aligned));
        if (p.forVehicle())
        {
            wireVehicleProblem(p, p.model, spec.slope);
            return p;
        }
        p.si = state_spaces::makeTerrainSpaceInformation(p.roads, p.dem, spec.slope.maxGrade);
        p.objective = std::make_shared<objectives::WeightedSlopeObjective>(p.si, p.roads, p.dem, spec.slope);
        return p;
    }
}  // namespace

terraplan::apps::Problem terraplan::apps::buildProblem(const ProblemSpec &spec)
{
    // GDAL's complaints while the maps load (say, corrupt GeoTIFF tags it ignores) go with our
    // one line: into the error when loading fails, else into the note.
    maps::takeGdalMessages();  // not ours
    Problem p;
    std::unique_ptr<PreparedInputs> inputs;  // warped rasters, removed once the maps are loaded
    try
    {
        ProblemSpec prepared = spec;
        inputs = std::make_unique<PreparedInputs>(prepared);
        p = loadProblem(prepared);
        if (!inputs->note().empty())
            p.note = inputs->note() + (p.note.empty() ? "" : "; ") + p.note;
    }
    catch (const std::bad_alloc &)
    {
        throw;  // main says where memory ran out (Phase)
    }
    catch (const std::exception &e)
    {
        // The first of GDAL's messages is the one that says what went wrong first.
        const auto gdal = maps::takeGdalMessages(1);
        if (gdal.empty())
            throw;
        throw std::runtime_error(std::string(e.what()) + " (" + gdal.front() + ")");
    }
    const std::string notes = gdalNotes();
    if (!notes.empty())
        p.note += (p.note.empty() ? "" : "; ") + notes;
    return p;
}

void terraplan::apps::checkPoint(const Problem &problem, const std::array<double, 2> &p, const std::string &what)
{
    // Outside the map or on a blocked road cell: the road map is to blame.
    checkPoint(problem.givenRoads ? *problem.givenRoads : *problem.roads, p, what);
    if (!problem.dem)
        return;
    const int c = static_cast<int>(p[0]), r = static_cast<int>(p[1]);
    if (std::isnan(problem.dem->z(c, r)))
        throw std::invalid_argument(what + " (" + pointText(p) + "): the DEM " + problem.dem->source() +
                                    " has no elevation there (nodata)");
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
