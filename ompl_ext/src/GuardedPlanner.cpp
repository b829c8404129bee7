#include <terraplan/ompl_ext/GuardedPlanner.h>

#include <ompl/util/Exception.h>

#include <cxxabi.h>
#include <new>

terraplan::ompl_ext::GuardedPlanner::GuardedPlanner(ompl::base::PlannerPtr inner)
    : ompl::base::Planner(inner ? inner->getSpaceInformation() : nullptr, inner ? inner->getName() : ""),
      inner_(std::move(inner))
{
    if (!inner_)
        throw ompl::Exception("GuardedPlanner", "no planner to guard");
    mirrorInner();
}

void terraplan::ompl_ext::GuardedPlanner::mirrorInner()
{
    inner_->setName(getName());
    specs_ = inner_->getSpecs();
    // The parameters are the inner planner's own (their setters are bound to it), so setting one
    // here sets the inner planner, and Benchmark logs the inner planner's values.
    params_.clear();
    params_.include(inner_->params());
    plannerProgressProperties_ = inner_->getPlannerProgressProperties();
}

ompl::base::PlannerStatus terraplan::ompl_ext::GuardedPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
{
    crash_.clear();
    inner_->setName(getName());
    try
    {
        if (stop_)
            return inner_->solve(
                ompl::base::plannerOrTerminationCondition(ptc, ompl::base::PlannerTerminationCondition(stop_)));
        return inner_->solve(ptc);
    }
    catch (const std::bad_alloc &)
    {
        crash_ = "out of memory";
    }
    catch (const std::exception &e)
    {
        // ompl::Exception's message is "<planner name>: <message>": keep the message.
        crash_ = e.what();
        const std::string prefix = getName() + ": ";
        if (crash_.compare(0, prefix.size(), prefix) == 0 && crash_.size() > prefix.size())
            crash_ = crash_.substr(prefix.size());
    }
    catch (const abi::__forced_unwind &)
    {
        throw;  // thread cancellation must unwind
    }
    catch (...)
    {
        crash_ = "unknown exception";
    }
    OMPL_ERROR("%s: crashed: %s", getName().c_str(), crash_.c_str());
    return ompl::base::PlannerStatus::CRASH;
}

void terraplan::ompl_ext::GuardedPlanner::setProblemDefinition(const ompl::base::ProblemDefinitionPtr &pdef)
{
    ompl::base::Planner::setProblemDefinition(pdef);
    inner_->setProblemDefinition(pdef);
}

void terraplan::ompl_ext::GuardedPlanner::setup()
{
    inner_->setName(getName());
    if (!inner_->isSetup())
    {
        try
        {
            inner_->setup();
        }
        catch (const std::exception &e)
        {
            // Reported once, as the CRASH of the next solve() (whose checkValidity() sets up again):
            // a SimpleSetup or Benchmark calling setup() first is not ended by it.
            OMPL_DEBUG("%s: setup failed: %s", getName().c_str(), e.what());
        }
    }
    if (!isSetup())
        ompl::base::Planner::setup();
    setup_ = inner_->isSetup();
    mirrorInner();  // some planners declare parameters or progress properties in setup()
}

void terraplan::ompl_ext::GuardedPlanner::clear()
{
    ompl::base::Planner::clear();
    inner_->clear();
    crash_.clear();
}

void terraplan::ompl_ext::GuardedPlanner::clearQuery()
{
    // Not Planner::clearQuery(): it calls clear(), which would clear the inner planner's roadmap.
    pis_.clear();
    pis_.update();
    crash_.clear();
    inner_->clearQuery();
}

void terraplan::ompl_ext::GuardedPlanner::getPlannerData(ompl::base::PlannerData &data) const
{
    inner_->getPlannerData(data);
}

void terraplan::ompl_ext::GuardedPlanner::printProperties(std::ostream &out) const
{
    inner_->setName(getName());  // a name given since the last setup(): "Planner NAME specs:"
    inner_->printProperties(out);
}

void terraplan::ompl_ext::GuardedPlanner::printSettings(std::ostream &out) const
{
    inner_->setName(getName());
    inner_->printSettings(out);
}

std::string terraplan::ompl_ext::GuardedPlanner::statusReason() const
{
    if (!crash_.empty())
        return crash_;
    const auto *explained = dynamic_cast<const StatusReason *>(inner_.get());
    return explained ? explained->statusReason() : std::string();
}

const ompl::base::Planner &terraplan::ompl_ext::unguarded(const ompl::base::Planner &planner)
{
    const ompl::base::Planner *p = &planner;
    while (const auto *guard = dynamic_cast<const GuardedPlanner *>(p))
        p = guard->inner().get();
    return *p;
}
