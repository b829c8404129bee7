#include <terraplan/ompl_ext/GridAnyAngle.h>

#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/src/CheckedParam.h>
#include <terraplan/ompl_ext/src/LatticeProblem.h>
#include <terraplan/ompl_ext/src/SolutionPlannerData.h>
#include <terraplan/ompl_ext/src/anyangle/PathRefinement.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <limits>
#include <variant>

namespace
{
    namespace ob = ompl::base;
    namespace aa = terraplan::ompl_ext::detail::anyangle;

    /** The segment oracle of a 2D RealVectorStateSpace problem: the objective's motionCost and
        the space's motion validator on two scratch states. */
    class OmplSegments : public aa::SegmentOracle
    {
    public:
        OmplSegments(const ob::SpaceInformationPtr &si, const ob::OptimizationObjective &opt)
            : si_(si), opt_(opt), a_(si), b_(si)
        {
        }
        double cost(const aa::Point &a, const aa::Point &b) override
        {
            place(a_.get(), a);
            place(b_.get(), b);
            return opt_.motionCost(a_.get(), b_.get()).value();
        }
        bool valid(const aa::Point &a, const aa::Point &b) override
        {
            place(a_.get(), a);
            place(b_.get(), b);
            return si_->checkMotion(a_.get(), b_.get());
        }
        bool validPoint(const aa::Point &p) override
        {
            place(a_.get(), p);
            return si_->satisfiesBounds(a_.get()) && si_->isValid(a_.get());
        }

    private:
        static void place(ob::State *s, const aa::Point &p)
        {
            double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            v[0] = p.x;
            v[1] = p.y;
        }
        ob::SpaceInformationPtr si_;
        const ob::OptimizationObjective &opt_;
        ob::ScopedState<> a_, b_;
    };

    aa::Point pointOf(const ob::State *s)
    {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return {v[0], v[1]};
    }

    /** Whether \e opt scores with the paper's step model (its lattice view's kernel says so). */
    bool paperStepModel(const ob::OptimizationObjective &opt)
    {
        namespace to = terraplan::objectives;
        const auto *lo = dynamic_cast<const to::LatticeObjective *>(&opt);
        const to::LatticeViewPtr view = lo ? lo->latticeView() : nullptr;
        return view && (std::holds_alternative<to::PaperStepKernel>(view->kernel()) ||
                        std::holds_alternative<to::PaperStepKernelT<to::ClassWeights>>(view->kernel()));
    }

    /** Whether two paths have the same states. */
    bool samePath(const ob::SpaceInformation &si, const ompl::geometric::PathGeometric &a,
                  const ompl::geometric::PathGeometric &b)
    {
        if (a.getStateCount() != b.getStateCount())
            return false;
        for (std::size_t k = 0; k < a.getStateCount(); ++k)
            if (!si.equalStates(a.getState(k), b.getState(k)))
                return false;
        return true;
    }
}  // namespace

terraplan::ompl_ext::GridAnyAngle::GridAnyAngle(const ompl::base::SpaceInformationPtr &si)
    : ompl::base::Planner(si, "GridAnyAngle"),
      lattice_(std::make_shared<GridDijkstra>(si)),
      latticeCost_(std::numeric_limits<double>::quiet_NaN())
{
    lattice_->setName(getName());  // its log lines name the planner the user chose
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = true;
    specs_.directed = true;
    specs_.multithreaded = false;
    specs_.recognizedGoal = ompl::base::GOAL_ANY;
    detail::declareCheckedParam<unsigned>(params_, "check_interval", this, &GridAnyAngle::setCheckInterval,
                                          &GridAnyAngle::getCheckInterval, "1:1:1000000");
    detail::declareCheckedParam<unsigned>(params_, "span", this, &GridAnyAngle::setSpan, &GridAnyAngle::getSpan,
                                          "2:1:4096");
    detail::declareCheckedParam<double>(params_, "segment_length", this, &GridAnyAngle::setSegmentLength,
                                        &GridAnyAngle::getSegmentLength, "0.5:0.5:1000");
    detail::declareCheckedParam<double>(params_, "first_step", this, &GridAnyAngle::setFirstStep,
                                        &GridAnyAngle::getFirstStep, "0.125:0.125:64");
    detail::declareCheckedParam<unsigned>(params_, "step_levels", this, &GridAnyAngle::setStepLevels,
                                          &GridAnyAngle::getStepLevels, "0:1:30");
    detail::declareCheckedParam<unsigned>(params_, "passes", this, &GridAnyAngle::setPasses, &GridAnyAngle::getPasses,
                                          "1:1:100");
    detail::declareCheckedParam<unsigned>(params_, "rounds", this, &GridAnyAngle::setRounds, &GridAnyAngle::getRounds,
                                          "0:1:100");
    addPlannerProgressProperty("expansions INTEGER", [this] { return std::to_string(expansions()); });
    addPlannerProgressProperty("segment evaluations INTEGER", [this] { return std::to_string(segmentEvaluations()); });
    addPlannerProgressProperty("working memory bytes INTEGER", [this] { return std::to_string(memoryBytes()); });
}

terraplan::ompl_ext::GridAnyAngle::~GridAnyAngle() = default;

void terraplan::ompl_ext::GridAnyAngle::setCheckInterval(unsigned n)
{
    if (n == 0)
        throw ompl::Exception(getName() + ": check_interval must be at least 1");
    lattice_->setCheckInterval(n);
}

unsigned terraplan::ompl_ext::GridAnyAngle::getCheckInterval() const
{
    return lattice_->getCheckInterval();
}

void terraplan::ompl_ext::GridAnyAngle::setSpan(unsigned n)
{
    if (n < 2 || n > 4096)
        throw ompl::Exception(getName() + ": span must be in [2, 4096]");
    span_ = n;
}

void terraplan::ompl_ext::GridAnyAngle::setSegmentLength(double cells)
{
    if (!(cells > 0.0) || !(cells <= 1000.0))
        throw ompl::Exception(getName() + ": segment_length must be in (0, 1000] cells");
    segmentLength_ = cells;
}

void terraplan::ompl_ext::GridAnyAngle::setFirstStep(double cells)
{
    if (!(cells > 0.0) || !(cells <= 64.0))
        throw ompl::Exception(getName() + ": first_step must be in (0, 64] cells");
    firstStep_ = cells;
}

void terraplan::ompl_ext::GridAnyAngle::setStepLevels(unsigned n)
{
    if (n > 30)
        throw ompl::Exception(getName() + ": step_levels must be at most 30");
    stepLevels_ = n;
}

void terraplan::ompl_ext::GridAnyAngle::setPasses(unsigned n)
{
    if (n == 0 || n > 100)
        throw ompl::Exception(getName() + ": passes must be in [1, 100]");
    passes_ = n;
}

void terraplan::ompl_ext::GridAnyAngle::setRounds(unsigned n)
{
    if (n > 100)
        throw ompl::Exception(getName() + ": rounds must be at most 100");
    rounds_ = n;
}

void terraplan::ompl_ext::GridAnyAngle::syncLatticeProblem()
{
    const ob::OptimizationObjectivePtr opt = pdef_->getOptimizationObjective();
    const bool fresh = !latticePdef_ || mirrored_ != pdef_.get() || latticePdef_->getOptimizationObjective() != opt ||
                       pdef_->getStartStateCount() < mirroredStarts_;
    if (fresh)
    {
        latticePdef_ = std::make_shared<ob::ProblemDefinition>(si_);
        latticePdef_->setOptimizationObjective(opt);
        mirrored_ = pdef_.get();
        mirroredStarts_ = 0;
    }
    for (; mirroredStarts_ < pdef_->getStartStateCount(); ++mirroredStarts_)
        latticePdef_->addStartState(pdef_->getStartState(mirroredStarts_));
    latticePdef_->setGoal(pdef_->getGoal());
    latticePdef_->clearSolutionPaths();
    if (fresh)
    {
        lattice_->clear();
        lattice_->setProblemDefinition(latticePdef_);
        lattice_->setup();
    }
}

void terraplan::ompl_ext::GridAnyAngle::setup()
{
    ompl::base::Planner::setup();
    const std::string refusal = detail::latticeRefusal(si_, getName());
    if (!refusal.empty())
    {
        OMPL_ERROR("%s", refusal.c_str());
        setup_ = false;
        return;
    }
    latticePdef_.reset();  // set up again for the problem of the next solve()
}

void terraplan::ompl_ext::GridAnyAngle::clear()
{
    ompl::base::Planner::clear();
    lattice_->clear();
    expansions_ = 0;
    evaluations_ = 0;
    latticeCost_ = std::numeric_limits<double>::quiet_NaN();
    lastPath_.reset();
    lastProblem_ = nullptr;
}

ompl::base::PlannerStatus terraplan::ompl_ext::GridAnyAngle::solve(const ompl::base::PlannerTerminationCondition &ptc)
{
    reason_ = detail::latticeRefusal(si_, getName());
    if (!reason_.empty())
    {
        OMPL_ERROR("%s", reason_.c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    checkValidity();
    const std::string &name = getName();
    if (!pdef_->hasOptimizationObjective())
    {
        OMPL_INFORM("%s: no optimization objective given; optimizing path length", name.c_str());
        pdef_->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si_));
    }
    const ob::OptimizationObjectivePtr opt = pdef_->getOptimizationObjective();
    evaluations_ = 0;

    // 1. The 8-connected lattice optimum: GridDijkstra's search on the private copy of the problem.
    syncLatticeProblem();
    const ob::PlannerStatus status = lattice_->solve(ptc);
    expansions_ = lattice_->expansions();
    memoryBytes_ = lattice_->memoryBytes();
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
    {
        reason_ = lattice_->statusReason();
        return status;
    }
    const auto latticePath = std::make_shared<ompl::geometric::PathGeometric>(
        *latticePdef_->getSolutionPath()->as<ompl::geometric::PathGeometric>());
    const ob::Cost latticeCost = latticePath->cost(opt);
    latticeCost_ = latticeCost.value();

    // 2. Any-angle refinement around it, with exact segment costs and checks.
    ompl::geometric::PathGeometricPtr path = latticePath;
    ob::Cost cost = latticeCost;
    if (rounds_ > 0 && !paperStepModel(*opt))
    {
        std::vector<detail::anyangle::Point> poly;
        for (const ob::State *s : latticePath->getStates())
            poly.push_back(pointOf(s));
        detail::anyangle::RefineParams rp;
        rp.span = span_;
        rp.segmentLength = segmentLength_;
        rp.firstStep = firstStep_;
        rp.stepLevels = stepLevels_;
        rp.passes = passes_;
        rp.rounds = rounds_;
        OmplSegments oracle(si_, *opt);
        const auto refined = detail::anyangle::refine(poly, oracle, rp, [&ptc] { return ptc(); });
        evaluations_ = refined.evaluations;
        // The polyline's vertices held at once: two polylines (in and out of a pull), two costs
        // per vertex (segment, prefix) and a flag.
        memoryBytes_ = lattice_->memoryBytes() +
                       refined.peakVertices * (2 * sizeof(detail::anyangle::Point) + 2 * sizeof(double) + 1);
        auto candidate = std::make_shared<ompl::geometric::PathGeometric>(si_);
        ob::ScopedState<> s(si_);
        for (std::size_t k = 0; k < refined.points.size(); ++k)
        {
            // The ends exactly as the lattice path has them (start and goal states).
            if (k == 0)
                candidate->append(latticePath->getState(0));
            else if (k + 1 == refined.points.size())
                candidate->append(latticePath->getState(latticePath->getStateCount() - 1));
            else
            {
                double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
                v[0] = refined.points[k].x;
                v[1] = refined.points[k].y;
                candidate->append(s.get());
            }
        }
        // 3. The cheaper of the two, and only a valid path: never dearer than the lattice optimum.
        const ob::Cost candidateCost = candidate->cost(opt);
        if (opt->isCostBetterThan(candidateCost, latticeCost))
        {
            if (candidate->check())
            {
                path = candidate;
                cost = candidateCost;
            }
            else  // every change was checked: this would be a bug, and the lattice path is kept
                OMPL_WARN("%s: the refined path fails its check; keeping the lattice optimum", name.c_str());
        }
        else
            OMPL_DEBUG("%s: refinement found nothing cheaper than the lattice optimum (%g >= %g)", name.c_str(),
                       candidateCost.value(), latticeCost.value());
    }

    // The same answer as the last solve(), still held by the problem definition: not added twice.
    if (lastPath_ && lastProblem_ == pdef_.get() && detail::holdsSolution(*pdef_, lastPath_) &&
        samePath(*si_, *path, *lastPath_))
        return ob::PlannerStatus::EXACT_SOLUTION;
    ob::PlannerSolution psol(path);
    psol.setPlannerName(name);
    psol.setOptimized(opt, cost, opt->isSatisfied(cost));
    pdef_->addSolutionPath(psol);
    lastPath_ = path;
    lastProblem_ = pdef_.get();
    return ob::PlannerStatus::EXACT_SOLUTION;
}

void terraplan::ompl_ext::GridAnyAngle::getPlannerData(ompl::base::PlannerData &data) const
{
    ompl::base::Planner::getPlannerData(data);
    data.properties["expansions INTEGER"] = std::to_string(expansions());
    data.properties["segment evaluations INTEGER"] = std::to_string(segmentEvaluations());
    data.properties["working memory bytes INTEGER"] = std::to_string(memoryBytes());
    const bool solved = lastPath_ && lastProblem_ == pdef_.get();
    detail::addSolutionPlannerData(data, *si_, pdef_, solved ? lastPath_.get() : nullptr);
}
