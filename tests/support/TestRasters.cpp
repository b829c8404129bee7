#include "tests/support/TestRasters.h"

#include <terraplan/maps/MapError.h>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace
{
    struct TempDir
    {
        std::string path;
        TempDir()
        {
            std::string tmpl = (std::filesystem::temp_directory_path() / "terraplan-test-XXXXXX").string();
            if (!::mkdtemp(tmpl.data()))
                throw std::runtime_error("cannot make a temporary folder");
            path = tmpl;
        }
        ~TempDir()
        {
            std::error_code ec;
            std::filesystem::remove_all(path, ec);
        }
    };

    GDALDriver *driverFor(const std::string &name)
    {
        GDALAllRegister();
        const auto ext = std::filesystem::path(name).extension().string();
        const char *drv = ext == ".png" ? "PNG" : (ext == ".jpg" ? "JPEG" : "GTiff");
        GDALDriver *d = GetGDALDriverManager()->GetDriverByName(drv);
        if (!d)
            throw std::runtime_error(std::string("no GDAL driver ") + drv);
        return d;
    }
}  // namespace

const std::string &terraplan::test::tempDir()
{
    static TempDir dir;
    return dir.path;
}

std::string terraplan::test::writeImage(const std::string &name, int width, int height, int bands,
                                        const std::vector<std::uint8_t> &pixels)
{
    const std::string path = tempDir() + "/" + name;
    GDALAllRegister();
    GDALDriver *mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDataset *ds = mem->Create("", width, height, bands, GDT_Byte, nullptr);
    for (int b = 0; b < bands; ++b)
    {
        std::vector<std::uint8_t> plane(static_cast<std::size_t>(width) * height);
        for (std::size_t i = 0; i < plane.size(); ++i)
            plane[i] = pixels[i * bands + b];
        if (ds->GetRasterBand(b + 1)->RasterIO(GF_Write, 0, 0, width, height, plane.data(), width, height, GDT_Byte, 0,
                                               0) != CE_None)
            throw std::runtime_error("write failed");
        if (bands == 4 && b == 3)
            ds->GetRasterBand(4)->SetColorInterpretation(GCI_AlphaBand);
    }
    GDALDataset *out = driverFor(name)->CreateCopy(path.c_str(), ds, FALSE, nullptr, nullptr, nullptr);
    if (!out)
        throw std::runtime_error("cannot write " + path);
    GDALClose(out);
    GDALClose(ds);
    std::remove((path + ".aux.xml").c_str());
    return path;
}

const std::string &terraplan::test::benchRoadsImage()
{
    static const std::string path = []
    {
        std::vector<std::uint8_t> px;
        for (int y = 0; y < 20; ++y)
            for (int x = 0; x < 30; ++x)
            {
                std::array<std::uint8_t, 3> c{{255, 255, 255}};
                if (y == 4 || x == 25)
                    c = {{0, 255, 0}};
                if (x == 12 && y > 8)
                    c = {{0, 0, 0}};
                px.insert(px.end(), c.begin(), c.end());
            }
        return writeImage("bench.png", 30, 20, 3, px);
    }();
    return path;
}

std::string terraplan::test::writeFloatTiff(const std::string &name, int width, int height,
                                            const std::vector<float> &values, std::optional<double> noData,
                                            std::optional<std::array<double, 6>> geoTransform, int epsg)
{
    const std::string path = tempDir() + "/" + name;
    GDALAllRegister();
    GDALDriver *tiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDataset *ds = tiff->Create(path.c_str(), width, height, 1, GDT_Float32, nullptr);
    if (!ds)
        throw std::runtime_error("cannot create " + path);
    if (noData)
        ds->GetRasterBand(1)->SetNoDataValue(*noData);
    if (geoTransform)
        ds->SetGeoTransform(geoTransform->data());
    if (epsg)
    {
        OGRSpatialReference srs;
        srs.importFromEPSG(epsg);
        ds->SetSpatialRef(&srs);
    }
    std::vector<float> copy = values;
    if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, width, height, copy.data(), width, height, GDT_Float32, 0, 0) !=
        CE_None)
        throw std::runtime_error("write failed");
    GDALClose(ds);
    return path;
}

std::string terraplan::test::writeTiledTiff(const std::string &name, int width, int height, int bands,
                                            const std::string &type, const std::vector<double> &values, int block,
                                            std::optional<double> noData)
{
    const std::string path = tempDir() + "/" + name;
    GDALAllRegister();
    GDALDriver *tiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    const std::string side = std::to_string(block);
    char **options = CSLSetNameValue(nullptr, "TILED", "YES");
    options = CSLSetNameValue(options, "BLOCKXSIZE", side.c_str());
    options = CSLSetNameValue(options, "BLOCKYSIZE", side.c_str());
    options = CSLSetNameValue(options, "INTERLEAVE", "PIXEL");
    GDALDataset *ds = tiff->Create(path.c_str(), width, height, bands, GDALGetDataTypeByName(type.c_str()), options);
    CSLDestroy(options);
    if (!ds)
        throw std::runtime_error("cannot create " + path);
    for (int b = 1; b <= bands; ++b)
    {
        if (noData)
            ds->GetRasterBand(b)->SetNoDataValue(*noData);
        std::vector<double> plane(values.begin() + std::size_t(b - 1) * width * height,
                                  values.begin() + std::size_t(b) * width * height);
        if (ds->GetRasterBand(b)->RasterIO(GF_Write, 0, 0, width, height, plane.data(), width, height, GDT_Float64, 0,
                                           0) != CE_None)
            throw std::runtime_error("write failed");
    }
    GDALClose(ds);
    return path;
}

std::string terraplan::test::writeTextFile(const std::string &name, const std::string &text)
{
    const std::string path = tempDir() + "/" + name;
    std::ofstream(path) << text;
    return path;
}

terraplan::maps::RoadMapPtr terraplan::test::mapFromArt(const std::vector<std::string> &rows, maps::CellSize cellSize)
{
    const int h = static_cast<int>(rows.size());
    const int w = static_cast<int>(rows.at(0).size());
    std::vector<float> weights;
    for (const auto &r : rows)
        for (char c : r)
            weights.push_back(c == '#' ? maps::BLOCKED : (c == '.' ? 1.f : static_cast<float>(c - '0')));
    return std::make_shared<maps::RoadMap>(w, h, std::move(weights), cellSize, "art");
}

terraplan::maps::RoadMapPtr terraplan::test::randomMap(std::mt19937 &rng, int width, int height, double pBlocked,
                                                       bool continuous, maps::CellSize cell)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const float classes[] = {1.f, 2.f, 5.f, 10.f, 100.f};
    std::vector<float> weights(static_cast<std::size_t>(width) * height);
    for (auto &w : weights)
    {
        if (u(rng) < pBlocked)
            w = maps::BLOCKED;
        else if (continuous)
            w = static_cast<float>(0.5 + 19.5 * u(rng));
        else
            w = classes[std::uniform_int_distribution<int>(0, 4)(rng)];
    }
    // Keep at least one free cell so the map is valid.
    weights[0] = weights[0] == maps::BLOCKED ? 1.f : weights[0];
    return std::make_shared<maps::RoadMap>(width, height, std::move(weights), cell, "random");
}

std::string terraplan::test::paperDir()
{
    std::string dir;
    if (const char *env = std::getenv("TERRAPLAN_PAPER_DIR"))
        dir = env;
    else
        dir = TERRAPLAN_DEFAULT_PAPER_DIR;
    return std::filesystem::exists(dir + "/maps/70933_weighted.png") ? dir : std::string();
}

std::string terraplan::test::mapErrorOf(const std::function<void()> &f)
{
    try
    {
        f();
    }
    catch (const maps::MapError &e)
    {
        return e.what();
    }
    return "(no error)";
}

const std::vector<std::string> &terraplan::test::twoWallsArt()
{
    static const std::vector<std::string> rows = {
        "....................#...................",  //
        "....................#...................",  //
        "....................#.........#.........",  //
        "......55555.........#.........#.........",  //
        "......55555.........#.........#.........",  //
        "....................#.........#.........",  //
        "..........###.......#.........#.........",  //
        "..........###.......#.........#.........",  //
        "....................#.........#.........",  //
        "..............................#.........",  //
        "..............................#.........",  //
        "..............................#.........",  //
    };
    return rows;
}
