#include "apps/WeightsCommand.h"

#include "apps/AtomicFile.h"
#include "apps/CommandLine.h"
#include <terraplan/imagery/ImageBands.h>
#include <terraplan/imagery/SurfaceClusters.h>
#include <terraplan/imagery/SurfaceFeatures.h>
#include <terraplan/imagery/SurfaceRules.h>
#include <terraplan/imagery/WeightRaster.h>
#include <terraplan/maps/CellGeometry.h>
#include <terraplan/maps/ElevationMapIO.h>
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/RasterWarp.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/maps/TextEscape.h>
#include <terraplan/maps/TextNumber.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace po = boost::program_options;

namespace
{
    using terraplan::imagery::Classification;

    /** What `weights` was asked for. */
    struct WeightsOptions
    {
        std::string mask, image, rules, dem, out, preview;
        terraplan::imagery::BandChoice bands;
        int classes{3};
        std::uint64_t seed{1};
        int window{5};
        std::optional<float> offroad;
        bool force{false}, json{false};
    };

    std::string usage(const po::options_description &desc)
    {
        return "usage: terraplan weights --mask MASK --image IMAGE [--nir BAND] [--red B --green B --blue B]\n"
               "         [--rules FILE | --classes K] [--window N] [--dem DEM] [--offroad W]\n"
               "         --out WEIGHTS.tif [--preview PREVIEW.png] [--force] [--json]\n"
               "A weighted road map from imagery: per road pixel of the mask a vegetation index (NDVI with\n"
               "--nir, else the visible-band ExG), brightness, texture, road width (and slope with --dem),\n"
               "classified by the rules file or by K-means into K classes (default 3) ordered by vegetation\n"
               "and texture; the weights go to a Float32 GeoTIFF on the mask's grid that `terraplan plan\n"
               "--map WEIGHTS.tif` reads (nodata 0 off the roads).\n" +
               [&]
        {
            std::ostringstream s;
            s << desc;
            return s.str();
        }();
    }

    int bandArgument(const po::variables_map &vm, const char *name)
    {
        if (!vm.count(name))
            return 0;
        return static_cast<int>(
            terraplan::apps::wholeArgument(std::string("--") + name, vm[name].as<std::string>(), 1, 65535));
    }

    std::optional<WeightsOptions> readOptions(const std::vector<std::string> &args)
    {
        using terraplan::apps::wholeArgument;
        WeightsOptions o;
        po::options_description desc("options");
        auto add = desc.add_options();
        add("mask", po::value(&o.mask),
            "road mask (as `plan --mask` reads it: road where the brightest channel "
            "exceeds half the mask's maximum)");
        add("image", po::value(&o.image), "the image (any raster GDAL reads) on the mask's grid");
        add("red", po::value<std::string>(), "red band number (default: the first colour band)");
        add("green", po::value<std::string>(), "green band number (default: the second colour band)");
        add("blue", po::value<std::string>(), "blue band number (default: the third colour band)");
        add("nir", po::value<std::string>(), "near-infrared band number: the vegetation index is then NDVI");
        add("rules", po::value(&o.rules),
            "rules file: NAME WEIGHT R,G,B FEATURE=LO..HI ... per line (see "
            "README); instead of K-means");
        add("classes", po::value<std::string>(), "K-means classes K, 1 to 16 (default 3)");
        add("seed", po::value<std::string>(), "K-means seed (default 1)");
        add("window", po::value<std::string>(), "texture window [cells], odd, 3 to 101 (default 5)");
        add("dem", po::value(&o.dem), "DEM on the mask's grid: gives the rules' slope feature");
        add("offroad", po::value<std::string>(), "weight of the cells off the road (default: blocked, nodata)");
        add("out", po::value(&o.out), "the weight GeoTIFF to write (.tif)");
        add("preview", po::value(&o.preview), "a PNG of the classes in their colours");
        add("force", po::bool_switch(&o.force), "replace --out and --preview if they exist");
        add("json", po::bool_switch(&o.json), "print one JSON object instead of the legend");
        add("help", "print this help");
        po::variables_map vm;
        po::store(po::command_line_parser(args).options(desc).run(), vm);
        if (vm.count("help"))
        {
            std::cout << usage(desc);
            return std::nullopt;
        }
        po::notify(vm);
        for (const char *required : {"mask", "image", "out"})
            if (!vm.count(required))
                throw std::invalid_argument(std::string("the option '--") + required + "' is required but missing");
        o.bands.red = bandArgument(vm, "red");
        o.bands.green = bandArgument(vm, "green");
        o.bands.blue = bandArgument(vm, "blue");
        o.bands.nir = bandArgument(vm, "nir");
        if (vm.count("rules") && vm.count("classes"))
            throw std::invalid_argument("give --rules FILE or --classes K, not both");
        if (vm.count("classes"))
            o.classes = static_cast<int>(
                wholeArgument("--classes", vm["classes"].as<std::string>(), 1, terraplan::imagery::MAX_CLUSTERS));
        if (vm.count("seed"))
        {
            if (vm.count("rules"))
                throw std::invalid_argument("--seed is for K-means (--classes), not --rules");
            o.seed = wholeArgument("--seed", vm["seed"].as<std::string>(), 0, UINT64_MAX);
        }
        if (vm.count("window"))
        {
            o.window = static_cast<int>(wholeArgument("--window", vm["window"].as<std::string>(), 3, 101));
            if (o.window % 2 == 0)
                throw std::invalid_argument("--window must be odd (the window is centred on the pixel), got " +
                                            std::to_string(o.window));
        }
        if (!o.dem.empty() && o.rules.empty())
            throw std::invalid_argument(
                "--dem gives the rules' slope feature: give --rules FILE too (K-means "
                "clusters surfaces only)");
        if (vm.count("offroad"))
        {
            const std::string t = vm["offroad"].as<std::string>();
            const auto w = terraplan::maps::parseFiniteNumber(t);
            if (!w || !(*w > 0.0) || !std::isfinite(static_cast<float>(*w)))
                throw std::invalid_argument("--offroad must be a weight > 0, got '" + terraplan::maps::escapeText(t) +
                                            "'");
            o.offroad = static_cast<float>(*w);
        }
        return o;
    }

    std::string lowerExtension(const std::string &path)
    {
        std::string e = std::filesystem::path(path).extension().string();
        for (char &c : e)
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return e;
    }

    /** Refuses outputs that would lose something or could not be written, before any work. */
    void checkWeightsOutputs(const WeightsOptions &o)
    {
        terraplan::apps::checkOutputs(
            {{"--out", o.out}, {"--preview", o.preview}},
            {{"--mask", o.mask}, {"--image", o.image}, {"--rules", o.rules}, {"--dem", o.dem}});
        const std::string e = lowerExtension(o.out);
        if (e != ".tif" && e != ".tiff")
            throw std::invalid_argument("--out " + o.out + ": the weight raster is a GeoTIFF: name it .tif");
        if (!o.preview.empty() && lowerExtension(o.preview) != ".png")
            throw std::invalid_argument("--preview " + o.preview + ": the preview is a PNG: name it .png");
        std::error_code ec;
        for (const auto &[option, path] : {std::make_pair("--out", o.out), std::make_pair("--preview", o.preview)})
            if (!path.empty() && !o.force && std::filesystem::exists(path, ec))
                throw std::invalid_argument(std::string(option) + " " + path + ": exists; give --force to replace it");
    }

    /** The mask's cell size [m]: from its georeference, else 1 m. */
    terraplan::maps::CellSize maskCell(const terraplan::maps::RasterFrame &frame, const std::string &path)
    {
        if (!frame.geo)
            return 1.0;
        return terraplan::maps::cellGeometry(*frame.geo, frame.width, frame.height, path).cell;
    }

    /** The DEM's grade per cell of the mask's grid (NaN without data). */
    std::vector<float> demSlope(const WeightsOptions &o, const terraplan::maps::RasterFrame &maskFrame,
                                terraplan::maps::CellSize cell)
    {
        const auto demFrame = terraplan::maps::readRasterFrame(o.dem);
        terraplan::imagery::checkSameGrid(o.dem, demFrame, o.mask, maskFrame);
        terraplan::maps::DemOptions d;
        d.cellSize = cell;
        return terraplan::maps::slopeMap(terraplan::maps::loadElevationMap(o.dem, d));
    }

    std::string jsonText(const std::string &s)
    {
        std::string out = "\"";
        for (char c : s)
        {
            if (c == '"' || c == '\\')
                out += '\\';
            if (static_cast<unsigned char>(c) < 0x20)
            {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                out += buf;
                continue;
            }
            out += c;
        }
        return out + "\"";
    }

    void printSummary(const WeightsOptions &o, const terraplan::imagery::SurfaceFeatures &f, const Classification &c,
                      const std::string &method)
    {
        const auto counts = c.counts();
        const double road = static_cast<double>(f.roadCells.size());
        const std::size_t cells = static_cast<std::size_t>(f.width) * f.height;
        auto weightText = [](float w)
        {
            if (w == terraplan::maps::BLOCKED)
                return std::string("blocked");
            std::ostringstream s;
            s << w;
            return s.str();
        };
        if (o.json)
        {
            std::cout << "{\"mask\":" << jsonText(o.mask) << ",\"image\":" << jsonText(o.image)
                      << ",\"out\":" << jsonText(o.out) << ",\"preview\":" << jsonText(o.preview)
                      << ",\"method\":" << jsonText(method) << ",\"width\":" << f.width << ",\"height\":" << f.height
                      << ",\"road_pixels\":" << f.roadCells.size() << ",\"classes\":[";
            for (std::size_t k = 0; k < c.classes.size(); ++k)
            {
                const auto &s = c.classes[k];
                std::cout << (k ? "," : "") << "{\"name\":" << jsonText(s.name) << ",\"weight\":"
                          << (s.weight == terraplan::maps::BLOCKED ? std::string("null") : weightText(s.weight))
                          << ",\"pixels\":" << counts[k] << ",\"share\":" << (road > 0 ? counts[k] / road : 0.0)
                          << ",\"colour\":[" << int(s.colour[0]) << "," << int(s.colour[1]) << "," << int(s.colour[2])
                          << "],\"description\":" << jsonText(s.description) << "}";
            }
            std::cout << "],\"unclassified_pixels\":" << counts.back() << "}" << std::endl;
            return;
        }
        std::cout << "terraplan weights: " << f.roadCells.size() << " road pixels of " << cells << " (" << std::fixed
                  << std::setprecision(2) << 100.0 * road / std::max<std::size_t>(1, cells) << " %), " << method
                  << "\n";
        std::cout << std::left << std::setw(16) << "class" << std::right << std::setw(10) << "weight" << std::setw(12)
                  << "pixels" << std::setw(9) << "share"
                  << "  colour       "
                  << "what\n";
        for (std::size_t k = 0; k < c.classes.size(); ++k)
        {
            const auto &s = c.classes[k];
            std::ostringstream colour;
            colour << int(s.colour[0]) << "," << int(s.colour[1]) << "," << int(s.colour[2]);
            std::cout << std::left << std::setw(16) << s.name << std::right << std::setw(10) << weightText(s.weight)
                      << std::setw(12) << counts[k] << std::setw(7) << std::setprecision(1)
                      << (road > 0 ? 100.0 * counts[k] / road : 0.0) << " %  " << std::left << std::setw(13)
                      << colour.str() << s.description << "\n";
        }
        if (counts.back())
            std::cout << counts.back() << " road pixels without slope data are blocked\n";
        std::cout << "wrote " << o.out << " (Float32, nodata 0 "
                  << (o.offroad ? "on blocked classes; off-road weight " : "off the roads")
                  << (o.offroad ? weightText(*o.offroad) : "") << ")" << (o.preview.empty() ? "" : ", " + o.preview)
                  << std::endl;
    }
}  // namespace

int terraplan::apps::weightsCommand(const std::vector<std::string> &args)
{
    const auto options = readOptions(args);
    if (!options)
        return 0;
    const WeightsOptions &o = *options;
    // 1. Everything that can be refused without reading pixels: outputs, the rules file.
    checkWeightsOutputs(o);
    std::optional<imagery::SurfaceRules> rules;
    if (!o.rules.empty())
        rules = imagery::SurfaceRules::fromFile(o.rules);
    // 2. The inputs on one grid: the mask (read as `plan --mask` reads it), the image, the DEM.
    maps::RasterLimits limits;
    limits.bytesPerCell = 64.0;  // bands and features [bytes/cell]
    limits.purpose = "computing the weights";
    const maps::RasterFrame maskFrame = maps::readRasterFrame(o.mask);
    int width = 0, height = 0;
    const std::vector<bool> road = maps::readMask(o.mask, width, height, limits);
    const imagery::ImageBands bands = imagery::readImageBands(o.image, o.bands, maskFrame, o.mask, limits);
    if (!maskFrame.geo && maps::readRasterFrame(o.image).geo)
        std::cerr << "terraplan: note: the mask " << o.mask << " has no georeference, so neither has " << o.out
                  << " (pixel coordinates)" << std::endl;
    const maps::CellSize cell = maskCell(maskFrame, o.mask);
    std::optional<std::vector<float>> slope;
    if (!o.dem.empty())
        slope = demSlope(o, maskFrame, cell);
    // 3. Features and classes.
    imagery::FeatureOptions fo;
    fo.window = o.window;
    fo.cell = cell;
    const imagery::SurfaceFeatures features = imagery::computeFeatures(bands, road, fo, slope ? &*slope : nullptr);
    if (features.roadCells.empty())
        throw maps::MapError(o.mask, "has no road pixels");
    std::string method;
    Classification classes;
    if (rules)
    {
        classes = rules->classify(features);
        method = "rules of " + o.rules;
    }
    else
    {
        imagery::ClusterOptions co;
        co.k = o.classes;
        co.seed = o.seed;
        classes = imagery::clusterSurfaces(features, co);
        std::ostringstream m;
        m << "K-means, " << o.classes << " classes (seed " << o.seed << ") on";
        for (auto f : imagery::clusterFeatures(features))
            m << " " << imagery::featureName(f);
        method = m.str();
    }
    // 4. The outputs, all or none.
    OutputSet outputs;
    imagery::writeWeightTiff(outputs.add(o.out), width, height, imagery::weightGrid(features, classes, o.offroad),
                             maskFrame.geo, o.out);
    if (!o.preview.empty())
        imagery::writePreviewPng(outputs.add(o.preview), features, classes, o.offroad.has_value(), o.preview);
    outputs.commit();
    printSummary(o, features, classes, method);
    return 0;
}
