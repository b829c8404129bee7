#include <terraplan/state_spaces/VehicleMotionValidator.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>

namespace
{
    const terraplan::state_spaces::VehicleSpace *requireVehicleSpace(const ompl::base::SpaceInformationPtr &si)
    {
        const auto *space = terraplan::state_spaces::vehicleSpaceOf(si->getStateSpace().get());
        if (space == nullptr)
            throw ompl::Exception("VehicleMotionValidator", "the state space is not a vehicle space");
        return space;
    }
}  // namespace

terraplan::state_spaces::VehicleMotionValidator::VehicleMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                                        std::shared_ptr<const BlockedGeometry> geometry,
                                                                        maps::ElevationMapPtr dem)
    : ompl::base::MotionValidator(si),
      space_(requireVehicleSpace(si)),
      collision_(std::move(geometry), space_->vehicle()),
      dem_(std::move(dem))
{
    sampleStep_ = 0.5 * std::max(space_->vehicle().width, std::min(space_->frame().cell.dx, space_->frame().cell.dy));
    if (dem_ && (dem_->width() != space_->width() || dem_->height() != space_->height()))
        throw ompl::Exception("VehicleMotionValidator", "the DEM and the road map differ in size");
}

double terraplan::state_spaces::VehicleMotionValidator::sweep(const VehicleCurve &curve, bool refine) const
{
    const double radius = space_->vehicle().bodyRadius();
    double done = 0.0;     // arc length of the pieces before this one [m]
    double lastOk = -1.0;  // arc length of the last pose checked valid [m]
    double lastD = -1.0;   // clearance there [m] (a piece starts where the previous one ends)
    for (const auto &piece : curve)
    {
        const double speed = 1.0 + std::abs(piece.yawRate()) * radius;  // body speed bound [m/m]
        // A straight piece of a box footprint is decided exactly by its swept box.
        const auto straight = collision_.straightCollides(piece);
        if (straight && !*straight)
        {
            done += piece.length;
            lastOk = done;
            lastD = -1.0;
            continue;
        }
        if (straight && !refine)
            return std::max(0.0, lastOk);
        double s = 0.0;
        if (lastD >= 0.0)  // the previous piece's end, already checked
            s = std::min(piece.length, std::max(lastD / speed, FLOOR));
        for (;;)
        {
            const Pose pose = piece.at(s);
            const double d = collision_.clearance(pose);
            if (d <= 0.0 && collision_.collides(pose))
            {
                if (!refine || lastOk < done)
                    return std::max(0.0, lastOk);
                // The contact lies between the last valid pose and this one (both on this
                // piece): bisect to REFINE [m] with exact collision tests.
                double lo = lastOk - done, hi = s;
                while (hi - lo > REFINE)
                {
                    const double mid = 0.5 * (lo + hi);
                    (collision_.collides(piece.at(mid)) ? hi : lo) = mid;
                }
                return done + lo;
            }
            lastOk = done + s;
            lastD = d;
            if (s >= piece.length)
                break;
            s = std::min(piece.length, s + std::max(d / speed, FLOOR));
        }
        if (straight)  // the swept box touches a cell the sweep's floor stepped over
            return done;
        done += piece.length;
    }
    return -1.0;
}

double terraplan::state_spaces::VehicleMotionValidator::terrain(const VehicleCurve &curve) const
{
    if (!dem_)
        return -1.0;
    const auto &frame = space_->frame();
    const auto &vehicle = space_->vehicle();
    const double h = 0.5 * std::min(frame.cell.dx, frame.cell.dy);
    const bool rollLimited = std::isfinite(vehicle.maxRoll);
    auto z = [&](const Pose &p) { return dem_->at(frame.pixelX(p), frame.pixelY(p)); };
    // |dz/dn| across the heading (n = the body's left axis), central difference over 2h [m].
    auto roll = [&](const Pose &p)
    {
        const double nx = -std::sin(p.yaw) * h, ny = std::cos(p.yaw) * h;
        const double zl = z({p.x + nx, p.y + ny, p.yaw});
        const double zr = z({p.x - nx, p.y - ny, p.yaw});
        return std::abs(zl - zr) / (2.0 * h);  // NaN when either is
    };
    double done = 0.0;
    double bad = -1.0;
    forEachCurveStep(curve, frame,
                     [&](const Pose &a, const Pose &b, double length, const CurvePiece &)
                     {
                         const double za = z(a), zb = z(b);
                         bool ok = !std::isnan(za) && !std::isnan(zb);
                         if (ok && length > 0.0)
                             ok = !(std::abs(zb - za) / length > vehicle.maxGrade);
                         if (ok && rollLimited)
                         {
                             const double ra = roll(a), rb = roll(b);
                             ok = !std::isnan(ra) && !std::isnan(rb) && ra <= vehicle.maxRoll && rb <= vehicle.maxRoll;
                         }
                         if (!ok)
                         {
                             bad = done;
                             return false;
                         }
                         done += length;
                         return true;
                     });
    return bad;
}

bool terraplan::state_spaces::VehicleMotionValidator::collidesOnSamples(const VehicleCurve &curve) const
{
    const double length = curveLength(curve);
    const int n = static_cast<int>(std::floor(length / sampleStep_));
    for (int i = n; i >= 1; --i)
        if (collision_.collides(poseAlong(curve, std::min(length, i * sampleStep_))))
            return true;
    return false;
}

double terraplan::state_spaces::VehicleMotionValidator::lastValidLength(const VehicleCurve &curve, bool refine) const
{
    const double t = terrain(curve);
    // The terrain check is cheap: when it fails, only the curve up to its failure is swept.
    if (t >= 0.0)
    {
        VehicleCurve head;
        double left = t;
        for (const auto &piece : curve)
        {
            if (left <= 0.0)
                break;
            head.push_back(piece);
            head.back().length = std::min(piece.length, left);
            left -= piece.length;
        }
        const double c = sweep(head, refine);
        return c >= 0.0 ? c : t;
    }
    return sweep(curve, refine);
}

bool terraplan::state_spaces::VehicleMotionValidator::checkMotion(const ompl::base::State *s1,
                                                                  const ompl::base::State *s2) const
{
    const VehicleCurve curve = space_->curve(s1, s2);
    bool ok = false;
    if (curve.empty())
        ok = !collision_.collides(space_->metricPose(s2));
    else
        ok = !collidesOnSamples(curve) && lastValidLength(curve, false) < 0.0;
    if (ok)
        ++valid_;
    else
        ++invalid_;
    return ok;
}

bool terraplan::state_spaces::VehicleMotionValidator::checkMotion(
    const ompl::base::State *s1, const ompl::base::State *s2, std::pair<ompl::base::State *, double> &lastValid) const
{
    const VehicleCurve curve = space_->curve(s1, s2);
    double bad = -1.0;
    if (curve.empty())
        bad = collision_.collides(space_->metricPose(s2)) ? 0.0 : -1.0;
    else
        bad = lastValidLength(curve, true);
    if (bad < 0.0)
    {
        ++valid_;
        return true;
    }
    ++invalid_;
    const double total = curveLength(curve);
    lastValid.second = total > 0.0 ? std::min(1.0, bad / total) : 0.0;
    if (lastValid.first != nullptr)
        space_->setMetricPose(lastValid.first, curve.empty() ? space_->metricPose(s1) : poseAlong(curve, bad));
    return false;
}
