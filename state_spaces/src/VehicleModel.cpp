#include <terraplan/state_spaces/VehicleModel.h>

#include <algorithm>
#include <cmath>

double terraplan::state_spaces::VehicleModel::bodyRadius() const
{
    double r = 0.0;
    for (const auto &p : footprint)
        r = std::max(r, std::hypot(p[0], p[1]));
    return r;
}

std::vector<terraplan::state_spaces::BodyPoint> terraplan::state_spaces::rectangleFootprint(double length, double width,
                                                                                            double rearOverhang)
{
    const double back = -rearOverhang;
    const double front = length - rearOverhang;
    const double half = 0.5 * width;
    return {{back, -half}, {front, -half}, {front, half}, {back, half}};
}

terraplan::state_spaces::VehicleModel terraplan::state_spaces::carVehicle()
{
    VehicleModel car;
    car.name = "car";
    car.length = 4.5;
    car.width = 1.8;
    car.footprint = rectangleFootprint(car.length, car.width, 1.0);
    car.turningRadius = 5.0;
    car.reverse = true;
    car.reverseFactor = 2.0;
    return car;
}

terraplan::state_spaces::VehicleModel terraplan::state_spaces::pointVehicle()
{
    VehicleModel point;
    point.name = "point";
    return point;
}

std::optional<terraplan::state_spaces::VehicleModel> terraplan::state_spaces::builtinVehicle(const std::string &name)
{
    if (name == "car")
        return carVehicle();
    if (name == "point")
        return pointVehicle();
    return std::nullopt;
}

namespace
{
    constexpr double MIN_TURNING_RADIUS = 0.01;  // [m]
    constexpr double MAX_TURNING_RADIUS = 1e6;   // [m]
    constexpr double MAX_REVERSE_FACTOR = 1000.0;
}  // namespace

std::string terraplan::state_spaces::vehicleProblem(const VehicleModel &vehicle)
{
    if (vehicle.isPoint())
        return {};
    // OMPL's Dubins and Reeds-Shepp curves assert on a radius near 0 (and lose all precision at
    // a huge one); a reverse factor beyond 1000 only makes costs overflow.
    if (!(vehicle.turningRadius >= MIN_TURNING_RADIUS && vehicle.turningRadius <= MAX_TURNING_RADIUS))
        return "the turning radius must be between 0.01 and 1e6 m";
    if (!(vehicle.reverseFactor >= 1.0 && vehicle.reverseFactor <= MAX_REVERSE_FACTOR))
        return "the reverse cost factor must be between 1 and 1000";
    if (!(vehicle.maxGrade >= 0.0) || !(vehicle.maxRoll >= 0.0))
        return "grade and roll limits must be >= 0 (rise/run)";
    const auto &f = vehicle.footprint;
    if (f.size() < 3)
        return "the footprint needs at least 3 vertices";
    for (const auto &p : f)
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
            return "a footprint vertex is not a finite number";
    // Convex and counter-clockwise: every turn is to the left and the turns add up to one
    // full turn (a star polygon turns left at every vertex too, but winds more than once).
    double turning = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        const auto &a = f[i];
        const auto &b = f[(i + 1) % f.size()];
        const auto &c = f[(i + 2) % f.size()];
        const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
        const double cross = ux * vy - uy * vx;
        if (!(cross > 0.0))
            return "the footprint must be a convex polygon, its vertices counter-clockwise";
        turning += std::atan2(cross, ux * vx + uy * vy);
    }
    if (std::abs(turning - 2.0 * M_PI) > 1e-6)
        return "the footprint must be a convex polygon, its vertices counter-clockwise";
    return {};
}
