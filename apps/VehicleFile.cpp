#include "apps/VehicleFile.h"

#include <terraplan/maps/TextNumber.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace
{
    using terraplan::apps::echoedText;
    using terraplan::apps::IniKey;
    using terraplan::apps::IniPlace;
    using terraplan::state_spaces::BodyPoint;

    const char *const KEYS[] = {"name",           "length",  "width",          "rear_overhang", "footprint",
                                "turning_radius", "reverse", "reverse_factor", "max_grade",     "max_roll"};

    std::string keyList()
    {
        std::string list;
        for (const char *k : KEYS)
            list += (list.empty() ? "" : ", ") + std::string(k);
        return list;
    }

    /** A finite number, or the error at the key's line. */
    double number(const IniPlace &place, const IniKey &key)
    {
        const auto v = terraplan::maps::parseFiniteNumber(key.value);
        if (!v)
            place.at(key).fail(key.name, echoedText(key.value) + " is not a number");
        return *v;
    }

    /** The largest vehicle dimension accepted [m]: a bigger one is a typo (and would print as 1e300). */
    constexpr double MAX_SIZE = 1000.0;
    /** The largest vehicle file read [bytes]: a vehicle is a dozen lines. */
    constexpr std::size_t MAX_VEHICLE_FILE_BYTES = std::size_t(1) << 20;

    double positive(const IniPlace &place, const IniKey &key, const char *unit)
    {
        const double v = number(place, key);
        if (!(v > 0.0))
            place.at(key).fail(key.name, echoedText(key.value) + " must be a number > 0 " + unit);
        return v;
    }

    double nonNegative(const IniPlace &place, const IniKey &key, const char *unit)
    {
        const double v = number(place, key);
        if (!(v >= 0.0))
            place.at(key).fail(key.name, echoedText(key.value) + " must be a number >= 0 " + unit);
        return v;
    }

    /** A length [m] of the body: at most MAX_SIZE. */
    double sized(const IniPlace &place, const IniKey &key, double v)
    {
        if (v > MAX_SIZE)
            place.at(key).fail(key.name, echoedText(key.value) + " must be at most 1000 m");
        return v;
    }

    bool boolean(const IniPlace &place, const IniKey &key)
    {
        if (key.value == "true" || key.value == "1" || key.value == "yes")
            return true;
        if (key.value == "false" || key.value == "0" || key.value == "no")
            return false;
        place.at(key).fail(key.name, echoedText(key.value) + " is not true or false");
    }

    /** "x,y x,y ..." [m]. */
    std::vector<BodyPoint> footprint(const IniPlace &place, const IniKey &key)
    {
        std::vector<BodyPoint> points;
        std::istringstream words(key.value);
        std::string word;
        while (words >> word)
        {
            const auto comma = word.find(',');
            const auto x =
                comma == std::string::npos ? std::nullopt : terraplan::maps::parseFiniteNumber(word.substr(0, comma));
            const auto y =
                comma == std::string::npos ? std::nullopt : terraplan::maps::parseFiniteNumber(word.substr(comma + 1));
            if (!x || !y)
                place.at(key).fail(key.name, echoedText(word) +
                                                 " is not a vertex x,y [m] (the footprint is \"x,y x,y ...\", "
                                                 "body frame: x forward, y left)");
            if (std::abs(*x) > MAX_SIZE || std::abs(*y) > MAX_SIZE)
                place.at(key).fail(key.name, echoedText(word) + ": a vertex coordinate must be at most 1000 m");
            points.push_back({*x, *y});
        }
        return points;
    }

    /** Whether a footprint is convex and counter-clockwise, as state_spaces::vehicleProblem
        checks it (a vehicle made of it alone). */
    std::string footprintProblem(const std::vector<BodyPoint> &points)
    {
        terraplan::state_spaces::VehicleModel v;
        v.footprint = points;
        v.turningRadius = 1.0;
        return terraplan::state_spaces::vehicleProblem(v);
    }
}  // namespace

terraplan::state_spaces::VehicleModel terraplan::apps::vehicleFromSection(const IniSection &section,
                                                                          const std::string &file,
                                                                          const std::string &defaultName)
{
    const IniPlace place{file, section.name, 0};
    std::map<std::string, const IniKey *> given;
    for (const auto &key : section.keys)
    {
        if (std::find(std::begin(KEYS), std::end(KEYS), key.name) == std::end(KEYS))
            place.at(key).fail(key.name, "unknown key (a vehicle has " + keyList() + ")");
        given[key.name] = &key;  // parseIni refuses a key given twice
    }
    const auto find = [&](const char *name) -> const IniKey *
    {
        const auto it = given.find(name);
        return it == given.end() ? nullptr : it->second;
    };
    const auto require = [&](const char *name, const char *what) -> const IniKey &
    {
        const IniKey *k = find(name);
        if (!k)
            place.fail(name, std::string("missing (") + what + ")");
        return *k;
    };

    state_spaces::VehicleModel v;
    v.name = defaultName;
    if (const IniKey *k = find("name"))
    {
        if (k->value.empty())
            place.at(*k).fail(k->name, "empty (leave the key out for the default, " + echoedText(defaultName) + ")");
        v.name = k->value;
    }
    if (const IniKey *k = find("footprint"))
    {
        for (const char *rect : {"length", "width", "rear_overhang"})
            if (const IniKey *r = find(rect))
                place.at(*r).fail(r->name, "give footprint or length, width and rear_overhang, not both");
        v.footprint = footprint(place, *k);
        const std::string problem = footprintProblem(v.footprint);
        if (!problem.empty())
            place.at(*k).fail(k->name, echoedText(k->value) + ": " + problem);
        double minX = std::numeric_limits<double>::infinity(), maxX = -minX, minY = minX, maxY = -minX;
        for (const auto &p : v.footprint)
        {
            minX = std::min(minX, p[0]);
            maxX = std::max(maxX, p[0]);
            minY = std::min(minY, p[1]);
            maxY = std::max(maxY, p[1]);
        }
        v.length = maxX - minX;
        v.width = maxY - minY;
    }
    else
    {
        const IniKey &length = require("length", "the vehicle's length, a number > 0 [m], or a footprint");
        v.length = sized(place, length, positive(place, length, "[m]"));
        const IniKey &width = require("width", "the vehicle's width, a number > 0 [m], or a footprint");
        v.width = sized(place, width, positive(place, width, "[m]"));
        double rearOverhang = v.length / 4.0;
        if (const IniKey *r = find("rear_overhang"))
        {
            rearOverhang = sized(place, *r, nonNegative(place, *r, "[m]"));
            if (rearOverhang > v.length)
                place.at(*r).fail(r->name, echoedText(r->value) +
                                               " puts the rear axle in front of the vehicle (at most length = " +
                                               length.value + " [m])");
        }
        v.footprint = state_spaces::rectangleFootprint(v.length, v.width, rearOverhang);
    }
    const IniKey &radius = require("turning_radius", "the minimum turning radius, 0.01 to 1e6 [m]");
    v.turningRadius = number(place, radius);
    if (!(v.turningRadius >= 0.01 && v.turningRadius <= 1e6))
        place.at(radius).fail(radius.name, echoedText(radius.value) + " must be between 0.01 and 1e6 m");
    if (const IniKey *k = find("reverse"))
        v.reverse = boolean(place, *k);
    v.reverseFactor = 2.0;
    if (const IniKey *k = find("reverse_factor"))
    {
        v.reverseFactor = number(place, *k);
        if (!(v.reverseFactor >= 1.0 && v.reverseFactor <= 1000.0))
            place.at(*k).fail(k->name,
                              echoedText(k->value) + " must be a number from 1 to 1000 (the cost factor of reversing)");
    }
    if (const IniKey *k = find("max_grade"))
        v.maxGrade = positive(place, *k, "(rise/run)");
    if (const IniKey *k = find("max_roll"))
        v.maxRoll = positive(place, *k, "(rise/run)");
    const std::string problem = state_spaces::vehicleProblem(v);  // what the checks above may have missed
    if (!problem.empty())
        throw std::invalid_argument(file + ": [" + section.name + "]: " + problem);
    return v;
}

std::string terraplan::apps::vehicleFileProblem(const std::string &path)
{
    if (path.empty())
        return "empty (give car, point or a vehicle file)";
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return echoedText(path) + " is a folder, not a vehicle file";
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return "cannot read the vehicle file " + echoedText(path) + " (give car, point or a vehicle file)";
    return {};
}

terraplan::state_spaces::VehicleModel terraplan::apps::readVehicleFile(const std::string &path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw std::invalid_argument(path + ": is a folder, not a vehicle file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::invalid_argument(path +
                                    ": cannot read the vehicle file (--vehicle takes car, point or a "
                                    "vehicle file)");
    // Bounded: /dev/zero or a raster given by mistake is not read to the end of memory.
    std::string text;
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0)
    {
        text.append(chunk, static_cast<std::size_t>(in.gcount()));
        if (text.size() > MAX_VEHICLE_FILE_BYTES)
            throw std::invalid_argument(path + ": is over 1 MiB: not a vehicle file");
    }
    const auto sections = parseIni(text, path);
    const IniSection *vehicle = nullptr;
    for (const auto &s : sections)
    {
        if (s.name != "vehicle")
            throw std::invalid_argument(path + ": [" + s.name +
                                        "]: unknown section (a vehicle file has one [vehicle])");
        vehicle = &s;
    }
    if (!vehicle)
        throw std::invalid_argument(path + ": no [vehicle] section");
    return vehicleFromSection(*vehicle, path, std::filesystem::path(path).stem().string());
}

terraplan::state_spaces::VehicleModel terraplan::apps::vehicleArgument(const std::string &text)
{
    if (const auto builtin = state_spaces::builtinVehicle(text))
        return *builtin;
    return readVehicleFile(text);
}

const char *terraplan::apps::vehicleFileFormat()
{
    return R"(Vehicle file (INI; --vehicle FILE, bench's [problem] vehicle = FILE or its [vehicle] section):
  [vehicle]
  name = van               ; optional (default: the file's stem; "vehicle" in bench)
  length = 5.2             ; [m] > 0
  width = 2.0              ; [m] > 0
  rear_overhang = 1.1      ; [m] rear axle centre (reference point) in front of the rear edge (default length / 4)
  footprint = 0,-1 4,-1 4,1 0,1   ; instead of length, width, rear_overhang: convex CCW polygon, body frame [m]
                           ;   (x forward, y left, origin at the rear axle centre)
  turning_radius = 6       ; [m] 0.01 to 1e6, of the rear axle centre
  reverse = true           ; true | false (default false: forward only, Dubins curves; true: Reeds-Shepp)
  reverse_factor = 2       ; 1 to 1000, cost factor of reversing pieces (default 2)
  max_grade = 0.25         ; optional, along the path [rise/run] (with --dem; the smaller of it and --max-grade)
  max_roll = 0.15          ; optional, across the path [rise/run] (with --dem)
Built-ins: car (4.5 x 1.8 m, rear axle 1.0 m from the rear edge, radius 5 m, reverse at factor 2), point.
)";
}
