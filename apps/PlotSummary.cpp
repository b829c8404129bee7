#include "apps/PlotSummary.h"

#include "apps/ShellCommand.h"

#include <filesystem>
#include <iostream>
#include <system_error>

#ifndef TERRAPLAN_DATA_FROM_BIN
#error "TERRAPLAN_DATA_FROM_BIN (the data folder relative to the executable's) is set by apps/CMakeLists.txt"
#endif

namespace fs = std::filesystem;

std::string terraplan::apps::plotSummaryScript()
{
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const fs::path bin = ec ? fs::path(".") : exe.parent_path();
    return (bin / TERRAPLAN_DATA_FROM_BIN / "plot_summary.py").lexically_normal().string();
}

bool terraplan::apps::plotSummary(const std::string &dir)
{
    const std::string script = plotSummaryScript();
    std::error_code ec;
    if (!fs::is_regular_file(script, ec))
    {
        std::cerr << "terraplan: warning: no summary plot (its script " << script << " is missing: reinstall "
                  << "terraplan)" << std::endl;
        return false;
    }
    const std::string command = "cd " + shellQuote(dir) + " && /usr/bin/python3 " + shellQuote(script) +
                                " benchmark.db summary.png >> statistics.txt 2>&1";
    if (runShellCommand(command) == 0)
        return true;
    std::cerr << "terraplan: warning: no summary plot (needs Debian's python3-matplotlib; see "
              << "statistics.txt in the results)" << std::endl;
    return false;
}
