#include "apps/PathFile.h"

#include <terraplan/maps/GridTraversal.h>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace
{
    using terraplan::apps::PathFormat;
    using Points = std::vector<std::array<double, 2>>;

    /** The extension of \e path after its last dot, lower case ("" if none). */
    std::string lowerExtension(const std::string &path)
    {
        const auto slash = path.find_last_of('/');
        const auto dot = path.find_last_of('.');
        if (dot == std::string::npos || (slash != std::string::npos && dot < slash + 2) || dot == 0)
            return "";
        std::string ext = path.substr(dot + 1);
        for (auto &c : ext)
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return ext;
    }

    /** \e path without its extension (the stem a shapefile's siblings share). */
    std::string withoutExtension(const std::string &path)
    {
        return path.substr(0, path.find_last_of('.'));
    }

    /** The siblings a shapefile may have, besides .shp: those terraplan writes. */
    const std::vector<std::string> &shapefileSiblings()
    {
        static const std::vector<std::string> s{".shx", ".dbf", ".prj", ".cpg"};
        return s;
    }

    void registerGdal()
    {
        static std::once_flag once;
        std::call_once(once, [] { GDALAllRegister(); });
    }

    /** GDAL's last error message, for ours. */
    std::string gdalReason()
    {
        const char *msg = CPLGetLastErrorMsg();
        return (msg && *msg) ? std::string(" (GDAL: ") + msg + ")" : "";
    }

    [[noreturn]] void cannotWrite(const std::string &shownAs, const std::string &what)
    {
        throw std::runtime_error(shownAs + ": cannot write " + what + gdalReason());
    }

    struct DatasetCloser
    {
        void operator()(GDALDataset *ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
    };
    using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

    struct FeatureDeleter
    {
        void operator()(OGRFeature *f) const { OGRFeature::DestroyFeature(f); }
    };

    /** Closes \e ds, throwing (naming \e shownAs) if GDAL reported a failure while writing or
        closing it (a full disk shows at the flush on close). */
    void closeChecked(DatasetPtr &ds, const std::string &shownAs)
    {
        ds.reset();
        if (CPLGetLastErrorType() == CE_Failure || CPLGetLastErrorType() == CE_Fatal)
            cannotWrite(shownAs, "the path");
    }

    /** The CRS of \e grid, x east (or longitude) first; when it has none: null, or for a
        GeoPackage (\e cartesian) its "Undefined Cartesian SRS" (srs_id -1: plane coordinates of
        no CRS; without it GDAL would write srs_id 0, the undefined geographic SRS). */
    std::unique_ptr<OGRSpatialReference> spatialReference(const terraplan::apps::PathGrid &grid, bool cartesian)
    {
        if (!grid.geo || grid.geo->crsWkt.empty())
        {
            if (!cartesian)
                return nullptr;
            auto undefined = std::make_unique<OGRSpatialReference>();
            undefined->SetLocalCS("Undefined Cartesian SRS");
            return undefined;
        }
        auto srs = std::make_unique<OGRSpatialReference>();
        if (srs->importFromWkt(grid.geo->crsWkt.c_str()) != OGRERR_NONE)
            return nullptr;  // GDAL read it from the raster: not expected; write no CRS rather than a wrong one
        srs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // the geotransform's x, y
        return srs;
    }

    /** The fields of every path layer, in order. */
    void createFields(OGRLayer &layer, const std::string &shownAs, bool vehicle)
    {
        const std::pair<const char *, OGRFieldType> fields[] = {{"planner", OFTString},
                                                                {"status", OFTString},
                                                                {"cost", OFTReal},
                                                                {"paper_cost", OFTReal},
                                                                {"length_m", OFTReal}};
        const std::pair<const char *, OGRFieldType> vehicleFields[] = {
            {"vehicle", OFTString}, {"veh_length", OFTReal}, {"veh_width", OFTReal},
            {"turn_rad", OFTReal},  {"reverse", OFTInteger}, {"rev_factor", OFTReal}};
        const auto add = [&](const char *name, OGRFieldType type)
        {
            OGRFieldDefn defn(name, type);
            if (layer.CreateField(&defn) != OGRERR_NONE)
                cannotWrite(shownAs, std::string("the field ") + name);
        };
        for (const auto &[name, type] : fields)
            add(name, type);
        if (vehicle)
            for (const auto &[name, type] : vehicleFields)
                add(name, type);
    }

    /** One feature: the LineString (Z on terrain) of \e record and its attributes. */
    void addFeature(OGRLayer &layer, const terraplan::apps::PathGrid &grid, const terraplan::apps::PathRecord &record,
                    const std::string &shownAs)
    {
        std::unique_ptr<OGRFeature, FeatureDeleter> feature(OGRFeature::CreateFeature(layer.GetLayerDefn()));
        const auto &a = record.attributes;
        feature->SetField("planner", a.planner.c_str());
        feature->SetField("status", a.status.c_str());
        const auto real = [&](const char *name, double v)
        {
            if (std::isfinite(v))
                feature->SetField(name, v);
            else
                feature->SetFieldNull(feature->GetFieldIndex(name));
        };
        real("cost", a.cost);
        real("paper_cost", a.paperCost);
        real("length_m", a.lengthMetres);
        if (const auto *v = a.vehicle)
        {
            feature->SetField("vehicle", v->name.c_str());
            real("veh_length", v->length);
            real("veh_width", v->width);
            real("turn_rad", v->turningRadius);
            feature->SetField("reverse", v->reverse ? 1 : 0);
            real("rev_factor", v->reverseFactor);
        }
        OGRLineString line;
        for (const auto &p : record.geometry.empty() ? record.points : record.geometry)
        {
            const std::array<double, 2> xy = grid.geo ? grid.geo->toMap(p[0], p[1]) : p;
            if (grid.dem)
                line.addPoint(xy[0], xy[1], grid.dem->at(p[0], p[1]));
            else
                line.addPoint(xy[0], xy[1]);
        }
        if (feature->SetGeometry(&line) != OGRERR_NONE || layer.CreateFeature(feature.get()) != OGRERR_NONE)
            cannotWrite(shownAs, "the path's feature");
    }

    /** A layer \e name in \e ds with the path fields and one feature per record. */
    void writeLayer(GDALDataset &ds, const std::string &name, const terraplan::apps::PathGrid &grid,
                    const std::vector<terraplan::apps::PathRecord> &records, char **options, const std::string &shownAs)
    {
        const auto srs = spatialReference(grid, std::string(ds.GetDriverName()) == "GPKG");
        OGRLayer *layer = ds.CreateLayer(name.c_str(), srs.get(), grid.dem ? wkbLineString25D : wkbLineString, options);
        if (!layer)
            cannotWrite(shownAs, "the layer " + name);
        createFields(*layer, shownAs, !records.empty() && records.front().attributes.vehicle);
        for (const auto &r : records)
            addFeature(*layer, grid, r, shownAs);
    }

    /** The bytes of the file \e path (throws naming it if it cannot be read). */
    std::string readFileBytes(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in.is_open())
            throw std::runtime_error(path + ": cannot read it back");
        std::ostringstream bytes;
        bytes << in.rdbuf();
        return bytes.str();
    }

    /** A folder of GDAL's in-memory file system (/vsimem/), unique in the process, removed
        with what it holds. Path files are made there, then written to disk as bytes with our
        own checked writes: GDAL's GeoJSON writer, for one, does not report a full disk. */
    class MemoryFolder
    {
    public:
        MemoryFolder()
        {
            static std::atomic<unsigned> counter{0};
            path_ = "/vsimem/terraplan-path-" + std::to_string(counter++);
            VSIMkdir(path_.c_str(), 0755);
        }
        MemoryFolder(const MemoryFolder &) = delete;
        MemoryFolder &operator=(const MemoryFolder &) = delete;
        ~MemoryFolder() { VSIRmdirRecursive(path_.c_str()); }
        const std::string &path() const { return path_; }

        /** (name, bytes) of every file in the folder, by name. */
        std::vector<std::pair<std::string, std::string>> files() const
        {
            std::vector<std::pair<std::string, std::string>> out;
            char **names = VSIReadDir(path_.c_str());
            for (int i = 0; names && names[i]; ++i)
            {
                vsi_l_offset size = 0;
                const GByte *data = VSIGetMemFileBuffer((path_ + "/" + names[i]).c_str(), &size, FALSE);
                if (data)
                    out.emplace_back(names[i], std::string(reinterpret_cast<const char *>(data), size));
            }
            CSLDestroy(names);
            std::sort(out.begin(), out.end());
            return out;
        }

    private:
        std::string path_;
    };

    /** A new vector dataset of \e driverName at \e path (in /vsimem/). */
    DatasetPtr createDataset(const char *driverName, const std::string &path, const std::string &shownAs)
    {
        registerGdal();
        GDALDriver *driver = GetGDALDriverManager()->GetDriverByName(driverName);
        if (!driver)
            throw std::runtime_error(shownAs + ": GDAL has no " + driverName + " driver");
        DatasetPtr ds(driver->Create(path.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
        if (!ds)
            cannotWrite(shownAs, "a " + std::string(driverName) + " file");
        return ds;
    }

    /** The files (name in \e folder, bytes) of one layer written by \e driverName as \e fileName. */
    std::vector<std::pair<std::string, std::string>> vectorFiles(const char *driverName, const std::string &fileName,
                                                                 const std::string &shownAs,
                                                                 const terraplan::apps::PathGrid &grid,
                                                                 const terraplan::apps::PathRecord &record,
                                                                 const std::string &layer, char **options)
    {
        const MemoryFolder folder;
        CPLErrorReset();
        DatasetPtr ds = createDataset(driverName, folder.path() + "/" + fileName, shownAs);
        writeLayer(*ds, layer, grid, {record}, options, shownAs);
        closeChecked(ds, shownAs);
        return folder.files();
    }

    /** One file: its bytes to \e path through \e outputs. */
    void writeSingleFile(terraplan::apps::OutputSet &outputs, const char *driverName, const std::string &path,
                         const terraplan::apps::PathGrid &grid, const terraplan::apps::PathRecord &record)
    {
        const std::string name = "path." + lowerExtension(path);
        for (const auto &[file, bytes] : vectorFiles(driverName, name, path, grid, record, "path", nullptr))
            if (file == name)  // (a driver's side files, e.g. a journal, are not the path)
                outputs.write(path, bytes);
    }

    /** A shapefile's files (.shp .shx .dbf .cpg, .prj with a CRS) through \e outputs, so that
        commit() renames them together. */
    void writeShapefile(terraplan::apps::OutputSet &outputs, const std::string &path,
                        const terraplan::apps::PathGrid &grid, const terraplan::apps::PathRecord &record)
    {
        const std::string stem = withoutExtension(path);
        const std::string base = fs::path(stem).filename().string();
        char **options = CSLSetNameValue(nullptr, "ENCODING", "UTF-8");  // and a .cpg that says so
        std::vector<std::pair<std::string, std::string>> files;
        try
        {
            files = vectorFiles("ESRI Shapefile", base + ".shp", path, grid, record, base, options);
        }
        catch (...)
        {
            CSLDestroy(options);
            throw;
        }
        CSLDestroy(options);
        for (const auto &[file, bytes] : files)
        {
            const std::string ext = file.substr(base.size());
            outputs.write(ext == ".shp" ? path : stem + ext, bytes);
        }
    }

    /** Cells are compared by their integer coordinates; a cell's centre. */
    std::array<double, 2> centre(int cx, int cy)
    {
        return {{cx + 0.5, cy + 0.5}};
    }
}  // namespace

terraplan::apps::PathFormat terraplan::apps::pathFormat(const std::string &path)
{
    const std::string ext = lowerExtension(path);
    if (ext == "csv")
        return PathFormat::CSV;
    if (ext == "geojson")
        return PathFormat::GEOJSON;
    if (ext == "gpkg")
        return PathFormat::GPKG;
    if (ext == "shp")
        return PathFormat::SHAPEFILE;
    throw std::invalid_argument(path + ": unknown path format " + (ext.empty() ? "(no extension)" : "'." + ext + "'") +
                                "; use .csv, .geojson, .gpkg or .shp");
}

std::vector<std::string> terraplan::apps::pathOutputFiles(const std::string &path)
{
    std::vector<std::string> files{path};
    if (lowerExtension(path) == "shp")  // (an unknown extension is pathFormat()'s to refuse)
        for (const auto &ext : shapefileSiblings())
            files.push_back(withoutExtension(path) + ext);
    return files;
}

void terraplan::apps::checkPathSiblings(const std::string &option, const std::string &path, bool withCrs)
{
    if (lowerExtension(path) != "shp")
        return;
    const std::string stem = withoutExtension(path);
    std::error_code ec;
    if (!withCrs && fs::exists(stem + ".prj", ec))
        throw std::invalid_argument(option + " " + path + ": " + stem +
                                    ".prj exists, but the new shapefile has no CRS (the map is not georeferenced) "
                                    "and would seem to have that one; remove it or write elsewhere");
    for (const char *ext : {".qix", ".sbn", ".sbx"})
        if (fs::exists(stem + ext, ec))
            throw std::invalid_argument(option + " " + path + ": " + stem + ext +
                                        " (a spatial index of an earlier shapefile) would not match the new one; "
                                        "remove it or write elsewhere");
}

std::optional<terraplan::maps::GeoReference> terraplan::apps::gridGeoReference(const maps::RoadMap &roads,
                                                                               const maps::ElevationMap *dem)
{
    if (roads.geoReference())
        return roads.geoReference();
    if (dem)
        return dem->geoReference();
    return std::nullopt;
}

std::vector<std::array<double, 2>> terraplan::apps::crossedCellCentres(const std::vector<std::array<double, 2>> &points)
{
    Points out;
    if (points.empty())
        return out;
    // As the paper model's chain (objectives/RoadCost.cpp): the start cell, every cell a
    // segment enters, and the cell of each segment's end (a segment ending on a border enters
    // no next cell, but its end point lies in it).
    int px = static_cast<int>(std::floor(points[0][0]));
    int py = static_cast<int>(std::floor(points[0][1]));
    out.push_back(centre(px, py));
    const auto enter = [&](int cx, int cy)
    {
        if (cx == px && cy == py)
            return;
        out.push_back(centre(cx, cy));
        px = cx;
        py = cy;
    };
    for (std::size_t i = 1; i < points.size(); ++i)
    {
        const auto &a = points[i - 1];
        const auto &b = points[i];
        maps::traverseSegment(a[0], a[1], b[0], b[1],
                              [&](int cx, int cy, double, double, maps::Step)
                              {
                                  enter(cx, cy);
                                  return true;
                              });
        enter(static_cast<int>(std::floor(b[0])), static_cast<int>(std::floor(b[1])));
    }
    return out;
}

double terraplan::apps::pathLengthMetres(const maps::CellSize &cell, const std::vector<std::array<double, 2>> &points)
{
    double length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
        length += cell.length(points[i][0] - points[i - 1][0], points[i][1] - points[i - 1][1]);
    return length;
}

std::string terraplan::apps::pathCsv(const PathGrid &grid, const std::vector<std::array<double, 2>> &points)
{
    const auto &geo = grid.geo;
    const maps::ElevationMap *dem = grid.dem;
    std::ostringstream csv;
    csv << std::setprecision(12) << "x,y" << (dem ? ",z,grade" : "") << (geo ? ",map_x,map_y" : "") << "\n";
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        const auto &p = points[i];
        csv << p[0] << "," << p[1];
        if (dem)
        {
            const double z = dem->at(p[0], p[1]);
            csv << "," << z << ",";
            if (i > 0)
            {
                const auto &q = points[i - 1];
                const double run = dem->cell().length(p[0] - q[0], p[1] - q[1]);  // horizontal [m]
                csv << (run > 0.0 ? (z - dem->at(q[0], q[1])) / run : 0.0);
            }
        }
        if (geo)
        {
            const auto mc = geo->toMap(p[0], p[1]);
            csv << "," << mc[0] << "," << mc[1];
        }
        csv << "\n";
    }
    return csv.str();
}

std::string terraplan::apps::recordCsv(const PathGrid &grid, const PathRecord &record)
{
    const std::string plain = pathCsv(grid, record.points);
    if (record.headingsDegrees.empty())
        return plain;
    if (record.headingsDegrees.size() != record.points.size() || record.reverse.size() != record.points.size())
        throw std::logic_error("pathCsv: one heading and one direction per point");
    // The same rows with the vehicle's columns at the end.
    std::ostringstream csv;
    csv << std::setprecision(12);
    std::size_t row = 0, begin = 0;
    while (begin < plain.size())
    {
        const std::size_t end = plain.find('\n', begin);
        csv << plain.substr(begin, end - begin);
        if (row == 0)
            csv << ",heading_deg,direction";
        else
            csv << "," << record.headingsDegrees[row - 1] << "," << (record.reverse[row - 1] ? "reverse" : "forward");
        csv << "\n";
        begin = end + 1;
        ++row;
    }
    return csv.str();
}

void terraplan::apps::writePathFile(OutputSet &outputs, const std::string &path, const PathGrid &grid,
                                    const PathRecord &record)
{
    switch (pathFormat(path))
    {
        case PathFormat::CSV:
            outputs.write(path, recordCsv(grid, record));
            return;
        case PathFormat::GEOJSON:
            writeSingleFile(outputs, "GeoJSON", path, grid, record);
            return;
        case PathFormat::GPKG:
            writeSingleFile(outputs, "GPKG", path, grid, record);
            return;
        case PathFormat::SHAPEFILE:
            writeShapefile(outputs, path, grid, record);
            return;
    }
}

void terraplan::apps::addPathLayer(const std::string &gpkg, const std::string &layer, const PathGrid &grid,
                                   const std::vector<PathRecord> &records)
{
    registerGdal();
    const MemoryFolder folder;
    const std::string memory = folder.path() + "/paths.gpkg";
    CPLErrorReset();
    DatasetPtr ds;
    std::error_code ec;
    if (fs::exists(gpkg, ec))
    {
        // The layers of the queries before: into memory, and the whole file written again.
        const std::string bytes = readFileBytes(gpkg);
        VSILFILE *f = VSIFOpenL(memory.c_str(), "wb");
        const bool copied = f && VSIFWriteL(bytes.data(), 1, bytes.size(), f) == bytes.size();
        if (f)
            VSIFCloseL(f);
        ds.reset(copied ? GDALDataset::FromHandle(
                              GDALOpenEx(memory.c_str(), GDAL_OF_VECTOR | GDAL_OF_UPDATE, nullptr, nullptr, nullptr))
                        : nullptr);
        if (!ds)
            cannotWrite(gpkg, "the layer " + layer + " (cannot open the file)");
    }
    else
        ds = createDataset("GPKG", memory, gpkg);
    writeLayer(*ds, layer, grid, records, nullptr, gpkg);
    closeChecked(ds, gpkg);
    for (const auto &[file, bytes] : folder.files())
        if (file == "paths.gpkg")
            writeFileBytes(gpkg, bytes);
}
