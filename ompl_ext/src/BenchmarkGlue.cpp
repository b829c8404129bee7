#include <terraplan/ompl_ext/BenchmarkGlue.h>

#include <terraplan/ompl_ext/PlannerFigures.h>

#include <ompl/config.h>
#include <ompl/util/Time.h>

#include <fstream>
#include <map>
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

void terraplan::ompl_ext::writeBenchmarkLog(const ompl::tools::Benchmark::CompleteExperiment &exp,
                                            const std::string &path)
{
    // Benchmark::saveResultsToStream's format, field for field, with two names filled in.
    std::ostringstream out;
    out << "OMPL version " << omplVersion() << '\n';  // Debian's OMPL_VERSION is empty
    out << "Experiment " << (exp.name.empty() ? "NO_NAME" : exp.name) << '\n';
    out << exp.parameters.size() << " experiment properties\n";
    for (const auto &parameter : exp.parameters)
        out << parameter.first << " = " << parameter.second << '\n';
    out << "Running on " << (exp.host.empty() ? "UNKNOWN" : exp.host) << '\n';
    out << "Starting at " << ompl::time::as_string(exp.startTime) << '\n';
    out << "<<<|\n" << exp.setupInfo << "|>>>\n";
    out << "<<<|\n" << exp.cpuInfo << "|>>>\n";
    out << exp.seed << " is the random seed\n";
    out << exp.maxTime << " seconds per run\n";
    out << exp.maxMem << " MB per run\n";
    out << exp.runCount << " runs per planner\n";
    out << exp.totalDuration << " seconds spent to collect the data\n";
    out << "1 enum type\nstatus";
    for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
    {
        const auto status = static_cast<ompl::base::PlannerStatus::StatusType>(i);
        // 1.5.2's asString() calls ABORT (our grid planners' "goal unreachable") "Unknown status",
        // like UNKNOWN.
        out << '|'
            << (status == ompl::base::PlannerStatus::ABORT ? "Aborted" : ompl::base::PlannerStatus(status).asString());
    }
    out << '\n' << exp.planners.size() << " planners\n";
    for (const auto &planner : exp.planners)
    {
        out << planner.name << '\n';
        out << planner.common.size() << " common properties\n";  // a std::map: sorted
        for (const auto &property : planner.common)
            out << property.first << " = " << property.second << '\n';
        std::map<std::string, bool> seen;
        for (const auto &run : planner.runs)
            for (const auto &property : run)
                seen[property.first] = true;
        out << seen.size() << " properties for each run\n";
        for (const auto &property : seen)
            out << property.first << '\n';
        out << planner.runs.size() << " runs\n";
        for (const auto &run : planner.runs)
        {
            for (const auto &property : seen)
            {
                const auto it = run.find(property.first);
                if (it != run.end())
                    out << it->second;
                out << "; ";
            }
            out << '\n';
        }
        if (!planner.runsProgressData.empty())
        {
            out << planner.progressPropertyNames.size() << " progress properties for each run\n";
            for (const auto &name : planner.progressPropertyNames)
                out << name << '\n';
            out << planner.runsProgressData.size() << " runs\n";
            for (const auto &run : planner.runsProgressData)
            {
                for (const auto &point : run)
                {
                    for (const auto &value : point)
                        out << value.second << ',';
                    out << ';';
                }
                out << '\n';
            }
        }
        out << ".\n";
    }
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file << out.str();
    file.close();
    if (!file)
        throw std::runtime_error(path + ": cannot write the benchmark log");
}

void terraplan::ompl_ext::saveBenchmarkLog(const ompl::tools::Benchmark &benchmark, const std::string &path)
{
    writeBenchmarkLog(benchmark.getRecordedExperimentData(), path);
}
