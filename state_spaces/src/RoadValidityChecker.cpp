#include <terraplan/state_spaces/RoadValidityChecker.h>

#include <terraplan/maps/Clearance.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

terraplan::state_spaces::RoadValidityChecker::RoadValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                                  maps::RoadMapPtr map)
    : ompl::base::StateValidityChecker(si), map_(std::move(map))
{
    if (!map_)
        throw ompl::Exception("RoadValidityChecker", "no road map");
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
}

const std::vector<float> &terraplan::state_spaces::RoadValidityChecker::clearanceMap() const
{
    std::call_once(clearanceOnce_, [this] { clearance_ = maps::clearanceMap(*map_); });
    return clearance_;
}

long terraplan::state_spaces::RoadValidityChecker::freeCellOf(const ompl::base::State *state) const
{
    const auto *s = state->as<ompl::base::RealVectorStateSpace::StateType>();
    const double x = s->values[0];
    const double y = s->values[1];
    if (!(x >= 0.0 && y >= 0.0 && x < map_->width() && y < map_->height()))
        return -1;
    const auto i = map_->index(static_cast<int>(x), static_cast<int>(y));
    return map_->isFreeAt(i) ? static_cast<long>(i) : -1;
}

bool terraplan::state_spaces::RoadValidityChecker::isValid(const ompl::base::State *state) const
{
    return freeCellOf(state) >= 0;
}

bool terraplan::state_spaces::RoadValidityChecker::isValid(const ompl::base::State *state, double &dist) const
{
    const long i = freeCellOf(state);
    dist = i >= 0 ? clearanceMap()[i] : 0.0;
    return i >= 0;
}

double terraplan::state_spaces::RoadValidityChecker::clearance(const ompl::base::State *state) const
{
    const long i = freeCellOf(state);
    return i >= 0 ? clearanceMap()[i] : 0.0;
}
