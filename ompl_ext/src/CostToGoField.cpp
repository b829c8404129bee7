#include <terraplan/ompl_ext/CostToGoField.h>

#include <terraplan/ompl_ext/src/LatticeGeometry.h>
#include <terraplan/ompl_ext/src/LatticeProblem.h>
#include <terraplan/ompl_ext/src/LatticeQuery.h>
#include <terraplan/ompl_ext/src/search/CostField.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
    using terraplan::objectives::CellIndex;
    constexpr double INF = std::numeric_limits<double>::infinity();
    /** next_ of a cell the search did not close (CostField writes 0xFF there and at the goal). */
    constexpr std::uint8_t NOT_EXACT = 0xFF;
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

    // 1. Dijkstra from the goal over the reversed lattice edges, to exhaustion (search/CostField.h):
    //    cost_[c] the least cost of a path from c to the goal, next_[c] its first step.
    cost_.assign(n, INF);
    next_.reset(new std::uint8_t[n]);
    complete_ = std::visit(
        [&](const auto &k)
        {
            return detail::costField(k, cells_->width, cells_->height, std::vector<CellIndex>{goalCell},
                                     detail::FieldDirection::TO_SOURCES, cost_.data(), next_.get(), ptc, &expansions_);
        },
        view_->kernel());
    if (complete_)
        return;
    // 2. Stopped: a cell not reached costs at least the last closed cost minus the least edge
    //    cost (the buckets serve costs in order up to their width, which is below the least edge
    //    cost; a heap in exact order), so the field stays a lower bound; only finite costs are exact.
    for (double c : cost_)
        if (std::isfinite(c))
            radius_ = std::max(radius_, c);
    const double slack = std::visit([](const auto &k) { return k.minEdgeCost(); }, view_->kernel());
    radius_ = std::max(0.0, radius_ - (std::isfinite(slack) ? slack : radius_));
    for (CellIndex c = 0; c < n; ++c)
        if (!std::isfinite(cost_[c]))
        {
            cost_[c] = radius_;
            next_[c] = NOT_EXACT;
        }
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
    return c < cost_.size() && (c == goal_ || next_[c] < 8);
}

std::vector<CellIndex> terraplan::ompl_ext::CostToGoField::cellPath(CellIndex start) const
{
    std::vector<CellIndex> cells;
    if (!exact(start) || !std::isfinite(cost_[start]))
        return cells;
    for (CellIndex c = start;; c = detail::latticeStep(c, next_[c], cells_->width))
    {
        cells.push_back(c);
        if (c == goal_)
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
    return cost_.capacity() * sizeof(double) + (next_ ? cost_.size() : 0);
}

std::function<ompl::base::Cost(const ompl::base::State *, const ompl::base::Goal *)>
terraplan::ompl_ext::costToGoHeuristic(const std::shared_ptr<const CostToGoField> &field)
{
    return [field](const ompl::base::State *s, const ompl::base::Goal *g) { return field->costToGo(s, g); };
}
