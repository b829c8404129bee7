#ifndef TERRAPLAN_OMPL_EXT_GUARDED_PLANNER_H
#define TERRAPLAN_OMPL_EXT_GUARDED_PLANNER_H

#include <terraplan/ompl_ext/StatusReason.h>

#include <ompl/base/Planner.h>

#include <functional>

#include <string>

namespace terraplan
{
    namespace ompl_ext
    {
        OMPL_CLASS_FORWARD(GuardedPlanner);

        /** \brief A planner that runs another one and turns an exception out of its solve() into
            PlannerStatus::CRASH, the message logged with OMPL_ERROR and kept as statusReason()
            (std::bad_alloc: "out of memory"). OMPL 1.5.2's LazyPRM and LazyPRMstar throw "Could
            not find solution path" out of solve(); in an ompl::tools::Benchmark the exception
            leaves the run thread and std::terminate ends the process. PlannerRegistry wraps
            every planner it allocates in one.

            Everything else is the inner planner's: the name (synchronised in setup() and
            solve(), since Planner::setName() is not virtual), specs, parameters (the inner
            ParamSet's parameters, so settings and the benchmark log reach the inner planner),
            progress properties, problem definition, setup(), clear(), getPlannerData(). Code that
            needs the concrete planner (GridPlanner's figures, NIACO's) looks through the guard
            with plannerAs<T>(). */
        class GuardedPlanner : public ompl::base::Planner, public StatusReason
        {
        public:
            /** \brief Guards \e inner (not null). */
            explicit GuardedPlanner(ompl::base::PlannerPtr inner);

            /** \brief The guarded planner. */
            const ompl::base::PlannerPtr &inner() const { return inner_; }

            using ompl::base::Planner::solve;  // keep solve(double seconds) visible
            /** \brief The inner planner's solve(); CRASH if it throws. */
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            /** \brief Sets the problem of both. */
            void setProblemDefinition(const ompl::base::ProblemDefinitionPtr &pdef) override;
            /** \brief Sets up the inner planner; set up when it is. An exception out of the inner
                setup() (NIACO's for an objective without a lattice view) leaves both not set up;
                the solve() that follows sets up again and returns CRASH with its message. */
            void setup() override;
            /** \brief Clears both, and the last crash. */
            void clear() override;
            /** \brief Clears the query of both (the inner planner keeps its roadmap). */
            void clearQuery() override;
            /** \brief The inner planner's data. */
            void getPlannerData(ompl::base::PlannerData &data) const override;
            /** \brief The inner planner's properties. */
            void printProperties(std::ostream &out) const override;
            /** \brief The inner planner's settings. */
            void printSettings(std::ostream &out) const override;
            /** \brief The exception's message after a CRASH, else the inner planner's reason. */
            std::string statusReason() const override;
            /** \brief A condition that ends every solve() too, besides the caller's (e.g. a
                Ctrl-C flag, for planners run by a Benchmark, which makes its own condition);
                null: none. */
            void setStopCondition(std::function<bool()> stop) { stop_ = std::move(stop); }

        private:
            /** \brief Copies the inner planner's name, specs, parameters and progress properties. */
            void mirrorInner();

            ompl::base::PlannerPtr inner_;
            std::string crash_;
            std::function<bool()> stop_;
        };

        /** \brief The planner inside a GuardedPlanner (recursively), else \e planner itself. */
        const ompl::base::Planner &unguarded(const ompl::base::Planner &planner);

        /** \brief The planner, looked at through any GuardedPlanner, as a \e T; null if it is not
            one. */
        template <class T>
        const T *plannerAs(const ompl::base::Planner &planner)
        {
            return dynamic_cast<const T *>(&unguarded(planner));
        }
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
