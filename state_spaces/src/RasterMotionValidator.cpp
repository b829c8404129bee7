#include <terraplan/state_spaces/RasterMotionValidator.h>

#include <terraplan/maps/GridTraversal.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>

terraplan::state_spaces::RasterMotionValidator::RasterMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                                      maps::RoadMapPtr map)
    : ompl::base::MotionValidator(si), map_(std::move(map))
{
    if (!map_)
        throw ompl::Exception("RasterMotionValidator", "no road map");
}

double terraplan::state_spaces::RasterMotionValidator::firstBlocked(const ompl::base::State *s1,
                                                                    const ompl::base::State *s2) const
{
    const auto *a = s1->as<ompl::base::RealVectorStateSpace::StateType>();
    const auto *b = s2->as<ompl::base::RealVectorStateSpace::StateType>();
    const maps::RoadMap &map = *map_;
    double blockedAt = 1.0;
    const bool whole = maps::traverseSegment(a->values[0], a->values[1], b->values[0], b->values[1],
                                             [&](int cx, int cy, double tIn, double, maps::Step)
                                             {
                                                 if (!map.contains(cx, cy) || !map.isFreeAt(map.index(cx, cy)))
                                                 {
                                                     blockedAt = tIn;
                                                     return false;
                                                 }
                                                 return true;
                                             });
    if (!whole && blockedAt == 1.0)
        blockedAt = 0.0;  // not a segment (non-finite coordinates)
    return blockedAt;
}

bool terraplan::state_spaces::RasterMotionValidator::checkMotion(const ompl::base::State *s1,
                                                                 const ompl::base::State *s2) const
{
    const bool ok = si_->isValid(s2) && firstBlocked(s1, s2) >= 1.0;
    if (ok)
        ++valid_;
    else
        ++invalid_;
    return ok;
}

bool terraplan::state_spaces::RasterMotionValidator::checkMotion(
    const ompl::base::State *s1, const ompl::base::State *s2, std::pair<ompl::base::State *, double> &lastValid) const
{
    double t = firstBlocked(s1, s2);
    if (t >= 1.0 && si_->isValid(s2))
    {
        ++valid_;
        return true;
    }
    ++invalid_;
    if (t >= 1.0)
        t = 1.0;
    // The border point at t belongs to the bad cell (or ends the motion on an invalid state):
    // step back a little, and fall back to s1 if that is not valid either.
    const double length = si_->distance(s1, s2);
    t = length > 0.0 ? std::max(0.0, t - 1e-6 / length) : 0.0;
    if (lastValid.first)
    {
        si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
        if (!si_->isValid(lastValid.first))
        {
            si_->copyState(lastValid.first, s1);
            t = 0.0;
        }
    }
    lastValid.second = t;
    return false;
}
