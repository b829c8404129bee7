#include "apps/PointText.h"

#include <terraplan/maps/TextEscape.h>
#include <terraplan/maps/TextNumber.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace
{
    /** The largest pixel coordinate a raster can have: GDAL's sizes are int. Larger numbers
        cannot name a cell of any map (and would overflow the integer text of pointText). */
    constexpr double LARGEST_COORDINATE = 2147483647.0;

    bool parseNumber(const std::string &s, double &v, bool &integer)
    {
        const auto n = terraplan::maps::parseFiniteNumber(s);
        if (!n)
            return false;
        v = *n;
        integer = s.find_first_of(".eE") == std::string::npos;
        return true;
    }

    /** A continuous coordinate as parsePoint reads it back: 15 significant digits, and never
        without a '.' or an exponent, which would make it a cell index (3.0 is not cell 3). */
    std::string decimal(double v)
    {
        std::ostringstream s;
        s << std::setprecision(15) << v;
        std::string t = s.str();
        if (std::isfinite(v) && t.find_first_of(".eE") == std::string::npos)
            t += ".0";
        return t;
    }
}  // namespace

std::array<double, 2> terraplan::apps::parsePoint(const std::string &text, const std::string &what)
{
    const auto comma = text.find(',');
    double x = 0, y = 0;
    bool ix = false, iy = false;
    if (comma == std::string::npos || !parseNumber(text.substr(0, comma), x, ix) ||
        !parseNumber(text.substr(comma + 1), y, iy))
        throw std::invalid_argument(what + " '" + maps::escapeText(text) + "' is not X,Y (pixel column, row)");
    if (std::abs(x) > LARGEST_COORDINATE || std::abs(y) > LARGEST_COORDINATE)
        throw std::invalid_argument(what + " " + maps::escapeText(text) +
                                    ": number too large (pixel coordinates are at most " +
                                    std::to_string(static_cast<long>(LARGEST_COORDINATE)) + ")");
    if (ix && iy)
        return {x + 0.5, y + 0.5};  // an integer pixel means that cell's centre
    return {x, y};
}

terraplan::apps::QueryPose terraplan::apps::parsePose(const std::string &text, const std::string &what)
{
    const auto first = text.find(',');
    const auto second = first == std::string::npos ? std::string::npos : text.find(',', first + 1);
    if (second == std::string::npos)
        return {parsePoint(text, what), std::nullopt};
    const std::string heading = text.substr(second + 1);
    QueryPose pose{parsePoint(text.substr(0, second), what), maps::parseFiniteNumber(heading)};
    if (!pose.headingDegrees)
        throw std::invalid_argument(what + " '" + maps::escapeText(text) + "': the heading '" +
                                    maps::escapeText(heading) +
                                    "' is not a finite number of degrees (X,Y,HEADING: 0 = east, 90 = north)");
    return pose;
}

double terraplan::apps::headingRadians(double degrees)
{
    return std::remainder(degrees, 360.0) * (M_PI / 180.0);  // exact reduction first: 360 is 0
}

void terraplan::apps::checkPoint(const maps::RoadMap &map, const std::array<double, 2> &p, const std::string &what)
{
    std::ostringstream where;
    where << what << " (" << pointText(p) << ")";
    if (!(p[0] >= 0 && p[1] >= 0 && p[0] < map.width() && p[1] < map.height()))
        throw std::invalid_argument(where.str() + " is outside the " + std::to_string(map.width()) + " x " +
                                    std::to_string(map.height()) + " map " + map.source());
    if (!map.isFree(static_cast<int>(p[0]), static_cast<int>(p[1])))
        throw std::invalid_argument(where.str() + " is on a blocked cell of " + map.source());
}

std::string terraplan::apps::pointText(const std::array<double, 2> &p)
{
    std::ostringstream s;
    const double cx = p[0] - 0.5, cy = p[1] - 0.5;
    // Cell centres as integers, but only where a long holds them (parsePoint takes any finite
    // number, and converting one beyond long's range is undefined behaviour).
    constexpr double LONG_SAFE = 9.0e15;
    if (cx == std::floor(cx) && cy == std::floor(cy) && std::abs(cx) < LONG_SAFE && std::abs(cy) < LONG_SAFE)
        s << static_cast<long>(cx) << "," << static_cast<long>(cy);
    else
        s << decimal(p[0]) << "," << decimal(p[1]);
    return s.str();
}
