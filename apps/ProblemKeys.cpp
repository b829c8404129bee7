#include "apps/ProblemKeys.h"

#include "apps/CommandLine.h"
#include "apps/IniFile.h"
#include "apps/VehicleFile.h"
#include "apps/WarpInput.h"
#include <terraplan/maps/RasterLimits.h>
#include <terraplan/maps/TextNumber.h>

#include <filesystem>
#include <stdexcept>

namespace
{
    using terraplan::apps::ProblemKey;
    using terraplan::apps::ProblemSpec;
    using terraplan::apps::ProblemValue;
    using Kind = terraplan::apps::ProblemValueKind;

    /** The value of a PATH, LEGEND or COST key. */
    const std::string &text(const ProblemValue &v)
    {
        return std::get<std::string>(v);
    }

    double number(const ProblemValue &v)
    {
        return std::get<double>(v);
    }

    std::string resolve(const std::string &base, const std::string &p)
    {
        if (p.empty() || std::filesystem::path(p).is_absolute())
            return p;
        return (std::filesystem::path(base) / p).lexically_normal().string();
    }

    // One row per key (clang-format would spread each lambda over several lines).
    // clang-format off
    const std::vector<ProblemKey> KEYS = {
        {"map", "map", Kind::PATH, "road map: colour-coded image (with --legend) or single-band weight raster", "",
         true, [](ProblemSpec &p, const ProblemValue &v) { p.map.map = text(v); }},
        {"legend", "legend", Kind::LEGEND,
         "colour legend: 'paper' (black blocked, green 1, white 100) or a legend file", "", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.map.legend = text(v); }},
        {"mask", "mask", Kind::PATH, "binary road mask: alone (with --weight/--weights), or restricting --map", "",
         true, [](ProblemSpec &p, const ProblemValue &v) { p.map.mask = text(v); }},
        {"roads", "roads", Kind::PATH, "the same as --mask (the roads over a --dem)", "", false,
         [](ProblemSpec &p, const ProblemValue &v) { p.map.mask = text(v); }},
        {"weights", "weights", Kind::PATH, "weight raster on --mask", "", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.map.weights = text(v); }},
        {"weight", "weight", Kind::FLOAT, "uniform road weight on --mask", "1", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.map.weight = std::get<float>(v); }},
        {"nodata", "nodata", Kind::NUMBER, "weight value meaning blocked", "the raster's nodata", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.map.noData = number(v); }},
        {"cell_size", "cell-size", Kind::CELL, "cell size [m]: DX (square) or DX,DY (along x, along y)",
         "from the georeference, else 1; a DEM needs one", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.map.cellSize = std::get<terraplan::maps::CellSize>(v); }},
        {"dem", "dem", Kind::PATH, "elevation model: plan on terrain with the weighted-slope cost", "", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.dem = text(v); }},
        {"z_scale", "z-scale", Kind::NUMBER, "DEM metres per raster unit", "1", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.demOptions.zScale = number(v); }},
        {"z_offset", "z-offset", Kind::NUMBER, "DEM metres added after scaling", "0", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.demOptions.zOffset = number(v); }},
        {"k_up", "k-up", Kind::NUMBER, "extra cost per unit of uphill grade", "1", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.slope.kUp = number(v); }},
        {"k_down", "k-down", Kind::NUMBER, "extra cost per unit of downhill grade", "0", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.slope.kDown = number(v); }},
        {"max_grade", "max-grade", Kind::NUMBER, "steepest drivable grade, rise/run", "no limit", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.slope.maxGrade = number(v); }},
        {"max_cells", "max-cells", Kind::CELLS, "largest raster accepted [cells]", "what fits in memory", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.map.limits.maxCells = std::get<std::uint64_t>(v); }},
        {"cost", "cost", Kind::COST,
         "cost model optimised: exact (line integral), paper (step model) or slope (weighted slope, with --dem)",
         "exact; slope with --dem", true, [](ProblemSpec &p, const ProblemValue &v) { p.cost = text(v); }},
        {"warp", "warp", Kind::WARP,
         "utm: first warp every raster to the UTM zone of the road map's centre (roads nearest, DEM bilinear)",
         "none", true, [](ProblemSpec &p, const ProblemValue &v) { p.warp = text(v); }},
        {"vehicle", "vehicle", Kind::VEHICLE,
         "vehicle planned for: car (4.5 x 1.8 m, radius 5 m, reverses), point, or a vehicle file (plan --help-vehicle); "
         "a vehicle's start and goal take a heading X,Y,HEADING [deg]", "point", true,
         [](ProblemSpec &p, const ProblemValue &v) { p.vehicle = terraplan::apps::vehicleArgument(text(v)); p.vehicleSource = text(v); }},
    };
    // clang-format on
}  // namespace

const char *const terraplan::apps::CELL_SIZE_EXPECTED = "is not a cell size (DX or DX,DY, each a number > 0 [m])";

std::optional<terraplan::maps::CellSize> terraplan::apps::parseCellSize(const std::string &text)
{
    const auto comma = text.find(',');
    const auto side = [](const std::string &part) -> std::optional<double>
    {
        const auto v = maps::parseFiniteNumber(part);
        if (!v || !(*v > 0.0))
            return std::nullopt;
        return v;
    };
    if (comma == std::string::npos)
    {
        const auto d = side(text);
        return d ? std::optional<maps::CellSize>(maps::CellSize(*d)) : std::nullopt;
    }
    const auto dx = side(text.substr(0, comma));
    const auto dy = side(text.substr(comma + 1));  // "1,2,3": "2,3" is not a number
    if (!dx || !dy)
        return std::nullopt;
    return maps::CellSize(*dx, *dy);
}

const std::vector<terraplan::apps::ProblemKey> &terraplan::apps::problemKeys()
{
    return KEYS;
}

const terraplan::apps::ProblemKey *terraplan::apps::findIniProblemKey(const std::string &ini)
{
    for (const auto &key : KEYS)
        if (ini == key.ini)
            return &key;
    return nullptr;
}

std::string terraplan::apps::iniProblemKeyList()
{
    std::string list;
    for (const auto &key : KEYS)
        if (key.listed)
            list += (list.empty() ? "" : ", ") + std::string(key.ini);
    return list;
}

terraplan::apps::ProblemValue terraplan::apps::iniProblemValue(const ProblemKey &key, const std::string &text,
                                                               const std::string &base)
{
    switch (key.kind)
    {
        case Kind::PATH:
            return resolve(base, text);
        case Kind::LEGEND:
            return text == "paper" ? text : resolve(base, text);
        case Kind::COST:
            if (text != "exact" && text != "paper" && text != "slope")
                throw std::invalid_argument(echoedText(text) + " is not exact, paper or slope");
            return text;
        case Kind::WARP:
            if (!isWarpValue(text))
                throw std::invalid_argument(echoedText(text) + " is not utm or none");
            return text;
        case Kind::VEHICLE:
        {
            if (terraplan::state_spaces::builtinVehicle(text))
                return text;
            // Refused here, at the config's line: what the file's own reader says names --vehicle.
            const std::string path = resolve(base, text);
            const std::string problem = terraplan::apps::vehicleFileProblem(path);
            if (!problem.empty())
                throw std::invalid_argument(problem);
            return path;
        }
        case Kind::NUMBER:
        case Kind::FLOAT:
        {
            const auto v = maps::parseFiniteNumber(text);
            if (!v)
                throw std::invalid_argument(echoedText(text) + " is not a number");
            return key.kind == Kind::FLOAT ? ProblemValue(static_cast<float>(*v)) : ProblemValue(*v);
        }
        case Kind::CELL:
        {
            const auto c = parseCellSize(text);
            if (!c)
                throw std::invalid_argument(echoedText(text) + " " + CELL_SIZE_EXPECTED);
            return *c;
        }
        case Kind::CELLS:
        {
            const auto n = parseWhole(text, 1, maps::MAX_INDEXABLE_CELLS);
            if (!n)
                throw std::invalid_argument(echoedText(text) + " is not a whole number from 1 to " +
                                            std::to_string(maps::MAX_INDEXABLE_CELLS));
            return *n;
        }
    }
    throw std::logic_error("iniProblemValue: unknown value kind");
}

void terraplan::apps::readIniProblemKey(const IniPlace &place, const ProblemKey &key, const IniKey &line,
                                        const std::string &base, ProblemSpec &spec)
{
    const IniPlace w = place.at(line);
    ProblemValue value;
    try
    {
        value = iniProblemValue(key, line.value, base);
    }
    catch (const std::invalid_argument &e)
    {
        w.fail(line.name, e.what());
    }
    if (key.kind == ProblemValueKind::COST && !spec.cost.empty() && spec.cost != line.value)
        w.fail(line.name, "cost and objective disagree");
    key.set(spec, value);
}
