#include <terraplan/ompl_ext/src/LatticeProblem.h>

#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <sstream>

std::string terraplan::ompl_ext::detail::latticeRefusal(const ompl::base::SpaceInformationPtr &si,
                                                        const std::string &planner)
{
    const ompl::base::StateSpace *space = si ? si->getStateSpace().get() : nullptr;
    if (space && space->getType() == ompl::base::STATE_SPACE_REAL_VECTOR &&
        space->as<ompl::base::RealVectorStateSpace>()->getDimension() == 2)
        return {};
    std::ostringstream msg;
    msg << planner << " plans for a point robot on the 2D lattice; ";
    if (!space)
        msg << "it was given no state space";
    else if (const auto *vehicle = state_spaces::vehicleSpaceOf(space))
    {
        const auto &v = vehicle->vehicle();
        msg << "this problem is for the vehicle '" << v.name << "' (" << v.length << " x " << v.width
            << " m, turning radius " << v.turningRadius << " m) in the SE(2) space " << space->getName()
            << ": use a sampling planner such as RRTstar, BITstar or RRTConnect";
    }
    else
        msg << "the space " << space->getName() << " is not a 2D RealVectorStateSpace (such as RasterStateSpace)";
    return msg.str();
}

terraplan::ompl_ext::detail::LatticeFit terraplan::ompl_ext::detail::matchLatticeView(
    const ompl::base::ProblemDefinitionPtr &pdef, const LatticeCells &cells, objectives::LatticeViewPtr &view)
{
    view.reset();
    const objectives::LatticeObjective *lo =
        pdef && pdef->hasOptimizationObjective()
            ? dynamic_cast<const objectives::LatticeObjective *>(pdef->getOptimizationObjective().get())
            : nullptr;
    if (!lo)
        return LatticeFit::NONE;
    auto v = lo->latticeView();
    if (!v || v->width() != cells.width || v->height() != cells.height || cells.lowX != 0.0 || cells.lowY != 0.0)
        return LatticeFit::MISMATCH;
    view = std::move(v);
    return LatticeFit::MATCH;
}

terraplan::ompl_ext::detail::LatticeSolution terraplan::ompl_ext::detail::addLatticeSolution(
    const ompl::base::SpaceInformationPtr &si, ompl::base::ProblemDefinition &pdef, const LatticeCells &cells,
    const std::vector<CellIndex> &cellPath, const ompl::base::State *startState, const std::vector<Endpoint> &goals,
    const std::string &planner)
{
    const auto &opt = pdef.getOptimizationObjective();
    const auto path = latticePath(si, cells, cellPath, startState, goals);
    for (std::size_t i = 1; i < path->getStateCount(); ++i)
        if (!si->checkMotion(path->getState(i - 1), path->getState(i)))
            OMPL_ERROR("%s: segment %zu of the lattice path is not a valid motion", planner.c_str(), i - 1);
    const ompl::base::Cost cost = path->cost(opt);
    ompl::base::PlannerSolution psol(path);
    psol.setPlannerName(planner);
    psol.setOptimized(opt, cost, opt->isSatisfied(cost));
    pdef.addSolutionPath(psol);
    return {path, cost};
}

bool terraplan::ompl_ext::detail::holdsSolution(const ompl::base::ProblemDefinition &pdef,
                                                const ompl::geometric::PathGeometricPtr &path)
{
    if (!path)
        return false;
    for (const auto &sol : pdef.getSolutions())
        if (sol.path_ == path)
            return true;
    return false;
}
