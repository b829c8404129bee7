#include <terraplan/ompl_ext/src/LatticeProblem.h>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/util/Console.h>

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
