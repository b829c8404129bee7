#include <terraplan/ompl_ext/GridAStar.h>

#include <terraplan/ompl_ext/src/CheckedParam.h>

#include <limits>

terraplan::ompl_ext::GridAStar::GridAStar(const ompl::base::SpaceInformationPtr &si)
    : GridPlanner(si, "GridAStar", true)
{
    detail::declareCheckedParam<double>(params_, "heuristic_weight", this, &GridAStar::setHeuristicWeight,
                                        &GridAStar::getHeuristicWeight, "1.:0.1:10.");
}

void terraplan::ompl_ext::GridAStar::setHeuristicWeight(double w)
{
    // Below 1 the heuristic is weakened, not wrong, but 1 is already optimal: a value below is a mistake.
    detail::requireRange("heuristic_weight", w, 1.0, std::numeric_limits<double>::max());
    heuristicWeight_ = w;
}
