#ifndef TERRAPLAN_APPS_PATH_FILE_H
#define TERRAPLAN_APPS_PATH_FILE_H

#include "apps/AtomicFile.h"
#include <terraplan/maps/ElevationMap.h>
#include <terraplan/maps/RoadMap.h>
#include <terraplan/maps/Types.h>
#include <terraplan/state_spaces/VehicleModel.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief The formats `plan --path` writes, chosen by the file's extension. */
        enum class PathFormat
        {
            CSV,       ///< .csv: our own text, one row per vertex (x,y[,z,grade][,map_x,map_y])
            GEOJSON,   ///< .geojson: OGR's GeoJSON driver
            GPKG,      ///< .gpkg: OGR's GeoPackage driver
            SHAPEFILE  ///< .shp: OGR's ESRI Shapefile driver (.shp .shx .dbf .cpg, .prj with a CRS)
        };

        /** \brief The format named by \e path's extension (case-insensitive); throws
            std::invalid_argument "PATH: unknown path format ..." naming the formats there are. */
        PathFormat pathFormat(const std::string &path);

        /** \brief Every file an output of \e path consists of: \e path itself, and for a
            shapefile its .shx .dbf .prj .cpg siblings (all that terraplan may write), so that
            checkOutputs() can check each (any extension: this does not check the format). */
        std::vector<std::string> pathOutputFiles(const std::string &path);

        /** \brief Throws std::invalid_argument (naming \e option and the file) if writing \e path
            would leave a stale sibling describing another file: for a shapefile, an existing
            .prj when the new one has no CRS (\e withCrs false), or a spatial index (.qix .sbn
            .sbx) of an earlier shapefile. Call once the georeference is known, before planning. */
        void checkPathSiblings(const std::string &option, const std::string &path, bool withCrs);

        /** \brief The grid a path lies on: the road map (cell size [m]), the DEM on terrain
            (z [m] of the vertices), and the georeference of map coordinates (none: pixel
            coordinates, no CRS). */
        struct PathGrid
        {
            const maps::RoadMap *roads{nullptr};     ///< planned on; never null
            const maps::ElevationMap *dem{nullptr};  ///< null on a 2D road map
            std::optional<maps::GeoReference> geo;   ///< the map's georeference, if any
        };

        /** \brief The georeference of a problem's grid: the road map's, else the DEM's (which
            then lies on the road grid: same pixel size, as the loader requires). */
        std::optional<maps::GeoReference> gridGeoReference(const maps::RoadMap &roads, const maps::ElevationMap *dem);

        /** \brief A path's attributes in the vector formats. NaN or infinite costs are written as
            null. */
        struct PathAttributes
        {
            std::string planner;  ///< the planner (plan) or configuration name (bench)
            std::string status;   ///< e.g. "Exact solution"
            double cost;          ///< the main cost: exact line integral or weighted slope [weight x m]
            double paperCost;     ///< the paper step model [weight x steps]; NaN: null
            double lengthMetres;  ///< length_m: the planned path's pathLengthMetres() [m]; a vehicle's: its curve's
            /** \brief A vehicle's path: null for the point robot. The vector formats then add the
                attributes vehicle (name), veh_length and veh_width [m], turn_rad [m], reverse (0/1)
                and rev_factor (names of at most 10 letters, for shapefiles). */
            const state_spaces::VehicleModel *vehicle{nullptr};
        };

        /** \brief One path to write: its vertices in continuous pixel coordinates (x = column,
            y = row; the polyline's corners, or crossedCellCentres()) and its attributes. */
        struct PathRecord
        {
            std::vector<std::array<double, 2>> points;
            PathAttributes attributes;
            /** \brief A vehicle's path: per point, its heading [deg] (CSV column heading_deg); empty for
                the point robot. */
            std::vector<double> headingsDegrees{};
            /** \brief Per point with headingsDegrees: whether the motion leaving it begins in reverse
                (CSV column direction: forward | reverse). */
            std::vector<bool> reverse{};
            /** \brief The vector formats' line when it is not the polyline of \e points: a vehicle's
                driven curve (sampled every 0.5 m at most). */
            std::vector<std::array<double, 2>> geometry{};
        };

        /** \brief The centres of every cell the polyline \e points crosses, in order: the chain
            of cells of the exact traversal (maps::traverseSegment), each cell once where the
            path enters it, the start cell first, the cell of the last point last. A pass exactly
            through a cell corner enters neither side cell. The chain is the one `path_cells`
            counts (the paper step model's chain). */
        std::vector<std::array<double, 2>> crossedCellCentres(const std::vector<std::array<double, 2>> &points);

        /** \brief The horizontal metric length [m] of the polyline \e points: each segment's
            pixel displacement (px, py) measured as cell.length(px, py) with the cell size (dx,
            dy) [m] the costs use. */
        double pathLengthMetres(const maps::CellSize &cell, const std::vector<std::array<double, 2>> &points);

        /** \brief The path as CSV (12 significant digits): x,y pixel coordinates; on terrain z [m]
            (the DEM, bilinear; exact at cell centres) and the grade (rise/run) of the segment
            arriving at the vertex, the run [m] measured with the DEM's (dx, dy); map_x,map_y in
            the map's CRS when the grid is georeferenced. */
        std::string pathCsv(const PathGrid &grid, const std::vector<std::array<double, 2>> &points);

        /** \brief The CSV of \e record: pathCsv with a vehicle's columns at the end of each row: heading_deg (0 = east,
            counter-clockwise as the map is seen) and direction (forward | reverse), from \e record
            (its headingsDegrees and reverse, one per point); pathCsv(grid, record.points) when
            headingsDegrees is empty. */
        std::string recordCsv(const PathGrid &grid, const PathRecord &record);

        /** \brief Write \e record to \e path in the format of its extension through \e outputs
            (renamed into place by OutputSet::commit(), all or nothing, a shapefile's files
            together). The vector files are made by OGR in GDAL's memory file system (/vsimem/)
            and written with OutputSet::write, so a full disk is reported naming the final file. Vector formats: one
            feature, a LineString (LineStringZ on terrain, z from the DEM) in map coordinates
            with the map's CRS, or in pixel coordinates without a CRS when the grid is not
            georeferenced; attributes planner, status, cost, paper_cost, length_m. Throws std::runtime_error naming \e
           path if GDAL cannot write. */
        void writePathFile(OutputSet &outputs, const std::string &path, const PathGrid &grid, const PathRecord &record);

        /** \brief Add the layer \e layer (one feature per record, as writePathFile) to the
            GeoPackage \e gpkg, created if it does not exist (bench's paths.gpkg, inside its
            working folder; made in memory and the whole file written again). Throws std::runtime_error naming \e gpkg
           if GDAL cannot write. */
        void addPathLayer(const std::string &gpkg, const std::string &layer, const PathGrid &grid,
                          const std::vector<PathRecord> &records);
    }  // namespace apps
}  // namespace terraplan

#endif
