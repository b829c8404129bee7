#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <terraplan/state_spaces/RasterProjection.h>

#include "DubinsWords.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace ob = ompl::base;
namespace tss = terraplan::state_spaces;

namespace
{
    /** An SE(2) state on the stack (no allocation): the metric twin of a pixel state, handed to
        OMPL's dubins() and reedsShepp(), which read x, y and yaw only. */
    struct MetricState
    {
        double xy[2]{0.0, 0.0};
        ob::RealVectorStateSpace::StateType position;
        ob::SO2StateSpace::StateType rotation;
        ob::State *parts[2]{&position, &rotation};
        ob::SE2StateSpace::StateType state;

        explicit MetricState(const tss::Pose &pose)
        {
            position.values = xy;
            xy[0] = pose.x;
            xy[1] = pose.y;
            rotation.value = pose.yaw;
            state.components = parts;
        }
        ~MetricState()
        {
            state.components = nullptr;
            position.values = nullptr;
        }
        MetricState(const MetricState &) = delete;
        MetricState &operator=(const MetricState &) = delete;
    };

    /** The piece of a curve from OMPL's segment type (left, straight, right) and signed length
        [radius units], appended to \e curve where the previous piece ends. Pieces shorter than
        1e-12 radii are rounding noise of OMPL's curve formulas (a straight line north comes back
        as L-S-L with two arcs of 1e-16): left out. */
    void appendPiece(tss::VehicleCurve &curve, tss::Pose &at, int turn, double signedLength, double radius)
    {
        if (!(std::abs(signedLength) > 1e-12))
            return;
        tss::CurvePiece piece;
        piece.start = at;
        piece.turn = turn;
        piece.reverse = signedLength < 0.0;
        piece.length = std::abs(signedLength) * radius;
        piece.radius = radius;
        at = piece.end();
        curve.push_back(piece);
    }

    /** OMPL's interpolate() for both vehicle spaces: the state a fraction t along the curve from
        \e from to \e to (the ends copied exactly). */
    void interpolateAlongCurve(const ob::StateSpace &space, const tss::VehicleSpace &vehicle, const ob::State *from,
                               const ob::State *to, double t, ob::State *state)
    {
        if (t >= 1.0)
            space.copyState(state, to);
        else if (t <= 0.0)
            space.copyState(state, from);
        else
        {
            const tss::VehicleCurve curve = vehicle.curve(from, to);
            if (curve.empty())  // from and to are one pose: no piece to walk along
                space.copyState(state, from);
            else
                vehicle.setMetricPose(state, tss::poseAlong(curve, t * tss::curveLength(curve)));
        }
    }

    ob::RealVectorBounds rasterBounds(int width, int height)
    {
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0.0);
        bounds.setHigh(0, width);
        bounds.setHigh(1, height);
        return bounds;
    }
}  // namespace

tss::Pose tss::poseAlong(const VehicleCurve &curve, double s)
{
    if (curve.empty())
        return {};
    for (const auto &piece : curve)
    {
        if (s <= piece.length)
            return piece.at(std::max(0.0, s));
        s -= piece.length;
    }
    return curve.back().end();
}

tss::VehicleSpace::VehicleSpace(VehicleModel vehicle, int width, int height, maps::CellSize cell)
    : vehicle_(std::move(vehicle)),
      width_(width),
      height_(height),
      frame_{cell},
      distanceUnit_(std::min(cell.dx, cell.dy))
{
    const std::string problem = vehicleProblem(vehicle_);
    if (vehicle_.isPoint())
        throw ompl::Exception("VehicleSpace", "the point vehicle plans on the 2D raster spaces, not on SE(2)");
    if (!problem.empty())
        throw ompl::Exception("VehicleSpace", "vehicle '" + vehicle_.name + "': " + problem);
    if (!cell.isValid() || width <= 0 || height <= 0)
        throw ompl::Exception("VehicleSpace", "the raster must have cells and a positive cell size");
}

tss::Pose tss::VehicleSpace::metricPose(const ob::State *state) const
{
    const auto *s = state->as<ob::SE2StateSpace::StateType>();
    return frame_.toMetric(s->getX(), s->getY(), s->getYaw());
}

void tss::VehicleSpace::setPose(ob::State *state, double x, double y, double yaw)
{
    auto *s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(x, y);
    double a = std::remainder(yaw, 2.0 * M_PI);  // [-pi, pi]
    if (a >= M_PI)
        a -= 2.0 * M_PI;  // [-pi, pi): OMPL's SO2 bounds (a goal at pi is out of bounds for goal sampling)
    s->setYaw(a);
}

void tss::VehicleSpace::setMetricPose(ob::State *state, const Pose &pose) const
{
    setPose(state, frame_.pixelX(pose), frame_.pixelY(pose), pose.yaw);
}

double tss::VehicleSpace::maximumCurveExtent() const
{
    // Every shortest Dubins curve is shorter than the straight distance plus 4 pi radii (go
    // round at most once at each end), and a Reeds-Shepp curve is never longer than the Dubins
    // one: OMPL checks distance() against this bound ("should not report values larger than the
    // maximum extent").
    const double diagonal = std::hypot(width_ * frame_.cell.dx, height_ * frame_.cell.dy);
    return (diagonal + 4.0 * M_PI * vehicle_.turningRadius) / distanceUnit_;
}

// --- Dubins ------------------------------------------------------------------------------------

tss::DubinsVehicleSpace::DubinsVehicleSpace(const VehicleModel &vehicle, int width, int height, maps::CellSize cell)
    : ob::DubinsStateSpace(vehicle.turningRadius, false), VehicleSpace(vehicle, width, height, cell)
{
    setName("DubinsVehicle" + getName());
    setBounds(rasterBounds(width, height));
}

tss::VehicleCurve tss::DubinsVehicleSpace::curve(const ob::State *from, const ob::State *to) const
{
    const Pose a = metricPose(from);
    const detail::DubinsWord word = detail::shortestDubinsWord(a, metricPose(to), rho_);
    VehicleCurve pieces;
    Pose at = a;
    for (int i = 0; i < 3; ++i)
        appendPiece(pieces, at, word.turn[i], word.length[i], rho_);
    return pieces;
}

double tss::DubinsVehicleSpace::curveLengthBetween(const ob::State *from, const ob::State *to) const
{
    return rho_ * detail::shortestDubinsWord(metricPose(from), metricPose(to), rho_).total();
}

double tss::DubinsVehicleSpace::distance(const ob::State *state1, const ob::State *state2) const
{
    return curveLengthBetween(state1, state2) / distanceUnit();
}

void tss::DubinsVehicleSpace::interpolate(const ob::State *from, const ob::State *to, double t, ob::State *state) const
{
    interpolateAlongCurve(*this, *this, from, to, t, state);
}

void tss::DubinsVehicleSpace::interpolate(const ob::State *from, const ob::State *to, double t, bool & /*firstTime*/,
                                          DubinsPath & /*path*/, ob::State *state) const
{
    interpolate(from, to, t, state);
}

double tss::DubinsVehicleSpace::getMaximumExtent() const
{
    return maximumCurveExtent();
}

void tss::DubinsVehicleSpace::registerProjections()
{
    registerDefaultProjection(std::make_shared<RasterProjection>(this, width(), height()));
}

void tss::DubinsVehicleSpace::sanityChecks() const
{
    // As OMPL's Dubins space: its distance is no metric, and interpolation follows the curve.
    const double zero = std::numeric_limits<double>::epsilon();
    const double eps = std::numeric_limits<float>::epsilon();
    StateSpace::sanityChecks(zero, eps,
                             ~(STATESPACE_INTERPOLATION | STATESPACE_TRIANGLE_INEQUALITY | STATESPACE_DISTANCE_BOUND |
                               STATESPACE_DISTANCE_SYMMETRIC));
}

// --- Reeds-Shepp -------------------------------------------------------------------------------

tss::ReedsSheppVehicleSpace::ReedsSheppVehicleSpace(const VehicleModel &vehicle, int width, int height,
                                                    maps::CellSize cell)
    : ob::ReedsSheppStateSpace(vehicle.turningRadius), VehicleSpace(vehicle, width, height, cell)
{
    setName("ReedsSheppVehicle" + getName());
    setBounds(rasterBounds(width, height));
}

tss::VehicleCurve tss::ReedsSheppVehicleSpace::curve(const ob::State *from, const ob::State *to) const
{
    // One curve for both directions: OMPL's reedsShepp(a, b) and reedsShepp(b, a) may pick
    // different curves of the same length, and a bidirectional planner (BKPIECE1, ...) that
    // checked b -> a would hand over a path whose a -> b curve was never checked. So the curve
    // is always computed from the lexicographically smaller state and, from the other one,
    // driven backwards: the same pieces in the opposite order, each with its sign flipped (a
    // left arc driven the other way is still a left arc). Same set swept, same length.
    const Pose a = metricPose(from);
    const Pose b = metricPose(to);
    const bool flip = std::tie(b.x, b.y, b.yaw) < std::tie(a.x, a.y, a.yaw);
    const MetricState m1(flip ? b : a), m2(flip ? a : b);
    const ReedsSheppPath path = reedsShepp(&m1.state, &m2.state);
    int count = 0;
    while (count < 5 && path.type_[count] != RS_NOP)
        ++count;
    VehicleCurve pieces;
    Pose at = a;
    for (int k = 0; k < count; ++k)
    {
        const int i = flip ? count - 1 - k : k;
        const int turn = path.type_[i] == RS_LEFT ? 1 : path.type_[i] == RS_RIGHT ? -1 : 0;
        appendPiece(pieces, at, turn, flip ? -path.length_[i] : path.length_[i], rho_);
    }
    return pieces;
}

double tss::ReedsSheppVehicleSpace::curveLengthBetween(const ob::State *from, const ob::State *to) const
{
    const MetricState m1(metricPose(from)), m2(metricPose(to));
    return rho_ * reedsShepp(&m1.state, &m2.state).length();
}

double tss::ReedsSheppVehicleSpace::distance(const ob::State *state1, const ob::State *state2) const
{
    return curveLengthBetween(state1, state2) / distanceUnit();
}

void tss::ReedsSheppVehicleSpace::interpolate(const ob::State *from, const ob::State *to, double t,
                                              ob::State *state) const
{
    interpolateAlongCurve(*this, *this, from, to, t, state);
}

void tss::ReedsSheppVehicleSpace::interpolate(const ob::State *from, const ob::State *to, double t,
                                              bool & /*firstTime*/, ReedsSheppPath & /*path*/, ob::State *state) const
{
    interpolate(from, to, t, state);
}

double tss::ReedsSheppVehicleSpace::getMaximumExtent() const
{
    return maximumCurveExtent();
}

void tss::ReedsSheppVehicleSpace::registerProjections()
{
    registerDefaultProjection(std::make_shared<RasterProjection>(this, width(), height()));
}

void tss::ReedsSheppVehicleSpace::sanityChecks() const
{
    // As OMPL's Reeds-Shepp space: interpolation follows the curve, not a straight blend.
    const double zero = std::numeric_limits<double>::epsilon();
    const double eps = 0.1;
    StateSpace::sanityChecks(zero, eps, ~STATESPACE_INTERPOLATION);
}

// --- both --------------------------------------------------------------------------------------

ob::StateSpacePtr tss::makeVehicleStateSpace(const VehicleModel &vehicle, int width, int height, maps::CellSize cell)
{
    if (vehicle.reverse)
        return std::make_shared<ReedsSheppVehicleSpace>(vehicle, width, height, cell);
    return std::make_shared<DubinsVehicleSpace>(vehicle, width, height, cell);
}

const tss::VehicleSpace *tss::vehicleSpaceOf(const ob::StateSpace *space)
{
    return dynamic_cast<const VehicleSpace *>(space);
}
