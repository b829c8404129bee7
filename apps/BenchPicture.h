#ifndef TERRAPLAN_APPS_BENCH_PICTURE_H
#define TERRAPLAN_APPS_BENCH_PICTURE_H

#include "apps/BenchConfig.h"

#include <ompl/geometric/PathGeometric.h>

#include <memory>
#include "apps/Problem.h"

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief A path's states as (x, y) pixel coordinates. */
        using BenchPoints = std::vector<std::array<double, 2>>;

        /** \brief The cheapest exact solution of one configuration on one query, and its run. */
        struct BestPath
        {
            double cost;
            BenchPoints points;
            std::size_t run;
            /** \brief A vehicle's path (its states with headings: the pictures and paths.gpkg draw
                its driven curve); null for the point robot. */
            std::shared_ptr<const ompl::geometric::PathGeometric> path;
        };

        /** \brief A solution path to save (save_paths): configuration index, run, states. */
        struct SavedPath
        {
            std::size_t planner, run;
            BenchPoints points;
            std::vector<double> yaws{};  ///< a vehicle's headings [rad], one per point (empty: the point robot)
        };

        /** \brief The headings [rad] of a vehicle path's states (empty when \e path is not a
            vehicle's), as OMPL.app's SE(2) path files write them after x and y. */
        std::vector<double> pathYaws(const ompl::geometric::PathGeometric &path);

        /** \brief The paper's colours for its planners (B, G, R), distinct others for the rest
            (by the configuration's \e index). */
        std::array<int, 3> plannerColour(const std::string &type, std::size_t index);

        /** \brief The GeoPackage of the best paths in a results folder: paths<suffix>.gpkg
            (\e suffix: shardSuffix(), "" unsharded). */
        std::string benchPathsFile(const std::string &suffix);

        /** \brief When the map is georeferenced: the layer \e query.name of \e dir /
            benchPathsFile(\e suffix), one LineString feature (LineStringZ on terrain) per
            configuration's best path in the map's CRS, attributes as `plan --path`'s (planner:
            the configuration's name); the layer is made even when no planner solved. Nothing
            when the map is not georeferenced. */
        void writeQueryPaths(const BenchConfig &config, const Problem &problem, const BenchQuery &query,
                             const std::string &suffix, const std::string &dir,
                             const std::map<std::size_t, BestPath> &best);

        /** \brief What bench leaves of one query besides its log, in \e dir: the picture
            <query><suffix>.png of each configuration's best path (\e best: by index in
            config.planners), its layer of paths<suffix>.gpkg (writeQueryPaths) and, as OMPL.app's
            save_paths, paths/<query><suffix>_geometric_<planner>_<run>.path, one state "x y" a
            line: \e saved (save_paths = all) or the best paths (save_paths = shortest). Returns
            the picture's legend (the configurations whose best path it draws). */
        std::vector<std::string> writeQueryPicture(const BenchConfig &config, const Problem &problem,
                                                   const BenchQuery &query, const std::string &suffix,
                                                   const std::string &dir, const std::map<std::size_t, BestPath> &best,
                                                   std::vector<SavedPath> saved);
    }  // namespace apps
}  // namespace terraplan

#endif
