#include <terraplan/ompl_ext/NIACO.h>

#include <terraplan/ompl_ext/src/CheckedParam.h>
#include <terraplan/ompl_ext/src/SolutionPlannerData.h>
#include <terraplan/ompl_ext/src/search/GridSearch.h>
#include <terraplan/ompl_ext/src/LatticeQuery.h>

#include <ompl/base/OptimizationObjective.h>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/util/Exception.h>
#include <ompl/util/String.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace
{
    using terraplan::objectives::CellIndex;

    constexpr std::uint8_t REACHABLE = 1;
    constexpr std::uint8_t GOAL = 2;
    /** Ant steps between polls of the termination condition: a step is ~100 ns, so a poll every
        256 steps answers well within 1 ms. */
    constexpr std::uint64_t POLL_STEPS = 256;
    /** Per-iteration decay of the evaporation rate before its floor (the floored recursion). */
    constexpr double RHO_DECAY = 0.95;
    /** Floor of the pheromone of dead-end cells [tau0]: low enough to outweigh eta^beta. */
    constexpr float TAU_DEAD_MIN = 1e-6f;
    /** Hop count of a cell from which no goal cell can be reached. */
    constexpr std::uint32_t NO_HOP = std::numeric_limits<std::uint32_t>::max();

    /** SplitMix64 finaliser: a bijective 64-bit mix. */
    inline std::uint64_t mix64(std::uint64_t z)
    {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

    /** A SplitMix64 stream: counter-based, so the stream of ant k in iteration t depends on
        (seed, t, k) only, never on which thread runs it. */
    struct SplitMix
    {
        std::uint64_t state;
        SplitMix(std::uint64_t seed, std::uint64_t iteration, std::uint64_t ant)
            : state(mix64(seed ^ mix64(iteration + 0x632BE59BD9B4E019ULL)) ^ mix64((ant + 1) * 0xD1B54A32D192ED03ULL))
        {
        }
        std::uint64_t next()
        {
            state += 0x9E3779B97F4A7C15ULL;
            return mix64(state);
        }
        /** Uniform in [0, 1). */
        double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    };

    /** x^e with fast paths for the common integer exponents. */
    struct Power
    {
        double e;
        int ie;  // e when it is a small non-negative integer, else -1
        explicit Power(double exponent) : e(exponent)
        {
            ie = (exponent >= 0.0 && exponent <= 16.0 && exponent == std::floor(exponent)) ? int(exponent) : -1;
        }
        double operator()(double x) const
        {
            if (ie < 0)
                return std::pow(x, e);
            double r = 1.0, b = x;
            for (int k = ie; k > 0; k >>= 1, b *= b)
                if (k & 1)
                    r *= b;
            return r;
        }
    };

    /** Direction d of the step a -> b (neighbours on the lattice). */
    inline int directionOf(CellIndex a, CellIndex b, int width)
    {
        const int dx = int(b % width) - int(a % width);
        const int dy = int(b / width) - int(a / width);
        static constexpr int TABLE[3][3] = {{7, 3, 6}, {1, -1, 0}, {5, 2, 4}};  // [dy + 1][dx + 1]
        return TABLE[dy + 1][dx + 1];
    }
}  // namespace

/** Flat per-cell arrays and per-ant buffers, kept between solves. */
struct terraplan::ompl_ext::NIACO::Workspace
{
    struct Worker
    {
        std::vector<std::uint32_t> stamp;  ///< tabu: stamp[c] == generation means visited
        std::uint32_t generation{0};
    };
    struct Ant
    {
        std::vector<CellIndex> path;
        std::vector<CellIndex> dead;  ///< cells the ant backtracked out of
        double cost{0.0};
        std::uint64_t steps{0};
        bool reached{false};
        bool walked{false};
    };

    std::vector<float> tau;           ///< pheromone / tau0 per cell
    std::vector<std::uint8_t> flags;  ///< REACHABLE | GOAL
    std::vector<std::uint32_t> hop;   ///< lattice hops to the nearest goal cell (NO_HOP: none)
    std::vector<CellIndex> queue;     ///< goal-side flood
    std::vector<Worker> workers;
    std::vector<Ant> ants;
    std::vector<CellIndex> best;
    // Corridor refinement [ours]: the grid planners' search core restricted to the cells near
    // the best path.
    std::vector<CellIndex> goals;                 ///< the goal cells
    terraplan::ompl_ext::detail::Workspace grid;  ///< the search's 5 bytes per cell and queue
    std::vector<CellIndex> refined;               ///< the corridor's cheapest path

    /** What a later solve() without clear() continues from (with tau and best). */
    struct Colony
    {
        bool valid{false};             ///< a colony ran: tau and best hold its pheromone and best path
        const void *problem{nullptr};  ///< for this problem definition
        const void *lattice{nullptr};  ///< and this lattice view (the objective's costs)
        CellIndex start{0};
        std::vector<CellIndex> goals;
        double bestCost{0.0}, greedyCost{0.0};
        double rho{0.0};       ///< evaporation rate of the next iteration
        std::uint64_t t{0};    ///< the next iteration's number, counted over all solves
        std::uint64_t cap{0};  ///< steps per ant
        std::uint64_t seed{0};
    } colony;

    std::size_t bytes() const
    {
        std::size_t b = tau.capacity() * sizeof(float) + flags.capacity() + hop.capacity() * sizeof(std::uint32_t) +
                        queue.capacity() * sizeof(CellIndex) + best.capacity() * sizeof(CellIndex) +
                        goals.capacity() * sizeof(CellIndex) + grid.bytes() + refined.capacity() * sizeof(CellIndex);
        for (const auto &w : workers)
            b += w.stamp.capacity() * sizeof(std::uint32_t);
        for (const auto &a : ants)
            b += (a.path.capacity() + a.dead.capacity()) * sizeof(CellIndex);
        return b;
    }
};

namespace
{
    /** A lattice kernel restricted to a corridor: only edges into cells stamped \e gen. */
    template <class Kernel>
    struct CorridorKernel
    {
        const Kernel &kernel;
        const std::uint32_t *stamp;
        std::uint32_t gen;
        const int *offset;

        std::uint8_t edges(CellIndex c) const
        {
            unsigned m = kernel.edges(c), inside = 0;
            while (m)
            {
                const int d = __builtin_ctz(m);
                m &= m - 1;
                if (stamp[static_cast<CellIndex>(static_cast<long long>(c) + offset[d])] == gen)
                    inside |= 1u << d;
            }
            return static_cast<std::uint8_t>(inside);
        }
        double edge(CellIndex a, CellIndex b, int d) const { return kernel.edge(a, b, d); }
        double heuristic(int x, int y, int gx, int gy) const { return kernel.heuristic(x, y, gx, gy); }
        double minEdgeCost() const { return kernel.minEdgeCost(); }
        static constexpr bool COSTLY_EDGES = terraplan::ompl_ext::detail::costlyEdges<Kernel>();
    };

    /** One ant's walk over a kernel: the pseudo-random proportional rule with tabu and
        backtracking. Reads the pheromone only; writes its own buffers. */
    template <class Kernel, class Worker, class Ant>
    struct Walker
    {
        const Kernel &kernel;
        const std::uint8_t *flags;
        const float *tau;
        const std::uint32_t *hop;
        int width;
        const std::vector<std::pair<int, int>> &goalXY;  // empty: no heuristic
        double h1;                                       // heuristic of one orthogonal step
        Power powAlpha, powBeta;
        int offset[8];

        Walker(const Kernel &k, const std::uint8_t *f, const float *t, const std::uint32_t *hp, int w,
               const std::vector<std::pair<int, int>> &g, double alpha, double beta)
            : kernel(k), flags(f), tau(t), hop(hp), width(w), goalXY(g), powAlpha(alpha), powBeta(beta)
        {
            h1 = k.heuristic(0, 0, 1, 0);
            if (!(h1 > 0.0))
                h1 = 1.0;  // no usable heuristic: eta from the edge cost alone
            for (int d = 0; d < 8; ++d)
                offset[d] = terraplan::objectives::LATTICE_DY[d] * w + terraplan::objectives::LATTICE_DX[d];
        }

        double h(CellIndex c) const
        {
            const int x = int(c % width), y = int(c / width);
            double best = std::numeric_limits<double>::infinity();
            for (const auto &g : goalXY)
                best = std::min(best, kernel.heuristic(x, y, g.first, g.second));
            return goalXY.empty() ? 0.0 : best;
        }

        double pathCost(const std::vector<CellIndex> &p) const
        {
            double c = 0.0;
            for (std::size_t i = 1; i < p.size(); ++i)
                c += kernel.edge(p[i - 1], p[i], directionOf(p[i - 1], p[i], width));
            return c;
        }

        /** Corridor refinement [ours]: the cheapest path from path.front() to a goal cell among
            the reachable cells within Chebyshev distance \e radius of \e path: the grid planners'
            exact A* (detail::search) over the kernel restricted to that corridor. Marks the
            corridor with a fresh tabu generation of \e w. Writes \e out and returns its cost, or
            infinity when stopped (sets \e stop). */
        template <class WS>
        double refine(Worker &w, WS &ws, const std::vector<CellIndex> &path, int radius, std::vector<CellIndex> &out,
                      const ompl::base::PlannerTerminationCondition &ptc, std::atomic<bool> &stop) const
        {
            std::uint32_t gen = ++w.generation;
            if (gen == 0)
            {
                std::fill(w.stamp.begin(), w.stamp.end(), 0u);
                gen = w.generation = 1;
            }
            std::uint32_t *stamp = w.stamp.data();
            const int height = static_cast<int>(w.stamp.size() / std::size_t(width));
            for (const CellIndex c : path)
            {
                const int cx = int(c % width), cy = int(c / width);
                for (int y = std::max(0, cy - radius); y <= std::min(height - 1, cy + radius); ++y)
                    for (int x = std::max(0, cx - radius); x <= std::min(width - 1, cx + radius); ++x)
                    {
                        const CellIndex q = static_cast<CellIndex>(y) * width + static_cast<CellIndex>(x);
                        if (flags[q] & REACHABLE)
                            stamp[q] = gen;
                    }
            }
            namespace dt = terraplan::ompl_ext::detail;
            const CorridorKernel<Kernel> corridor{kernel, stamp, gen, offset};
            dt::SearchRequest q;
            q.width = width;
            q.height = height;
            q.starts = {path.front()};
            q.goals = ws.goals;
            q.useHeuristic = ws.goals.size() <= dt::MAX_HEURISTIC_GOALS;
            q.checkInterval = POLL_STEPS;
            ws.grid.reserve(w.stamp.size());
            const ompl::base::PlannerTerminationCondition halt([&] { return stop.load() || ptc(); });
            const dt::SearchResult r = dt::search(corridor, q, ws.grid, halt);
            if (r.outcome == dt::Outcome::TERMINATED)
            {
                stop = true;
                return std::numeric_limits<double>::infinity();
            }
            if (r.outcome != dt::Outcome::FOUND)
                return std::numeric_limits<double>::infinity();  // cannot happen: the path lies in the corridor
            out = dt::tracePath(ws.grid, width, r.goal);
            return pathCost(out);  // the same summation as the ants' costs
        }

        /** Walk from \e start until a goal cell, a dead start, the step cap or termination
            (sets \e stop). */
        void walk(Worker &w, Ant &ant, CellIndex start, double q0, SplitMix rng, std::uint64_t cap,
                  const ompl::base::PlannerTerminationCondition &ptc, std::atomic<bool> &stop) const
        {
            ant.walked = true;
            ant.reached = false;
            ant.steps = 0;
            auto &path = ant.path;
            path.clear();
            ant.dead.clear();
            std::uint32_t gen = ++w.generation;
            if (gen == 0)  // wrapped: the only time the stamps are cleared
            {
                std::fill(w.stamp.begin(), w.stamp.end(), 0u);
                gen = w.generation = 1;
            }
            std::uint32_t *stamp = w.stamp.data();
            path.push_back(start);
            stamp[start] = gen;
            CellIndex cand[8];
            double weight[8];
            std::uint64_t steps = 0;
            while (!(flags[path.back()] & GOAL))
            {
                if (steps >= cap)
                    break;
                ++steps;
                if (steps % POLL_STEPS == 0 && (stop.load(std::memory_order_relaxed) || ptc()))
                {
                    stop = true;
                    break;
                }
                const CellIndex c = path.back();
                const double hc = h(c);
                const double hopc = double(hop[c]);
                const std::uint8_t mask = kernel.edges(c);
                int n = 0, argmax = 0;
                double sum = 0.0;
                for (int d = 0; d < 8; ++d)
                {
                    if (!(mask & (1u << d)))
                        continue;
                    const CellIndex nb = static_cast<CellIndex>(static_cast<long long>(c) + offset[d]);
                    if (stamp[nb] == gen || hop[nb] == NO_HOP)
                        continue;
                    const double ec = kernel.edge(c, nb, d);
                    // Reduced cost under the straight-line heuristic or under the road-network
                    // (hop) distance, whichever favours the step [ours]: see the class comment.
                    const double reduced = std::max(0.0, std::min(ec + h(nb) - hc, ec + h1 * (double(hop[nb]) - hopc)));
                    const double wgt = powAlpha(tau[nb]) * powBeta(h1 / (reduced + h1));
                    cand[n] = nb;
                    weight[n] = wgt;
                    if (wgt > weight[argmax])
                        argmax = n;
                    sum += wgt;
                    ++n;
                }
                if (n == 0)
                {
                    // Dead end: step back; c stays tabu, so the walk never re-enters it.
                    ant.dead.push_back(c);
                    path.pop_back();
                    if (path.empty())
                        break;
                    continue;
                }
                int pick = argmax;
                if (n > 1 && rng.uniform() >= q0 && sum > 0.0)
                {
                    double r = rng.uniform() * sum;
                    pick = n - 1;
                    for (int i = 0; i < n; ++i)
                    {
                        r -= weight[i];
                        if (r < 0.0)
                        {
                            pick = i;
                            break;
                        }
                    }
                }
                stamp[cand[pick]] = gen;
                path.push_back(cand[pick]);
            }
            ant.steps = steps;
            ant.reached = !path.empty() && (flags[path.back()] & GOAL);
            ant.cost = ant.reached ? pathCost(path) : std::numeric_limits<double>::infinity();
        }
    };
}  // namespace

terraplan::ompl_ext::NIACO::NIACO(const ompl::base::SpaceInformationPtr &si)
    : ompl::base::Planner(si, "NIACO"), ws_(std::make_unique<Workspace>())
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
    detail::LatticeCells cells;
    if (!detail::latticeCellsOf(si_, getName(), cells))
    {
        setup_ = false;
        return;
    }
    width_ = cells.width;
    height_ = cells.height;
    const objectives::LatticeObjective *lo =
        pdef_ && pdef_->hasOptimizationObjective()
            ? dynamic_cast<const objectives::LatticeObjective *>(pdef_->getOptimizationObjective().get())
            : nullptr;
    if (!lo)
    {
        setup_ = false;
        // Refused up front (once, clearly) rather than an ABORT of every solve(): the colony's
        // ants evaluate millions of edges, too many for OMPL calls per edge.
        throw ompl::Exception(getName() + ": the optimization objective (" +
                              (pdef_ && pdef_->hasOptimizationObjective()
                                   ? pdef_->getOptimizationObjective()->getDescription()
                                   : std::string("none")) +
                              ") has no lattice view; NIACO needs one (RoadCostObjective or WeightedSlopeObjective); "
                              "GridDijkstra and GridAStar search any objective");
    }
    auto view = lo->latticeView();
    if (!view || view->width() != width_ || view->height() != height_ || cells.lowX != 0.0 || cells.lowY != 0.0)
    {
        OMPL_ERROR("%s: the objective's lattice does not match the space's cells", getName().c_str());
        setup_ = false;
        return;
    }
    lattice_ = std::move(view);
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

ompl::base::PlannerStatus terraplan::ompl_ext::NIACO::solve(const ompl::base::PlannerTerminationCondition &ptc)
{
    reason_.clear();
    checkValidity();
    const std::string &name = getName();
    if (!lattice_)
    {
        OMPL_ERROR("%s: not set up (the objective needs a lattice view)", name.c_str());
        reason_ = "the objective has no lattice view";
        return ompl::base::PlannerStatus::ABORT;
    }
    const auto &opt = pdef_->getOptimizationObjective();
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
    const ompl::base::State *startState = starts.front().second;

    // Goals: the cells of goal states, or every free cell whose centre satisfies the goal.
    const std::size_t n = static_cast<std::size_t>(width_) * height_;
    auto &ws = *ws_;
    ws.flags.assign(n, 0);
    const auto goalCells = detail::goalCells(si_, pdef_->getGoal().get(), cells, lattice_.get());
    if (goalCells.empty())
    {
        OMPL_ERROR("%s: %s", name.c_str(), detail::noGoalMessage(pdef_->getGoal().get()).c_str());
        return ompl::base::PlannerStatus::INVALID_GOAL;
    }
    std::vector<std::pair<int, int>> goalXY;
    ws.goals.clear();
    for (const auto &g : goalCells)
    {
        ws.goals.push_back(g.first);
        ws.flags[g.first] |= GOAL;
        if (goalCells.size() <= detail::MAX_HEURISTIC_GOALS)
            goalXY.emplace_back(int(g.first % width_), int(g.first / width_));
    }

    // One goal-side breadth-first flood over the lattice's edges, followed backwards (p -> c is
    // an edge iff bit d of edges(p) is set, p = c - offset[d]): hop[c] = fewest lattice steps
    // from c to a goal cell. A cell is reachable (can reach a goal) iff it has a hop count; an
    // unreachable goal fails here, not in the ants.
    const std::uint8_t *masks = lattice_->neighbours();
    ws.hop.assign(n, NO_HOP);
    ws.queue.clear();
    ws.queue.reserve(n);
    for (const auto &g : goalCells)
        if (ws.hop[g.first] == NO_HOP)
        {
            ws.hop[g.first] = 0;
            ws.queue.push_back(g.first);
        }
    for (std::size_t head = 0; head < ws.queue.size(); ++head)
    {
        const CellIndex c = ws.queue[head];
        if (head % 65536 == 0 && ptc())
        {
            OMPL_INFORM("%s: stopped by the termination condition during the goal-side flood", name.c_str());
            return ompl::base::PlannerStatus::TIMEOUT;
        }
        ws.flags[c] |= REACHABLE;
        const int cx = int(c % width_), cy = int(c / width_);
        const std::uint32_t next = ws.hop[c] + 1;
        for (int d = 0; d < 8; ++d)
        {
            const int px = cx - objectives::LATTICE_DX[d], py = cy - objectives::LATTICE_DY[d];
            if (px < 0 || py < 0 || px >= width_ || py >= height_)
                continue;
            const CellIndex p = static_cast<CellIndex>(py) * width_ + static_cast<CellIndex>(px);
            if ((masks[p] & (1u << d)) && ws.hop[p] == NO_HOP)
            {
                ws.hop[p] = next;
                ws.queue.push_back(p);
            }
        }
    }
    const std::size_t nReach = ws.queue.size();
    if (ws.hop[start] == NO_HOP)
    {
        OMPL_WARN("%s: goal unreachable: %zu cells reach a goal, the start is not among them", name.c_str(), nReach);
        memoryBytes_ = ws.bytes();
        reason_ = "goal unreachable";
        return ompl::base::PlannerStatus::ABORT;
    }

    // A solve() without clear() on the same start and goal cells continues the colony: its
    // pheromone, best path, schedules and random streams (iteration numbers go on counting).
    auto &colony = ws.colony;
    const bool resume = colony.valid && colony.problem == pdef_.get() && colony.lattice == lattice_.get() &&
                        colony.start == start && colony.goals == ws.goals && ws.tau.size() == n && !ws.best.empty() &&
                        ws.best.front() == start;
    if (!resume)
    {
        colony.valid = false;
        bestCost_ = std::numeric_limits<double>::infinity();
        lastPath_.reset();
    }
    const std::uint64_t seed =
        resume       ? colony.seed
        : seed_ != 0 ? mix64(seed_)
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
    std::atomic<bool> stop{false};
    bool improvedAny = !resume;

    const bool solved = std::visit(
        [&](const auto &kernel)
        {
            using Kernel = std::decay_t<decltype(kernel)>;
            const Walker<Kernel, Workspace::Worker, Workspace::Ant> walker(
                kernel, ws.flags.data(), ws.tau.data(), ws.hop.data(), width_, goalXY, alpha_, beta_);
            // The greedy first ant (q0 = 1, uniform pheromone): C_greedy for tau0, the first
            // best path, and the automatic step cap. Tabu and backtracking make it a depth-first
            // search, so it reaches the goal within 2 n_reach steps. A resumed colony has them.
            double bestCost = colony.bestCost;
            double greedyCost = colony.greedyCost;
            std::uint64_t cap = colony.cap;
            const int radius = static_cast<int>(refineRadius_);
            if (!resume)
            {
                auto &first = ws.ants[0];
                walker.walk(ws.workers[0], first, start, 1.0, SplitMix(seed, ~0ULL, 0), 2 * nReach + 2, ptc, stop);
                ++antsDone_;
                if (!first.reached)
                    return false;
                ws.best = first.path;
                bestCost = first.cost;
                greedyCost = first.cost;
                cap = stepCap_ != 0 ? stepCap_ : 3 * first.steps + 1000;
                colony = Workspace::Colony{
                    true, pdef_.get(), lattice_.get(), start, ws.goals, bestCost, greedyCost, rhoStart_, 0, cap, seed};
            }
            if (radius > 0)
            {
                ws.refined.reserve(std::min<std::size_t>(nReach + 1, 4 * ws.best.size() + 1024));
            }
            // Corridor refinement of a new best path [ours]: see the class comment.
            const auto refineBest = [&]
            {
                if (radius <= 0 || stop)
                    return;
                const double c = walker.refine(ws.workers[0], ws, ws.best, radius, ws.refined, ptc, stop);
                if (c < bestCost)
                {
                    bestCost = c;
                    ws.best.swap(ws.refined);
                }
            };
            if (!resume)
                refineBest();
            bestCost_ = bestCost;
            colony.bestCost = bestCost;
            const std::size_t reserve = std::min<std::size_t>(nReach + 1, 4 * ws.best.size() + 1024);
            for (auto &a : ws.ants)
            {
                a.path.reserve(reserve);
                a.dead.reserve(std::min<std::size_t>(nReach + 1, cap));
            }
            ws.best.reserve(reserve);

            // T iterations per solve; a resumed colony's schedules stay at their ends (t >= T).
            const unsigned T = iterations_;
            double rho = colony.rho;
            std::vector<std::thread> pool;
            pool.reserve(threads);
            const std::uint64_t tEnd = colony.t + T;
            for (std::uint64_t t = colony.t; t < tEnd && !stop; ++t)
            {
                if (ptc())
                    break;
                const double ts = double(std::min<std::uint64_t>(t, T - 1));  // the schedules' t
                const double q0 = T > 1 ? q0Start_ + (q0End_ - q0Start_) * ts / double(T - 1) : q0Start_;
                for (auto &a : ws.ants)
                    a.walked = false;
                const auto work = [&](unsigned tid)
                {
                    for (unsigned k = tid; k < ants_ && !stop.load(std::memory_order_relaxed); k += threads)
                        walker.walk(ws.workers[tid], ws.ants[k], start, q0, SplitMix(seed, t, k), cap, ptc, stop);
                };
                pool.clear();
                for (unsigned tid = 1; tid < threads; ++tid)
                    pool.emplace_back(work, tid);
                work(0);
                for (auto &th : pool)
                    th.join();

                // Reduce in ant order (deterministic for any thread count).
                bool improved = false;
                for (const auto &a : ws.ants)
                {
                    if (!a.walked)
                        continue;
                    ++antsDone_;
                    if (a.reached && a.cost < bestCost)
                    {
                        bestCost = a.cost;
                        ws.best.assign(a.path.begin(), a.path.end());
                        improved = true;
                    }
                }
                if (improved)
                {
                    refineBest();
                    improvedAny = true;
                }
                bestCost_ = bestCost;
                colony.bestCost = bestCost;
                if (stop)
                    break;  // a partial iteration updates no pheromone

                // ACS local update of every ant's moves, in ant order: tau <- (1 - xi) tau + xi tau0.
                float *tau = ws.tau.data();
                const float xi = static_cast<float>(localRho_);
                for (const auto &a : ws.ants)
                    for (std::size_t i = 1; i < a.path.size(); ++i)
                        tau[a.path[i]] = (1.0f - xi) * tau[a.path[i]] + xi;
                // NIACO evaporation on every cell, floored at tau0; then the decreasing deposit
                // along the best-so-far path, proportional to 1 / C_best.
                const float keep = static_cast<float>(1.0 - rho);
                for (std::size_t c = 0; c < n; ++c)
                    if (tau[c] > 1.0f)
                        tau[c] = std::max(1.0f, keep * tau[c]);
                // Dead-end penalty [chosen]: cells an ant backtracked out of lose pheromone, so
                // later ants learn to skip the pockets the goal-directed heuristic leads into.
                const float deadKeep = static_cast<float>(deadPenalty_);
                for (const auto &a : ws.ants)
                    for (const CellIndex c : a.dead)
                        tau[c] = std::max(TAU_DEAD_MIN, deadKeep * tau[c]);
                const double dtau = deposit_ * (1.0 - ts / (2.0 * T)) * greedyCost / bestCost;
                const float add = static_cast<float>(rho * dtau);
                for (std::size_t i = 1; i < ws.best.size(); ++i)
                    tau[ws.best[i]] += add;
                rho = std::max(rhoMin_, RHO_DECAY * rho);
                colony.rho = rho;
                colony.t = t + 1;
                ++iterationsDone_;
            }
            return true;
        },
        lattice_->kernel());
    memoryBytes_ = ws.bytes();

    if (!solved)
    {
        OMPL_INFORM("%s: stopped by the termination condition before the first ant reached the goal", name.c_str());
        return ompl::base::PlannerStatus::TIMEOUT;
    }

    // No better path than the one the problem definition already holds from us: not added twice.
    if (!improvedAny && lastPath_)
        for (const auto &sol : pdef_->getSolutions())
            if (sol.path_ == lastPath_)
            {
                OMPL_INFORM("%s: best cost %g unchanged after %llu more iterations", name.c_str(), bestCost(),
                            static_cast<unsigned long long>(iterations()));
                return ompl::base::PlannerStatus::EXACT_SOLUTION;
            }
    const auto path = detail::latticePath(si_, cells, ws.best, startState, goalCells);
    for (std::size_t i = 1; i < path->getStateCount(); ++i)  // the truth for "valid segment fraction"
        if (!si_->checkMotion(path->getState(i - 1), path->getState(i)))
            OMPL_ERROR("%s: segment %zu of the lattice path is not a valid motion", name.c_str(), i - 1);
    const ompl::base::Cost cost = path->cost(opt);
    ompl::base::PlannerSolution psol(path);
    psol.setPlannerName(name);
    psol.setOptimized(opt, cost, opt->isSatisfied(cost));
    pdef_->addSolutionPath(psol);
    lastPath_ = path;
    OMPL_INFORM("%s: best cost %g after %llu iterations, %llu ants", name.c_str(), cost.value(),
                static_cast<unsigned long long>(iterations()), static_cast<unsigned long long>(antsWalked()));
    return ompl::base::PlannerStatus::EXACT_SOLUTION;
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
