#include <terraplan/ompl_ext/GridDijkstra.h>

terraplan::ompl_ext::GridDijkstra::GridDijkstra(const ompl::base::SpaceInformationPtr &si)
    : GridPlanner(si, "GridDijkstra", false)
{
}
