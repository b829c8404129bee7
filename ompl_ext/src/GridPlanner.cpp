#include <terraplan/ompl_ext/GridPlanner.h>

#include <terraplan/ompl_ext/src/GridSearch.h>
#include <terraplan/ompl_ext/src/LatticeQuery.h>
#include <terraplan/ompl_ext/src/OmplLatticeKernel.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <cmath>

namespace
{
    using terraplan::objectives::CellIndex;
}  // namespace

terraplan::ompl_ext::GridPlanner::GridPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name,
                                              bool useHeuristic)
    : ompl::base::Planner(si, name),
      useHeuristic_(useHeuristic),
      cells_(std::make_unique<detail::LatticeCells>()),
      ws_(std::make_unique<detail::Workspace>())
{
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = true;
    specs_.directed = true;
    specs_.multithreaded = false;
    specs_.recognizedGoal = ompl::base::GOAL_ANY;
    declareParam<unsigned>("check_interval", this, &GridPlanner::setCheckInterval, &GridPlanner::getCheckInterval,
                           "1:1:1000000");
    addPlannerProgressProperty("expansions INTEGER", [this] { return std::to_string(expansions()); });
    addPlannerProgressProperty("working memory bytes INTEGER", [this] { return std::to_string(memoryBytes()); });
}

terraplan::ompl_ext::GridPlanner::~GridPlanner() = default;

void terraplan::ompl_ext::GridPlanner::setup()
{
    ompl::base::Planner::setup();
    lattice_.reset();
    if (!detail::latticeCellsOf(si_, getName(), *cells_))
    {
        setup_ = false;
        return;
    }
    if (pdef_ && pdef_->hasOptimizationObjective())
    {
        if (const auto *lo =
                dynamic_cast<const objectives::LatticeObjective *>(pdef_->getOptimizationObjective().get()))
        {
            auto view = lo->latticeView();
            if (view && view->width() == cells_->width && view->height() == cells_->height && cells_->lowX == 0.0 &&
                cells_->lowY == 0.0)
                lattice_ = std::move(view);
            else
                OMPL_WARN("%s: the objective's lattice does not match the space's cells; using OMPL calls",
                          getName().c_str());
        }
    }
    if (!lattice_)
        OMPL_INFORM("%s: objective has no lattice view; searching through OMPL calls (slow)", getName().c_str());
}

void terraplan::ompl_ext::GridPlanner::clear()
{
    ompl::base::Planner::clear();
    expansions_ = 0;
    // The working arrays stay allocated (they are reset at the start of every solve) so that
    // repeated benchmark runs measure the search, not the page faults of a fresh allocation.
}

ompl::base::PlannerStatus terraplan::ompl_ext::GridPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
{
    reason_.clear();
    checkValidity();
    const std::string &name = getName();
    if (!pdef_->hasOptimizationObjective())
    {
        OMPL_INFORM("%s: no optimization objective given; optimizing path length", name.c_str());
        pdef_->setOptimizationObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(si_));
    }
    const auto &opt = pdef_->getOptimizationObjective();

    detail::Query q;
    q.width = cells_->width;
    q.height = cells_->height;
    const auto starts = detail::startCells(pis_, *cells_, lattice_.get(), name);
    if (starts.empty())
    {
        OMPL_ERROR("%s: no valid start state", name.c_str());
        return ompl::base::PlannerStatus::INVALID_START;
    }
    for (const auto &s : starts)
        q.starts.push_back(s.first);
    const auto goals = detail::goalCells(si_, pdef_->getGoal().get(), *cells_, lattice_.get());
    if (goals.empty())
    {
        OMPL_ERROR("%s: no valid goal (goal states outside the lattice or on blocked cells)", name.c_str());
        return ompl::base::PlannerStatus::INVALID_GOAL;
    }
    for (const auto &g : goals)
        q.goals.push_back(g.first);

    q.useHeuristic = useHeuristic_ && q.goals.size() <= detail::MAX_HEURISTIC_GOALS;
    if (useHeuristic_ && !q.useHeuristic)
        OMPL_INFORM("%s: %zu goal cells; searching without a heuristic", name.c_str(), q.goals.size());
    q.heuristicWeight = heuristicWeight_;
    q.checkInterval = checkInterval_;

    ws_->reserve(cells_->size());
    detail::Result r;
    if (lattice_)
        r = std::visit([&](const auto &kernel) { return detail::search(kernel, q, *ws_, ptc); }, lattice_->kernel());
    else
        r = detail::search(
            detail::OmplLatticeKernel(si_, *opt, cells_->width, cells_->height, cells_->lowX, cells_->lowY), q, *ws_,
            ptc);
    expansions_ = r.expansions;
    memoryBytes_ = ws_->bytes();

    if (r.outcome == detail::Outcome::TERMINATED)
    {
        OMPL_INFORM("%s: stopped by the termination condition after %llu expansions", name.c_str(),
                    static_cast<unsigned long long>(r.expansions));
        return ompl::base::PlannerStatus::TIMEOUT;
    }
    if (r.outcome == detail::Outcome::EXHAUSTED)
    {
        OMPL_WARN("%s: goal unreachable: search exhausted after %llu expansions", name.c_str(),
                  static_cast<unsigned long long>(r.expansions));
        reason_ = "goal unreachable";
        return ompl::base::PlannerStatus::ABORT;
    }

    const auto cells = detail::tracePath(*ws_, cells_->width, r.goal);
    const ompl::base::State *startState = nullptr;
    for (const auto &s : starts)
        if (s.first == cells.front())
            startState = s.second;
    const auto path = detail::latticePath(si_, *cells_, cells, startState, goals);
    const ompl::base::Cost cost = path->cost(opt);
    ompl::base::PlannerSolution psol(path);
    psol.setPlannerName(name);
    psol.setOptimized(opt, cost, opt->isSatisfied(cost));
    pdef_->addSolutionPath(psol);
    return ompl::base::PlannerStatus::EXACT_SOLUTION;
}

void terraplan::ompl_ext::GridPlanner::getPlannerData(ompl::base::PlannerData &data) const
{
    ompl::base::Planner::getPlannerData(data);
    data.properties["expansions INTEGER"] = std::to_string(expansions());
    data.properties["working memory bytes INTEGER"] = std::to_string(memoryBytes());
}
