#ifndef TERRAPLAN_OMPL_EXT_PLANNER_REGISTRY_H
#define TERRAPLAN_OMPL_EXT_PLANNER_REGISTRY_H

#include <ompl/base/Planner.h>

#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        /** \brief Thrown for an unknown planner or parameter, or a bad parameter value; the
            message lists the valid names. */
        class RegistryError : public std::invalid_argument
        {
        public:
            using std::invalid_argument::invalid_argument;
        };

        /** \brief Planner names -> allocators: terraplan's grid planners and OMPL's geometric
            planners, by the names OMPL gives them (RRTstar, RRTConnect, ...; RRTsharp for OMPL's
            "RRT#"). Allocated planners carry the registry name. User code registers its own
            planners on the one instance (PlannerRegistry::instance().add("Mine", allocator)):
            allocate(), names() and applySettings() then know them like ours. Thread-safe. */
        class PlannerRegistry
        {
        public:
            /** \brief The registry with every planner terraplan knows, and those user code added. */
            static PlannerRegistry &instance();

            /** \brief All planner names, sorted. */
            std::vector<std::string> names() const;
            /** \brief Whether \e name is registered. */
            bool has(const std::string &name) const;
            /** \brief A new planner, wrapped in a GuardedPlanner (an exception out of solve() is
                PlannerStatus::CRASH; plannerAs<T>() reaches the concrete planner); throws
                RegistryError naming the valid planners. */
            ompl::base::PlannerPtr allocate(const std::string &name, const ompl::base::SpaceInformationPtr &si) const;

            /** \brief Add (or replace) a planner. \e name must be non-empty without '.', '=' or
                white space (settings are "Planner.param=value"), \e alloc non-empty; throws
                RegistryError otherwise. */
            void add(const std::string &name, ompl::base::PlannerAllocator alloc);
            /** \brief Remove a planner; false if \e name was not registered. */
            bool remove(const std::string &name);
            /** \brief Whether \e name is one of terraplan's own planners (GridDijkstra, GridAStar,
                GridAnyAngle, NIACO, LatticeSE2, tested under AddressSanitizer and fuzzed), not
                OMPL's or one user code added or replaced. bench runs the others in child
                processes ([benchmark] isolate = ompl). */
            bool isOwn(const std::string &name) const;

        private:
            PlannerRegistry();
            mutable std::mutex mutex_;
            std::map<std::string, ompl::base::PlannerAllocator> allocators_;
            std::set<std::string> own_;
        };

        /** \brief Apply settings "param=value" or "Planner.param=value" to a planner through its
            ParamSet. Throws RegistryError for a setting meant for another planner (the prefix is
            not the planner's name: it would leave this one at its defaults), naming both, for an
            unknown parameter (listing the planner's parameters) and for a rejected value. A key
            that is itself a parameter name (one with a dot) is that parameter. Returns the
            number applied. */
        std::size_t applySettings(ompl::base::Planner &planner, const std::vector<std::string> &settings);
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
