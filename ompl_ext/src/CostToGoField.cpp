#include <terraplan/ompl_ext/CostToGoField.h>

#include <terraplan/ompl_ext/src/LatticeGeometry.h>
#include <terraplan/ompl_ext/src/LatticeProblem.h>
#include <terraplan/ompl_ext/src/LatticeQuery.h>
#include <terraplan/ompl_ext/src/search/GridSearch.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    using terraplan::objectives::CellIndex;
    constexpr double INF = std::numeric_limits<double>::infinity();
}  // namespace

terraplan::ompl_ext::CostToGoField::CostToGoField(const ompl::base::SpaceInformationPtr &si,
                                                  const ompl::base::OptimizationObjectivePtr &objective,
                                                  const ompl::base::State *goal,
                                                  const ompl::base::PlannerTerminationCondition &ptc)
    : si_(si), objective_(objective), cells_(std::make_unique<detail::LatticeCells>())
{
    if (!detail::latticeCellsOf(si_, "CostToGoField", *cells_))
        throw ompl::Exception("CostToGoField: the space is not a 2D lattice of unit cells");
    CellIndex c = 0;
    if (!goal || !cells_->cellOf(goal, c))
        throw ompl::Exception("CostToGoField: the goal state is outside the lattice's cells");
    compute(c, ptc);
}

terraplan::ompl_ext::CostToGoField::CostToGoField(const ompl::base::SpaceInformationPtr &si,
                                                  const ompl::base::OptimizationObjectivePtr &objective,
                                                  CellIndex goalCell,
                                                  const ompl::base::PlannerTerminationCondition &ptc)
    : si_(si), objective_(objective), cells_(std::make_unique<detail::LatticeCells>())
{
    if (!detail::latticeCellsOf(si_, "CostToGoField", *cells_))
        throw ompl::Exception("CostToGoField: the space is not a 2D lattice of unit cells");
    compute(goalCell, ptc);
}

terraplan::ompl_ext::CostToGoField::~CostToGoField() = default;

int terraplan::ompl_ext::CostToGoField::width() const
{
    return cells_->width;
}

int terraplan::ompl_ext::CostToGoField::height() const
{
    return cells_->height;
}

void terraplan::ompl_ext::CostToGoField::compute(CellIndex goalCell, const ompl::base::PlannerTerminationCondition &ptc)
{
    if (!objective_)
        throw ompl::Exception("CostToGoField: no objective");
    if (!objective_->isSymmetric())
        throw ompl::Exception(
            "CostToGoField: the objective is not symmetric (a field searched from the goal "
            "needs every edge to cost what its reverse costs)");
    auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si_);
    pdef->setOptimizationObjective(objective_);
    if (detail::matchLatticeView(pdef, *cells_, view_) != detail::LatticeFit::MATCH)
        throw ompl::Exception("CostToGoField: the objective has no lattice view of the space's cells");
    const std::size_t n = cells_->size();
    if (goalCell >= n)
        throw ompl::Exception("CostToGoField: the goal cell " + std::to_string(goalCell) + " is outside the " +
                              std::to_string(cells_->width) + " x " + std::to_string(cells_->height) + " cells");
    if (!view_->isFree(goalCell))
        throw ompl::Exception("CostToGoField: the goal cell (" + std::to_string(goalCell % cells_->width) + ", " +
                              std::to_string(goalCell / cells_->width) + ") is blocked");
    goal_ = goalCell;

    // 1. Dijkstra from the goal over the whole lattice (no goal cell: it runs until the queue is
    //    dry). With a symmetric objective a cell's cost from the goal is its cost to the goal.
    detail::Workspace ws;
    ws.reserve(n);
    detail::SearchRequest q;
    q.width = cells_->width;
    q.height = cells_->height;
    q.starts = {goalCell};
    const detail::SearchResult r =
        std::visit([&](const auto &k) { return detail::search(k, q, ws, ptc); }, view_->kernel());
    complete_ = r.outcome == detail::Outcome::EXHAUSTED;
    expansions_ = r.expansions;
    flags_ = std::move(ws.flags);
    ws.release();

    // 2. The exact costs: each closed cell's cost is its parent's plus the edge, the very sum
    //    the search made (g = g(parent) + edge(parent, cell)); parents before children by a walk
    //    up to a known cost.
    cost_.assign(n, std::numeric_limits<double>::quiet_NaN());
    cost_[goalCell] = 0.0;
    const detail::LatticeDeltas delta(cells_->width);
    std::vector<CellIndex> chain;
    std::visit(
        [&](const auto &k)
        {
            for (CellIndex c = 0; c < n; ++c)
            {
                if (!(flags_[c] & detail::CLOSED))
                {
                    cost_[c] = INF;
                    continue;
                }
                CellIndex u = c;
                while (std::isnan(cost_[u]))
                {
                    chain.push_back(u);
                    u = static_cast<CellIndex>(static_cast<long>(u) - delta.d[flags_[u] & detail::DIR_MASK]);
                }
                while (!chain.empty())
                {
                    const CellIndex v = chain.back();
                    chain.pop_back();
                    const int d = flags_[v] & detail::DIR_MASK;
                    const CellIndex p = static_cast<CellIndex>(static_cast<long>(v) - delta.d[d]);
                    cost_[v] = cost_[p] + k.edge(p, v, d);
                }
                radius_ = std::max(radius_, cost_[c]);
            }
        },
        view_->kernel());
    if (complete_)
        return;
    // Stopped: a cell not closed costs at least what the last closed one did (Dijkstra closes in
    // order of cost); blocked cells and cells cut off from the goal stay unknown, so bounded too.
    for (CellIndex c = 0; c < n; ++c)
        if (!(flags_[c] & detail::CLOSED))
            cost_[c] = radius_;
}

double terraplan::ompl_ext::CostToGoField::cost(CellIndex c) const
{
    return c < cost_.size() ? cost_[c] : INF;
}

double terraplan::ompl_ext::CostToGoField::cost(const ompl::base::State *s) const
{
    CellIndex c = 0;
    return s && cells_->cellOf(s, c) ? cost_[c] : INF;
}

bool terraplan::ompl_ext::CostToGoField::exact(CellIndex c) const
{
    return c < cost_.size() && (flags_[c] & detail::CLOSED);
}

std::vector<CellIndex> terraplan::ompl_ext::CostToGoField::cellPath(CellIndex start) const
{
    std::vector<CellIndex> cells;
    if (!exact(start) || !std::isfinite(cost_[start]))
        return cells;
    const detail::LatticeDeltas delta(cells_->width);
    for (CellIndex c = start;; c = static_cast<CellIndex>(static_cast<long>(c) - delta.d[flags_[c] & detail::DIR_MASK]))
    {
        cells.push_back(c);
        if (flags_[c] & detail::START)
            return cells;
    }
}

ompl::geometric::PathGeometricPtr terraplan::ompl_ext::CostToGoField::path(const ompl::base::State *start,
                                                                           const ompl::base::State *goal) const
{
    CellIndex s = 0;
    if (!start || !cells_->cellOf(start, s))
        return nullptr;
    const auto cells = cellPath(s);
    if (cells.empty())
        return nullptr;
    std::vector<detail::Endpoint> goals{{goal_, goal}};
    return detail::latticePath(si_, *cells_, cells, start, goals);
}

ompl::base::Cost terraplan::ompl_ext::CostToGoField::costToGo(const ompl::base::State *s,
                                                              const ompl::base::Goal *goal) const
{
    const double own = goal ? objective_->costToGo(s, goal).value() : 0.0;
    return ompl::base::Cost(std::max(cost(s), own));
}

std::size_t terraplan::ompl_ext::CostToGoField::memoryBytes() const
{
    return cost_.capacity() * sizeof(double) + (flags_ ? cost_.size() : 0);
}

std::function<ompl::base::Cost(const ompl::base::State *, const ompl::base::Goal *)>
terraplan::ompl_ext::costToGoHeuristic(const std::shared_ptr<const CostToGoField> &field)
{
    return [field](const ompl::base::State *s, const ompl::base::Goal *g) { return field->costToGo(s, g); };
}
