// An OMPL program outside terraplan's source tree, built against the installed package: a road
// map made in memory, terraplan's space information, objective and grid planner, and otherwise
// plain OMPL calls. Exit code 0 only for an exact solution of the expected cost.

#include "maps/Types.h"  // the consumer's own, not terraplan's

#include <terraplan/maps/RoadMap.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/state_spaces/RoadSpace.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

int main()
{
    const consumer::MapTile tile;  // the consumer's own maps/Types.h is the one it sees
    if (tile.row != 0)
        return 1;
    namespace ob = ompl::base;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    // 20 x 20 cells of 0.5 m, all blocked but row 10, a road of weight 2. From cell (3, 10) to
    // cell (16, 10) the only way is straight along the road: 13 cells x 0.5 m x weight 2 = 13.
    const int size = 20;
    const double cellSize = 0.5;
    const float roadWeight = 2.f;
    std::vector<float> weights(size * size, terraplan::maps::BLOCKED);
    for (int x = 0; x < size; ++x)
        weights[10 * size + x] = roadWeight;
    auto map = std::make_shared<const terraplan::maps::RoadMap>(size, size, weights, cellSize, "consumer road");
    const double expected = (16 - 3) * cellSize * roadWeight;

    ob::SpaceInformationPtr si = terraplan::state_spaces::makeRoadSpaceInformation(map);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si), goal(si);
    start[0] = 3.5;
    start[1] = 10.5;
    goal[0] = 16.5;
    goal[1] = 10.5;
    pdef->setStartAndGoalStates(start, goal);
    auto objective =
        std::make_shared<terraplan::objectives::RoadCostObjective>(si, map, terraplan::objectives::CostModel::EXACT);
    pdef->setOptimizationObjective(objective);

    ob::PlannerPtr planner = std::make_shared<terraplan::ompl_ext::GridAStar>(si);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(5.0);

    if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution())
    {
        std::cerr << "consumer: no exact solution: " << status.asString() << "\n";
        return 1;
    }
    const auto *path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    const double cost = path->cost(objective).value();
    std::cout << "consumer: " << planner->getName() << " " << status.asString() << ", cost " << cost << " (expected "
              << expected << "), " << path->getStateCount() << " states\n";
    if (!(std::fabs(cost - expected) < 1e-9))
    {
        std::cerr << "consumer: cost " << cost << " != expected " << expected << "\n";
        return 1;
    }
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
    {
        const double *v = path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
        if (v[1] != 10.5)
        {
            std::cerr << "consumer: state " << i << " (" << v[0] << ", " << v[1] << ") leaves the road\n";
            return 1;
        }
    }
    return 0;
}
