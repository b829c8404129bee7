#include <terraplan/ompl_ext/NIACO.h>

#include <terraplan/ompl_ext/src/CheckedParam.h>
#include <terraplan/ompl_ext/src/LatticeProblem.h>
#include <terraplan/ompl_ext/src/SolutionPlannerData.h>
#include <terraplan/ompl_ext/src/niaco/Colony.h>
#include <terraplan/ompl_ext/src/niaco/HopFlood.h>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/util/Exception.h>
#include <ompl/util/String.h>

#include <algorithm>
#include <limits>

// The colony itself is in src/niaco/ (docs/niaco.md); this file is its OMPL planner: parameters,
// setup, the start and goal cells, the goal-side flood, resuming, and the solution.

namespace
{
    using terraplan::objectives::CellIndex;
    namespace dn = terraplan::ompl_ext::detail::niaco;

    /** Flags the goal cells in ws (goals, flags); their coordinates for the heuristic, none when
        there are more than MAX_HEURISTIC_GOALS. */
    std::vector<std::pair<int, int>> markGoals(const std::vector<terraplan::ompl_ext::detail::Endpoint> &goalCells,
                                               int width, dn::Workspace &ws)
    {
        namespace dt = terraplan::ompl_ext::detail;
        std::vector<std::pair<int, int>> goalXY;
        ws.goals.clear();
        for (const auto &g : goalCells)
        {
            ws.goals.push_back(g.first);
            ws.flags[g.first] |= dn::GOAL;
            if (goalCells.size() <= dt::MAX_HEURISTIC_GOALS)
                goalXY.emplace_back(dt::cellX(g.first, width), dt::cellY(g.first, width));
        }
        return goalXY;
    }

    /** The objective's description for messages ("none" without one). */
    std::string objectiveName(const ompl::base::ProblemDefinitionPtr &pdef)
    {
        return pdef && pdef->hasOptimizationObjective() ? pdef->getOptimizationObjective()->getDescription()
                                                        : std::string("none");
    }
}  // namespace

terraplan::ompl_ext::NIACO::NIACO(const ompl::base::SpaceInformationPtr &si)
    : ompl::base::Planner(si, "NIACO"), ws_(std::make_unique<detail::niaco::Workspace>())
{
    bestCost_ = std::numeric_limits<double>::infinity();
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = true;
    specs_.directed = true;
    specs_.multithreaded = true;
    specs_.recognizedGoal = ompl::base::GOAL_ANY;
    detail::declareCheckedParam<unsigned>(params_, "ants", this, &NIACO::setAnts, &NIACO::getAnts, "1:1:1000");
    detail::declareCheckedParam<unsigned>(params_, "iterations", this, &NIACO::setIterations, &NIACO::getIterations,
                                          "1:1:100000");
    detail::declareCheckedParam<double>(params_, "alpha", this, &NIACO::setAlpha, &NIACO::getAlpha, "0.:0.1:10.");
    detail::declareCheckedParam<double>(params_, "beta", this, &NIACO::setBeta, &NIACO::getBeta, "0.:0.5:20.");
    detail::declareCheckedParam<double>(params_, "q0_start", this, &NIACO::setQ0Start, &NIACO::getQ0Start,
                                        "0.:0.01:1.");
    detail::declareCheckedParam<double>(params_, "q0_end", this, &NIACO::setQ0End, &NIACO::getQ0End, "0.:0.01:1.");
    detail::declareCheckedParam<double>(params_, "rho_start", this, &NIACO::setRhoStart, &NIACO::getRhoStart,
                                        "0.:0.01:1.");
    detail::declareCheckedParam<double>(params_, "rho_min", this, &NIACO::setRhoMin, &NIACO::getRhoMin, "0.:0.01:1.");
    detail::declareCheckedParam<double>(params_, "local_rho", this, &NIACO::setLocalRho, &NIACO::getLocalRho,
                                        "0.:0.01:1.");
    detail::declareCheckedParam<double>(params_, "deposit", this, &NIACO::setDeposit, &NIACO::getDeposit,
                                        "0.:0.5:1000.");
    detail::declareCheckedParam<double>(params_, "dead_penalty", this, &NIACO::setDeadPenalty, &NIACO::getDeadPenalty,
                                        "0.:0.05:1.");
    detail::declareCheckedParam<unsigned>(params_, "refine_radius", this, &NIACO::setRefineRadius,
                                          &NIACO::getRefineRadius, "0:1:64");
    detail::declareCheckedParam<unsigned>(params_, "step_cap", this, &NIACO::setStepCap, &NIACO::getStepCap,
                                          "0:1000:100000000");
    detail::declareCheckedParam<unsigned>(params_, "threads", this, &NIACO::setThreads, &NIACO::getThreads, "1:1:64");
    detail::declareCheckedParam<unsigned>(params_, "seed", this, &NIACO::setSeed, &NIACO::getSeed, "0:1:4294967295");
    addPlannerProgressProperty("best cost REAL", [this] { return ompl::toString(bestCost()); });
    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations()); });
    addPlannerProgressProperty("ants INTEGER", [this] { return std::to_string(antsWalked()); });
}

terraplan::ompl_ext::NIACO::~NIACO() = default;

void terraplan::ompl_ext::NIACO::setAnts(unsigned n)
{
    if (n < 1)
        throw ompl::Exception(getName() + ": ants must be at least 1");
    ants_ = n;
}

void terraplan::ompl_ext::NIACO::setIterations(unsigned n)
{
    if (n < 1)
        throw ompl::Exception(getName() + ": iterations must be at least 1");
    iterations_ = n;
}

void terraplan::ompl_ext::NIACO::setAlpha(double a)
{
    detail::requireRange("alpha", a, 0.0, std::numeric_limits<double>::max());
    alpha_ = a;
}

void terraplan::ompl_ext::NIACO::setBeta(double b)
{
    detail::requireRange("beta", b, 0.0, std::numeric_limits<double>::max());
    beta_ = b;
}

void terraplan::ompl_ext::NIACO::setQ0Start(double q)
{
    detail::requireRange("q0_start", q, 0.0, 1.0);
    q0Start_ = q;
}

void terraplan::ompl_ext::NIACO::setQ0End(double q)
{
    detail::requireRange("q0_end", q, 0.0, 1.0);
    q0End_ = q;
}

void terraplan::ompl_ext::NIACO::setRhoStart(double r)
{
    detail::requireRange("rho_start", r, 0.0, 1.0);
    rhoStart_ = r;
}

void terraplan::ompl_ext::NIACO::setRhoMin(double r)
{
    detail::requireRange("rho_min", r, 0.0, 1.0);
    rhoMin_ = r;
}

void terraplan::ompl_ext::NIACO::setLocalRho(double r)
{
    detail::requireRange("local_rho", r, 0.0, 1.0);
    localRho_ = r;
}

void terraplan::ompl_ext::NIACO::setDeposit(double q)
{
    detail::requireRange("deposit", q, 0.0, std::numeric_limits<double>::max());
    deposit_ = q;
}

void terraplan::ompl_ext::NIACO::setDeadPenalty(double f)
{
    detail::requireRange("dead_penalty", f, 0.0, 1.0);
    deadPenalty_ = f;
}

void terraplan::ompl_ext::NIACO::setThreads(unsigned n)
{
    if (n < 1)
        throw ompl::Exception(getName() + ": threads must be at least 1");
    threads_ = n;
}

void terraplan::ompl_ext::NIACO::setup()
{
    ompl::base::Planner::setup();
    lattice_.reset();
    ws_->colony.valid = false;  // a new objective or space: the colony's pheromone means nothing
    const std::string refusal = detail::latticeRefusal(si_, getName());
    if (!refusal.empty())
    {
        OMPL_ERROR("%s", refusal.c_str());
        setup_ = false;
        return;
    }
    detail::LatticeCells cells;
    if (!detail::latticeCellsOf(si_, getName(), cells))
    {
        setup_ = false;
        return;
    }
    width_ = cells.width;
    height_ = cells.height;
    const detail::LatticeFit fit = detail::matchLatticeView(pdef_, cells, lattice_);
    if (fit == detail::LatticeFit::NONE)
    {
        setup_ = false;
        // Refused up front (once, clearly) rather than an ABORT of every solve(): the colony's
        // ants evaluate millions of edges, too many for OMPL calls per edge.
        throw ompl::Exception(getName() + ": the optimization objective (" + objectiveName(pdef_) +
                              ") has no lattice view; NIACO needs one (RoadCostObjective or WeightedSlopeObjective); "
                              "GridDijkstra and GridAStar search any objective");
    }
    if (fit == detail::LatticeFit::MISMATCH)
    {
        OMPL_ERROR("%s: the objective's lattice does not match the space's cells", getName().c_str());
        setup_ = false;
    }
}

void terraplan::ompl_ext::NIACO::clear()
{
    ompl::base::Planner::clear();
    iterationsDone_ = 0;
    antsDone_ = 0;
    bestCost_ = std::numeric_limits<double>::infinity();
    ws_->colony.valid = false;
    lastPath_.reset();
    // The arrays stay allocated (reset per solve): benchmark runs measure the colony, not page faults.
}

terraplan::ompl_ext::detail::LatticeCells terraplan::ompl_ext::NIACO::cells() const
{
    detail::LatticeCells c;
    c.width = width_;
    c.height = height_;
    return c;  // setup() checked that the lattice starts at 0, 0
}

terraplan::ompl_ext::detail::niaco::Settings terraplan::ompl_ext::NIACO::settings() const
{
    detail::niaco::Settings s;
    s.ants = ants_;
    s.iterations = iterations_;
    s.alpha = alpha_;
    s.beta = beta_;
    s.q0Start = q0Start_;
    s.q0End = q0End_;
    s.rhoStart = rhoStart_;
    s.rhoMin = rhoMin_;
    s.localRho = localRho_;
    s.deposit = deposit_;
    s.deadPenalty = deadPenalty_;
    s.refineRadius = refineRadius_;
    s.stepCap = stepCap_;
    return s;
}

ompl::base::PlannerStatus terraplan::ompl_ext::NIACO::solve(const ompl::base::PlannerTerminationCondition &ptc)
{
    const std::string &name = getName();
    // Refused before checkValidity(), which would set up (and log the refusal) again.
    reason_ = detail::latticeRefusal(si_, name);
    if (!reason_.empty())
    {
        OMPL_ERROR("%s", reason_.c_str());
        return ompl::base::PlannerStatus::INVALID_START;
    }
    checkValidity();
    if (!lattice_)
    {
        OMPL_ERROR("%s: not set up (the objective needs a lattice view)", name.c_str());
        reason_ = "the objective has no lattice view";
        return ompl::base::PlannerStatus::ABORT;
    }
    iterationsDone_ = 0;
    antsDone_ = 0;

    // Start: the first valid start state on a free cell (of all the problem's, on every solve).
    const detail::LatticeCells cells = this->cells();
    const auto starts = detail::startCells(si_, *pdef_, cells, lattice_.get(), name);
    if (starts.empty())
    {
        OMPL_ERROR("%s: no valid start state", name.c_str());
        return ompl::base::PlannerStatus::INVALID_START;
    }
    const CellIndex start = starts.front().first;

    // Goals: the cells of goal states, or every free cell whose centre satisfies the goal.
    ws_->flags.assign(cells.size(), 0);
    const auto goalCells = detail::goalCells(si_, pdef_->getGoal().get(), cells, lattice_.get());
    if (goalCells.empty())
    {
        OMPL_ERROR("%s: %s", name.c_str(), detail::noGoalMessage(pdef_->getGoal().get()).c_str());
        return ompl::base::PlannerStatus::INVALID_GOAL;
    }
    const auto goalXY = markGoals(goalCells, width_, *ws_);
    if (const auto status = floodFromGoals(start, ptc))
        return *status;

    const detail::niaco::ColonyResult result = runColony(start, goalXY, ptc);
    memoryBytes_ = ws_->bytes();
    if (!result.reached)
    {
        OMPL_INFORM("%s: stopped by the termination condition before the first ant reached the goal", name.c_str());
        return ompl::base::PlannerStatus::TIMEOUT;
    }
    // No better path than the one the problem definition already holds from us: not added twice.
    if (!result.improved && detail::holdsSolution(*pdef_, lastPath_))
    {
        OMPL_INFORM("%s: best cost %g unchanged after %llu more iterations", name.c_str(), bestCost(),
                    static_cast<unsigned long long>(iterations()));
        return ompl::base::PlannerStatus::EXACT_SOLUTION;
    }
    const auto solution =
        detail::addLatticeSolution(si_, *pdef_, cells, ws_->best, starts.front().second, goalCells, name);
    lastPath_ = solution.path;
    OMPL_INFORM("%s: best cost %g after %llu iterations, %llu ants", name.c_str(), solution.cost.value(),
                static_cast<unsigned long long>(iterations()), static_cast<unsigned long long>(antsWalked()));
    return ompl::base::PlannerStatus::EXACT_SOLUTION;
}

std::optional<ompl::base::PlannerStatus> terraplan::ompl_ext::NIACO::floodFromGoals(
    CellIndex start, const ompl::base::PlannerTerminationCondition &ptc)
{
    // An unreachable goal fails here, not in the ants.
    const std::string &name = getName();
    auto &ws = *ws_;
    if (!detail::niaco::floodHops(lattice_->neighbours(), width_, height_, ws, ptc))
    {
        OMPL_INFORM("%s: stopped by the termination condition during the goal-side flood", name.c_str());
        return ompl::base::PlannerStatus::TIMEOUT;
    }
    if (ws.hop[start] == detail::niaco::NO_HOP)
    {
        OMPL_WARN("%s: goal unreachable: %zu cells reach a goal, the start is not among them", name.c_str(),
                  ws.queue.size());
        memoryBytes_ = ws.bytes();
        reason_ = "goal unreachable";
        return ompl::base::PlannerStatus::ABORT;
    }
    return std::nullopt;
}

bool terraplan::ompl_ext::NIACO::resumes(CellIndex start) const
{
    // A solve() without clear() on the same start and goal cells continues the colony: its
    // pheromone, best path, schedules and random streams (iteration numbers go on counting).
    const auto &ws = *ws_;
    const auto &colony = ws.colony;
    return colony.valid && colony.problem == pdef_.get() && colony.lattice == lattice_.get() && colony.start == start &&
           colony.goals == ws.goals && ws.tau.size() == cells().size() && !ws.best.empty() && ws.best.front() == start;
}

terraplan::ompl_ext::detail::niaco::ColonyResult terraplan::ompl_ext::NIACO::runColony(
    CellIndex start, const std::vector<std::pair<int, int>> &goalXY, const ompl::base::PlannerTerminationCondition &ptc)
{
    auto &ws = *ws_;
    const std::size_t n = cells().size();
    const bool resume = resumes(start);
    if (!resume)
    {
        ws.colony.valid = false;
        bestCost_ = std::numeric_limits<double>::infinity();
        lastPath_.reset();
    }
    const std::uint64_t seed =
        resume       ? ws.colony.seed
        : seed_ != 0 ? detail::niaco::mix64(seed_)
                     : (static_cast<std::uint64_t>(rng_.uniformInt(0, std::numeric_limits<int>::max())) << 32) ^
                           static_cast<std::uint64_t>(rng_.uniformInt(0, std::numeric_limits<int>::max()));
    const unsigned threads = std::max(1u, std::min(threads_, ants_));
    ws.workers.resize(threads);
    for (auto &w : ws.workers)
        if (w.stamp.size() != n)
        {
            w.stamp.assign(n, 0u);
            w.generation = 0;
        }
    ws.ants.resize(ants_);
    if (!resume)
        ws.tau.assign(n, 1.0f);  // tau / tau0, so tau0 = 1 whatever the map's size and costs
    const detail::niaco::Run run{pdef_.get(), lattice_.get(), start,   ws.queue.size(), seed,
                                 resume,      width_,         threads, goalXY};
    detail::niaco::Progress progress{antsDone_, iterationsDone_, bestCost_};
    const detail::niaco::Settings s = settings();
    return std::visit([&](const auto &kernel) { return detail::niaco::runColony(kernel, s, run, ws, progress, ptc); },
                      lattice_->kernel());
}

void terraplan::ompl_ext::NIACO::getPlannerData(ompl::base::PlannerData &data) const
{
    namespace ob = ompl::base;
    ob::Planner::getPlannerData(data);
    const bool solved = lastPath_ && lastPath_->getStateCount() > 0 && ws_->colony.problem == pdef_.get();
    detail::addSolutionPlannerData(data, *si_, pdef_, solved ? lastPath_.get() : nullptr);
    data.properties["iterations INTEGER"] = std::to_string(iterations());
    data.properties["ants INTEGER"] = std::to_string(antsWalked());
    data.properties["best cost REAL"] = ompl::toString(bestCost());
    data.properties["working memory bytes INTEGER"] = std::to_string(memoryBytes());
}
