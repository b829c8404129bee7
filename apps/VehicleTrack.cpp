#include "apps/VehicleTrack.h"

#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>

namespace
{
    const ompl::base::SE2StateSpace::StateType &se2(const ompl::base::State *s)
    {
        return *s->as<ompl::base::SE2StateSpace::StateType>();
    }

    /** Degrees in (-180, 180]. */
    double degrees(double yaw)
    {
        double d = std::remainder(yaw * (180.0 / M_PI), 360.0);
        return d == -180.0 ? 180.0 : d;
    }
}  // namespace

std::vector<terraplan::apps::VehiclePathState> terraplan::apps::vehiclePathStates(
    const state_spaces::VehicleSpace &space, const ompl::geometric::PathGeometric &path)
{
    std::vector<VehiclePathState> states;
    const std::size_t n = path.getStateCount();
    bool lastReverse = false;
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto &s = se2(path.getState(i));
        VehiclePathState v{s.getX(), s.getY(), degrees(s.getYaw()), lastReverse};
        if (i + 1 < n)
        {
            const auto curve = space.curve(path.getState(i), path.getState(i + 1));
            if (!curve.empty())
            {
                v.reverse = curve.front().reverse;
                lastReverse = curve.back().reverse;
            }
        }
        states.push_back(v);
    }
    return states;
}

std::vector<terraplan::apps::TrackSample> terraplan::apps::vehicleTrack(const state_spaces::VehicleSpace &space,
                                                                        const ompl::geometric::PathGeometric &path,
                                                                        double step)
{
    std::vector<TrackSample> track;
    const auto &frame = space.frame();
    const auto add = [&](const state_spaces::Pose &p, bool reverse) {
        track.push_back({{frame.pixelX(p), frame.pixelY(p)}, p.yaw, reverse});
    };
    const std::size_t n = path.getStateCount();
    if (n == 0)
        return track;
    const auto &first = se2(path.getState(0));
    track.push_back({{first.getX(), first.getY()}, first.getYaw(), false});
    for (std::size_t i = 0; i + 1 < n; ++i)
    {
        for (const auto &piece : space.curve(path.getState(i), path.getState(i + 1)))
        {
            const int k = std::max(1, static_cast<int>(std::ceil(piece.length / step)));
            for (int j = 1; j <= k; ++j)
                add(piece.at(j == k ? piece.length : piece.length * j / k), piece.reverse);
        }
        // The state itself ends the motion (the curve's end equals it up to rounding).
        const auto &s = se2(path.getState(i + 1));
        track.back().point = {s.getX(), s.getY()};
    }
    if (!track.empty() && track.size() > 1)
        track.front().reverse = track[1].reverse;
    return track;
}

std::vector<std::array<double, 2>> terraplan::apps::trackPoints(const std::vector<TrackSample> &track)
{
    std::vector<std::array<double, 2>> points;
    points.reserve(track.size());
    for (const auto &t : track)
        points.push_back(t.point);
    return points;
}

std::vector<std::array<double, 2>> terraplan::apps::footprintOutline(const state_spaces::VehicleModel &vehicle,
                                                                     const state_spaces::MetricFrame &frame, double x,
                                                                     double y, double yaw)
{
    const state_spaces::Pose at = frame.toMetric(x, y, yaw);
    const double c = std::cos(yaw), s = std::sin(yaw);
    std::vector<std::array<double, 2>> outline;
    for (const auto &b : vehicle.footprint)
    {
        const state_spaces::Pose p{at.x + c * b[0] - s * b[1], at.y + s * b[0] + c * b[1], yaw};
        outline.push_back({frame.pixelX(p), frame.pixelY(p)});
    }
    return outline;
}
