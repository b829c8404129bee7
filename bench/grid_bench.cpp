// Grid planner benchmark on the paper's queries: median solve time (map loading and the
// objective's lattice view excluded), expansions, time per expansion and the planner's working
// memory per cell. 2D: the weighted road map 70933 in the paper and exact models. 3D: roads
// 70934 over its grey elevation raster as a DEM (0.1 m per grey level, 0.5 m cells) with the
// weighted-slope cost (k_up 2, k_down 0.5, max grade 1). Prints figures; asserts nothing.
//
// usage: grid_bench [PAPER_DIR] [RUNS] [WARMUP]   (PAPER_DIR defaults to ../shared/paper, RUNS to 25,
// WARMUP, the untimed solves of a case before each timed one, to 1)
#include "bench/PaperScenes.h"
#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/state_spaces/RoadSpace.h>

#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace
{
    using terraplan::bench::PaperQuery;

    namespace tp = terraplan;

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /** One planner on one query of one scene, set up once and solved many times. */
    struct Case
    {
        std::string query, model;
        std::shared_ptr<tp::ompl_ext::GridPlanner> planner;
        ompl::base::ProblemDefinitionPtr pdef;
        ompl::base::OptimizationObjectivePtr opt;
        std::size_t cells{0};
        std::vector<double> ms;
        double cost{-1.0};

        bool dijkstra() const { return planner->getName() == "GridDijkstra"; }
        double nsPerExpansion() const { return 1e6 * median(ms) / std::max<double>(1.0, planner->expansions()); }
        /** One solve, timed unless \e warmUp. */
        void solveOnce(bool warmUp)
        {
            planner->clear();
            pdef->clearSolutionPaths();
            const auto t0 = std::chrono::steady_clock::now();
            // A time-checking condition: solve(double) would add a watchdog thread whose 1 ms
            // sleep steps quantise the measured time.
            planner->solve(ompl::base::timedPlannerTerminationCondition(10.0));
            if (!warmUp)
                ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            cost = pdef->getSolutionPath() ? pdef->getSolutionPath()->cost(opt).value() : -1.0;
        }
    };

    /** Both grid planners on every query of a scene. */
    void addCases(std::vector<Case> &cases, const char *model, const ompl::base::SpaceInformationPtr &si,
                  const ompl::base::OptimizationObjectivePtr &opt, const std::vector<PaperQuery> &queries,
                  std::size_t cells)
    {
        for (const auto &q : queries)
            for (int which = 0; which < 2; ++which)
            {
                Case c;
                c.query = q.name;
                c.model = model;
                if (which == 0)
                    c.planner = std::make_shared<tp::ompl_ext::GridDijkstra>(si);
                else
                    c.planner = std::make_shared<tp::ompl_ext::GridAStar>(si);
                c.pdef = terraplan::bench::paperProblem(si, opt, q);
                c.opt = opt;
                c.cells = cells;
                c.planner->setProblemDefinition(c.pdef);
                c.planner->setup();
                cases.push_back(std::move(c));
            }
    }

    /** Median ns per expansion over the cases of one model and planner. */
    double medianNs(const std::vector<Case> &cases, const std::string &model, bool dijkstra)
    {
        std::vector<double> ns;
        for (const auto &c : cases)
            if (c.model == model && c.dijkstra() == dijkstra)
                ns.push_back(c.nsPerExpansion());
        return median(ns);
    }

    /** Every case: both planners on the 2D queries (paper and exact models), the 3D queries
        (weighted slope) and the 3D queries on the same roads without the terrain. Each case
        holds what it needs (planner, problem, objective: shared pointers). */
    std::vector<Case> paperCases(const std::string &dir, const std::string &map2d)
    {
        std::vector<Case> cases;
        const auto map = std::make_shared<tp::maps::RoadMap>(tp::maps::loadColourMap(map2d, tp::maps::Legend::paper()));
        const auto si = tp::state_spaces::makeRoadSpaceInformation(map);
        for (const char *modelName : {"paper", "exact"})
        {
            auto opt = std::make_shared<tp::objectives::RoadCostObjective>(
                si, map, tp::objectives::costModelFromString(modelName));
            opt->latticeView();
            addCases(cases, modelName, si, opt, terraplan::bench::paperQueries2d(), map->size());
        }
        const auto terrain = terraplan::bench::paperTerrain(dir);
        addCases(cases, "slope", terrain.si, terrain.objective, terraplan::bench::paperQueries3d(),
                 terrain.roads->size());
        // The same roads without the terrain: what the slope itself costs per expansion (the wide
        // roads of 70934 give a cell more free neighbours than the thin roads of 70933).
        const auto flatSi = tp::state_spaces::makeRoadSpaceInformation(terrain.roads);
        auto flatOpt = std::make_shared<tp::objectives::RoadCostObjective>(flatSi, terrain.roads);
        flatOpt->latticeView();
        addCases(cases, "flat", flatSi, flatOpt, terraplan::bench::paperQueries3d(), terrain.roads->size());
        return cases;
    }

    /** Round robin: every run solves every case, so a change in machine speed during the
        benchmark (a shared VM) reaches 2D and 3D cases alike instead of biasing their ratio. Each
        timed solve follows \e warmup untimed ones of the same case: the caches then hold that
        case's data, as in OMPL's Benchmark, which runs a planner's runs on a problem back to back. */
    void runRoundRobin(std::vector<Case> &cases, int runs, int warmup)
    {
        for (int r = 0; r < runs; ++r)
            for (auto &c : cases)
            {
                for (int k = 0; k < warmup; ++k)
                    c.solveOnce(true);
                c.solveOnce(false);
            }
    }

    /** One line per case; cost_exact is the cost to the last digit (%.17g). */
    void printCases(const std::vector<Case> &cases, int runs, int warmup)
    {
        std::printf(
            "%d runs per planner and query (each after %d untimed solves of the same case), round robin over "
            "all cases, median; solve() only\n",
            runs, warmup);
        std::printf("%-10s %-6s %-13s %12s %10s %12s %10s %10s %24s\n", "query", "model", "planner", "cost", "time_ms",
                    "expansions", "ns/exp", "bytes/cell", "cost_exact");
        for (const auto &c : cases)
            std::printf("%-10s %-6s %-13s %12.4f %10.3f %12llu %10.1f %10.2f %24.17g\n", c.query.c_str(),
                        c.model.c_str(), c.planner->getName().c_str(), c.cost, median(c.ms),
                        static_cast<unsigned long long>(c.planner->expansions()), c.nsPerExpansion(),
                        double(c.planner->memoryBytes()) / double(c.cells), c.cost);
    }

    /** The median time per expansion per planner and model, and their ratios. */
    void printPerExpansion(const std::vector<Case> &cases)
    {
        std::printf("time per expansion, median over the three queries (ns):\n");
        std::printf("%-13s %8s %8s %8s %8s %12s\n", "planner", "2D", "3D", "3D flat", "3D/2D", "3D/3D flat");
        for (bool dijkstra : {true, false})
        {
            const double ns2 = medianNs(cases, "exact", dijkstra), ns3 = medianNs(cases, "slope", dijkstra),
                         nsF = medianNs(cases, "flat", dijkstra);
            std::printf("%-13s %8.1f %8.1f %8.1f %8.2f %12.2f\n", dijkstra ? "GridDijkstra" : "GridAStar", ns2, ns3,
                        nsF, ns3 / ns2, ns3 / nsF);
        }
        std::printf(
            "(2D: roads 70933 in the exact model; 3D: the weighted-slope cost; 3D flat: roads 70934 "
            "without the terrain)\n");
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::string dir = argc > 1 ? argv[1] : "../shared/paper";
    const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 25;
    const int warmup = argc > 3 ? std::max(0, std::atoi(argv[3])) : 1;
    const std::string map2d = dir + "/maps/70933_weighted.png";
    if (!std::ifstream(map2d))
    {
        std::printf("grid_bench: %s not found; skipped (give the paper folder as first argument)\n", map2d.c_str());
        return 0;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto cases = paperCases(dir, map2d);
    runRoundRobin(cases, runs, warmup);
    printCases(cases, runs, warmup);
    printPerExpansion(cases);
    return 0;
}
