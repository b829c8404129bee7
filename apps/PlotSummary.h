#ifndef TERRAPLAN_APPS_PLOT_SUMMARY_H
#define TERRAPLAN_APPS_PLOT_SUMMARY_H

#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief Where plot_summary.py (scripts/ in the source tree) is: TERRAPLAN_DATA_FROM_BIN
            (e.g. "../share/terraplan") from the folder of the running executable
            (/proc/self/exe). That is where it is installed, and the build copies it to the same
            place relative to the build tree's executable, so both find it without an absolute
            path. The path whether or not the file is there. */
        std::string plotSummaryScript();

        /** \brief Runs plot_summary.py with Debian's /usr/bin/python3 (which has matplotlib)
            inside \e dir: summary.png from benchmark.db, its output appended to
            statistics.txt. False, with a warning on stderr, when it made no plot. Throws
            Interrupted when a signal asked to stop. */
        bool plotSummary(const std::string &dir);
    }  // namespace apps
}  // namespace terraplan

#endif
