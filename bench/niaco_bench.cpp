// NIACO on the paper's queries against the lattice optimum (GridDijkstra): median cost over 10
// seeds, its ratio to the optimum, the median solve time with the default parameters, and the
// latency between a 0.3 s timed termination condition firing and solve() returning (one run with
// unbounded iterations). 2D: road map 70933, paper legend, paper step model. 3D: roads 70934 over
// its grey raster as a DEM (0.1 m per grey level, 0.5 m cells), weighted slope (k_up 2, k_down
// 0.5, max grade 1), as grid_bench builds it. Paper 3D: the paper's own "3D" cost, the 70934 road
// mask restricting weights read from its grey raster through legends/paper_grey80.legend (grey < 80
// -> 1, else 100), paper step model. Prints figures; asserts nothing.
//
// usage: niaco_bench [PAPER_DIR] [SEEDS] [Param=value ...]   (PAPER_DIR defaults to ../shared/paper;
//        the legend is read from $NIACO_BENCH_SOURCE_DIR/legends/paper_grey80.legend, else from
//        legends/paper_grey80.legend or ../legends/paper_grey80.legend relative to the current
//        directory; the paper 3D case is skipped when none exists)
#include "bench/PaperScenes.h"
#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/NIACO.h>
#include <terraplan/state_spaces/RoadSpace.h>

#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace
{
    using terraplan::bench::PaperQuery;

    namespace tp = terraplan;
    namespace ob = ompl::base;
    using Clock = std::chrono::steady_clock;

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    double solutionCost(const ob::ProblemDefinitionPtr &pdef, const ob::OptimizationObjectivePtr &opt)
    {
        return pdef->hasExactSolution() ? pdef->getSolutionPath()->cost(opt).value() : -1.0;
    }

    /** The lattice optimum of \e pdef (GridDijkstra), or -1 when there is none. */
    double latticeOptimum(const ob::SpaceInformationPtr &si, const ob::ProblemDefinitionPtr &pdef,
                          const ob::OptimizationObjectivePtr &opt)
    {
        tp::ompl_ext::GridDijkstra dijkstra(si);
        dijkstra.setProblemDefinition(pdef);
        dijkstra.setup();
        dijkstra.solve(ob::timedPlannerTerminationCondition(60.0));
        return solutionCost(pdef, opt);
    }

    /** Apply the command line's Param=value settings, naming those NIACO refuses. */
    void applySettings(tp::ompl_ext::NIACO &niaco, const std::vector<std::string> &settings)
    {
        for (const auto &s : settings)
        {
            const auto eq = s.find('=');
            if (eq == std::string::npos || !niaco.params().setParam(s.substr(0, eq), s.substr(eq + 1)))
                std::printf("niaco_bench: ignored setting '%s'\n", s.c_str());
        }
    }

    /** The solves of seeds 1 .. \e seeds: their costs (infinite when none), times, iterations. */
    struct SeedRuns
    {
        std::vector<double> costs, ms;
        double iterations{0.0};
    };

    SeedRuns runSeeds(tp::ompl_ext::NIACO &niaco, const ob::ProblemDefinitionPtr &pdef,
                      const ob::OptimizationObjectivePtr &opt, int seeds)
    {
        SeedRuns runs;
        for (int seed = 1; seed <= seeds; ++seed)
        {
            niaco.clear();
            pdef->clearSolutionPaths();
            niaco.setSeed(static_cast<unsigned>(seed));
            const auto t0 = Clock::now();
            niaco.solve(ob::timedPlannerTerminationCondition(10.0));
            runs.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
            const double c = solutionCost(pdef, opt);
            runs.costs.push_back(c < 0.0 ? std::numeric_limits<double>::infinity() : c);
            runs.iterations += double(niaco.iterations());
        }
        return runs;
    }

    /** Latency: unbounded iterations, a 0.3 s condition; the time from it firing to the return
        [ms], and the cost then. */
    std::pair<double, double> latencyRun(tp::ompl_ext::NIACO &niaco, const ob::ProblemDefinitionPtr &pdef,
                                         const ob::OptimizationObjectivePtr &opt)
    {
        const unsigned keepIterations = niaco.getIterations();
        niaco.setIterations(100000000);
        niaco.clear();
        pdef->clearSolutionPaths();
        niaco.setSeed(1);
        const auto deadline = std::chrono::duration<double>(0.3);
        const auto t0 = Clock::now();
        niaco.solve(ob::timedPlannerTerminationCondition(0.3));
        const double latencyMs = std::chrono::duration<double, std::milli>(Clock::now() - t0 - deadline).count();
        niaco.setIterations(keepIterations);
        return {latencyMs, solutionCost(pdef, opt)};
    }

    void runCase(const char *model, const ob::SpaceInformationPtr &si, const ob::OptimizationObjectivePtr &opt,
                 const std::vector<PaperQuery> &queries, int seeds, const std::vector<std::string> &settings,
                 std::vector<double> &ratios)
    {
        for (const auto &q : queries)
        {
            auto pdef = terraplan::bench::paperProblem(si, opt, q);
            const double optimum = latticeOptimum(si, pdef, opt);
            tp::ompl_ext::NIACO niaco(si);
            applySettings(niaco, settings);
            niaco.setProblemDefinition(pdef);
            niaco.setup();
            const SeedRuns runs = runSeeds(niaco, pdef, opt, seeds);
            const double med = median(runs.costs);
            const auto [latencyMs, longCost] = latencyRun(niaco, pdef, opt);
            ratios.push_back(med / optimum);
            std::printf("%-10s %-6s %11.1f %11.1f %7.3f %9.1f %7.0f %9.2f %8.3f %10.2f\n", q.name, model, optimum, med,
                        med / optimum, median(runs.ms), runs.iterations / seeds, latencyMs, longCost / optimum,
                        double(niaco.memoryBytes()) / (1024.0 * 1024.0));
        }
    }

    /** The grey-80 legend of the paper 3D case: $NIACO_BENCH_SOURCE_DIR/legends/, legends/ or
        ../legends/; empty when none exists. */
    std::string findGreyLegend()
    {
        std::vector<std::string> paths;
        if (const char *src = std::getenv("NIACO_BENCH_SOURCE_DIR"))
            paths.push_back(std::string(src) + "/legends/paper_grey80.legend");
        paths.push_back("legends/paper_grey80.legend");
        paths.push_back("../legends/paper_grey80.legend");
        for (const auto &p : paths)
            if (std::ifstream(p))
                return p;
        return std::string();
    }

    /** Paper 3D: the 70934 mask over grey-raster weights through the grey-80 legend, paper step
        model. */
    void runPaper3d(const std::string &dir, const std::string &legendPath, int seeds,
                    const std::vector<std::string> &settings, std::vector<double> &ratios)
    {
        const auto grey =
            tp::maps::loadColourMap(dir + "/maps/70934_graymask.jpg", tp::maps::Legend::fromFile(legendPath));
        const auto pmap = std::make_shared<tp::maps::RoadMap>(tp::maps::applyMask(grey, dir + "/maps/70934_mask.png"));
        const auto psi = tp::state_spaces::makeRoadSpaceInformation(pmap);
        auto popt = std::make_shared<tp::objectives::RoadCostObjective>(psi, pmap, tp::objectives::CostModel::PAPER);
        popt->latticeView();
        const std::vector<PaperQuery> queriesP3d = {
            {"P3D path 1", 670, 579, 646, 29}, {"P3D path 2", 725, 640, 587, 124}, {"P3D path 3", 588, 920, 644, 27}};
        runCase("paper", psi, popt, queriesP3d, seeds, settings, ratios);
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::string dir = argc > 1 ? argv[1] : "../shared/paper";
    const int seeds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 10;
    const std::vector<std::string> settings(argv + std::min(argc, 3), argv + argc);
    const std::string map2d = dir + "/maps/70933_weighted.png";
    if (!std::ifstream(map2d))
    {
        std::printf("niaco_bench: %s not found; skipped (give the paper folder as first argument)\n", map2d.c_str());
        return 0;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto map = std::make_shared<tp::maps::RoadMap>(tp::maps::loadColourMap(map2d, tp::maps::Legend::paper()));
    const auto si = tp::state_spaces::makeRoadSpaceInformation(map);
    auto opt = std::make_shared<tp::objectives::RoadCostObjective>(si, map, tp::objectives::CostModel::PAPER);
    opt->latticeView();
    const auto queries2d = terraplan::bench::paperQueries2d();
    std::printf("NIACO, default parameters%s; %d seeds per query, medians; latency: 0.3 s timed condition\n",
                settings.empty() ? "" : " plus settings", seeds);
    std::printf("%-10s %-6s %11s %11s %7s %9s %7s %9s %8s %10s\n", "query", "model", "optimum", "niaco_med", "ratio",
                "time_ms", "iters", "late_ms", "ratio03", "mem_MiB");
    std::vector<double> ratios;
    runCase("paper", si, opt, queries2d, seeds, settings, ratios);

    const auto terrain = terraplan::bench::paperTerrain(dir);
    const auto &tsi = terrain.si;
    const auto &topt = terrain.objective;
    const auto queries3d = terraplan::bench::paperQueries3d();
    runCase("slope", tsi, topt, queries3d, seeds, settings, ratios);

    const std::string legendPath = findGreyLegend();
    if (legendPath.empty())
        std::printf("niaco_bench: legends/paper_grey80.legend not found; paper 3D skipped\n");
    else
        runPaper3d(dir, legendPath, seeds, settings, ratios);
    std::printf("cost ratio to the optimum: median %.3f, worst %.3f\n", median(ratios),
                *std::max_element(ratios.begin(), ratios.end()));
    return 0;
}
