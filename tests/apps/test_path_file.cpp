// apps/PathFile: the path files for GIS tools (CSV, GeoJSON, GeoPackage, shapefile), read back
// with OGR; `plan --path` and `bench`'s paths.gpkg run as a user runs them, map coordinates
// checked against GDAL's own gdaltransform.

#include "apps/PathFile.h"
#include "tests/support/CliRunner.h"
#include "tests/support/JsonReader.h"
#include "tests/support/TestRasters.h"

#include <terraplan/maps/GridTraversal.h>
#include <terraplan/objectives/RoadCost.h>

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <gtest/gtest.h>

#include <iomanip>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using terraplan::test::tempDir;

namespace
{
    using Points = std::vector<std::array<double, 2>>;
    using terraplan::test::CliResult;

    CliResult run(const std::string &command, const std::vector<std::string> &args)
    {
        return terraplan::test::runCommand(TERRAPLAN_BINARY, command, args);
    }

    using terraplan::test::describe;

    /** A fresh, empty folder for the current test. */
    std::string outDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        const std::string dir = tempDir() + "/pathfile_" + info->test_suite_name() + "_" + info->name();
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    using terraplan::test::filesIn;

    /** What OGR reads back of one layer. */
    struct LayerRead
    {
        std::string name;
        std::string geometryType;  // of the first feature, e.g. "LINESTRING"
        bool hasZ{false};
        int epsg{0};  // 0: no CRS
        bool hasCrs{false};
        std::vector<std::array<double, 3>> vertices;  // of the first feature
        std::size_t features{0};
        std::vector<std::map<std::string, std::optional<std::string>>> attributes;  // per feature
        std::vector<std::map<std::string, double>> reals;                           // per feature
        std::vector<std::size_t> vertexCounts;                                      // per feature
    };

    struct DatasetCloser
    {
        void operator()(GDALDataset *ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
    };

    /** Every layer of the vector file \e path, by OGR (fails the test if it cannot open it). */
    std::vector<LayerRead> readVector(const std::string &path)
    {
        GDALAllRegister();
        std::unique_ptr<GDALDataset, DatasetCloser> ds(GDALDataset::FromHandle(
            GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
        std::vector<LayerRead> out;
        if (!ds)
        {
            ADD_FAILURE() << "OGR cannot open " << path;
            return out;
        }
        for (int l = 0; l < ds->GetLayerCount(); ++l)
        {
            OGRLayer *layer = ds->GetLayer(l);
            LayerRead r;
            r.name = layer->GetName();
            const OGRSpatialReference *srs = layer->GetSpatialRef();
            // A GeoPackage's "no CRS" is its Undefined Cartesian SRS (srs_id -1).
            if (srs && srs->IsLocal() && std::string(srs->GetName() ? srs->GetName() : "") == "Undefined Cartesian SRS")
                srs = nullptr;
            if (srs)
            {
                r.hasCrs = true;
                OGRSpatialReference copy(*srs);
                copy.AutoIdentifyEPSG();
                const char *code = copy.GetAuthorityCode(nullptr);
                r.epsg = code ? std::atoi(code) : -1;
            }
            layer->ResetReading();
            while (OGRFeature *f = layer->GetNextFeature())
            {
                ++r.features;
                std::map<std::string, std::optional<std::string>> attrs;
                std::map<std::string, double> reals;
                for (int i = 0; i < f->GetFieldCount(); ++i)
                {
                    const std::string name = f->GetFieldDefnRef(i)->GetNameRef();
                    if (f->IsFieldSetAndNotNull(i))
                    {
                        attrs[name] = std::string(f->GetFieldAsString(i));
                        if (f->GetFieldDefnRef(i)->GetType() == OFTReal)
                            reals[name] = f->GetFieldAsDouble(i);
                    }
                    else
                        attrs[name] = std::nullopt;
                }
                r.attributes.push_back(attrs);
                r.reals.push_back(reals);
                const OGRGeometry *g = f->GetGeometryRef();
                if (g && wkbFlatten(g->getGeometryType()) == wkbLineString)
                {
                    const auto *line = g->toLineString();
                    r.vertexCounts.push_back(static_cast<std::size_t>(line->getNumPoints()));
                    if (r.features == 1)
                    {
                        r.geometryType = "LINESTRING";
                        r.hasZ = g->Is3D();
                        for (int i = 0; i < line->getNumPoints(); ++i)
                            r.vertices.push_back({{line->getX(i), line->getY(i), line->getZ(i)}});
                    }
                }
                OGRFeature::DestroyFeature(f);
            }
            out.push_back(std::move(r));
        }
        return out;
    }

    /** The one layer of \e path (fails the test unless there is exactly one). */
    LayerRead readOneLayer(const std::string &path)
    {
        auto layers = readVector(path);
        EXPECT_EQ(layers.size(), 1u) << path;
        return layers.empty() ? LayerRead{} : layers.front();
    }

    /** Map coordinates of pixel coordinates (px, py) of \e raster, by GDAL's gdaltransform tool. */
    std::array<double, 2> gdaltransform(const std::string &raster, double px, double py)
    {
        std::ostringstream in;
        in << std::setprecision(17) << px << " " << py;
        const auto r = terraplan::test::runCli(
            "sh", {"-c", "echo '" + in.str() + "' | gdaltransform " + terraplan::test::shellQuoted(raster)});
        EXPECT_EQ(r.code, 0) << r.out << r.err;
        std::istringstream out(r.out);
        std::array<double, 2> xy{{NAN, NAN}};
        out >> xy[0] >> xy[1];
        return xy;
    }

    /** CSV rows as numbers (header in \e header). */
    std::vector<std::vector<double>> readCsv(const std::string &path, std::string &header)
    {
        std::istringstream in(terraplan::test::readFile(path));
        std::string line;
        std::getline(in, header);
        std::vector<std::vector<double>> rows;
        while (std::getline(in, line))
        {
            std::vector<double> row;
            std::istringstream cells(line);
            std::string cell;
            while (std::getline(cells, cell, ','))
                row.push_back(cell.empty() ? NAN : std::stod(cell));
            rows.push_back(row);
        }
        return rows;
    }

    double jsonReal(const std::map<std::string, std::string> &json, const std::string &key)
    {
        const auto it = json.find(key);
        return it == json.end() || it->second == "null" ? NAN : std::stod(it->second);
    }

    // A 30 x 20 weight map: weight 1, a wall (nodata) on column 12 from row 0 to row 14, a dear
    // patch (weight 4) right of it, so that paths bend around the wall.
    constexpr int W = 30, H = 20;
    constexpr double NODATA = -1.0;
    std::vector<float> wallWeights()
    {
        std::vector<float> v(W * H, 1.f);
        for (int y = 0; y < 15; ++y)
            v[y * W + 12] = static_cast<float>(NODATA);
        for (int y = 0; y < 6; ++y)
            for (int x = 16; x < 20; ++x)
                v[y * W + x] = 4.f;
        return v;
    }

    // UTM 34S (EPSG:32734) near 21.5 deg S: 10 m cells.
    constexpr std::array<double, 6> UTM{{500000.0, 10.0, 0.0, 7620000.0, 0.0, -10.0}};
    // EPSG:4326 near 21.5 deg S, 18 deg E: square pixels of 1e-5 deg (the cell size is given).
    constexpr std::array<double, 6> WGS84{{18.0, 1e-5, 0.0, -21.5, 0.0, -1e-5}};

    const std::string &utmWeights()
    {
        static const std::string p =
            terraplan::test::writeFloatTiff("pf_utm.tif", W, H, wallWeights(), NODATA, UTM, 32734);
        return p;
    }
    const std::string &wgs84Weights()
    {
        static const std::string p =
            terraplan::test::writeFloatTiff("pf_wgs84.tif", W, H, wallWeights(), NODATA, WGS84, 4326);
        return p;
    }
    const std::string &pixelWeights()
    {
        static const std::string p = terraplan::test::writeFloatTiff("pf_pixels.tif", W, H, wallWeights(), NODATA);
        return p;
    }

    std::vector<std::string> query(const std::string &map)
    {
        return {"--map", map, "--start", "2,3", "--goal", "27,4", "--planner", "GridAStar"};
    }

    std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string> &b)
    {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    }
}  // namespace

// ---------------------------------------------------------------------------------------------
// The library parts, on maps made in memory.

TEST(PathFile, FormatFromExtension)
{
    using terraplan::apps::PathFormat;
    using terraplan::apps::pathFormat;
    EXPECT_EQ(pathFormat("p.csv"), PathFormat::CSV);
    EXPECT_EQ(pathFormat("a.b/p.CSV"), PathFormat::CSV);
    EXPECT_EQ(pathFormat("p.geojson"), PathFormat::GEOJSON);
    EXPECT_EQ(pathFormat("out/p.GPKG"), PathFormat::GPKG);
    EXPECT_EQ(pathFormat("p.shp"), PathFormat::SHAPEFILE);
    for (const char *bad : {"p.txt", "p", "dir.csv/p", "p.json", ".csv", "p.csv.bak"})
    {
        try
        {
            pathFormat(bad);
            ADD_FAILURE() << bad << " accepted";
        }
        catch (const std::invalid_argument &e)
        {
            const std::string m = e.what();
            EXPECT_EQ(m.rfind(std::string(bad) + ": unknown path format", 0), 0u) << m;
            EXPECT_NE(m.find(".csv, .geojson, .gpkg or .shp"), std::string::npos) << m;
        }
    }
    EXPECT_EQ(terraplan::apps::pathOutputFiles("d/p.shp"),
              (std::vector<std::string>{"d/p.shp", "d/p.shx", "d/p.dbf", "d/p.prj", "d/p.cpg"}));
    EXPECT_EQ(terraplan::apps::pathOutputFiles("d/p.gpkg"), std::vector<std::string>{"d/p.gpkg"});
}

TEST(PathFile, CrossedCellsAreTheChainPathCellsCounts)
{
    // Against the paper model's chain count (scorePath) and against dense sampling: the cells a
    // sampled point lies in, in order, are a subsequence of the chain, and consecutive cells of
    // the chain are 8-neighbours.
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> coord(0.0, 20.0);
    auto map = terraplan::test::mapFromArt(std::vector<std::string>(20, std::string(20, '.')));
    for (int trial = 0; trial < 200; ++trial)
    {
        Points pts;
        const int n = 2 + trial % 4;
        for (int i = 0; i < n; ++i)
            pts.push_back(trial % 3 == 0
                              ? std::array<double, 2>{{std::floor(coord(rng)) + 0.5, std::floor(coord(rng)) + 0.5}}
                              : std::array<double, 2>{{coord(rng), coord(rng)}});
        const auto cells = terraplan::apps::crossedCellCentres(pts);
        const auto score = terraplan::objectives::scorePath(*map, pts);
        ASSERT_EQ(cells.size(), score.cells) << "trial " << trial;
        EXPECT_EQ(cells.front()[0], std::floor(pts.front()[0]) + 0.5);
        EXPECT_EQ(cells.front()[1], std::floor(pts.front()[1]) + 0.5);
        EXPECT_EQ(cells.back()[0], std::floor(pts.back()[0]) + 0.5);
        EXPECT_EQ(cells.back()[1], std::floor(pts.back()[1]) + 0.5);
        for (std::size_t i = 1; i < cells.size(); ++i)
        {
            const double ddx = std::abs(cells[i][0] - cells[i - 1][0]), ddy = std::abs(cells[i][1] - cells[i - 1][1]);
            EXPECT_TRUE(ddx <= 1.0 && ddy <= 1.0 && ddx + ddy > 0.0) << "trial " << trial << " cell " << i;
        }
        std::size_t at = 0;
        for (std::size_t s = 1; s < pts.size(); ++s)
            for (int k = 0; k <= 2000; ++k)
            {
                const double t = k / 2000.0;
                const double x = pts[s - 1][0] + t * (pts[s][0] - pts[s - 1][0]);
                const double y = pts[s - 1][1] + t * (pts[s][1] - pts[s - 1][1]);
                if (x == std::floor(x) || y == std::floor(y))
                    continue;  // on a border (a corner pass touches cells it does not enter)
                const std::array<double, 2> c{{std::floor(x) + 0.5, std::floor(y) + 0.5}};
                while (at < cells.size() && cells[at] != c)
                    ++at;
                ASSERT_LT(at, cells.size())
                    << "trial " << trial << ": sampled cell " << c[0] << "," << c[1] << " is not next in the chain";
            }
    }
    EXPECT_TRUE(terraplan::apps::crossedCellCentres({}).empty());
    // A lattice path keeps its cells: (0.5,0.5) -> (3.5,0.5) -> (5.5,2.5).
    const auto lattice = terraplan::apps::crossedCellCentres({{{0.5, 0.5}}, {{3.5, 0.5}}, {{5.5, 2.5}}});
    EXPECT_EQ(lattice, (Points{{{0.5, 0.5}}, {{1.5, 0.5}}, {{2.5, 0.5}}, {{3.5, 0.5}}, {{4.5, 1.5}}, {{5.5, 2.5}}}));
}

TEST(PathFile, LengthUsesDxAndDy)
{
    const terraplan::maps::CellSize cell(1.0, 2.0);
    // 3 cells east, then 4 cells south, then a 3-4 diagonal: 3 + 8 + hypot(3, 8).
    const Points pts{{{0.5, 0.5}}, {{3.5, 0.5}}, {{3.5, 4.5}}, {{6.5, 8.5}}};
    EXPECT_DOUBLE_EQ(terraplan::apps::pathLengthMetres(cell, pts), 3.0 + 8.0 + std::hypot(3.0, 8.0));
    EXPECT_EQ(terraplan::apps::pathLengthMetres(cell, {{{1.0, 1.0}}}), 0.0);
}

TEST(PathFile, CsvKeepsItsColumnsAndGradeUsesDxDy)
{
    using terraplan::apps::PathGrid;
    auto roads = terraplan::test::mapFromArt(std::vector<std::string>(4, std::string(6, '.')));
    // 2D, not georeferenced: x,y only, 12 significant digits, as before issue 13.
    const PathGrid flat{roads.get(), nullptr, std::nullopt};
    EXPECT_EQ(terraplan::apps::pathCsv(flat, {{{0.5, 0.5}}, {{1.0 / 3.0, 2.5}}}), "x,y\n0.5,0.5\n0.333333333333,2.5\n");
    // Terrain with dx = 1, dy = 2 [m]: z = 0.1 x Y [m] (Y = north-south metres), so a step
    // along y rises 0.1 per metre: grade 0.1, and along x grade 0.
    std::vector<float> z;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 6; ++x)
            z.push_back(static_cast<float>(0.1 * (y + 0.5) * 2.0));
    const terraplan::maps::ElevationMap dem(6, 4, z, terraplan::maps::CellSize(1.0, 2.0), "dem");
    terraplan::maps::GeoReference geo;
    geo.geoTransform = {{1000.0, 1.0, 0.0, 2000.0, 0.0, -2.0}};
    const PathGrid terrain{roads.get(), &dem, geo};
    std::string header;
    const std::string file = tempDir() + "/pf_grade.csv";
    terraplan::apps::writeText(file, terraplan::apps::pathCsv(terrain, {{{0.5, 0.5}}, {{0.5, 2.5}}, {{4.5, 2.5}}}));
    const auto rows = readCsv(file, header);
    EXPECT_EQ(header, "x,y,z,grade,map_x,map_y");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_NEAR(rows[0][2], 0.1, 1e-6);
    EXPECT_TRUE(std::isnan(rows[0][3]));  // empty: no segment arrives at the first vertex
    EXPECT_NEAR(rows[1][3], 0.1, 1e-6);
    EXPECT_NEAR(rows[2][3], 0.0, 1e-12);
    EXPECT_EQ(rows[2][4], 1004.5);
    EXPECT_EQ(rows[2][5], 1995.0);
}

TEST(PathFile, EveryVectorFormatReadsBackWithOgr)
{
    using namespace terraplan::apps;
    auto roads = terraplan::test::mapFromArt(std::vector<std::string>(10, std::string(10, '.')));
    OGRSpatialReference srs;
    srs.importFromEPSG(32734);
    char *wkt = nullptr;
    srs.exportToWkt(&wkt);
    terraplan::maps::GeoReference geo;
    geo.geoTransform = UTM;
    geo.crsWkt = wkt;
    CPLFree(wkt);
    const Points pts{{{0.5, 0.5}}, {{3.5, 0.5}}, {{5.5, 2.5}}};
    const PathRecord record{pts, {"GridAStar", "Exact solution", 1.0 / 3.0, std::nan(""), 123.25}};
    const std::string dir = outDir();
    for (const char *ext : {".geojson", ".gpkg", ".shp"})
    {
        for (const bool georeferenced : {true, false})
        {
            const std::string path = dir + "/p" + (georeferenced ? "geo" : "px") + ext;
            {
                OutputSet outputs;
                writePathFile(outputs, path, {roads.get(), nullptr, georeferenced ? std::optional(geo) : std::nullopt},
                              record);
                outputs.commit();
            }
            const auto layer = readOneLayer(path);
            EXPECT_EQ(layer.features, 1u) << path;
            EXPECT_EQ(layer.geometryType, "LINESTRING") << path;
            EXPECT_FALSE(layer.hasZ) << path;
            ASSERT_EQ(layer.vertices.size(), 3u) << path;
            for (std::size_t i = 0; i < pts.size(); ++i)
            {
                const auto m = georeferenced ? geo.toMap(pts[i][0], pts[i][1]) : pts[i];
                EXPECT_NEAR(layer.vertices[i][0], m[0], 1e-6) << path;
                EXPECT_NEAR(layer.vertices[i][1], m[1], 1e-6) << path;
            }
            if (std::string(ext) == ".geojson" && !georeferenced)
                EXPECT_EQ(terraplan::test::readFile(path).find("\"crs\""), std::string::npos) << path;
            else
                EXPECT_EQ(layer.hasCrs, georeferenced) << path;
            if (georeferenced)
            {
                EXPECT_EQ(layer.epsg, 32734) << path;
            }
            ASSERT_EQ(layer.attributes.size(), 1u);
            const auto &a = layer.attributes.front();
            EXPECT_EQ(a.at("planner"), std::optional<std::string>("GridAStar")) << path;
            EXPECT_EQ(a.at("status"), std::optional<std::string>("Exact solution")) << path;
            EXPECT_EQ(a.at("paper_cost"), std::nullopt) << path << ": NaN is null";
            EXPECT_NEAR(layer.reals.front().at("cost"), 1.0 / 3.0, 1e-14) << path;
            EXPECT_EQ(layer.reals.front().at("length_m"), 123.25) << path;
        }
    }
    // The shapefiles are .shp .shx .dbf .cpg, and .prj only with a CRS; no temporary left.
    std::vector<std::string> names = filesIn(dir);
    names.erase(
        std::remove_if(names.begin(), names.end(),
                       [](const std::string &n) { return n.rfind("pgeo.", 0) != 0 && n.rfind("ppx.", 0) != 0; }),
        names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"pgeo.cpg", "pgeo.dbf", "pgeo.geojson", "pgeo.gpkg", "pgeo.prj",
                                               "pgeo.shp", "pgeo.shx", "ppx.cpg", "ppx.dbf", "ppx.geojson", "ppx.gpkg",
                                               "ppx.shp", "ppx.shx"}));
    EXPECT_EQ(filesIn(dir).size(), names.size()) << "temporary files left";
}

TEST(PathFile, TerrainGivesLineStringZFromTheDem)
{
    using namespace terraplan::apps;
    auto roads = terraplan::test::mapFromArt(std::vector<std::string>(8, std::string(8, '.')));
    // z = 100 + 2 x + 3 y at the cell centres (x, y in pixels): bilinear is exact on a plane.
    std::vector<float> z;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            z.push_back(static_cast<float>(100.0 + 2.0 * (x + 0.5) + 3.0 * (y + 0.5)));
    const terraplan::maps::ElevationMap dem(8, 8, z, 1.0, "dem");
    const Points pts{{{0.5, 0.5}}, {{2.25, 4.75}}, {{7.5, 7.5}}};
    const std::string path = outDir() + "/terrain.gpkg";
    {
        OutputSet outputs;
        writePathFile(outputs, path, {roads.get(), &dem, std::nullopt}, {pts, {"X", "Exact solution", 1.0, 2.0, 3.0}});
        outputs.commit();
    }
    const auto layer = readOneLayer(path);
    EXPECT_TRUE(layer.hasZ);
    ASSERT_EQ(layer.vertices.size(), 3u);
    for (std::size_t i = 0; i < pts.size(); ++i)
        EXPECT_NEAR(layer.vertices[i][2], 100.0 + 2.0 * pts[i][0] + 3.0 * pts[i][1], 1e-4) << i;
}

TEST(PathFile, UncommittedShapefileLeavesNothing)
{
    using namespace terraplan::apps;
    auto roads = terraplan::test::mapFromArt(std::vector<std::string>(4, std::string(4, '.')));
    const std::string dir = outDir();
    {
        OutputSet outputs;
        writePathFile(outputs, dir + "/p.shp", {roads.get(), nullptr, std::nullopt},
                      {{{{0.5, 0.5}}, {{2.5, 2.5}}}, {"X", "Exact solution", 1.0, 1.0, 1.0}});
        EXPECT_FALSE(fs::exists(dir + "/p.shp"));  // not before commit
    }
    EXPECT_TRUE(filesIn(dir).empty()) << filesIn(dir).front();
}

TEST(PathFile, StaleShapefileSiblingsAreRefused)
{
    using terraplan::apps::checkPathSiblings;
    const std::string dir = outDir();
    const std::string shp = dir + "/p.shp";
    EXPECT_NO_THROW(checkPathSiblings("--path", shp, false));
    terraplan::apps::writeText(dir + "/p.prj", "PROJCS[...]");
    EXPECT_NO_THROW(checkPathSiblings("--path", shp, true));  // replaced by ours
    try
    {
        checkPathSiblings("--path", shp, false);
        ADD_FAILURE() << "a stale .prj accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find(dir + "/p.prj exists"), std::string::npos) << e.what();
    }
    fs::remove(dir + "/p.prj");
    terraplan::apps::writeText(dir + "/p.qix", "");
    EXPECT_THROW(checkPathSiblings("--path", shp, true), std::invalid_argument);
    EXPECT_NO_THROW(checkPathSiblings("--path", dir + "/p.gpkg", false));
}

// ---------------------------------------------------------------------------------------------
// `plan --path`, run as a user runs it.

TEST(PathFileCli, MapCoordinatesAndCrsAgreeWithGdaltransform)
{
    const std::string dir = outDir();
    struct Case
    {
        const std::string &raster;
        int epsg;
        std::vector<std::string> extra;
        double dx, dy;  ///< the cell size the costs and length_m use [m]
    };
    // The UTM raster has 10 m cells; --cell-size overrides them, also with rectangular cells.
    const std::vector<Case> cases{{utmWeights(), 32734, {}, 10.0, 10.0},
                                  {utmWeights(), 32734, {"--cell-size", "1,2"}, 1.0, 2.0},
                                  {wgs84Weights(), 4326, {"--cell-size", "1"}, 1.0, 1.0}};
    for (const auto &c : cases)
    {
        const std::string stem = dir + "/p" + std::to_string(c.epsg) + (c.dx == c.dy ? "" : "rect");
        const auto csvRun =
            run("plan", query(c.raster) + c.extra + std::vector<std::string>{"--path", stem + ".csv", "--json"});
        ASSERT_EQ(csvRun.code, 0) << describe(csvRun);
        const auto json = terraplan::test::parseJsonObject(csvRun.out);
        std::string header;
        const auto rows = readCsv(stem + ".csv", header);
        EXPECT_EQ(header, "x,y,map_x,map_y");
        ASSERT_GE(rows.size(), 3u) << "the wall makes the path bend";
        const auto first = gdaltransform(c.raster, 2.5, 3.5);
        const auto last = gdaltransform(c.raster, 27.5, 4.5);
        for (const char *ext : {".geojson", ".gpkg", ".shp"})
        {
            const std::string path = stem + ext;
            const auto r = run("plan", query(c.raster) + c.extra + std::vector<std::string>{"--path", path});
            ASSERT_EQ(r.code, 0) << describe(r);
            const auto layer = readOneLayer(path);
            EXPECT_EQ(layer.features, 1u) << path;
            EXPECT_TRUE(layer.hasCrs) << path;
            EXPECT_EQ(layer.epsg, c.epsg) << path;
            EXPECT_FALSE(layer.hasZ) << path;
            ASSERT_EQ(layer.vertices.size(), rows.size()) << path;
            const double tol = c.epsg == 4326 ? 1e-9 : 1e-6;  // [deg] or [m]
            EXPECT_NEAR(layer.vertices.front()[0], first[0], tol) << path;
            EXPECT_NEAR(layer.vertices.front()[1], first[1], tol) << path;
            EXPECT_NEAR(layer.vertices.back()[0], last[0], tol) << path;
            EXPECT_NEAR(layer.vertices.back()[1], last[1], tol) << path;
            for (std::size_t i = 0; i < rows.size(); ++i)
            {
                EXPECT_NEAR(layer.vertices[i][0], rows[i][2], tol) << path << " vertex " << i;
                EXPECT_NEAR(layer.vertices[i][1], rows[i][3], tol) << path << " vertex " << i;
            }
            const auto &a = layer.attributes.at(0);
            EXPECT_EQ(a.at("planner"), std::optional<std::string>("GridAStar"));
            EXPECT_EQ(a.at("status"), std::optional<std::string>("Exact solution"));
            const double rel = std::string(ext) == ".gpkg" ? 0.0 : 1e-14;  // the GeoPackage keeps the double
            EXPECT_NEAR(layer.reals[0].at("cost"), jsonReal(json, "cost"), rel * jsonReal(json, "cost")) << path;
            EXPECT_NEAR(layer.reals[0].at("paper_cost"), jsonReal(json, "paper_cost"),
                        rel * jsonReal(json, "paper_cost"))
                << path;
            // length_m: the polyline measured with the cell size (10 m, or the one given).
            double length = 0.0;
            for (std::size_t i = 1; i < rows.size(); ++i)
                length += std::hypot(c.dx * (rows[i][0] - rows[i - 1][0]), c.dy * (rows[i][1] - rows[i - 1][1]));
            EXPECT_NEAR(layer.reals[0].at("length_m"), length, 1e-9 * length) << path;
        }
        // 4326: x is the longitude (east of 18 deg), y the latitude (south of 21.5 deg).
        if (c.epsg == 4326)
        {
            const auto layer = readOneLayer(stem + ".gpkg");
            EXPECT_GT(layer.vertices.front()[0], 18.0);
            EXPECT_LT(layer.vertices.front()[1], -21.5);
        }
    }
}

TEST(PathFileCli, NotGeoreferencedGivesPixelCoordinatesAndNoCrs)
{
    const std::string dir = outDir();
    for (const char *ext : {".geojson", ".gpkg", ".shp"})
    {
        const std::string path = dir + "/p" + ext;
        const auto r = run("plan", query(pixelWeights()) + std::vector<std::string>{"--path", path});
        ASSERT_EQ(r.code, 0) << describe(r);
        const auto layer = readOneLayer(path);
        // GeoJSON cannot say "no CRS" (RFC 7946: always WGS 84, which readers assume): no crs member.
        if (std::string(ext) == ".geojson")
        {
            EXPECT_EQ(terraplan::test::readFile(path).find("\"crs\""), std::string::npos) << path;
            EXPECT_NE(r.err.find("terraplan: note: the map has no CRS, so " + path + " holds pixel coordinates"),
                      std::string::npos)
                << r.err;
        }
        else
        {
            EXPECT_FALSE(layer.hasCrs) << path;
            EXPECT_TRUE(r.err.empty()) << r.err;
        }
        ASSERT_GE(layer.vertices.size(), 3u) << path;
        EXPECT_EQ(layer.vertices.front()[0], 2.5) << path;
        EXPECT_EQ(layer.vertices.front()[1], 3.5) << path;
        EXPECT_EQ(layer.vertices.back()[0], 27.5) << path;
        EXPECT_EQ(layer.vertices.back()[1], 4.5) << path;
    }
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"p.cpg", "p.dbf", "p.geojson", "p.gpkg", "p.shp", "p.shx"}));
}

TEST(PathFileCli, TerrainPathIsLineStringZWithMapCoordinates)
{
    // Roads: a PNG mask (not georeferenced); DEM: a UTM GeoTIFF of the same size, a plane
    // z = 50 + 0.05 X - 0.02 Y [m] (X, Y metres east and south of the corner): the path takes the
    // DEM's georeference.
    const int w = 20, h = 12;
    const std::string mask =
        terraplan::test::writeImage("pf_mask.png", w, h, 1, std::vector<std::uint8_t>(std::size_t(w) * h, 255));
    std::vector<float> z;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            z.push_back(static_cast<float>(50.0 + 0.05 * 10.0 * (x + 0.5) - 0.02 * 10.0 * (y + 0.5)));
    const std::string dem = terraplan::test::writeFloatTiff("pf_dem.tif", w, h, z, std::nullopt, UTM, 32734);
    const std::string dir = outDir();
    const std::vector<std::string> args{"--roads", mask, "--dem", dem, "--start", "1,2", "--goal", "17,9"};
    const auto c = run("plan", args + std::vector<std::string>{"--path", dir + "/t.csv"});
    ASSERT_EQ(c.code, 0) << describe(c);
    std::string header;
    const auto rows = readCsv(dir + "/t.csv", header);
    EXPECT_EQ(header, "x,y,z,grade,map_x,map_y");
    const auto r = run("plan", args + std::vector<std::string>{"--path", dir + "/t.geojson"});
    ASSERT_EQ(r.code, 0) << describe(r);
    const auto layer = readOneLayer(dir + "/t.geojson");
    EXPECT_TRUE(layer.hasZ);
    EXPECT_EQ(layer.epsg, 32734);
    ASSERT_EQ(layer.vertices.size(), rows.size());
    const auto first = gdaltransform(dem, 1.5, 2.5);
    EXPECT_NEAR(layer.vertices.front()[0], first[0], 1e-6);
    EXPECT_NEAR(layer.vertices.front()[1], first[1], 1e-6);
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
        const double plane = 50.0 + 0.05 * 10.0 * rows[i][0] - 0.02 * 10.0 * rows[i][1];
        EXPECT_NEAR(layer.vertices[i][2], plane, 1e-4) << i;
        EXPECT_NEAR(rows[i][2], plane, 1e-4) << i;
        EXPECT_NEAR(layer.vertices[i][0], rows[i][4], 1e-6) << i;
    }
}

TEST(PathFileCli, UnknownExtensionIsRefusedBeforeAnything)
{
    const std::string dir = outDir();
    // Even with a map that does not exist: the extension is checked first.
    for (const auto &map : {pixelWeights(), std::string("/nonexistent/map.tif")})
    {
        const auto r = run("plan", query(map) + std::vector<std::string>{"--path", dir + "/p.kml"});
        EXPECT_EQ(r.code, 2) << describe(r);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << describe(r);
        EXPECT_NE(r.err.find("terraplan: error: --path " + dir + "/p.kml: unknown path format '.kml'"),
                  std::string::npos)
            << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
    EXPECT_TRUE(filesIn(dir).empty());
    const auto cells = run("plan", query(pixelWeights()) + std::vector<std::string>{"--path-cells"});
    EXPECT_EQ(cells.code, 2) << describe(cells);
    EXPECT_NE(cells.err.find("--path-cells needs --path"), std::string::npos) << cells.err;
}

TEST(PathFileCli, OutputsThatWouldLoseSomethingAreRefused)
{
    const std::string dir = outDir();
    // A folder where a shapefile's sibling goes; an input named by a sibling; a stale .prj.
    fs::create_directories(dir + "/p.dbf");
    const auto folder = run("plan", query(pixelWeights()) + std::vector<std::string>{"--path", dir + "/p.shp"});
    EXPECT_EQ(folder.code, 2) << describe(folder);
    EXPECT_NE(folder.err.find(dir + "/p.dbf: is a folder"), std::string::npos) << folder.err;
    EXPECT_FALSE(fs::exists(dir + "/p.shp"));
    const std::string input = terraplan::test::writeFloatTiff("pf_input.dbf", W, H, wallWeights(), NODATA);
    const auto inRun = run("plan", query(input) + std::vector<std::string>{"--path", tempDir() + "/pf_input.shp"});
    EXPECT_EQ(inRun.code, 2) << describe(inRun);
    EXPECT_NE(inRun.err.find("is the input --map"), std::string::npos) << inRun.err;
    EXPECT_FALSE(fs::exists(tempDir() + "/pf_input.shp"));
    terraplan::apps::writeText(dir + "/q.prj", "a CRS of an earlier q.shp");
    const auto prj = run("plan", query(pixelWeights()) + std::vector<std::string>{"--path", dir + "/q.shp"});
    EXPECT_EQ(prj.code, 2) << describe(prj);
    EXPECT_NE(prj.err.find("q.prj exists"), std::string::npos) << prj.err;
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"p.dbf", "q.prj"}));
    EXPECT_EQ(terraplan::test::readFile(dir + "/q.prj"), "a CRS of an earlier q.shp");
    // An existing path file is replaced by a complete new one, as every output (docs/cli.md).
    const auto first = run("plan", query(utmWeights()) + std::vector<std::string>{"--path", dir + "/r.gpkg"});
    ASSERT_EQ(first.code, 0) << describe(first);
    const auto second = run("plan", {"--map", utmWeights(), "--start", "2,3", "--goal", "27,4", "--planner",
                                     "GridDijkstra", "--path", dir + "/r.gpkg"});
    ASSERT_EQ(second.code, 0) << describe(second);
    EXPECT_EQ(readOneLayer(dir + "/r.gpkg").attributes.at(0).at("planner"), std::optional<std::string>("GridDijkstra"));
}

TEST(PathFileCli, AFullDiskIsReportedWithTheFinalNameAndLeavesNothing)
{
    // A 64 KiB tmpfs in a private mount namespace, filled to 60 kB: none of the vector files
    // fits (GDAL's GeoJSON writer would not even notice: the files are made in memory first).
    const std::string dir = outDir();
    const std::string mnt = dir + "/small";
    fs::create_directory(mnt);
    using terraplan::test::shellQuoted;
    const std::string probe =
        "unshare -rm sh -c " + shellQuoted("mount -t tmpfs -o size=64k tmpfs " + shellQuoted(mnt) + " && echo ok");
    if (terraplan::test::runCli("sh", {"-c", probe}).out != "ok\n")
        GTEST_SKIP() << "cannot mount a small tmpfs here (unshare -rm): the full-disk case is not run";
    // The paper-sized map gives a path of some hundred vertices.
    const int w = 300, h = 200;
    std::vector<float> v(std::size_t(w) * h, 1.f);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> weight(1.f, 20.f);
    for (auto &x : v)
        x = weight(rng);
    const std::string map = terraplan::test::writeFloatTiff("pf_big.tif", w, h, v, std::nullopt, UTM, 32734);
    for (const char *ext : {".geojson", ".gpkg", ".shp"})
    {
        const std::string out = mnt + "/p" + ext;
        const std::string inside = "mount -t tmpfs -o size=64k tmpfs " + shellQuoted(mnt) +
                                   " && head -c 60000 /dev/zero > " + shellQuoted(mnt + "/fill") + " && " +
                                   shellQuoted(TERRAPLAN_BINARY) + " plan --map " + shellQuoted(map) +
                                   " --start 1,1 --goal 298,198 --path " + shellQuoted(out) +
                                   " >/dev/null; echo rc=$?; ls -A " + shellQuoted(mnt);
        const auto r = terraplan::test::runCli("sh", {"-c", "unshare -rm sh -c " + shellQuoted(inside)});
        EXPECT_NE(r.out.find("rc=2\nfill\n"), std::string::npos) << ext << ": " << r.out << r.err;
        EXPECT_EQ(r.out.find("fill\n") + 5, r.out.size()) << ext << ": only the filler is left: " << r.out;
        EXPECT_NE(r.err.find(": cannot write (no space left on device)"), std::string::npos) << ext << ": " << r.err;
        EXPECT_NE(r.err.find("terraplan: error: " + mnt + "/p."), std::string::npos) << ext << ": " << r.err;
        EXPECT_EQ(r.err.find(".tmp"), std::string::npos) << ext << ": " << r.err;
    }
}

TEST(PathFileCli, PathCellsGivesEveryCrossedCell)
{
    const std::string dir = outDir();
    const auto corners =
        run("plan", query(utmWeights()) + std::vector<std::string>{"--path", dir + "/c.csv", "--json"});
    ASSERT_EQ(corners.code, 0) << describe(corners);
    const auto json = terraplan::test::parseJsonObject(corners.out);
    const auto cells =
        run("plan", query(utmWeights()) + std::vector<std::string>{"--path", dir + "/a.csv", "--path-cells"});
    ASSERT_EQ(cells.code, 0) << describe(cells);
    std::string header;
    const auto c = readCsv(dir + "/c.csv", header);
    const auto a = readCsv(dir + "/a.csv", header);
    EXPECT_EQ(header, "x,y,map_x,map_y");
    EXPECT_EQ(std::to_string(a.size()), json.at("path_cells"));
    EXPECT_LT(c.size(), a.size());
    EXPECT_EQ(a.front(), c.front());
    EXPECT_EQ(a.back(), c.back());
    const auto g =
        run("plan", query(utmWeights()) + std::vector<std::string>{"--path", dir + "/a.gpkg", "--path-cells"});
    ASSERT_EQ(g.code, 0) << describe(g);
    const auto layer = readOneLayer(dir + "/a.gpkg");
    EXPECT_EQ(layer.vertices.size(), a.size());
}

TEST(PathFileCli, PaperQueryCornersAreTheTurnsOfIts789Cells)
{
    // The paper's query (docs/cli.md): path_cells 789. --path keeps the polyline's corners,
    // --path-cells every cell; for a lattice path the corners are the cells where the chain turns.
    const std::string paper = terraplan::test::paperDir();
    if (paper.empty())
        GTEST_SKIP() << "the paper's data (../shared/paper) is absent";
    const std::string dir = outDir();
    const std::vector<std::string> q{"--map",     paper + "/maps/70933_weighted.png",
                                     "--legend",  "paper",
                                     "--start",   "82,176",
                                     "--goal",    "736,478",
                                     "--planner", "GridAStar",
                                     "--cost",    "paper"};
    const auto corners = run("plan", q + std::vector<std::string>{"--path", dir + "/c.csv", "--json"});
    ASSERT_EQ(corners.code, 0) << describe(corners);
    EXPECT_EQ(terraplan::test::parseJsonObject(corners.out).at("path_cells"), "789");
    const auto cells = run("plan", q + std::vector<std::string>{"--path", dir + "/a.csv", "--path-cells"});
    ASSERT_EQ(cells.code, 0) << describe(cells);
    std::string header;
    const auto c = readCsv(dir + "/c.csv", header);
    const auto a = readCsv(dir + "/a.csv", header);
    ASSERT_EQ(a.size(), 789u);
    std::vector<std::vector<double>> turns{a.front()};
    for (std::size_t i = 1; i + 1 < a.size(); ++i)
        if (a[i][0] - a[i - 1][0] != a[i + 1][0] - a[i][0] || a[i][1] - a[i - 1][1] != a[i + 1][1] - a[i][1])
            turns.push_back(a[i]);
    turns.push_back(a.back());
    EXPECT_EQ(c, turns);
    EXPECT_LT(c.size(), a.size());
}

TEST(PathFileCli, JsonCostsRoundTripToTheDouble)
{
    // The GeoPackage keeps the cost as a double: the JSON's text must read back as that double,
    // and the text output keeps its 10 significant digits.
    const std::string dir = outDir();
    const auto j = run("plan", query(utmWeights()) + std::vector<std::string>{"--path", dir + "/p.gpkg", "--json"});
    ASSERT_EQ(j.code, 0) << describe(j);
    const auto json = terraplan::test::parseJsonObject(j.out);
    const auto layer = readOneLayer(dir + "/p.gpkg");
    EXPECT_EQ(std::stod(json.at("cost")), layer.reals.at(0).at("cost")) << json.at("cost");
    EXPECT_EQ(std::stod(json.at("paper_cost")), layer.reals.at(0).at("paper_cost")) << json.at("paper_cost");
    EXPECT_GT(json.at("cost").size(), 11u) << "the cost has diagonal steps: more than 10 digits";
    const auto t = run("plan", query(utmWeights()));
    ASSERT_EQ(t.code, 0) << describe(t);
    std::ostringstream ten;
    ten << std::setprecision(10) << layer.reals.at(0).at("cost");
    EXPECT_NE(t.out.find("cost          " + ten.str() + "  ("), std::string::npos) << t.out;
}

// ---------------------------------------------------------------------------------------------
// bench: paths.gpkg.

TEST(PathFileCli, BenchWritesPathsGpkgWhenGeoreferenced)
{
    const auto config = [](const std::string &name, const std::string &map)
    {
        return terraplan::test::writeTextFile(name, "[problem]\nmap = " + map +
                                                        "\n[query.east]\nstart = 2,3\ngoal = 27,4\n"
                                                        "[query.back]\nstart = 25,18\ngoal = 1,1\n"
                                                        "[benchmark]\ntime_limit = 0.5\nrun_count = 2\nseed = 3\n"
                                                        "plots = false\n[planner.GridDijkstra]\n[planner.GridAStar]\n");
    };
    const std::string out = tempDir() + "/pf_bench";
    fs::remove_all(out);
    const auto r = run("bench", {config("pf_bench.cfg", utmWeights()), "--output", out});
    ASSERT_EQ(r.code, 0) << describe(r);
    EXPECT_NE(r.out.find("paths.gpkg"), std::string::npos) << r.out;
    const auto layers = readVector(out + "/paths.gpkg");
    ASSERT_EQ(layers.size(), 2u);
    std::set<std::string> names;
    for (const auto &l : layers)
    {
        names.insert(l.name);
        EXPECT_EQ(l.epsg, 32734) << l.name;
        ASSERT_EQ(l.features, 2u) << l.name;
        std::set<std::string> planners;
        for (const auto &a : l.attributes)
            planners.insert(a.at("planner").value_or(""));
        EXPECT_EQ(planners, (std::set<std::string>{"GridAStar", "GridDijkstra"})) << l.name;
        // Both are optimal: the same cost.
        EXPECT_NEAR(l.reals[0].at("cost"), l.reals[1].at("cost"), 1e-9) << l.name;
        const auto start = gdaltransform(utmWeights(), l.name == "east" ? 2.5 : 25.5, l.name == "east" ? 3.5 : 18.5);
        EXPECT_NEAR(l.vertices.front()[0], start[0], 1e-6) << l.name;
        EXPECT_NEAR(l.vertices.front()[1], start[1], 1e-6) << l.name;
    }
    EXPECT_EQ(names, (std::set<std::string>{"east", "back"}));
    // The results folder owns it: --overwrite replaces it, and the marker lists it.
    const auto again = run("bench", {config("pf_bench.cfg", utmWeights()), "--output", out, "--overwrite"});
    ASSERT_EQ(again.code, 0) << describe(again);
    EXPECT_EQ(readVector(out + "/paths.gpkg").size(), 2u);
    EXPECT_NE(terraplan::test::readFile(out + "/.terraplan-bench").find("paths.gpkg"), std::string::npos);

    // Not georeferenced: no paths.gpkg.
    const std::string px = tempDir() + "/pf_bench_px";
    fs::remove_all(px);
    const auto p = run("bench", {config("pf_bench_px.cfg", pixelWeights()), "--output", px});
    ASSERT_EQ(p.code, 0) << describe(p);
    EXPECT_FALSE(fs::exists(px + "/paths.gpkg"));
    EXPECT_EQ(p.out.find("paths.gpkg"), std::string::npos) << p.out;
}

TEST(PathFileCli, ShardsWriteTheirOwnPathsAndMergeKeepsThem)
{
    const std::string cfg = terraplan::test::writeTextFile(
        "pf_shards.cfg", "[problem]\nmap = " + utmWeights() +
                             "\n[query.east]\nstart = 2,3\ngoal = 27,4\n[benchmark]\ntime_limit = 0.5\nrun_count = "
                             "2\nseed = 3\nplots = false\n[planner.GridAStar]\n");
    const std::string a = tempDir() + "/pf_shard_a", b = tempDir() + "/pf_shard_b", m = tempDir() + "/pf_merged";
    for (const auto &d : {a, b, m})
        fs::remove_all(d);
    ASSERT_EQ(run("bench", {cfg, "--output", a, "--shard", "1/2"}).code, 0);
    ASSERT_EQ(run("bench", {cfg, "--output", b, "--shard", "2/2"}).code, 0);
    EXPECT_TRUE(fs::exists(a + "/paths.shard-1-of-2.gpkg"));
    EXPECT_TRUE(fs::exists(b + "/paths.shard-2-of-2.gpkg"));
    const auto merged = run("merge", {a, b, "--output", m});
    ASSERT_EQ(merged.code, 0) << describe(merged);
    for (const char *f : {"/paths.shard-1-of-2.gpkg", "/paths.shard-2-of-2.gpkg"})
    {
        const auto layers = readVector(m + f);
        ASSERT_EQ(layers.size(), 1u) << f;
        EXPECT_EQ(layers[0].name, "east");
        EXPECT_EQ(layers[0].features, 1u);
    }
}
