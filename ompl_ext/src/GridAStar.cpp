#include <terraplan/ompl_ext/GridAStar.h>

terraplan::ompl_ext::GridAStar::GridAStar(const ompl::base::SpaceInformationPtr &si)
    : GridPlanner(si, "GridAStar", true)
{
    declareParam<double>("heuristic_weight", this, &GridAStar::setHeuristicWeight, &GridAStar::getHeuristicWeight,
                         "1.:0.1:10.");
}
