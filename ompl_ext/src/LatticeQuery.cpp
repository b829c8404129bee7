#include <terraplan/ompl_ext/src/LatticeQuery.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>

namespace
{
    using RV = ompl::base::RealVectorStateSpace;
}

bool terraplan::ompl_ext::detail::LatticeCells::cellOf(const ompl::base::State *s, CellIndex &c) const
{
    const double *v = s->as<RV::StateType>()->values;
    const double x = v[0] - lowX;
    const double y = v[1] - lowY;
    if (!(x >= 0.0 && y >= 0.0 && x < width && y < height))
        return false;
    c = static_cast<CellIndex>(static_cast<int>(y)) * width + static_cast<CellIndex>(static_cast<int>(x));
    return true;
}

void terraplan::ompl_ext::detail::LatticeCells::centre(CellIndex c, ompl::base::State *s) const
{
    double *v = s->as<RV::StateType>()->values;
    v[0] = lowX + static_cast<double>(c % width) + 0.5;
    v[1] = lowY + static_cast<double>(c / width) + 0.5;
}

bool terraplan::ompl_ext::detail::latticeCellsOf(const ompl::base::SpaceInformationPtr &si, const std::string &planner,
                                                 LatticeCells &cells)
{
    const auto &space = si->getStateSpace();
    if (space->getType() != ompl::base::STATE_SPACE_REAL_VECTOR || space->as<RV>()->getDimension() != 2)
    {
        OMPL_ERROR("%s: needs a 2D RealVectorStateSpace (such as RasterStateSpace)", planner.c_str());
        return false;
    }
    const auto &b = space->as<RV>()->getBounds();
    cells.lowX = b.low[0];
    cells.lowY = b.low[1];
    cells.width = static_cast<int>(std::floor(b.high[0] - b.low[0]));
    cells.height = static_cast<int>(std::floor(b.high[1] - b.low[1]));
    if (cells.width <= 0 || cells.height <= 0)
    {
        OMPL_ERROR("%s: the space's bounds hold no unit cell", planner.c_str());
        return false;
    }
    return true;
}

std::vector<terraplan::ompl_ext::detail::Endpoint> terraplan::ompl_ext::detail::startCells(
    const ompl::base::SpaceInformationPtr &si, const ompl::base::ProblemDefinition &pdef, const LatticeCells &cells,
    const objectives::LatticeView *lattice, const std::string &planner)
{
    std::vector<Endpoint> starts;
    for (unsigned i = 0; i < pdef.getStartStateCount(); ++i)
    {
        const ompl::base::State *st = pdef.getStartState(i);
        CellIndex c = 0;
        if (si->satisfiesBounds(st) && si->isValid(st) && cells.cellOf(st, c) && (!lattice || lattice->isFree(c)))
            starts.emplace_back(c, st);
        else
            OMPL_WARN("%s: start state outside the lattice or on a blocked cell", planner.c_str());
    }
    return starts;
}

bool terraplan::ompl_ext::detail::goalIsStates(const ompl::base::Goal *goal)
{
    return dynamic_cast<const ompl::base::GoalState *>(goal) || dynamic_cast<const ompl::base::GoalStates *>(goal);
}

std::string terraplan::ompl_ext::detail::noGoalMessage(const ompl::base::Goal *goal)
{
    return goalIsStates(goal) ? "no valid goal (goal states outside the lattice or on blocked cells)"
                              : "no valid goal (no free cell's centre lies in the goal region)";
}

std::vector<terraplan::ompl_ext::detail::Endpoint> terraplan::ompl_ext::detail::goalCells(
    const ompl::base::SpaceInformationPtr &si, const ompl::base::Goal *goal, const LatticeCells &cells,
    const objectives::LatticeView *lattice, std::vector<double> *regionDistance)
{
    std::vector<const ompl::base::State *> states;
    if (const auto *gs = dynamic_cast<const ompl::base::GoalState *>(goal))
        states.push_back(gs->getState());
    else if (const auto *gss = dynamic_cast<const ompl::base::GoalStates *>(goal))
        for (std::size_t i = 0; i < gss->getStateCount(); ++i)
            states.push_back(gss->getState(i));

    if (regionDistance)
        regionDistance->clear();
    std::vector<Endpoint> goals;
    if (!states.empty() || goalIsStates(goal))
    {
        for (const ompl::base::State *g : states)
        {
            CellIndex c = 0;
            if (si->isValid(g) && cells.cellOf(g, c) && (!lattice || lattice->isFree(c)))
                goals.emplace_back(c, g);
        }
        return goals;
    }
    const auto *region = dynamic_cast<const ompl::base::GoalRegion *>(goal);
    if (region && regionDistance)
        regionDistance->assign(cells.size(), 0.0);
    ompl::base::ScopedState<> centre(si);
    for (CellIndex c = 0; c < cells.size(); ++c)
    {
        if (lattice && !lattice->isFree(c))
            continue;
        cells.centre(c, centre.get());
        if (region && regionDistance)
            (*regionDistance)[c] = std::max(0.0, region->distanceGoal(centre.get()) - region->getThreshold());
        if (si->isValid(centre.get()) && goal->isSatisfied(centre.get()))
            goals.emplace_back(c, nullptr);
    }
    return goals;
}

ompl::geometric::PathGeometricPtr terraplan::ompl_ext::detail::latticePath(const ompl::base::SpaceInformationPtr &si,
                                                                           const LatticeCells &cells,
                                                                           const std::vector<CellIndex> &path,
                                                                           const ompl::base::State *startState,
                                                                           const std::vector<Endpoint> &goals)
{
    const auto step = [w = static_cast<long>(cells.width)](CellIndex a, CellIndex b)
    { return std::make_pair(long(b % w) - long(a % w), long(b / w) - long(a / w)); };
    auto out = std::make_shared<ompl::geometric::PathGeometric>(si);
    ompl::base::ScopedState<> centre(si);
    cells.centre(path.front(), centre.get());
    if (si->distance(startState, centre.get()) > 0.0)
        out->append(startState);
    for (std::size_t i = 0; i < path.size(); ++i)
    {
        const bool turn = i == 0 || i + 1 == path.size() || step(path[i - 1], path[i]) != step(path[i], path[i + 1]);
        if (!turn)
            continue;
        cells.centre(path[i], centre.get());
        out->append(centre.get());
    }
    for (const auto &g : goals)
        if (g.first == path.back() && g.second && si->distance(g.second, centre.get()) > 0.0)
        {
            out->append(g.second);
            break;
        }
    if (out->getStateCount() == 1)
        out->append(out->getState(0));
    return out;
}
