#include <terraplan/ompl_ext/GridAStar.h>

#include <terraplan/ompl_ext/src/CheckedParam.h>

#include <limits>

terraplan::ompl_ext::GridAStar::GridAStar(const ompl::base::SpaceInformationPtr &si)
    : GridPlanner(si, "GridAStar", true)
{
    // Off by default: measured slower than A* and GridDijkstra on the paper's maps (README-astar.md).
    bidirectional_ = false;
    detail::declareCheckedParam<double>(params_, "heuristic_weight", this, &GridAStar::setHeuristicWeight,
                                        &GridAStar::getHeuristicWeight, "1.:0.1:10.");
    detail::declareCheckedParam<int>(params_, "landmarks", this, &GridAStar::setLandmarks, &GridAStar::getLandmarks,
                                     "0:1:64");
    detail::declareCheckedParam<bool>(params_, "bidirectional", this, &GridAStar::setBidirectional,
                                      &GridAStar::getBidirectional, "0,1");
    addPlannerProgressProperty("landmark preprocessing time REAL",
                               [this] { return std::to_string(landmarkSeconds()); });
    addPlannerProgressProperty("landmark memory bytes INTEGER", [this] { return std::to_string(landmarkBytes()); });
}

void terraplan::ompl_ext::GridAStar::setLandmarks(int n)
{
    detail::requireRange("landmarks", n, 0, 64);
    landmarks_ = n;
}

void terraplan::ompl_ext::GridAStar::setHeuristicWeight(double w)
{
    // Below 1 the heuristic is weakened, not wrong, but 1 is already optimal: a value below is a mistake.
    // Above 1e6 the keys g + w h overflow to +infinity and the search would call the goal unreachable.
    detail::requireRange("heuristic_weight", w, 1.0, 1e6);
    heuristicWeight_ = w;
}
