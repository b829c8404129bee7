#ifndef TERRAPLAN_APPS_CHILD_PROCESS_H
#define TERRAPLAN_APPS_CHILD_PROCESS_H

#include <functional>
#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief How a child process ended, and what it sent back. */
        struct ChildOutcome
        {
            std::string output;  ///< every byte the child wrote to its pipe
            int exitCode{-1};    ///< its exit status, if it exited (else -1)
            int signal{0};       ///< the signal that ended it (SIGSEGV, SIGKILL, ...), or 0

            /** \brief It returned from its body (exit status 0). */
            bool finished() const { return signal == 0 && exitCode == 0; }
        };

        /** \brief Runs \e body in a forked child process, which sends its answer with
            sendToParent(); returns once the child ended. A crash in the child (a segmentation
            fault inside a planner, an abort, the kernel's out-of-memory killer) ends only the
            child: the caller sees the signal and goes on. An exception out of \e body ends the
            child with exit status 70 and its message on stderr.

            The child is the caller's copy at the moment of the fork (maps, planners, the
            random-number generators), single-threaded; it dies with the parent
            (PR_SET_PDEATHSIG). While waiting, a SIGINT or SIGTERM that asked this process to stop
            (interruptSignal()) is passed on to the child once, so that its planner stops too.
            Throws std::runtime_error if no process or pipe can be made. */
        ChildOutcome runInChild(const std::function<void()> &body);

        /** \brief Inside runInChild's body: appends \e bytes to what the parent receives. Throws
            std::runtime_error if the parent is gone. */
        void sendToParent(const std::string &bytes);

        /** \brief "signal 11 (Segmentation fault)", "exit status 70". */
        std::string describeEnd(const ChildOutcome &outcome);
    }  // namespace apps
}  // namespace terraplan

#endif
