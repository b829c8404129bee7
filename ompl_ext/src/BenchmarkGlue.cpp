#include <terraplan/ompl_ext/BenchmarkGlue.h>

#include <terraplan/ompl_ext/PlannerFigures.h>

#include <ompl/config.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

void terraplan::ompl_ext::recordRunProperties(
    ompl::tools::Benchmark &benchmark,
    std::function<void(const ompl::base::PlannerPtr &, ompl::tools::Benchmark::RunProperties &)> extra,
    std::function<void()> progress, std::function<void()> beforeRun)
{
    auto heapBefore = std::make_shared<std::size_t>(0);
    benchmark.setPreRunEvent(
        [heapBefore, beforeRun](const ompl::base::PlannerPtr &)
        {
            if (beforeRun)
                beforeRun();
            *heapBefore = heapInUse();
        });
    benchmark.setPostRunEvent(
        [heapBefore, extra, progress](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
        {
            const PlannerFigures figures = plannerFigures(*planner, *heapBefore, heapInUse());
            if (figures.expansions)
                run["expansions INTEGER"] = std::to_string(*figures.expansions);
            if (figures.iterations)
                run["iterations INTEGER"] = std::to_string(*figures.iterations);
            if (figures.ants)
                run["ants INTEGER"] = std::to_string(*figures.ants);
            run["planner memory bytes INTEGER"] = std::to_string(figures.memoryBytes);
            if (extra)
                extra(planner, run);
            if (progress)
                progress();
        });
}

std::string terraplan::ompl_ext::omplVersion()
{
    return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
           std::to_string(OMPL_PATCH_VERSION);
}

void terraplan::ompl_ext::saveBenchmarkLog(const ompl::tools::Benchmark &benchmark, const std::string &path)
{
    if (!benchmark.saveResultsToFile(path.c_str()))
        throw std::runtime_error(path + ": cannot write the benchmark log");
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    in.close();
    std::string log = text.str();
    // The writer prints "OMPL version " followed by OMPL_VERSION: empty in Debian's build.
    const std::string empty = "OMPL version \n";
    const auto at = log.find(empty);
    if (at != std::string::npos)
        log.replace(at, empty.size(), "OMPL version " + omplVersion() + "\n");
    // The status enum names each PlannerStatus by asString(), which in 1.5.2 calls ABORT (our grid
    // planners' "goal unreachable") "Unknown status", like UNKNOWN: name it.
    const std::string abort = "|Crash|Unknown status\n";
    const auto enumAt = log.find(abort);
    if (enumAt != std::string::npos)
        log.replace(enumAt, abort.size(), "|Crash|Aborted\n");
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << log;
    if (!out)
        throw std::runtime_error(path + ": cannot write the benchmark log");
}
