#include "apps/BenchTable.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace
{
    double median(std::vector<double> v)
    {
        v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
        if (v.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    double value(const ompl::tools::Benchmark::RunProperties &run, const std::string &key)
    {
        const auto it = run.find(key);
        if (it == run.end() || it->second.empty())
            return std::numeric_limits<double>::quiet_NaN();
        try
        {
            return std::stod(it->second);
        }
        catch (const std::exception &)
        {
            return std::numeric_limits<double>::quiet_NaN();
        }
    }

    std::string num(double v, int precision = 6)
    {
        if (!std::isfinite(v))
            return "";
        std::ostringstream s;
        s << std::setprecision(precision) << v;
        return s.str();
    }

    std::string withoutPrefix(const std::string &logged)
    {
        for (const char *prefix : {"geometric_", "control_"})
            if (logged.rfind(prefix, 0) == 0)
                return logged.substr(std::string(prefix).size());
        return logged;
    }
}  // namespace

std::vector<int> terraplan::apps::configIndexOfLoggedPlanners(
    const BenchConfig &config, const ompl::tools::Benchmark::CompleteExperiment &experiment)
{
    const std::size_t n = experiment.planners.size(), m = config.planners.size();
    std::vector<int> index(n, -1);
    std::vector<bool> taken(m, false);
    auto match = [&](auto &&same)
    {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < m && index[i] < 0; ++j)
                if (!taken[j] && same(withoutPrefix(experiment.planners[i].name), i, j))
                {
                    index[i] = static_cast<int>(j);
                    taken[j] = true;
                }
    };
    match([&](const std::string &logged, std::size_t, std::size_t j) { return logged == config.planners[j].name; });
    // BIT* and ABIT* rename themselves when k-nearest (OMPL_WARN "Changing the name to 'kBITstar'").
    match([&](const std::string &logged, std::size_t, std::size_t j)
          { return logged == "k" + config.planners[j].name || logged == "k" + config.planners[j].type; });
    if (n == m)
        match([](const std::string &, std::size_t i, std::size_t j) { return i == j; });
    return index;
}

std::vector<terraplan::apps::BenchRow> terraplan::apps::benchRows(
    const BenchConfig &config,
    const std::map<std::string, std::vector<ompl::tools::Benchmark::CompleteExperiment>> &experiments, bool paperModel)
{
    std::vector<BenchRow> all;
    for (const auto &q : config.queries)
    {
        const auto found = experiments.find(q.name);
        if (found == experiments.end())
            continue;
        std::vector<BenchRow> rows;
        std::vector<std::vector<int>> configOf;  // per experiment (shard log), per logged planner
        for (const auto &exp : found->second)
            configOf.push_back(configIndexOfLoggedPlanners(config, exp));
        for (std::size_t j = 0; j < config.planners.size(); ++j)
        {
            const auto &pc = config.planners[j];
            std::vector<double> cost, paper, time, memory, expansions;
            std::size_t runs = 0, solved = 0;
            for (std::size_t e = 0; e < found->second.size(); ++e)
                for (std::size_t i = 0; i < found->second[e].planners.size(); ++i)
                {
                    if (configOf[e][i] != static_cast<int>(j))
                        continue;
                    for (const auto &run : found->second[e].planners[i].runs)
                    {
                        ++runs;
                        const double c = value(run, "path cost REAL");
                        solved += std::isfinite(c) ? 1 : 0;
                        cost.push_back(c);
                        paper.push_back(value(run, "paper cost REAL"));
                        time.push_back(value(run, "time REAL"));
                        memory.push_back(value(run, "planner memory bytes INTEGER"));
                        expansions.push_back(value(run, "expansions INTEGER"));
                    }
                }
            if (runs == 0)
                continue;  // e.g. an interrupted run that never reached this planner
            rows.push_back({q.name, q.startText, q.goalText, pc.name, pc.type, runs, solved, median(cost),
                            median(paper), median(time), median(memory), median(expansions), NAN});
        }
        auto optimised = [&](const BenchRow &r) { return paperModel ? r.paper : r.cost; };
        double best = std::numeric_limits<double>::infinity();
        for (const auto &r : rows)
            if (std::isfinite(optimised(r)))
                best = std::min(best, optimised(r));
        for (auto &r : rows)
            r.ratio = std::isfinite(optimised(r)) ? optimised(r) / best : NAN;
        all.insert(all.end(), rows.begin(), rows.end());
    }
    return all;
}

std::string terraplan::apps::benchTableCsv(const std::vector<BenchRow> &rows)
{
    std::ostringstream table;
    table << "query,start,goal,planner,type,runs,solved,cost,paper_cost,time_s,memory_bytes,expansions,cost_ratio\n";
    for (const auto &r : rows)
        table << r.query << ",\"" << r.startText << "\",\"" << r.goalText << "\"," << r.planner << "," << r.type << ","
              << r.runs << "," << r.solved << "," << num(r.cost, 10) << "," << num(r.paper, 10) << "," << num(r.time)
              << "," << num(r.memory, 12) << "," << num(r.expansions, 12) << "," << num(r.ratio, 6) << "\n";
    return table.str();
}

std::string terraplan::apps::benchSummaryText(const std::vector<BenchRow> &rows)
{
    std::ostringstream out;
    out << std::left << std::setw(16) << "query"
        << " " << std::setw(18) << "planner" << std::right << std::setw(8) << "solved" << std::setw(14) << "cost"
        << std::setw(12) << "paper_cost" << std::setw(12) << "time_s" << std::setw(14) << "memory_B" << std::setw(8)
        << "ratio"
        << "\n";
    for (const auto &r : rows)
        out << std::left << std::setw(16) << r.query << " " << std::setw(18) << r.planner << std::right << std::setw(8)
            << (std::to_string(r.solved) + "/" + std::to_string(r.runs)) << std::setw(14) << num(r.cost, 8)
            << std::setw(12) << num(r.paper, 8) << std::setw(12) << num(r.time, 4) << std::setw(14) << num(r.memory, 10)
            << std::setw(8) << num(r.ratio, 4) << "\n";
    return out.str();
}
