#include <terraplan/ompl_ext/GridPlanner.h>

#include <terraplan/ompl_ext/src/CheckedParam.h>
#include <terraplan/ompl_ext/src/LatticeGeometry.h>
#include <terraplan/ompl_ext/src/LatticeProblem.h>
#include <terraplan/ompl_ext/src/SolutionPlannerData.h>
#include <terraplan/ompl_ext/src/search/Bidirectional.h>
#include <terraplan/ompl_ext/src/search/GridSearch.h>
#include <terraplan/ompl_ext/src/LatticeQuery.h>
#include <terraplan/ompl_ext/src/search/OmplLatticeKernel.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>

namespace
{
    using terraplan::objectives::CellIndex;

    /** A lower bound of a kernel's cost per unit of Euclidean length [cost / state-space unit]:
        an E-W edge (length 1) costs at least hx, a N-S one (length 1) hy, a diagonal one (length
        sqrt 2) hDiag. With cells dx x dy that is w_min x min(dx, dy), the same bound the
        objectives' goal-region heuristics use. */
    template <class Kernel>
    double costPerUnitLength(const Kernel &k)
    {
        return std::max(0.0, std::min(std::min(k.hx, k.hy), k.hDiag / std::sqrt(2.0)));
    }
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
    detail::declareCheckedParam<unsigned>(params_, "check_interval", this, &GridPlanner::setCheckInterval,
                                          &GridPlanner::getCheckInterval, "1:1:1000000");
    detail::declareCheckedParam<bool>(params_, "planner_data_tree", this, &GridPlanner::setPlannerDataTree,
                                      &GridPlanner::getPlannerDataTree, "0,1");
    detail::declareCheckedParam<int>(params_, "connectivity", this, &GridPlanner::setConnectivity,
                                     &GridPlanner::getConnectivity, "8,16,32");
    addPlannerProgressProperty("expansions INTEGER", [this] { return std::to_string(expansions()); });
    addPlannerProgressProperty("working memory bytes INTEGER", [this] { return std::to_string(memoryBytes()); });
}

terraplan::ompl_ext::GridPlanner::~GridPlanner()
{
    freeTreeStates();
}

void terraplan::ompl_ext::GridPlanner::setCheckInterval(unsigned n)
{
    if (n == 0)
        throw ompl::Exception(getName() + ": check_interval must be at least 1");
    checkInterval_ = n;
}

void terraplan::ompl_ext::GridPlanner::setConnectivity(int n)
{
    if (!objectives::isConnectivity(n))
        throw ompl::Exception(getName() + ": connectivity must be 8, 16 or 32, not " + std::to_string(n));
    connectivity_ = n;
}

std::string terraplan::ompl_ext::GridPlanner::connectivityRefusal() const
{
    if (connectivity_ == 8 || !lattice_ ||
        !std::visit(
            [](const auto &k)
            {
                using K = std::decay_t<decltype(k)>;
                return std::is_same_v<K, objectives::PaperStepKernel> ||
                       std::is_same_v<K, objectives::PaperStepKernelT<objectives::ClassWeights>>;
            },
            lattice_->kernel()))
        return {};
    return getName() + ": connectivity " + std::to_string(connectivity_) +
           " is not defined for the paper's step model (it costs 8-connected steps only); use connectivity 8, "
           "or the exact or slope cost";
}

void terraplan::ompl_ext::GridPlanner::freeTreeStates() const
{
    for (ompl::base::State *s : treeStates_)
        if (s)
            si_->freeState(s);
    treeStates_.clear();
}

void terraplan::ompl_ext::GridPlanner::setup()
{
    ompl::base::Planner::setup();
    lattice_.reset();
    const std::string refusal = detail::latticeRefusal(si_, getName());
    if (!refusal.empty())
    {
        OMPL_ERROR("%s", refusal.c_str());
        setup_ = false;
        return;
    }
    if (!detail::latticeCellsOf(si_, getName(), *cells_))
    {
        setup_ = false;
        return;
    }
    if (detail::matchLatticeView(pdef_, *cells_, lattice_) == detail::LatticeFit::MISMATCH)
        OMPL_WARN("%s: the objective's lattice does not match the space's cells; using OMPL calls", getName().c_str());
    if (!lattice_)
        OMPL_INFORM("%s: objective has no lattice view; searching through OMPL calls (slow)", getName().c_str());
    // A connectivity the objective cannot serve (connectivityRefusal()) is refused by solve().
    // Landmarks are preprocessing, not query time: computed here (once per view and count).
    ensureLandmarks(ompl::base::plannerNonTerminatingCondition());
}

bool terraplan::ompl_ext::GridPlanner::ensureLandmarks(const ompl::base::PlannerTerminationCondition &ptc)
{
    // Landmark fields hold 8-connected costs: no bound for a wider lattice's cheaper paths.
    if (!useHeuristic_ || landmarks_ <= 0 || !lattice_ || connectivity_ > 8)
        return true;
    if (landmarkSet_ && landmarkView_ == lattice_ && landmarkCount_ == landmarks_)
        return true;
    // A new map or objective (another view), or another count: the old fields go first.
    landmarkSet_.reset();
    landmarkView_.reset();
    landmarkSeconds_ = 0.0;
    landmarkBytes_ = 0;
    auto set = std::make_shared<detail::LandmarkSet>();
    const auto t0 = std::chrono::steady_clock::now();
    const bool done =
        std::visit([&](const auto &k)
                   { return detail::buildLandmarks(k, lattice_->width(), lattice_->height(), landmarks_, *set, ptc); },
                   lattice_->kernel());
    if (!done)
        return false;
    set->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    landmarkSeconds_ = set->seconds;
    landmarkBytes_ = set->bytes();
    OMPL_INFORM("%s: %d landmarks (%s costs) in %.3f s, %zu bytes", getName().c_str(), set->count(),
                set->symmetric ? "symmetric" : "directed", set->seconds, set->bytes());
    landmarkSet_ = std::move(set);
    landmarkView_ = lattice_;
    landmarkCount_ = landmarks_;
    return true;
}

void terraplan::ompl_ext::GridPlanner::clear()
{
    ompl::base::Planner::clear();
    expansions_ = 0;
    searched_ = false;
    lastCells_.clear();
    lastStart_ = nullptr;
    lastPath_.reset();
    freeTreeStates();
    // The working arrays stay allocated (they are reset at the start of every solve) so that
    // repeated benchmark runs measure the search, not the page faults of a fresh allocation.
}

ompl::base::PlannerStatus terraplan::ompl_ext::GridPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
{
    reason_.clear();
    freeTreeStates();
    searched_ = false;
    const std::string &name = getName();
    // Refused before checkValidity(), which would set up (and log the refusal) again.
    reason_ = detail::latticeRefusal(si_, name);
    if (!reason_.empty())
    {
        OMPL_ERROR("%s", reason_.c_str());
        return ompl::base::PlannerStatus::INVALID_START;
    }
    checkValidity();
    reason_ = connectivityRefusal();
    if (!reason_.empty())
    {
        OMPL_ERROR("%s", reason_.c_str());
        return ompl::base::PlannerStatus::ABORT;
    }
    if (!pdef_->hasOptimizationObjective())
    {
        OMPL_INFORM("%s: no optimization objective given; optimizing path length", name.c_str());
        pdef_->setOptimizationObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(si_));
    }
    // Every start state of the problem, also on a second solve() (PlannerInputStates hands each
    // out once only, which made a second solve() without clear() fail with INVALID_START).
    const auto starts = detail::startCells(si_, *pdef_, *cells_, lattice_.get(), name);
    if (starts.empty())
    {
        OMPL_ERROR("%s: no valid start state", name.c_str());
        return ompl::base::PlannerStatus::INVALID_START;
    }
    const ompl::base::Goal *goal = pdef_->getGoal().get();
    const auto goals = detail::goalCells(si_, goal, *cells_, lattice_.get(), useHeuristic_ ? &regionH_ : nullptr);
    if (goals.empty())
    {
        OMPL_ERROR("%s: %s", name.c_str(), detail::noGoalMessage(goal).c_str());
        return ompl::base::PlannerStatus::INVALID_GOAL;
    }

    const detail::SearchResult r = search(starts, goals, ptc);
    searched_ = true;
    expansions_ = r.expansions;
    memoryBytes_ = ws_->bytes() + regionH_.capacity() * sizeof(double);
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
    return addSolution(r.path.empty() ? detail::tracePath(*ws_, cells_->width, r.goal) : r.path, starts, goals);
}

terraplan::ompl_ext::detail::SearchResult terraplan::ompl_ext::GridPlanner::search(
    const Endpoints &starts, const Endpoints &goals, const ompl::base::PlannerTerminationCondition &ptc)
{
    detail::SearchRequest q;
    q.width = cells_->width;
    q.height = cells_->height;
    for (const auto &s : starts)
        q.starts.push_back(s.first);
    for (const auto &g : goals)
        q.goals.push_back(g.first);
    q.useHeuristic = useHeuristic_ && q.goals.size() <= detail::MAX_HEURISTIC_GOALS;
    q.cellHeuristic = regionHeuristic(useHeuristic_ && !q.useHeuristic);
    if (q.cellHeuristic)
        q.useHeuristic = true;
    if (useHeuristic_ && !q.useHeuristic)
        OMPL_INFORM("%s: %zu goal cells; searching without a heuristic", getName().c_str(), q.goals.size());
    q.heuristicWeight = heuristicWeight_;
    q.checkInterval = checkInterval_;
    // ALT landmarks join the heuristic of a guided search (computed in setup(); here only if
    // the parameter changed since).
    detail::LandmarkHeuristic landmarkH;
    if (q.useHeuristic && landmarks_ > 0 && connectivity_ > 8)
        OMPL_INFORM("%s: landmarks bound 8-connected costs only; connectivity %d searches without them",
                    getName().c_str(), connectivity_);
    if (q.useHeuristic && landmarks_ > 0 && connectivity_ == 8 && lattice_ && ensureLandmarks(ptc) && landmarkSet_ &&
        landmarkSet_->count() > 0)
    {
        landmarkH = detail::landmarkHeuristic(*landmarkSet_, q.starts, q.goals);
        q.landmarks = &landmarkH;
        q.heuristicExcess = detail::landmarkExcess(*landmarkSet_);
    }

    // A* of weight 1 to a few goal cells without landmarks: both ways instead, when the kernel
    // states a least edge cost (the octile bound prunes little on road maps; two balls of half
    // the radius hold fewer cells), unless "bidirectional" is off.
    q.bidirectional = bidirectional_ && q.useHeuristic && !q.cellHeuristic && !q.landmarks && heuristicWeight_ == 1.0;
    ws_->reserve(cells_->size());
    const auto &opt = *pdef_->getOptimizationObjective();
    if (connectivity_ > 8)
    {
        // The long edges of the objective's kernel; else (the slope cost) through OMPL calls.
        const objectives::WideKernel wide =
            lattice_ ? objectives::wideKernel(*lattice_, connectivity_) : objectives::WideKernel{};
        if (!std::holds_alternative<std::monostate>(wide))
            return std::visit(
                [&](const auto &kernel) -> detail::SearchResult
                {
                    if constexpr (std::is_same_v<std::decay_t<decltype(kernel)>, std::monostate>)
                        return {};
                    else
                        return detail::search(kernel, q, *ws_, ptc);
                },
                wide);
        return detail::search(detail::OmplWideLatticeKernel(si_, opt, cells_->width, cells_->height, cells_->lowX,
                                                            cells_->lowY, connectivity_),
                              q, *ws_, ptc);
    }
    if (lattice_)
        return std::visit(
            [&](const auto &kernel)
            {
                const double minEdge = kernel.minEdgeCost();
                if (q.bidirectional && minEdge > 0.0 && minEdge < std::numeric_limits<double>::infinity())
                    return detail::bidirectionalSearch(kernel, q, *ws_, ptc);
                return detail::search(kernel, q, *ws_, ptc);
            },
            lattice_->kernel());
    return detail::search(
        detail::OmplLatticeKernel(si_, opt, cells_->width, cells_->height, cells_->lowX, cells_->lowY), q, *ws_, ptc);
}

const double *terraplan::ompl_ext::GridPlanner::regionHeuristic(bool wanted)
{
    if (!wanted || regionH_.empty() || !lattice_)
    {
        std::vector<double>().swap(regionH_);
        return nullptr;
    }
    // A goal region of many cells: the distance to it [cells] times the least cost per unit
    // length (with few goal cells the octile distance to them is the better bound).
    const double rate = std::visit([](const auto &k) { return costPerUnitLength(k); }, lattice_->kernel());
    for (double &v : regionH_)
        v *= rate;
    return regionH_.data();
}

ompl::base::PlannerStatus terraplan::ompl_ext::GridPlanner::addSolution(std::vector<CellIndex> cells,
                                                                        const Endpoints &starts, const Endpoints &goals)
{
    const ompl::base::State *startState = nullptr;
    for (const auto &s : starts)
        if (s.first == cells.front())
        {
            startState = s.second;
            break;
        }
    // The same answer as the last solve(), still held by the problem definition: not added twice.
    if (cells == lastCells_ && startState == lastStart_ && detail::holdsSolution(*pdef_, lastPath_))
        return ompl::base::PlannerStatus::EXACT_SOLUTION;
    lastPath_ = detail::addLatticeSolution(si_, *pdef_, *cells_, cells, startState, goals, getName()).path;
    lastCells_ = std::move(cells);
    lastStart_ = startState;
    lastProblem_ = pdef_.get();
    return ompl::base::PlannerStatus::EXACT_SOLUTION;
}

void terraplan::ompl_ext::GridPlanner::getPlannerData(ompl::base::PlannerData &data) const
{
    ompl::base::Planner::getPlannerData(data);
    data.properties["expansions INTEGER"] = std::to_string(expansions());
    data.properties["working memory bytes INTEGER"] = std::to_string(memoryBytes());
    if (landmarks_ > 0)
    {
        data.properties["landmark preprocessing time REAL"] = std::to_string(landmarkSeconds());
        data.properties["landmark memory bytes INTEGER"] = std::to_string(landmarkBytes());
    }
    // The solution (not one of an earlier problem), the other starts, the goals without one.
    const bool solved = lastPath_ && lastProblem_ == pdef_.get();
    detail::addSolutionPlannerData(data, *si_, pdef_, solved ? lastPath_.get() : nullptr);
    if (plannerDataTree_ && searched_ && ws_->cells == cells_->size())
        addSearchTree(data);
}

void terraplan::ompl_ext::GridPlanner::addSearchTree(ompl::base::PlannerData &data) const
{
    namespace ob = ompl::base;
    const ob::OptimizationObjectivePtr opt =
        pdef_ && pdef_->hasOptimizationObjective() ? pdef_->getOptimizationObjective() : nullptr;
    const auto edgeCost = [&](const ob::State *a, const ob::State *b)
    { return opt ? opt->motionCost(a, b) : ob::Cost(si_->distance(a, b)); };
    // The search tree: every closed cell's centre, and the edge from its parent.
    const std::size_t n = cells_->size();
    const std::uint8_t *flags = ws_->flags.get();
    if (treeStates_.empty())
    {
        treeStates_.assign(n, nullptr);
        for (CellIndex c = 0; c < n; ++c)
            if (flags[c] & detail::CLOSED)
            {
                treeStates_[c] = si_->allocState();
                cells_->centre(c, treeStates_[c]);
            }
    }
    const long w = cells_->width;
    for (CellIndex c = 0; c < n; ++c)
    {
        if (!(flags[c] & detail::CLOSED))
            continue;
        const ob::PlannerDataVertex v(treeStates_[c], 1);
        if (flags[c] & detail::START)
        {
            data.addVertex(v);
            continue;
        }
        const int d = ws_->parentDirection(c);
        const CellIndex p =
            static_cast<CellIndex>(static_cast<long>(c) - (objectives::WIDE_DY[d] * w + objectives::WIDE_DX[d]));
        // Long edges (d >= 8) cost what the objective says of their segment.
        const double cost = lattice_ && d < 8
                                ? std::visit([&](const auto &k) { return k.edge(p, c, d); }, lattice_->kernel())
                                : edgeCost(treeStates_[p], treeStates_[c]).value();
        data.addEdge(ob::PlannerDataVertex(treeStates_[p], 1), v, ob::PlannerDataEdge(), ob::Cost(cost));
    }
}
