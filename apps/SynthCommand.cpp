#include "apps/SynthCommand.h"

#include "apps/AtomicFile.h"
#include "apps/CommandLine.h"
#include <terraplan/maps/RasterLimits.h>

#include <boost/program_options.hpp>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace po = boost::program_options;

namespace
{
    /** SplitMix64: a tiny generator whose output is fixed by the seed on every platform
        (std::uniform_*_distribution is not), so synth files are byte-identical everywhere. */
    class Rng
    {
    public:
        explicit Rng(std::uint64_t seed) : state_(seed) {}
        std::uint64_t next()
        {
            std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
            return z ^ (z >> 31);
        }
        /** Uniform in [0, 1). */
        double uniform() { return (next() >> 11) * (1.0 / 9007199254740992.0); }
        /** Uniform integer in [lo, hi]. */
        int between(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }

    private:
        std::uint64_t state_;
    };

    // Road classes (B, G, R for OpenCV) and their legend weights.
    const cv::Scalar PAVED(0, 200, 0), GRAVEL(0, 200, 230), TRACK(255, 255, 255), RIVER(200, 0, 0);

    /** Fractal terrain by the diamond-square algorithm on a (2^k + 1)^2 grid [m]. */
    std::vector<double> diamondSquare(Rng &rng, int k, double relief, double roughness)
    {
        const int n = (1 << k) + 1;
        std::vector<double> z(static_cast<std::size_t>(n) * n, 0.0);
        auto at = [&](int x, int y) -> double & { return z[static_cast<std::size_t>(y) * n + x]; };
        for (int y : {0, n - 1})
            for (int x : {0, n - 1})
                at(x, y) = relief * rng.uniform();
        double amp = relief;
        for (int step = n - 1; step > 1; step /= 2, amp *= roughness)
        {
            const int h = step / 2;
            for (int y = h; y < n; y += step)
                for (int x = h; x < n; x += step)
                    at(x, y) = 0.25 * (at(x - h, y - h) + at(x + h, y - h) + at(x - h, y + h) + at(x + h, y + h)) +
                               amp * (rng.uniform() - 0.5);
            for (int y = 0; y < n; y += h)
                for (int x = (y / h) % 2 == 0 ? h : 0; x < n; x += step)
                {
                    double sum = 0.0;
                    int count = 0;
                    for (const auto &d :
                         {std::make_pair(-h, 0), std::make_pair(h, 0), std::make_pair(0, -h), std::make_pair(0, h)})
                    {
                        const int xx = x + d.first, yy = y + d.second;
                        if (xx >= 0 && yy >= 0 && xx < n && yy < n)
                        {
                            sum += at(xx, yy);
                            ++count;
                        }
                    }
                    at(x, y) = sum / count + amp * (rng.uniform() - 0.5);
                }
        }
        return z;
    }

    void road(cv::Mat &img, cv::Point a, cv::Point b, const cv::Scalar &c, int width)
    {
        cv::line(img, a, b, c, width, cv::LINE_8);  // no anti-aliasing: only legend colours
    }

    /** The road network: a paved loop, gravel diagonals, a jittered track grid, dead-end spurs,
        and a river (blocked) crossed by two bridges. */
    cv::Mat roadNetwork(Rng &rng, int w, int h)
    {
        cv::Mat img(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
        for (int y = h / 14; y < h; y += h / 5)
            road(img, {2, y}, {w - 3, y + rng.between(-h / 25, h / 25)}, TRACK, 2);
        for (int x = w / 16; x < w; x += w / 6)
            road(img, {x, 2}, {x + rng.between(-w / 25, w / 25), h - 3}, TRACK, 2);
        road(img, {w / 40, h - h / 10}, {w / 2, h / 8}, GRAVEL, 3);
        road(img, {w - w / 4, h - 5}, {w - w / 40, h / 4}, GRAVEL, 3);
        const int m = w / 25;
        road(img, {m, m}, {m, h - h / 5}, PAVED, 3);
        road(img, {m, h - h / 5}, {w - m, h - h / 5}, PAVED, 3);
        road(img, {w - m, h - h / 5}, {w - m, m}, PAVED, 3);
        for (int i = 0; i < 8; ++i)
        {
            const cv::Point a(rng.between(w / 10, w - w / 10), rng.between(h / 10, h - h / 10));
            road(img, a, a + cv::Point(rng.between(-w / 12, w / 12), rng.between(-h / 12, h / 12)), TRACK, 2);
        }
        // The river meanders down the map at 60 % of the width; two bridges cross it.
        double x = 0.6 * w;
        std::vector<int> riverX(h);
        for (int y = 0; y < h; ++y)
        {
            x += 1.6 * (rng.uniform() - 0.5);
            riverX[y] = static_cast<int>(x);
            for (int dx = -3; dx <= 3; ++dx)
                img.at<cv::Vec3b>(y, std::clamp(riverX[y] + dx, 0, w - 1)) = cv::Vec3b(200, 0, 0);
        }
        for (const auto &bridge : {std::make_pair(h * 2 / 5, TRACK), std::make_pair(h - h / 5, PAVED)})
        {
            const int y = bridge.first;
            road(img, {riverX[y] - 8, y}, {riverX[y] + 8, y}, bridge.second, 3);
        }
        return img;
    }

    void writePng(const std::string &path, const cv::Mat &img)
    {
        // Fixed PNG settings: the bytes depend on the pixels only.
        if (!cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 9, cv::IMWRITE_PNG_STRATEGY, 0}))
            throw std::runtime_error(path + ": cannot write");
    }

    void writeDem(const std::string &path, const std::vector<float> &z, int w, int h, double cell)
    {
        GDALAllRegister();
        GDALDriver *tiff = GetGDALDriverManager()->GetDriverByName("GTiff");
        char **options = nullptr;
        options = CSLSetNameValue(options, "COMPRESS", "DEFLATE");
        GDALDataset *ds = tiff->Create(path.c_str(), w, h, 1, GDT_Float32, options);
        CSLDestroy(options);
        if (!ds)
            throw std::runtime_error(path + ": cannot write");
        double gt[6] = {500000.0, cell, 0.0, 5000000.0, 0.0, -cell};  // UTM 33N, north up
        ds->SetGeoTransform(gt);
        OGRSpatialReference srs;
        srs.importFromEPSG(32633);
        ds->SetSpatialRef(&srs);
        ds->GetRasterBand(1)->SetNoDataValue(-9999.0);
        std::vector<float> copy = z;
        const CPLErr err = ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, copy.data(), w, h, GDT_Float32, 0, 0);
        GDALClose(ds);
        if (err != CE_None)
            throw std::runtime_error(path + ": cannot write");
        std::remove((path + ".aux.xml").c_str());
    }

    /** The vehicle demo's weight raster: demo_vehicle.tif [m] geometry at 0.5 m cells. */
    constexpr int VEHICLE_W = 300, VEHICLE_H = 200;  // [cells]
    constexpr double VEHICLE_CELL = 0.5;             // [m]
    constexpr std::uint8_t VEHICLE_PAVED = 1, VEHICLE_GRAVEL = 3;

    /** Fills the cells [x0, x1) x [y0, y1) with \e weight. */
    void fillCells(cv::Mat &m, int x0, int y0, int x1, int y1, std::uint8_t weight)
    {
        m(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(weight);
    }

    /** The vehicle demo map (300 x 200 cells of 0.5 m; 0 = blocked), one query through three
        places where a car (4.5 x 1.8 m, radius 5 m) and a point answer differently:
        - a dead-end spur, 4 m wide (rows 22-29, x 10-59), where the query starts facing the dead
          end (west): no car can turn round in it, so it backs out into the yard north of the
          junction (x 60-83, rows 2-21) and drives off forwards (Reeds-Shepp), or is stuck
          (forward only);
        - the main road, 5 m wide (x 60-69, down to row 149), turning east at a right-angle
          corner into the bottom road (rows 140-149, x 60-149): the point hugs the inner corner
          (70, 140), the car swings wide;
        - from there to the goal's road (rows 140-149, x 250-291), a narrow paved alley 1.5 m
          wide (rows 144-146, x 150-249) that the point takes and the 1.8 m car cannot, and a
          gravel loop 8 m wide round the block (x 134-149 and 250-265, rows 78-149; rows 78-93
          between them) that the car must take.
        The bottom 50 rows stay blocked (the pictures' legend goes there). Fixed geometry: no
        part depends on the seed. */
    cv::Mat vehicleDemoMap()
    {
        cv::Mat m(VEHICLE_H, VEHICLE_W, CV_8UC1, cv::Scalar(0));
        const int bottom = 140;                                         // first row of the bottom roads
        fillCells(m, 134, 78, 150, bottom + 10, VEHICLE_GRAVEL);        // the loop: up,
        fillCells(m, 134, 78, 266, 94, VEHICLE_GRAVEL);                 // across,
        fillCells(m, 250, 78, 266, bottom + 10, VEHICLE_GRAVEL);        // and down
        fillCells(m, 10, 22, 60, 30, VEHICLE_PAVED);                    // the dead-end spur
        fillCells(m, 60, 2, 84, 22, VEHICLE_PAVED);                     // the yard
        fillCells(m, 60, 2, 70, bottom + 10, VEHICLE_PAVED);            // the main road
        fillCells(m, 60, bottom, 150, bottom + 10, VEHICLE_PAVED);      // after the corner
        fillCells(m, 150, bottom + 4, 250, bottom + 7, VEHICLE_PAVED);  // the alley
        fillCells(m, 250, bottom, 292, bottom + 10, VEHICLE_PAVED);     // the goal's road
        return m;
    }

    /** A byte weight GeoTIFF (UTM 33N, north up, \e cell [m], nodata 0 = blocked). */
    void writeWeights(const std::string &path, const cv::Mat &weights, double cell)
    {
        GDALAllRegister();
        GDALDriver *tiff = GetGDALDriverManager()->GetDriverByName("GTiff");
        char **options = nullptr;
        options = CSLSetNameValue(options, "COMPRESS", "DEFLATE");
        GDALDataset *ds = tiff->Create(path.c_str(), weights.cols, weights.rows, 1, GDT_Byte, options);
        CSLDestroy(options);
        if (!ds)
            throw std::runtime_error(path + ": cannot write");
        double gt[6] = {510000.0, cell, 0.0, 5000000.0, 0.0, -cell};
        ds->SetGeoTransform(gt);
        OGRSpatialReference srs;
        srs.importFromEPSG(32633);
        ds->SetSpatialRef(&srs);
        ds->GetRasterBand(1)->SetNoDataValue(0.0);
        cv::Mat copy = weights.clone();
        const CPLErr err = ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, weights.cols, weights.rows, copy.data,
                                                          weights.cols, weights.rows, GDT_Byte, 0, 0);
        GDALClose(ds);
        if (err != CE_None)
            throw std::runtime_error(path + ": cannot write");
        std::remove((path + ".aux.xml").c_str());
    }

    /** What `synth` was asked for. */
    struct SynthOptions
    {
        std::uint64_t seed = 1;
        std::string out = "maps/data";
        int width = 200, height = 150;
        double cell = 2.0, relief = 60.0;  ///< DEM cell size and relief [m]
    };

    /** The options from \e args, checked; none after printing the help. */
    std::optional<SynthOptions> parseSynthOptions(const std::vector<std::string> &args)
    {
        SynthOptions o;
        std::string seedText;
        po::options_description desc("options");
        auto add = desc.add_options();
        add("seed", po::value(&seedText), "random seed (default 1; 0 to 2^64 - 1): the same seed gives the same bytes");
        add("out", po::value(&o.out), "output folder (default maps/data)");
        add("width", po::value(&o.width), "columns (200)");
        add("height", po::value(&o.height), "rows (150)");
        add("cell-size", po::value(&o.cell), "DEM cell size [m] (2)");
        add("relief", po::value(&o.relief), "DEM relief [m] (60)");
        add("help", "print this help");
        po::variables_map vm;
        po::store(po::command_line_parser(args).options(desc).run(), vm);
        po::notify(vm);
        if (vm.count("help"))
        {
            std::cout << "usage: terraplan synth [--seed N] [--out DIR]\n" << desc;
            return std::nullopt;
        }
        if (o.width < 32 || o.height < 32 || o.width > 8192 || o.height > 8192)
            throw std::invalid_argument("--width and --height must be in [32, 8192]");
        if (vm.count("seed"))
            o.seed = terraplan::apps::wholeArgument("--seed", seedText, 0, UINT64_MAX);
        if (!(o.cell > 0) || !std::isfinite(o.cell) || !(o.relief >= 0) || !std::isfinite(o.relief))
            throw std::invalid_argument("--cell-size must be finite and > 0 and --relief finite and >= 0 [m]");
        return o;
    }

    /** The smallest k >= 1 whose (2^k + 1) square covers the map. */
    int coveringPower(int width, int height)
    {
        int k = 1;
        while ((1 << k) + 1 < std::max(width, height))
            ++k;
        return k;
    }

    /** Refuses a map too large for the memory available, or an output that is not a folder. */
    void checkCanGenerate(const SynthOptions &o, int n)
    {
        // What synth holds at once: the fractal field (doubles on the covering n x n square),
        // the DEM and its copy for GDAL (floats), the road picture (3 bytes) and two masks.
        terraplan::maps::RasterLimits limits;
        limits.bytesPerCell = 8.0 * n * n / (double(o.width) * o.height) + 4.0 + 4.0 + 3.0 + 1.0 + 1.0;
        limits.purpose = "generating the maps";
        terraplan::maps::checkRasterSize("--width " + std::to_string(o.width) + " --height " + std::to_string(o.height),
                                         o.width, o.height, limits);
        if (!std::filesystem::is_directory(o.out))
            throw std::invalid_argument("--out " + o.out + ": not a folder");
    }

    /** The DEM [m]: the map's top-left part of the n x n \e field, as floats; refuses a relief
        whose elevations leave the range of floats. */
    std::vector<float> cropDem(const std::vector<double> &field, int n, const SynthOptions &o)
    {
        std::vector<float> dem(static_cast<std::size_t>(o.width) * o.height);
        for (int y = 0; y < o.height; ++y)
            for (int x = 0; x < o.width; ++x)
            {
                const float z = static_cast<float>(field[static_cast<std::size_t>(y) * n + x]);
                if (!std::isfinite(z))
                {
                    std::ostringstream msg;
                    msg << "--relief " << o.relief << " [m] gives elevations beyond the range of the DEM's floats";
                    throw std::invalid_argument(msg.str());
                }
                dem[static_cast<std::size_t>(y) * o.width + x] = z;
            }
        return dem;
    }

    /** The terrain's road mask: every road of the network white, the rest (and the river) black. */
    cv::Mat terrainRoadMask(const cv::Mat &roads)
    {
        cv::Mat mask;
        cv::inRange(roads, cv::Scalar(0, 150, 0), cv::Scalar(255, 255, 255), mask);
        cv::Mat river;
        cv::inRange(roads, RIVER, RIVER, river);
        mask.setTo(0, river);
        return mask;
    }

    /** Writes the five files into o.out, all or none. */
    void writeMaps(const SynthOptions &o, const cv::Mat &roads, const std::vector<float> &dem, const cv::Mat &mask)
    {
        terraplan::apps::OutputSet outputs;
        writePng(outputs.add(o.out + "/demo_roads.png"), roads);
        terraplan::apps::writeText(outputs.add(o.out + "/demo_roads.legend"),
                                   "# terraplan legend for demo_roads.png: r g b weight (first match wins)\n"
                                   "0-9     180-255 0-9     1        # green: paved\n"
                                   "200-255 180-220 0-9     5        # yellow: gravel\n"
                                   "250-255 250-255 250-255 20       # white: track\n"
                                   "0-9     0-9     0-9     blocked  # black: no road\n"
                                   "0-9     0-9     150-255 blocked  # blue: river\n");
        writeDem(outputs.add(o.out + "/demo_dem.tif"), dem, o.width, o.height, o.cell);
        writePng(outputs.add(o.out + "/demo_terrain_roads.png"), mask);
        writeWeights(outputs.add(o.out + "/demo_vehicle.tif"), vehicleDemoMap(), VEHICLE_CELL);
        outputs.commit();
    }
}  // namespace

int terraplan::apps::synthCommand(const std::vector<std::string> &args)
{
    const auto options = parseSynthOptions(args);
    if (!options)
        return 0;
    const SynthOptions &o = *options;
    const int k = coveringPower(o.width, o.height);
    const int n = (1 << k) + 1;
    checkCanGenerate(o, n);

    Rng rng(o.seed);
    const cv::Mat roads = roadNetwork(rng, o.width, o.height);
    // The terrain: fractal, cropped from the smallest (2^k + 1) square that covers the map.
    const auto field = diamondSquare(rng, k, o.relief, 0.55);
    writeMaps(o, roads, cropDem(field, n, o), terrainRoadMask(roads));
    std::cout << "wrote " << o.out
              << "/demo_roads.png, demo_roads.legend, demo_dem.tif, demo_terrain_roads.png, demo_vehicle.tif (seed "
              << o.seed << ")\n";
    return 0;
}
