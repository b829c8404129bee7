#include "apps/BenchPicture.h"

#include "apps/AtomicFile.h"
#include "apps/PathFile.h"
#include "apps/PathImage.h"
#include "apps/VehicleProblem.h"
#include <terraplan/maps/ElevationMapIO.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/spaces/SE2StateSpace.h>

#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
    /** OMPL.app's save_paths files: EXPERIMENT_PLANNER_RUN.path, one state "x y" a line. */
    void writeSavedPaths(const terraplan::apps::BenchConfig &config, const std::string &stem, const std::string &dir,
                         const std::vector<terraplan::apps::SavedPath> &saved)
    {
        for (const auto &[index, run, points, yaws] : saved)
        {
            std::ostringstream text;
            text << std::setprecision(17);
            for (std::size_t i = 0; i < points.size(); ++i)
            {
                text << points[i][0] << " " << points[i][1];
                if (i < yaws.size())
                    text << " " << yaws[i];  // OMPL.app's SE(2): x y yaw
                text << "\n";
            }
            fs::create_directories(dir + "/paths");
            terraplan::apps::writeFileBytes(dir + "/paths/" + stem + "_geometric_" + config.planners[index].name + "_" +
                                                std::to_string(run) + ".path",
                                            text.str());
        }
    }
}  // namespace

std::vector<double> terraplan::apps::pathYaws(const ompl::geometric::PathGeometric &path)
{
    std::vector<double> yaws;
    if (!state_spaces::vehicleSpaceOf(path.getSpaceInformation()->getStateSpace().get()))
        return yaws;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        yaws.push_back(path.getState(i)->as<ompl::base::SE2StateSpace::StateType>()->getYaw());
    return yaws;
}

std::string terraplan::apps::benchPathsFile(const std::string &suffix)
{
    return "paths" + suffix + ".gpkg";
}

void terraplan::apps::writeQueryPaths(const BenchConfig &config, const Problem &problem, const BenchQuery &query,
                                      const std::string &suffix, const std::string &dir,
                                      const std::map<std::size_t, BestPath> &best)
{
    const PathGrid grid{problem.roads.get(), problem.dem.get(), gridGeoReference(*problem.roads, problem.dem.get())};
    if (!grid.geo)
        return;  // pixel coordinates: the pictures and paths/ say it all
    std::vector<PathRecord> records;
    for (std::size_t index = 0; index < config.planners.size(); ++index)
    {
        const auto it = best.find(index);
        if (it == best.end())
            continue;
        const auto &points = it->second.points;
        if (it->second.path)
        {
            const auto v = scoreVehicle(problem, *it->second.path);
            records.emplace_back();
            auto &record = records.back();
            record.points = points;
            record.attributes.planner = config.planners[index].name;
            record.attributes.status = "Exact solution";
            record.attributes.cost = v.cost;
            record.attributes.paperCost = std::numeric_limits<double>::quiet_NaN();
            record.attributes.lengthMetres = v.lengthMetres;
            record.attributes.vehicle = &problem.vehicle;
            record.geometry = trackPoints(v.track);
            continue;
        }
        const auto score = problem.score(points);
        records.push_back({points,
                           {config.planners[index].name, "Exact solution", score.exact, score.paper,
                            pathLengthMetres(problem.roads->cell(), points)},
                           {},
                           {},
                           {}});
    }
    addPathLayer(dir + "/" + benchPathsFile(suffix), query.name, grid, records);
}

std::array<int, 3> terraplan::apps::plannerColour(const std::string &type, std::size_t index)
{
    if (type == "GridAStar")
        return {{230, 80, 0}};  // blue
    if (type == "GridDijkstra")
        return {{0, 190, 255}};  // gold
    if (type == "RRTstar")
        return {{30, 30, 220}};  // red
    if (type == "RRTConnect")
        return {{90, 0, 150}};  // dark red: both are red in the paper, but in different tables
    if (type == "NIACO")
        return {{250, 206, 135}};  // light blue
    static const std::array<int, 3> others[] = {{{180, 0, 180}}, {{0, 140, 0}},  {{0, 100, 200}},
                                                {{120, 120, 0}}, {{60, 60, 60}}, {{200, 100, 255}}};
    return others[index % (sizeof(others) / sizeof(others[0]))];
}

std::vector<std::string> terraplan::apps::writeQueryPicture(const BenchConfig &config, const Problem &problem,
                                                            const BenchQuery &query, const std::string &suffix,
                                                            const std::string &dir,
                                                            const std::map<std::size_t, BestPath> &best,
                                                            std::vector<SavedPath> saved)
{
    std::vector<DrawnPath> drawn;
    std::vector<std::string> legend;
    for (std::size_t index = 0; index < config.planners.size(); ++index)
    {
        const auto &pc = config.planners[index];
        const auto it = best.find(index);
        if (it == best.end())
            continue;
        if (it->second.path)
            drawn.push_back(vehicleDrawnPath(problem, scoreVehicle(problem, *it->second.path),
                                             plannerColour(pc.type, index), pc.name));
        else
            drawn.push_back({it->second.points, plannerColour(pc.type, index), pc.name, {}, {}});
        legend.push_back(pc.name);
        if (config.savePaths == "shortest")
            saved.push_back({index, it->second.run, it->second.points,
                             it->second.path ? pathYaws(*it->second.path) : std::vector<double>()});
    }
    writeSavedPaths(config, query.name + suffix, dir, saved);
    writeQueryPaths(config, problem, query, suffix, dir, best);
    const auto shade = problem.dem ? maps::hillshadeMap(*problem.dem) : std::vector<std::uint8_t>();
    const std::string picture = dir + "/" + query.name + suffix + ".png";
    QueryHeadings headings;
    if (query.startHeading && query.goalHeading)
        headings = {headingRadians(*query.startHeading), headingRadians(*query.goalHeading)};
    writeFileBytes(picture, encodePathImage(picture, *problem.roads, drawn, query.start, query.goal,
                                            problem.dem ? &shade : nullptr, headings));
    return legend;
}
