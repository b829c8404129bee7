#ifndef TERRAPLAN_BENCH_PAPER_SCENES_H
#define TERRAPLAN_BENCH_PAPER_SCENES_H

// The paper's queries and its terrain scene as the benchmarks use them (one definition for
// grid_bench and niaco_bench).

#include <terraplan/maps/ElevationMapIO.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/maps/TerrainRoads.h>
#include <terraplan/objectives/WeightedSlopeObjective.h>
#include <terraplan/state_spaces/RasterProblem.h>
#include <terraplan/state_spaces/TerrainSpaceInformation.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace terraplan
{
    namespace bench
    {
        /** A start/goal query in integer pixels (cell centres). */
        struct PaperQuery
        {
            const char *name;
            int sx, sy, gx, gy;
        };

        /** The problem of query \e q (its cells' centres) on \e si, optimizing \e opt. */
        inline ompl::base::ProblemDefinitionPtr paperProblem(const ompl::base::SpaceInformationPtr &si,
                                                             const ompl::base::OptimizationObjectivePtr &opt,
                                                             const PaperQuery &q)
        {
            return state_spaces::makeRasterProblem(si, q.sx + 0.5, q.sy + 0.5, q.gx + 0.5, q.gy + 0.5, opt);
        }

        /** The paper's Table I queries on 70933_weighted.png. */
        inline std::vector<PaperQuery> paperQueries2d()
        {
            return {
                {"2D path 1", 82, 176, 736, 478}, {"2D path 2", 590, 43, 679, 689}, {"2D path 3", 173, 414, 931, 195}};
        }

        /** The paper's Table II queries on the 70934 scene. */
        inline std::vector<PaperQuery> paperQueries3d()
        {
            return {
                {"3D path 1", 670, 579, 646, 29}, {"3D path 2", 725, 640, 587, 124}, {"3D path 3", 588, 920, 644, 27}};
        }

        /** Roads 70934 over its grey raster as a DEM (0.1 m per grey level, 0.5 m cells) with the
            weighted-slope cost k_up 2, k_down 0.5, max grade 1; the lattice view already built. */
        struct TerrainScene
        {
            maps::ElevationMapPtr dem;
            maps::RoadMapPtr roads;
            ompl::base::SpaceInformationPtr si;
            std::shared_ptr<objectives::WeightedSlopeObjective> objective;
        };

        inline TerrainScene paperTerrain(const std::string &paperDir)
        {
            TerrainScene t;
            maps::DemOptions demOptions;
            demOptions.zScale = 0.1;
            demOptions.cellSize = 0.5;
            t.dem = std::make_shared<maps::ElevationMap>(
                maps::loadElevationMap(paperDir + "/maps/70934_graymask.jpg", demOptions));
            const auto mask = maps::loadMaskMap(paperDir + "/maps/70934_mask.png", 1.f);
            t.roads = std::make_shared<maps::RoadMap>(maps::roadsWithElevation(mask, *t.dem));
            objectives::SlopeParams slope;
            slope.kUp = 2.0;
            slope.kDown = 0.5;
            slope.maxGrade = 1.0;
            t.si = state_spaces::makeTerrainSpaceInformation(t.roads, t.dem, slope.maxGrade);
            t.objective = std::make_shared<objectives::WeightedSlopeObjective>(t.si, t.roads, t.dem, slope);
            t.objective->latticeView();
            return t;
        }
        /** Road map \e map (weight classes) upscaled by nearest neighbour to \e big x \e big cells
            (as tile_bench's tiles; the cell size shrinks so that the extent stays); null when the
            map keeps float weights. */
        inline maps::RoadMapPtr upscaledRoads(const maps::RoadMap &map, int big)
        {
            if (!map.weightClasses() || big <= 0)
                return nullptr;
            const int sw = map.width(), sh = map.height();
            std::vector<std::uint8_t> classes(static_cast<std::size_t>(big) * big);
            for (int y = 0; y < big; ++y)
            {
                const std::uint8_t *row = map.weightClasses() + static_cast<std::size_t>(long(y) * sh / big) * sw;
                for (int x = 0; x < big; ++x)
                    classes[static_cast<std::size_t>(y) * big + x] = row[long(x) * sw / big];
            }
            const std::vector<float> table(map.weightTable(), map.weightTable() + 256);
            const maps::CellSize cell{map.cell().dx * sw / big, map.cell().dy * sh / big};
            return std::make_shared<maps::RoadMap>(big, big, std::move(classes), table, cell, "upscaled");
        }

        /** Query \e q of a \e w x \e h map scaled to the centres of its cells' blocks on a \e big x
            \e big upscaled map, named \e name (kept by the caller). */
        inline PaperQuery upscaledQuery(const PaperQuery &q, int w, int h, int big, const char *name)
        {
            auto scale = [&](int v, int s) { return static_cast<int>(long(v) * big / s + big / (2 * s)); };
            return {name, scale(q.sx, w), scale(q.sy, h), scale(q.gx, w), scale(q.gy, h)};
        }
    }  // namespace bench
}  // namespace terraplan

#endif
