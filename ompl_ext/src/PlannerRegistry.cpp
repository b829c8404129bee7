#include <terraplan/ompl_ext/PlannerRegistry.h>

#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridAnyAngle.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/LatticeSE2.h>
#include <terraplan/ompl_ext/NIACO.h>
#include <terraplan/ompl_ext/src/CheckedParam.h>

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <sstream>

namespace
{
    template <class P>
    ompl::base::PlannerAllocator alloc()
    {
        return [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
    }

    std::string joined(const std::vector<std::string> &names)
    {
        std::string out;
        for (const auto &n : names)
            out += (out.empty() ? "" : ", ") + n;
        return out;
    }
}  // namespace

terraplan::ompl_ext::PlannerRegistry::PlannerRegistry()
{
    namespace og = ompl::geometric;
    add("GridDijkstra", alloc<GridDijkstra>());
    add("GridAStar", alloc<GridAStar>());
    add("GridAnyAngle", alloc<GridAnyAngle>());
    add("NIACO", alloc<NIACO>());
    add("LatticeSE2", alloc<LatticeSE2>());  // vehicles (SE(2)) only
    add("RRT", alloc<og::RRT>());
    add("RRTConnect", alloc<og::RRTConnect>());
    add("RRTstar", alloc<og::RRTstar>());
    add("InformedRRTstar", alloc<og::InformedRRTstar>());
    add("SORRTstar", alloc<og::SORRTstar>());
    add("RRTsharp", alloc<og::RRTsharp>());
    add("RRTXstatic", alloc<og::RRTXstatic>());
    add("LBTRRT", alloc<og::LBTRRT>());
    add("LazyRRT", alloc<og::LazyRRT>());
    add("TRRT", alloc<og::TRRT>());
    add("BiTRRT", alloc<og::BiTRRT>());
    add("BITstar", alloc<og::BITstar>());
    add("ABITstar", alloc<og::ABITstar>());
    add("AITstar", alloc<og::AITstar>());
    add("PRM", alloc<og::PRM>());
    add("PRMstar", alloc<og::PRMstar>());
    add("LazyPRM", alloc<og::LazyPRM>());
    add("LazyPRMstar", alloc<og::LazyPRMstar>());
    add("SPARS", alloc<og::SPARS>());
    add("SPARStwo", alloc<og::SPARStwo>());
    add("FMT", alloc<og::FMT>());
    add("BFMT", alloc<og::BFMT>());
    add("EST", alloc<og::EST>());
    add("BiEST", alloc<og::BiEST>());
    add("ProjEST", alloc<og::ProjEST>());  // projection planners: RasterProjection makes them work
    add("PDST", alloc<og::PDST>());
    add("SBL", alloc<og::SBL>());
    add("KPIECE1", alloc<og::KPIECE1>());
    add("BKPIECE1", alloc<og::BKPIECE1>());
    add("LBKPIECE1", alloc<og::LBKPIECE1>());
    add("STRIDE", alloc<og::STRIDE>());
    add("SST", alloc<og::SST>());
    own_ = {"GridDijkstra", "GridAStar", "GridAnyAngle", "NIACO", "LatticeSE2"};
}

terraplan::ompl_ext::PlannerRegistry &terraplan::ompl_ext::PlannerRegistry::instance()
{
    static PlannerRegistry registry;
    return registry;
}

void terraplan::ompl_ext::PlannerRegistry::add(const std::string &name, ompl::base::PlannerAllocator alloc)
{
    if (name.empty() || name.find_first_of(".= \t\n") != std::string::npos)
        throw RegistryError("planner name '" + name +
                            "' cannot be registered: it must be non-empty, without '.', '=' or white space");
    if (!alloc)
        throw RegistryError("planner '" + name + "' cannot be registered without an allocator");
    const std::lock_guard<std::mutex> lock(mutex_);
    allocators_[name] = std::move(alloc);
    own_.erase(name);  // user code's now
}

bool terraplan::ompl_ext::PlannerRegistry::remove(const std::string &name)
{
    const std::lock_guard<std::mutex> lock(mutex_);
    own_.erase(name);
    return allocators_.erase(name) != 0;
}

bool terraplan::ompl_ext::PlannerRegistry::isOwn(const std::string &name) const
{
    const std::lock_guard<std::mutex> lock(mutex_);
    return own_.count(name) != 0;
}

bool terraplan::ompl_ext::PlannerRegistry::has(const std::string &name) const
{
    const std::lock_guard<std::mutex> lock(mutex_);
    return allocators_.count(name) != 0;
}

std::vector<std::string> terraplan::ompl_ext::PlannerRegistry::names() const
{
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const auto &kv : allocators_)
        out.push_back(kv.first);
    return out;
}

ompl::base::PlannerPtr terraplan::ompl_ext::PlannerRegistry::allocate(const std::string &name,
                                                                      const ompl::base::SpaceInformationPtr &si) const
{
    ompl::base::PlannerAllocator alloc;
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        const auto it = allocators_.find(name);
        if (it != allocators_.end())
            alloc = it->second;
    }
    if (!alloc)
        throw RegistryError("unknown planner '" + name + "'; valid planners: " + joined(names()));
    auto inner = alloc(si);
    if (!inner)
        throw RegistryError("the allocator of planner '" + name + "' returned no planner");
    inner->setName(name);  // OMPL calls RRTsharp "RRT#": logs and settings use the registry name
    // Every planner, ours too (a huge map's bad_alloc), runs guarded: an exception out of solve()
    // is a CRASH status, never std::terminate in a Benchmark's run thread.
    return std::make_shared<GuardedPlanner>(std::move(inner));
}

std::size_t terraplan::ompl_ext::applySettings(ompl::base::Planner &planner, const std::vector<std::string> &settings)
{
    std::size_t applied = 0;
    auto &params = planner.params();
    for (const auto &s : settings)
    {
        const auto eq = s.find('=');
        if (eq == std::string::npos || eq == 0)
            throw RegistryError("setting '" + s + "' is not param=value or Planner.param=value");
        std::string key = s.substr(0, eq);
        const std::string value = s.substr(eq + 1);
        const auto dot = key.find('.');
        if (dot != std::string::npos && !params.hasParam(key))
        {
            // A setting for another planner would silently leave this one at its defaults.
            const std::string target = key.substr(0, dot);
            if (target != planner.getName())
                throw RegistryError("setting '" + s + "' is for planner " + target +
                                    (PlannerRegistry::instance().has(target) ? "" : " (no such planner)") +
                                    ", but the planner in use is " + planner.getName());
            key = key.substr(dot + 1);
        }
        if (!params.hasParam(key))
        {
            std::vector<std::string> names;
            params.getParamNames(names);
            throw RegistryError("planner " + planner.getName() + " has no parameter '" + key +
                                "'; its parameters: " + joined(names));
        }
        bool accepted = false;
        // Our parameters refuse out-of-range values; the reason goes into the error, not the log.
        auto &rejection = detail::paramRejection();
        rejection = detail::ParamRejection{std::string(), true};
        try
        {
            accepted = params.setParam(key, value);
        }
        catch (const std::exception &e)
        {
            // OMPL 1.5.2's ParamSet throws (e.g. "Failed converting string to real number") for
            // a value it cannot parse instead of returning false.
            rejection = detail::ParamRejection{};
            throw RegistryError("setting '" + s + "': " + e.what());
        }
        const std::string reason = rejection.reason;
        rejection = detail::ParamRejection{};
        if (!accepted)
            throw RegistryError("planner " + planner.getName() + " rejected " + key + " = '" + value + "'" +
                                (reason.empty() ? "" : ": " + reason));
        ++applied;
    }
    return applied;
}
