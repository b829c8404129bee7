#include <terraplan/ompl_ext/BenchmarkLog.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
    /** Lines of one log, with the file name and line number for messages. */
    class LogLines
    {
    public:
        explicit LogLines(const std::string &path) : path_(path), in_(path)
        {
            if (!in_)
                throw std::runtime_error(path + ": cannot read the benchmark log");
        }

        std::string next(const char *expected)
        {
            std::string line;
            if (!std::getline(in_, line))
                fail(std::string("ends early (expected ") + expected + ")");
            ++number_;
            return line;
        }

        /** The count N of a line "N <suffix>". */
        std::size_t count(const std::string &suffix)
        {
            const std::string line = next(suffix.c_str());
            std::size_t n = 0, used = 0;
            try
            {
                n = std::stoul(line, &used);
            }
            catch (const std::exception &)
            {
                fail("'" + line + "' is not '<count> " + suffix + "'");
            }
            if (line.compare(used, std::string::npos, " " + suffix) != 0)
                fail("'" + line + "' is not '<count> " + suffix + "'");
            return n;
        }

        [[noreturn]] void fail(const std::string &what) const
        {
            throw std::runtime_error(path_ + ": line " + std::to_string(number_) + ": " + what);
        }

    private:
        std::string path_;
        std::ifstream in_;
        std::size_t number_{0};
    };

    double leadingNumber(const std::string &line)
    {
        try
        {
            return std::stod(line);
        }
        catch (const std::exception &)
        {
            return 0.0;
        }
    }

    bool endsWith(const std::string &line, const std::string &tail)
    {
        return line.size() >= tail.size() && line.compare(line.size() - tail.size(), tail.size(), tail) == 0;
    }

    /** The experiment's name, host, seed and limits, from the log's start up to the enum lines
        (skipped): experiment properties, start time and the setup and machine blocks
        (<<<| ... |>>>, free text) are read over. */
    void readHeader(LogLines &in, ompl::tools::Benchmark::CompleteExperiment &exp)
    {
        std::string line = in.next("OMPL version");
        if (line.rfind("OMPL version", 0) == 0)
            line = in.next("Experiment");
        if (line.rfind("Experiment ", 0) != 0)
            in.fail("'" + line + "' is not 'Experiment <name>': not an OMPL benchmark log");
        exp.name = line.substr(11);
        while (!endsWith(line = in.next("random seed"), " is the random seed"))
        {
            if (line.rfind("Running on ", 0) == 0)
                exp.host = line.substr(11);
            else if (line == "<<<|")
                while (in.next("|>>>") != "|>>>")
                {
                }
        }
        exp.seed = static_cast<std::uint32_t>(leadingNumber(line));
        exp.maxTime = leadingNumber(in.next("seconds per run"));
        exp.maxMem = leadingNumber(in.next("MB per run"));
        exp.runCount = static_cast<std::size_t>(leadingNumber(in.next("runs per planner")));
        exp.totalDuration = leadingNumber(in.next("seconds spent"));
        const std::size_t enums = in.count("enum type");
        for (std::size_t i = 0; i < enums; ++i)
            in.next("enum values");
    }

    /** The planner's common properties, lines "name = value" (others are ignored). */
    void readCommon(LogLines &in, ompl::tools::Benchmark::PlannerExperiment &pe)
    {
        const std::size_t common = in.count("common properties");
        for (std::size_t i = 0; i < common; ++i)
        {
            const std::string line = in.next("common property");
            const auto eq = line.find(" = ");
            if (eq != std::string::npos)
                pe.common[line.substr(0, eq)] = line.substr(eq + 3);
        }
    }

    /** One run's values, "v1; v2; ...;" in the order of \e names; empty values are left out. */
    ompl::tools::Benchmark::RunProperties readRun(LogLines &in, const std::vector<std::string> &names)
    {
        const std::string line = in.next("run values");
        ompl::tools::Benchmark::RunProperties run;
        std::size_t at = 0;
        for (const auto &n : names)
        {
            const auto end = line.find(';', at);
            if (end == std::string::npos)
                in.fail("a run with fewer values than the " + std::to_string(names.size()) + " properties");
            std::string v = line.substr(at, end - at);
            if (!v.empty() && v.front() == ' ')
                v.erase(0, 1);
            if (!v.empty())
                run[n] = v;
            at = end + 1;
        }
        return run;
    }

    /** After the runs, a planner ends with "." or with progress data (skipped): "N progress
        properties for each run", the names, "R runs", R lines, then ".". */
    void skipProgress(LogLines &in)
    {
        const std::string line = in.next(".");
        if (line == ".")
            return;
        std::istringstream head(line);
        std::size_t n = 0;
        if (!(head >> n))
            in.fail("'" + line + "' is neither '.' nor progress properties");
        for (std::size_t i = 0; i < n; ++i)
            in.next("progress property name");
        const std::size_t progressRuns = in.count("runs");
        for (std::size_t i = 0; i < progressRuns; ++i)
            in.next("progress values");
        if (in.next(".") != ".")
            in.fail("expected '.' after the planner's runs");
    }

    /** One planner's block: name, common properties, run property names, runs, progress. */
    ompl::tools::Benchmark::PlannerExperiment readPlanner(LogLines &in)
    {
        ompl::tools::Benchmark::PlannerExperiment pe;
        pe.name = in.next("planner name");
        readCommon(in, pe);
        const std::size_t nprops = in.count("properties for each run");
        std::vector<std::string> names(nprops);
        for (auto &n : names)
            n = in.next("property name");
        const std::size_t runs = in.count("runs");
        for (std::size_t r = 0; r < runs; ++r)
            pe.runs.push_back(readRun(in, names));
        skipProgress(in);
        return pe;
    }
}  // namespace

ompl::tools::Benchmark::CompleteExperiment terraplan::ompl_ext::readBenchmarkLog(const std::string &path)
{
    ompl::tools::Benchmark::CompleteExperiment exp;
    LogLines in(path);
    readHeader(in, exp);
    const std::size_t planners = in.count("planners");
    for (std::size_t p = 0; p < planners; ++p)
        exp.planners.push_back(readPlanner(in));
    return exp;
}
