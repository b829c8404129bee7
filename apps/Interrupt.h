#ifndef TERRAPLAN_APPS_INTERRUPT_H
#define TERRAPLAN_APPS_INTERRUPT_H

#include <ompl/base/PlannerTerminationCondition.h>

#include <exception>
#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief SIGINT and SIGTERM become a flag the commands poll: the first one asks the work
            to stop cleanly (after printing \e message to stderr), a second one ends the process
            at once (the default action). */
        void catchInterrupts(const std::string &message);

        /** \brief Signals are still caught, but print nothing (a child process: its parent has
            said it). */
        void quietInterrupts();

        /** \brief The signal that asked to stop (SIGINT, SIGTERM), or 0. */
        int interruptSignal();

        /** \brief A termination condition that fires once a signal asked to stop. */
        ompl::base::PlannerTerminationCondition interruptCondition();

        /** \brief "SIGINT", "SIGTERM", ... */
        std::string signalName(int signal);

        /** \brief Thrown to leave the work when a signal asked to stop; not a std::runtime_error,
            so that OMPL's Benchmark (which catches those in its events) lets it through. */
        class Interrupted : public std::exception
        {
        public:
            const char *what() const noexcept override { return "interrupted"; }
        };

        /** \brief Throws Interrupted if a signal asked to stop. */
        void throwIfInterrupted();
    }  // namespace apps
}  // namespace terraplan

#endif
