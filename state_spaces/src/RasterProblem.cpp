#include <terraplan/state_spaces/RasterProblem.h>

#include <ompl/base/ScopedState.h>

ompl::base::ProblemDefinitionPtr terraplan::state_spaces::makeRasterProblem(
    const ompl::base::SpaceInformationPtr &si, double sx, double sy, double gx, double gy,
    const ompl::base::OptimizationObjectivePtr &opt)
{
    auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
    ompl::base::ScopedState<> s(si), g(si);
    s[0] = sx;
    s[1] = sy;
    g[0] = gx;
    g[1] = gy;
    pdef->setStartAndGoalStates(s, g);
    pdef->setOptimizationObjective(opt);
    return pdef;
}
