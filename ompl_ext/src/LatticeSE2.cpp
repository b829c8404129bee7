#include <terraplan/ompl_ext/LatticeSE2.h>

#include <terraplan/objectives/PrimitiveCosts.h>
#include <terraplan/objectives/VehicleRoadObjective.h>
#include <terraplan/objectives/VehicleSlopeObjective.h>
#include <terraplan/ompl_ext/src/CheckedParam.h>
#include <terraplan/ompl_ext/src/LatticeProblem.h>
#include <terraplan/ompl_ext/src/SolutionPlannerData.h>
#include <terraplan/ompl_ext/src/lattice/LatticeStates.h>
#include <terraplan/ompl_ext/src/lattice/LowerBoundField.h>
#include <terraplan/ompl_ext/src/lattice/RelaxedMoves.h>
#include <terraplan/ompl_ext/src/lattice/SureCells.h>
#include <terraplan/ompl_ext/src/search/BinaryHeapQueue.h>
#include <terraplan/state_spaces/MotionPrimitives.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace ob = ompl::base;

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace lattice
            {
                /** An endpoint of the query: its OMPL state, and its lattice state when it is one. */
                struct Endpoint
                {
                    const ob::State *state{nullptr};
                    std::uint32_t lattice{0};  ///< state index (when onLattice)
                    bool onLattice{false};
                    double x{0.0}, y{0.0};  ///< [pixels]
                };

                /** What one search found. */
                enum class Outcome
                {
                    FOUND,
                    EXHAUSTED,
                    TERMINATED
                };

                /** Everything LatticeSE2 keeps between setup(), solve() and getPlannerData(). */
                struct Search
                {
                    ob::SpaceInformationPtr si;
                    const state_spaces::VehicleSpace *space{nullptr};
                    const objectives::VehicleRoadObjective *objective{nullptr};
                    maps::RoadMapPtr roads;
                    // Primitives: what they were made for, and their flat ids.
                    std::shared_ptr<const state_spaces::MotionPrimitives> prims;
                    const state_spaces::VehicleSpace *primsSpace{nullptr};
                    unsigned primsHeadings{0};
                    std::string primsFile;
                    std::vector<std::pair<std::uint16_t, std::uint16_t>> ids;  ///< id -> (heading, k)
                    std::vector<std::uint32_t> firstId;                        ///< per heading
                    std::shared_ptr<SureCells> sure;                           ///< of prims (sureCellsOf)
                    // The cost table of the roads.
                    std::shared_ptr<const objectives::PrimitiveCostTable> table;
                    maps::RoadMapPtr tableRoads;
                    std::unique_ptr<LowerBoundField> field;
                    // Search state.
                    unsigned width{0}, height{0}, headings{0};
                    LatticeStates states;
                    BinaryHeapQueue<Entry> open;
                    std::unordered_map<std::uint32_t, std::uint32_t> startOf;  ///< state -> start index
                    std::unordered_map<std::uint32_t, ob::State *> treeIndex;  ///< planner data's tree states
                    std::vector<Endpoint> starts, goals;
                    double wMin{0.0};
                    bool curveHeuristic{false};  ///< the curve length, not the straight distance
                    bool searched{false};
                    // The solution found.
                    Entry found;
                    std::vector<std::uint32_t> lastSequence;
                    std::uint32_t lastStart{0}, lastGoal{0};
                    std::shared_ptr<ompl::geometric::PathGeometric> lastPath;
                    const ob::ProblemDefinition *lastProblem{nullptr};
                    std::vector<double> lastKey;  ///< the problem's and settings' figures then
                    ob::State *scratch{nullptr};
                    ob::State *from{nullptr};  ///< the oracle's motion start
                    ob::State *to{nullptr};    ///< and end

                    ~Search()
                    {
                        for (ob::State *st : {scratch, from, to})
                            if (st && si)
                                si->freeState(st);
                    }

                    /** Queue \e e, which is still to be checked (a shot): it does not bound its
                        state, so that, should it prove invalid, it hides no dearer entry. */
                    void pushUnchecked(const Entry &e)
                    {
                        const std::uint32_t kept = states.bound[e.cell];
                        open.push(e);
                        states.bound[e.cell] = kept;
                    }

                    /** Whether one of \e cells (offsets from cell (x, y)) is blocked or off the map. */
                    bool anyBlocked(long x, long y, const std::vector<state_spaces::CellOffset> &cells) const
                    {
                        for (const auto &o : cells)
                        {
                            const long cx = x + o.dx, cy = y + o.dy;
                            if (cx < 0 || cy < 0 || cx >= static_cast<long>(width) || cy >= static_cast<long>(height) ||
                                !std::isfinite(table->weight(static_cast<std::uint32_t>(cy * width + cx))))
                                return true;
                        }
                        return false;
                    }

                    std::uint32_t goalNode() const { return static_cast<std::uint32_t>(states.size()); }
                    std::uint32_t cellOf(std::uint32_t s) const { return s / headings; }
                    unsigned headingOf(std::uint32_t s) const { return s % headings; }
                    /** Set \e out to lattice state \e s. */
                    void setState(std::uint32_t s, ob::State *out) const
                    {
                        const std::uint32_t c = cellOf(s);
                        state_spaces::VehicleSpace::setPose(out, c % width + 0.5, c / width + 0.5,
                                                            prims->headingYaw(headingOf(s)));
                    }
                    /** The lattice state of \e state, if it is one (cell centre, lattice heading). */
                    bool latticeStateOf(const ob::State *state, std::uint32_t &s) const
                    {
                        const auto *se2 = state->as<ob::SE2StateSpace::StateType>();
                        const double fx = se2->getX() - 0.5, fy = se2->getY() - 0.5;
                        const double rx = std::round(fx), ry = std::round(fy);
                        if (std::abs(fx - rx) > 1e-9 || std::abs(fy - ry) > 1e-9 || rx < 0 || ry < 0 || rx >= width ||
                            ry >= height)
                            return false;
                        const auto k = prims->headingOf(se2->getYaw());
                        if (!k)
                            return false;
                        s = (static_cast<std::uint32_t>(ry) * width + static_cast<std::uint32_t>(rx)) * headings + *k;
                        return true;
                    }
                    /** The admissible heuristic of state \e s: max(w_min x a lower bound of the
                        length to the nearest goal, field); the bound is the space's curve length
                        (curveHeuristic; exact, about 10 us a call) or the straight distance (no
                        path is shorter; a few ns). */
                    double heuristic(std::uint32_t s)
                    {
                        double len = std::numeric_limits<double>::infinity();
                        if (curveHeuristic)
                        {
                            setState(s, scratch);
                            for (const Endpoint &g : goals)
                                len = std::min(len, space->curveLengthBetween(scratch, g.state));
                        }
                        else
                        {
                            const std::uint32_t c = cellOf(s);
                            const double x = c % width + 0.5, y = c / width + 0.5;
                            const auto &cell = space->frame().cell;
                            for (const Endpoint &g : goals)
                                len = std::min(len, std::hypot((g.x - x) * cell.dx, (g.y - y) * cell.dy));
                        }
                        double h = wMin * len;
                        if (field)
                            h = std::max(h, field->at(cellOf(s)));
                        return h;
                    }
                };

                namespace
                {
                    /** Metres [m] between the centre of \e cell and pixel (x, y). */
                    double metresTo(const state_spaces::MetricFrame &frame, unsigned width, std::uint32_t cell,
                                    double x, double y)
                    {
                        const double ddx = (cell % width + 0.5 - x) * frame.cell.dx;
                        const double ddy = (cell / width + 0.5 - y) * frame.cell.dy;
                        return std::hypot(ddx, ddy);
                    }
                }  // namespace
            }      // namespace lattice
        }          // namespace detail
    }              // namespace ompl_ext
}  // namespace terraplan

namespace dl = terraplan::ompl_ext::detail::lattice;

terraplan::ompl_ext::LatticeSE2::LatticeSE2(const ob::SpaceInformationPtr &si)
    : ob::Planner(si, "LatticeSE2"), search_(std::make_unique<dl::Search>())
{
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = true;
    specs_.directed = true;
    specs_.multithreaded = false;
    specs_.recognizedGoal = ob::GOAL_STATE;
    bestCost_ = std::numeric_limits<double>::infinity();
    detail::declareCheckedParam<unsigned>(params_, "headings", this, &LatticeSE2::setHeadings, &LatticeSE2::getHeadings,
                                          "4:4:360");
    detail::declareCheckedParam<double>(params_, "heuristic_weight", this, &LatticeSE2::setHeuristicWeight,
                                        &LatticeSE2::getHeuristicWeight, "1.:0.5:5.");
    detail::declareCheckedParam<double>(params_, "shot_radius", this, &LatticeSE2::setShotRadius,
                                        &LatticeSE2::getShotRadius, "0.:1.:50.");
    detail::declareCheckedParam<unsigned>(params_, "check_interval", this, &LatticeSE2::setCheckInterval,
                                          &LatticeSE2::getCheckInterval, "1:1:1000000");
    detail::declareCheckedParam<bool>(params_, "curve_heuristic", this, &LatticeSE2::setCurveHeuristic,
                                      &LatticeSE2::getCurveHeuristic, "0,1");
    detail::declareCheckedParam<bool>(params_, "exact_validity", this, &LatticeSE2::setExactValidity,
                                      &LatticeSE2::getExactValidity, "0,1");
    detail::declareCheckedParam<bool>(params_, "planner_data_tree", this, &LatticeSE2::setPlannerDataTree,
                                      &LatticeSE2::getPlannerDataTree, "0,1");
    detail::declareCheckedParam<std::string>(params_, "primitives_file", this, &LatticeSE2::setPrimitivesFile,
                                             &LatticeSE2::getPrimitivesFile, "");
    addPlannerProgressProperty("expansions INTEGER", [this] { return std::to_string(expansions()); });
    addPlannerProgressProperty("working memory bytes INTEGER", [this] { return std::to_string(memoryBytes()); });
    addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost()); });
}

terraplan::ompl_ext::LatticeSE2::~LatticeSE2()
{
    freeTreeStates();
}

void terraplan::ompl_ext::LatticeSE2::setHeadings(unsigned k)
{
    if (k < 4 || k > 360)
        throw ompl::Exception(getName() + ": headings must be 4 to 360, not " + std::to_string(k));
    if (k != headings_)
        setup_ = false;
    headings_ = k;
}

void terraplan::ompl_ext::LatticeSE2::setHeuristicWeight(double w)
{
    if (!(w >= 1.0 && w <= 1e6))
        throw ompl::Exception(getName() + ": heuristic_weight must be a number from 1 to 1e6");
    heuristicWeight_ = w;
}

void terraplan::ompl_ext::LatticeSE2::setPrimitivesFile(const std::string &file)
{
    const auto *space = state_spaces::vehicleSpaceOf(si_->getStateSpace().get());
    if (!file.empty() && space)
    {
        try
        {
            (void)state_spaces::readMotionPrimitivesFile(file, *space);
        }
        catch (const std::exception &e)
        {
            throw ompl::Exception(getName() + ": " + e.what());
        }
    }
    primitivesFile_ = file;
}

void terraplan::ompl_ext::LatticeSE2::setShotRadius(double metres)
{
    if (!(metres >= 0.0) || !std::isfinite(metres))
        throw ompl::Exception(getName() + ": shot_radius must be a finite number of metres >= 0");
    shotRadius_ = metres;
}

void terraplan::ompl_ext::LatticeSE2::setCheckInterval(unsigned n)
{
    if (n == 0)
        throw ompl::Exception(getName() + ": check_interval must be at least 1");
    checkInterval_ = n;
}

double terraplan::ompl_ext::LatticeSE2::shotRadiusUsed() const
{
    if (shotRadius_ > 0.0)
        return shotRadius_;
    const auto *space = state_spaces::vehicleSpaceOf(si_->getStateSpace().get());
    return space ? 2.0 * space->vehicle().turningRadius : 0.0;
}

std::size_t terraplan::ompl_ext::LatticeSE2::primitiveCount() const
{
    return search_->prims ? search_->prims->size() : 0;
}

std::string terraplan::ompl_ext::LatticeSE2::refusal() const
{
    const ob::StateSpace *space = si_ ? si_->getStateSpace().get() : nullptr;
    const auto *vehicle = space ? state_spaces::vehicleSpaceOf(space) : nullptr;
    if (!vehicle)
        return getName() + " plans for a vehicle in its SE(2) space; " +
               (space ? "the space " + space->getName() + " is not a vehicle space" : std::string("no state space")) +
               ": use GridAStar or GridDijkstra for the point robot, or give a vehicle (--vehicle car)";
    if (!pdef_ || !pdef_->hasOptimizationObjective())
        return getName() + " needs the vehicle's road objective (VehicleRoadObjective); the problem has none";
    const ob::OptimizationObjective *opt = pdef_->getOptimizationObjective().get();
    if (dynamic_cast<const objectives::VehicleSlopeObjective *>(opt))
        return getName() +
               " plans on road maps only (VehicleRoadObjective): the terrain's slope objective is not supported; "
               "use RRTstar or BITstar on terrain";
    if (!dynamic_cast<const objectives::VehicleRoadObjective *>(opt))
        return getName() + " needs the vehicle's road objective (VehicleRoadObjective), not " +
               (opt->getDescription().empty() ? std::string("this objective") : opt->getDescription());
    return {};
}

void terraplan::ompl_ext::LatticeSE2::freeTreeStates() const
{
    for (ob::State *s : treeStates_)
        si_->freeState(s);
    treeStates_.clear();
    search_->treeIndex.clear();
}

void terraplan::ompl_ext::LatticeSE2::setup()
{
    ob::Planner::setup();
    const std::string why = refusal();
    if (!why.empty())
    {
        OMPL_ERROR("%s", why.c_str());
        setup_ = false;
        return;
    }
    dl::Search &s = *search_;
    s.si = si_;
    s.space = state_spaces::vehicleSpaceOf(si_->getStateSpace().get());
    s.objective = dynamic_cast<const objectives::VehicleRoadObjective *>(pdef_->getOptimizationObjective().get());
    s.roads = s.objective->roads();
    for (ob::State **st : {&s.scratch, &s.from, &s.to})
        if (!*st)
            *st = si_->allocState();
    // The primitives: generated (or read) once per space, headings and file.
    if (!s.prims || s.primsSpace != s.space || s.primsHeadings != headings_ || s.primsFile != primitivesFile_)
    {
        s.sure.reset();
        try
        {
            if (primitivesFile_.empty())
            {
                state_spaces::PrimitiveOptions o;
                o.headings = headings_;
                s.prims =
                    std::make_shared<state_spaces::MotionPrimitives>(state_spaces::makeMotionPrimitives(*s.space, o));
            }
            else
                s.prims = std::make_shared<state_spaces::MotionPrimitives>(
                    state_spaces::readMotionPrimitivesFile(primitivesFile_, *s.space));
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            s.prims.reset();
            setup_ = false;
            return;
        }
        s.primsSpace = s.space;
        s.primsHeadings = headings_;
        s.primsFile = primitivesFile_;
        s.ids.clear();
        s.firstId.clear();
        for (unsigned h = 0; h < s.prims->headings(); ++h)
        {
            s.firstId.push_back(static_cast<std::uint32_t>(s.ids.size()));
            for (std::size_t k = 0; k < s.prims->from(h).size(); ++k)
                s.ids.emplace_back(static_cast<std::uint16_t>(h), static_cast<std::uint16_t>(k));
        }
        if (s.ids.size() >= dl::FROM_START)
        {
            OMPL_ERROR("%s: %zu motion primitives; at most %u are supported", getName().c_str(), s.ids.size(),
                       static_cast<unsigned>(dl::FROM_START - 1));
            s.prims.reset();
            setup_ = false;
            return;
        }
        s.sure = dl::sureCellsOf(*s.prims);
        s.table.reset();
    }
    if (!s.table || s.tableRoads != s.roads)
    {
        s.table = std::make_shared<objectives::PrimitiveCostTable>(s.roads, *s.prims, s.space->vehicle().reverseFactor);
        s.tableRoads = s.roads;
        s.field = std::make_unique<dl::LowerBoundField>(
            static_cast<unsigned>(s.roads->width()), static_cast<unsigned>(s.roads->height()),
            [t = s.table](std::uint32_t c) { return t->weight(c); },
            dl::relaxedMoves(*s.prims, *s.table, s.space->vehicle().reverseFactor));
        // Cells too near a blocked cell (or the edge) to hold the reference point of a valid pose.
        s.field->blockTightCells(s.roads->cell(), dl::referenceRadius(s.space->vehicle()));
    }
    s.width = static_cast<unsigned>(s.space->width());
    s.height = static_cast<unsigned>(s.space->height());
    s.headings = s.prims->headings();
    s.wMin = s.table->minWeight();
}

void terraplan::ompl_ext::LatticeSE2::clear()
{
    ob::Planner::clear();
    expansions_ = 0;
    shots_ = 0;
    bestCost_ = std::numeric_limits<double>::infinity();
    freeTreeStates();
    search_->searched = false;
    search_->lastSequence.clear();
    search_->lastPath.reset();
    search_->lastProblem = nullptr;
    // The state arrays, primitives and table stay allocated (reset at every solve).
}

namespace
{
    /** The search proper: A* over the lattice from the queued start entries. */
    dl::Outcome runSearch(dl::Search &s, double weight, unsigned checkInterval, double shotRadius, bool exactValidity,
                          const ob::PlannerTerminationCondition &ptc, std::atomic<std::uint64_t> &expansions,
                          std::atomic<std::uint64_t> &shots, std::uint64_t &oracle)
    {
        const auto &frame = s.space->frame();
        const std::uint32_t goalNode = s.goalNode();
        const auto &opt = *s.objective;
        ob::State *shotEnd = s.si->allocState();
        struct Free
        {
            const ob::SpaceInformationPtr &si;
            ob::State *st;
            ~Free() { si->freeState(st); }
        } freeShotEnd{s.si, shotEnd};
        std::uint64_t n = 0;
        std::uint64_t shotCount = 0;
        const auto W = static_cast<long>(s.width);
        while (!s.open.empty())
        {
            const dl::Entry e = s.open.pop();
            if (e.kind == dl::BY_GOAL_BOUND)
            {
                // A curve to a goal, keyed by w_min x its length: costed now, queued again.
                s.setState(e.from, shotEnd);
                ++shotCount;
                const double cost = opt.motionCost(shotEnd, s.goals[e.goal].state).value();
                if (!std::isfinite(cost))
                    continue;
                dl::Entry q = e;
                q.cost = e.cost + cost;
                q.f = q.cost;
                q.kind = dl::BY_GOAL_SHOT;
                s.pushUnchecked(q);
                continue;
            }
            if (e.cell == goalNode)
            {
                // A curve to a goal: checked now that it is the cheapest thing open.
                const ob::State *from = shotEnd;
                if (e.kind == dl::BY_DIRECT)
                    from = s.starts[e.from].state;
                else
                    s.setState(e.from, shotEnd);
                if (!s.si->checkMotion(from, s.goals[e.goal].state))
                    continue;
                s.found = e;
                expansions = n;
                shots = shotCount;
                return dl::Outcome::FOUND;
            }
            if (s.states.flags[e.cell] & dl::STATE_CLOSED)
                continue;
            if (e.kind == dl::BY_START_BOUND)
            {
                // A curve from an off-lattice start, keyed by w_min x its length: costed now.
                s.setState(e.cell, shotEnd);
                ++shotCount;
                const double cost = opt.motionCost(s.starts[e.from].state, shotEnd).value();
                if (!std::isfinite(cost))
                    continue;
                dl::Entry q = e;
                q.cost = cost;
                q.f = cost + weight * s.heuristic(e.cell);
                q.kind = dl::BY_START_SHOT;
                s.pushUnchecked(q);
                continue;
            }
            if (e.kind == dl::BY_START_SHOT)
            {
                s.setState(e.cell, shotEnd);
                if (!s.si->checkMotion(s.starts[e.from].state, shotEnd))
                    continue;
            }
            s.states.flags[e.cell] |= dl::STATE_CLOSED;
            if (e.kind == dl::BY_PRIMITIVE)
                s.states.parent[e.cell] = static_cast<std::uint16_t>(e.from);
            else
            {
                s.states.parent[e.cell] = dl::FROM_START;
                s.startOf[e.cell] = e.from;
            }
            // A goal on the lattice, reached by primitives (or the start itself).
            for (std::size_t gi = 0; gi < s.goals.size(); ++gi)
                if (s.goals[gi].onLattice && s.goals[gi].lattice == e.cell)
                {
                    s.found = e;
                    s.found.goal = static_cast<std::uint16_t>(gi);
                    expansions = n;
                    shots = shotCount;
                    return dl::Outcome::FOUND;
                }
            ++n;
            if (n % checkInterval == 0)
            {
                expansions = n;
                if (ptc())
                {
                    shots = shotCount;
                    return dl::Outcome::TERMINATED;
                }
            }
            const std::uint32_t c = s.cellOf(e.cell);
            const unsigned h = s.headingOf(e.cell);
            const long cx = c % s.width, cy = c / s.width;
            const auto &from = s.prims->from(h);
            for (unsigned k = 0; k < from.size(); ++k)
            {
                const auto &p = from[k];
                const long nx = cx + p.end.dx, ny = cy + p.end.dy;
                if (nx < 0 || ny < 0 || nx >= W || ny >= static_cast<long>(s.height))
                    continue;
                const double cost = s.table->cost(c, h, k);
                if (!std::isfinite(cost))
                    continue;
                const auto next = static_cast<std::uint32_t>((ny * W + nx) * s.headings + p.toHeading);
                if (s.states.flags[next] & dl::STATE_CLOSED)
                    continue;
                const double g = e.cost + cost;
                if (!s.open.improves(next, g))
                    continue;
                // Valid by table when the swept superset is free; invalid when a cell the
                // footprint surely overlaps is blocked; in between (grazing) the oracle decides.
                if (!s.table->sweptFree(c, h, k))
                {
                    if (!exactValidity || s.anyBlocked(cx, cy, s.sure->of(h, k)))
                        continue;
                    s.setState(e.cell, s.from);
                    s.setState(next, s.to);
                    ++oracle;
                    if (!s.si->checkMotion(s.from, s.to))
                        continue;
                }
                dl::Entry q;
                q.cell = next;
                q.cost = g;
                q.f = g + weight * s.heuristic(next);
                if (!std::isfinite(q.f))
                    continue;  // the field proves that no lattice path reaches a shot's cell
                q.from = s.firstId[h] + k;
                q.kind = dl::BY_PRIMITIVE;
                s.open.push(q);
            }
            // Analytic expansion: the curve to every goal near enough.
            for (std::size_t gi = 0; gi < s.goals.size(); ++gi)
            {
                const dl::Endpoint &goal = s.goals[gi];
                if (dl::metresTo(frame, s.width, c, goal.x, goal.y) > shotRadius)
                    continue;
                s.setState(e.cell, shotEnd);
                dl::Entry q;
                q.cell = goalNode;
                q.cost = e.cost;  // costed when it comes out (BY_GOAL_BOUND)
                q.f = e.cost + s.wMin * s.space->curveLengthBetween(shotEnd, goal.state);
                q.from = e.cell;
                q.goal = static_cast<std::uint16_t>(gi);
                q.kind = dl::BY_GOAL_BOUND;
                s.pushUnchecked(q);
            }
        }
        expansions = n;
        shots = shotCount;
        return dl::Outcome::EXHAUSTED;
    }
}  // namespace

ob::PlannerStatus terraplan::ompl_ext::LatticeSE2::solve(const ob::PlannerTerminationCondition &ptc)
{
    reason_.clear();
    freeTreeStates();
    dl::Search &s = *search_;
    s.searched = false;
    const std::string &name = getName();
    // Not a vehicle space: refused before checkValidity(), which would set up (and log) again.
    if (!state_spaces::vehicleSpaceOf(si_->getStateSpace().get()))
    {
        reason_ = refusal();
        OMPL_ERROR("%s", reason_.c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    reason_ = refusal();
    if (!reason_.empty())
    {
        OMPL_ERROR("%s", reason_.c_str());
        return ob::PlannerStatus::ABORT;
    }
    checkValidity();
    if (!setup_ || !s.prims)
    {
        reason_ = name + ": the motion primitives could not be made (see the error above)";
        return ob::PlannerStatus::ABORT;
    }
    // setup() saw another objective (or map): set up again.
    if (s.objective != pdef_->getOptimizationObjective().get())
    {
        setup();
        if (!setup_)
        {
            reason_ = name + ": setup failed";
            return ob::PlannerStatus::ABORT;
        }
    }

    // The same problem and settings as the last solve(), whose solution the problem still holds:
    // the search would give the same answer again (it is deterministic), so it is not repeated.
    std::vector<double> key = {static_cast<double>(pdef_->getStartStateCount()),
                               static_cast<double>(reinterpret_cast<std::uintptr_t>(pdef_->getGoal().get())),
                               static_cast<double>(headings_),
                               heuristicWeight_,
                               shotRadius_,
                               exactValidity_ ? 1.0 : 0.0,
                               curveHeuristic_ ? 1.0 : 0.0};
    for (unsigned i = 0; i < pdef_->getStartStateCount(); ++i)  // the same start states
        key.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(pdef_->getStartState(i))));
    if (s.lastPath && s.lastProblem == pdef_.get() && s.lastKey == key && detail::holdsSolution(*pdef_, s.lastPath))
    {
        s.searched = true;  // the arrays still hold that search (its tree for the planner data)
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    // Goals: GoalState or GoalStates.
    s.goals.clear();
    const ob::Goal *goal = pdef_->getGoal().get();
    std::vector<const ob::State *> goalStates;
    if (const auto *gs = dynamic_cast<const ob::GoalStates *>(goal))
        for (std::size_t i = 0; i < gs->getStateCount(); ++i)
            goalStates.push_back(gs->getState(i));
    else if (const auto *g1 = dynamic_cast<const ob::GoalState *>(goal))
        goalStates.push_back(g1->getState());
    else
    {
        OMPL_ERROR("%s: the goal must be a state (GoalState or GoalStates)", name.c_str());
        return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    }
    // A start or goal state as the search sees it: its pose, and its lattice state if it is one.
    const auto endpointOf = [&s](const ob::State *st)
    {
        dl::Endpoint ep;
        ep.state = st;
        ep.onLattice = s.latticeStateOf(st, ep.lattice);
        ep.x = st->as<ob::SE2StateSpace::StateType>()->getX();
        ep.y = st->as<ob::SE2StateSpace::StateType>()->getY();
        return ep;
    };
    for (const ob::State *g : goalStates)
        if (si_->satisfiesBounds(g) && si_->isValid(g))
            s.goals.push_back(endpointOf(g));
    if (s.goals.empty())
    {
        OMPL_ERROR("%s: no valid goal state (the footprint collides or lies off the map)", name.c_str());
        return ob::PlannerStatus::INVALID_GOAL;
    }
    s.starts.clear();
    for (unsigned i = 0; i < pdef_->getStartStateCount(); ++i)
    {
        const ob::State *st = pdef_->getStartState(i);
        if (si_->satisfiesBounds(st) && si_->isValid(st))
            s.starts.push_back(endpointOf(st));
    }
    if (s.starts.empty())
    {
        OMPL_ERROR("%s: no valid start state", name.c_str());
        return ob::PlannerStatus::INVALID_START;
    }

    s.curveHeuristic = curveHeuristic_;
    // The state arrays (lazily allocated), the field seeded with every cell a shot may start from.
    const std::size_t n = static_cast<std::size_t>(s.width) * s.height * s.headings;
    s.states.reset(n);
    s.open.setCells(s.states.bound.data());
    s.open.clear();
    s.startOf.clear();
    const double radius = shotRadiusUsed();
    const auto &frame = s.space->frame();
    {
        // Each seed at a lower bound of the rest from there: the least radial bound
        // (radialLowerBounds) of a curve from its centre to a goal it may shoot at or reach.
        std::unordered_map<std::uint32_t, double> value;
        for (const auto &g : s.goals)
        {
            std::vector<std::uint32_t> cells;
            for (std::uint32_t c = 0; c < s.width * s.height; ++c)
                if (dl::metresTo(frame, s.width, c, g.x, g.y) <= radius || (g.onLattice && s.cellOf(g.lattice) == c))
                    cells.push_back(c);
            const std::vector<double> bounds = dl::radialLowerBounds(*s.field, s.width, frame.cell, g.x, g.y, cells);
            for (std::size_t i = 0; i < cells.size(); ++i)
            {
                const auto it = value.find(cells[i]);
                if (it == value.end() || bounds[i] < it->second)
                    value[cells[i]] = bounds[i];
            }
        }
        std::vector<std::pair<std::uint32_t, double>> seeds(value.begin(), value.end());
        std::sort(seeds.begin(), seeds.end());
        s.field->computeFrom(seeds, std::numeric_limits<double>::infinity());
    }

    if (ptc())  // already over (e.g. Ctrl-C before the search)
        return ob::PlannerStatus::TIMEOUT;
    // Start entries: a lattice start itself; an off-lattice one, the curves to the lattice
    // states within the radius (checked when popped).
    std::uint64_t startShots = 0;
    for (std::uint32_t i = 0; i < s.starts.size(); ++i)
    {
        const dl::Endpoint &st = s.starts[i];
        if (st.onLattice)
        {
            dl::Entry q;
            q.cell = st.lattice;
            q.cost = 0.0;
            q.f = heuristicWeight_ * s.heuristic(st.lattice);
            q.from = i;
            q.kind = dl::BY_START;
            if (s.open.improves(q.cell, 0.0))
                s.open.push(q);
            continue;
        }
        // The lattice states within half the shot radius (an off-lattice goal's shots reach as far).
        const double joinRadius = 0.5 * radius;
        const double rx = joinRadius / frame.cell.dx, ry = joinRadius / frame.cell.dy;
        const long x0 = std::max(0L, static_cast<long>(std::floor(st.x - rx))),
                   x1 = std::min(static_cast<long>(s.width) - 1, static_cast<long>(std::ceil(st.x + rx)));
        const long y0 = std::max(0L, static_cast<long>(std::floor(st.y - ry))),
                   y1 = std::min(static_cast<long>(s.height) - 1, static_cast<long>(std::ceil(st.y + ry)));
        ob::State *end = si_->allocState();
        for (long y = y0; y <= y1 && !ptc(); ++y)
            for (long x = x0; x <= x1; ++x)
            {
                const auto c = static_cast<std::uint32_t>(y * s.width + x);
                if (dl::metresTo(frame, s.width, c, st.x, st.y) > joinRadius || !std::isfinite(s.table->weight(c)))
                    continue;
                for (unsigned k = 0; k < s.headings; ++k)
                {
                    const std::uint32_t ls = c * s.headings + k;
                    s.setState(ls, end);
                    // Keyed by w_min x the curve's length, costed when it comes out.
                    const double bound = s.wMin * s.space->curveLengthBetween(st.state, end);
                    dl::Entry q;
                    q.cell = ls;
                    q.cost = 0.0;
                    q.f = bound + heuristicWeight_ * s.heuristic(ls);
                    q.from = i;
                    q.kind = dl::BY_START_BOUND;
                    s.pushUnchecked(q);
                }
            }
        si_->freeState(end);
        // A goal near an off-lattice start: the curve straight to it (checked when popped).
        for (std::size_t gi = 0; gi < s.goals.size(); ++gi)
        {
            if (std::hypot((s.goals[gi].x - st.x) * frame.cell.dx, (s.goals[gi].y - st.y) * frame.cell.dy) > radius)
                continue;
            ++startShots;
            const double cost = s.objective->motionCost(st.state, s.goals[gi].state).value();
            if (!std::isfinite(cost))
                continue;
            dl::Entry q;
            q.cell = s.goalNode();
            q.cost = cost;
            q.f = cost;
            q.from = i;
            q.goal = static_cast<std::uint16_t>(gi);
            q.kind = dl::BY_DIRECT;
            s.pushUnchecked(q);
        }
    }

    std::uint64_t oracle = 0;
    if (ptc())  // over while the start was joined
    {
        shots_ = startShots;
        return ob::PlannerStatus::TIMEOUT;
    }
    const dl::Outcome outcome =
        runSearch(s, heuristicWeight_, checkInterval_, radius, exactValidity_, ptc, expansions_, shots_, oracle);
    oracleChecks_ = oracle;
    shots_ += startShots;
    s.searched = true;
    memoryBytes_ = s.states.bytes() + s.open.bytes() + s.prims->bytes() + s.table->bytes() + s.sure->bytes() +
                   (s.field ? s.field->bytes() : 0) + s.startOf.size() * 16;
    if (outcome == dl::Outcome::TERMINATED)
    {
        OMPL_INFORM("%s: stopped by the termination condition after %llu expansions", name.c_str(),
                    static_cast<unsigned long long>(expansions()));
        return ob::PlannerStatus::TIMEOUT;
    }
    if (outcome == dl::Outcome::EXHAUSTED)
    {
        if (expansions() == 0)
        {
            OMPL_WARN(
                "%s: goal unreachable: no valid curve joins the start to a lattice state within %g m "
                "(a start at a cell centre with one of the lattice's headings needs none)",
                name.c_str(), 0.5 * radius);
            reason_ = "goal unreachable: the start joins no lattice state";
            return ob::PlannerStatus::ABORT;
        }
        OMPL_WARN("%s: goal unreachable: search exhausted after %llu expansions", name.c_str(),
                  static_cast<unsigned long long>(expansions()));
        reason_ = "goal unreachable";
        return ob::PlannerStatus::ABORT;
    }

    // The lattice states of the solution, start to goal.
    std::vector<std::uint32_t> seq;
    const bool direct = s.found.kind == dl::BY_DIRECT;
    std::uint32_t st = s.found.cell == s.goalNode() ? s.found.from : s.found.cell;
    while (!direct)
    {
        seq.push_back(st);
        const std::uint16_t pid = s.states.parent[st];
        if (pid == dl::FROM_START)
            break;
        const auto [ph, pk] = s.ids[pid];
        const auto &p = s.prims->from(ph)[pk];
        const long c = static_cast<long>(s.cellOf(st)) - (static_cast<long>(p.end.dy) * s.width + p.end.dx);
        st = static_cast<std::uint32_t>(c) * s.headings + ph;
    }
    std::reverse(seq.begin(), seq.end());
    const std::uint32_t startIndex = direct ? s.found.from : s.startOf.at(seq.front());
    const std::uint32_t goalIndex = s.found.goal;
    bestCost_ = s.found.cost;
    if (seq == s.lastSequence && startIndex == s.lastStart && goalIndex == s.lastGoal && s.lastPath &&
        s.lastProblem == pdef_.get() && detail::holdsSolution(*pdef_, s.lastPath))
        return ob::PlannerStatus::EXACT_SOLUTION;

    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    const dl::Endpoint &start = s.starts[startIndex];
    const dl::Endpoint &goalEnd = s.goals[goalIndex];
    path->append(start.state);
    ob::State *tmp = si_->allocState();
    for (std::size_t i = 0; i < seq.size(); ++i)
    {
        if (i == 0 && start.onLattice && start.lattice == seq[0])
            continue;  // the start itself
        if (i + 1 == seq.size() && goalEnd.onLattice && goalEnd.lattice == seq[i] && s.found.cell != s.goalNode())
            continue;  // the goal itself, appended below
        s.setState(seq[i], tmp);
        path->append(tmp);
    }
    si_->freeState(tmp);
    path->append(goalEnd.state);
    ob::PlannerSolution sol(path);
    sol.setPlannerName(name);
    sol.setOptimized(pdef_->getOptimizationObjective(), ob::Cost(s.found.cost), true);
    pdef_->addSolutionPath(sol);
    s.lastSequence = std::move(seq);
    s.lastStart = startIndex;
    s.lastGoal = goalIndex;
    s.lastPath = path;
    s.lastProblem = pdef_.get();
    s.lastKey = key;
    return ob::PlannerStatus::EXACT_SOLUTION;
}

void terraplan::ompl_ext::LatticeSE2::getPlannerData(ob::PlannerData &data) const
{
    ob::Planner::getPlannerData(data);
    data.properties["expansions INTEGER"] = std::to_string(expansions());
    data.properties["working memory bytes INTEGER"] = std::to_string(memoryBytes());
    const dl::Search &s = *search_;
    const bool solved = s.lastPath && s.lastProblem == pdef_.get();
    detail::addSolutionPlannerData(data, *si_, pdef_, solved ? s.lastPath.get() : nullptr);
    if (!plannerDataTree_ || !s.searched || !s.prims)
        return;
    // The search tree: every closed state and the edge from its parent primitive (the states
    // stay the planner's until the next solve() or clear(), as GridPlanner's).
    std::unordered_map<std::uint32_t, ob::State *> &at = search_->treeIndex;
    const auto stateOf = [&](std::uint32_t i)
    {
        auto it = at.find(i);
        if (it != at.end())
            return it->second;
        ob::State *st = si_->allocState();
        s.setState(i, st);
        treeStates_.push_back(st);
        at.emplace(i, st);
        return st;
    };
    for (std::uint32_t i = 0; i < s.states.size(); ++i)
    {
        if (!(s.states.flags[i] & dl::STATE_CLOSED))
            continue;
        const ob::PlannerDataVertex v(stateOf(i), 1);
        const std::uint16_t pid = s.states.parent[i];
        if (pid == dl::FROM_START)
        {
            data.addVertex(v);
            continue;
        }
        const auto [ph, pk] = s.ids[pid];
        const auto &p = s.prims->from(ph)[pk];
        const long c = static_cast<long>(s.cellOf(i)) - (static_cast<long>(p.end.dy) * s.width + p.end.dx);
        const auto parent = static_cast<std::uint32_t>(c) * s.headings + ph;
        data.addEdge(ob::PlannerDataVertex(stateOf(parent), 1), v, ob::PlannerDataEdge(),
                     ob::Cost(s.table->cost(static_cast<std::uint32_t>(c), ph, pk)));
    }
}
