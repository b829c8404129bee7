#ifndef TERRAPLAN_APPS_SHELL_COMMAND_H
#define TERRAPLAN_APPS_SHELL_COMMAND_H

#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief Runs \e command with /bin/sh; its exit code, or -1. Unlike std::system, which
            ignores SIGINT while the child runs, a Ctrl-C meanwhile reaches our handler too: an
            interrupted post-processing step is an interruption (throws Interrupted), not a
            failure. */
        int runShellCommand(const std::string &command);

        /** \brief \e s single-quoted for /bin/sh. */
        std::string shellQuote(const std::string &s);
    }  // namespace apps
}  // namespace terraplan

#endif
