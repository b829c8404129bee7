// Grid planner benchmark on the paper's queries: median solve time (map loading and the
// objective's lattice view excluded), expansions, time per expansion and the planner's working
// memory per cell. 2D: the weighted road map 70933 in the paper and exact models. 3D: roads
// 70934 over its grey elevation raster as a DEM (0.1 m per grey level, 0.5 m cells) with the
// weighted-slope cost (k_up 2, k_down 0.5, max grade 1). Optionally the 2D map upscaled by nearest
// neighbour to BIG x BIG cells (exact model, query 2D path 1 scaled). Each query is also solved by
// a textbook binary-heap Dijkstra (std::priority_queue of (double, uint32), a double cost and a
// uint32 parent per cell: 12 bytes per cell, the kernel's edges and costs), timed in the same
// round robin; every time is also given as a ratio to it. GridAStar+L<n>: GridAStar with n ALT
// landmarks, whose preprocessing (once per map and objective, in setup()) is printed apart.
// Prints figures; asserts nothing.
//
// usage: grid_bench [PAPER_DIR] [RUNS] [WARMUP] [BIG] [LANDMARKS]   (PAPER_DIR defaults to
// ../shared/paper, RUNS to 25, WARMUP, the untimed solves of a case before each timed one, to 1,
// BIG to 0 (none; e.g. 8192), LANDMARKS to 16 (0: no landmark cases))
#include "bench/PaperScenes.h"
#include "bench/TextbookDijkstra.h"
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
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <variant>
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

    using terraplan::bench::TextbookDijkstra;

    /** One planner (or the textbook Dijkstra) on one query of one scene, set up once and solved
        many times. */
    struct Case
    {
        std::string query, model, name;
        std::shared_ptr<tp::ompl_ext::GridPlanner> planner;  ///< null: the textbook Dijkstra
        ompl::base::ProblemDefinitionPtr pdef;
        ompl::base::OptimizationObjectivePtr opt;
        tp::objectives::LatticeViewPtr view;  ///< the textbook's lattice
        std::uint32_t startCell{0}, goalCell{0};
        std::shared_ptr<TextbookDijkstra> textbook;
        std::size_t cells{0};
        std::vector<double> ms;
        double cost{-1.0};

        bool isTextbook() const { return !planner; }
        std::uint64_t lastExpansions{0};  ///< of this case's last solve (a planner may be shared)
        std::size_t lastBytes{0};

        std::uint64_t expansions() const { return lastExpansions; }
        std::size_t bytes() const { return lastBytes; }
        double nsPerExpansion() const { return 1e6 * median(ms) / std::max<double>(1.0, expansions()); }
        /** One solve, timed unless \e warmUp. */
        void solveOnce(bool warmUp)
        {
            if (!planner)
            {
                const auto t0 = std::chrono::steady_clock::now();
                cost = std::visit([&](const auto &k)
                                  { return textbook->run(k, view->width(), cells, startCell, goalCell); },
                                  view->kernel());
                if (!warmUp)
                    ms.push_back(
                        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
                lastExpansions = textbook->expansions;
                lastBytes = cells * 12 + textbook->heapBytes;
                return;
            }
            // A planner shared by the queries of a scene (GridAStar+L keeps its landmarks).
            if (planner->getProblemDefinition() != pdef)
                planner->setProblemDefinition(pdef);
            planner->clear();
            pdef->clearSolutionPaths();
            const auto t0 = std::chrono::steady_clock::now();
            // A time-checking condition: solve(double) would add a watchdog thread whose 1 ms
            // sleep steps quantise the measured time.
            planner->solve(ompl::base::timedPlannerTerminationCondition(600.0));
            if (!warmUp)
                ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            cost = pdef->getSolutionPath() ? pdef->getSolutionPath()->cost(opt).value() : -1.0;
            lastExpansions = planner->expansions();
            lastBytes = planner->memoryBytes();
        }
    };

    /** The textbook Dijkstra, both grid planners and GridAStar with \e landmarks landmarks (0:
        not) on every query of a scene (one GridAStar+L per scene: its landmarks are computed
        once, in the first setup(), and kept for every query, as a planner keeps them). */
    void addCases(std::vector<Case> &cases, const char *model, const ompl::base::SpaceInformationPtr &si,
                  const std::shared_ptr<tp::objectives::LatticeObjective> &lattice,
                  const ompl::base::OptimizationObjectivePtr &opt, const std::vector<PaperQuery> &queries,
                  std::size_t cells, int landmarks)
    {
        const auto view = lattice->latticeView();
        std::shared_ptr<tp::ompl_ext::GridAStar> alt;
        if (landmarks > 0)
        {
            alt = std::make_shared<tp::ompl_ext::GridAStar>(si);
            alt->setLandmarks(landmarks);
        }
        for (const auto &q : queries)
            for (int which = 0; which < (alt ? 4 : 3); ++which)
            {
                Case c;
                c.query = q.name;
                c.model = model;
                c.pdef = terraplan::bench::paperProblem(si, opt, q);
                c.opt = opt;
                c.cells = cells;
                if (which == 0)
                {
                    c.name = "textbook";
                    c.view = view;
                    c.startCell = static_cast<std::uint32_t>(q.sy * view->width() + q.sx);
                    c.goalCell = static_cast<std::uint32_t>(q.gy * view->width() + q.gx);
                    c.textbook = std::make_shared<TextbookDijkstra>();
                    cases.push_back(std::move(c));
                    continue;
                }
                if (which == 1)
                    c.planner = std::make_shared<tp::ompl_ext::GridDijkstra>(si);
                else if (which == 2)
                    c.planner = std::make_shared<tp::ompl_ext::GridAStar>(si);
                else
                    c.planner = alt;
                c.name = which == 3 ? "GridAStar+L" + std::to_string(landmarks) : c.planner->getName();
                c.planner->setProblemDefinition(c.pdef);
                if (which != 3 || &q == &queries.front())
                    c.planner->setup();  // the shared one once: its landmarks are computed there
                cases.push_back(std::move(c));
            }
    }

    /** Median ns per expansion over the cases of one model and planner. */
    double medianNs(const std::vector<Case> &cases, const std::string &model, const std::string &name)
    {
        std::vector<double> ns;
        for (const auto &c : cases)
            if (c.model == model && c.name == name)
                ns.push_back(c.nsPerExpansion());
        return median(ns);
    }

    /** Every case: both planners on the 2D queries (paper and exact models), the 3D queries
        (weighted slope) and the 3D queries on the same roads without the terrain. Each case
        holds what it needs (planner, problem, objective: shared pointers). */
    std::vector<Case> paperCases(const std::string &dir, const std::string &map2d, int big, int landmarks)
    {
        std::vector<Case> cases;
        const auto map = std::make_shared<tp::maps::RoadMap>(tp::maps::loadColourMap(map2d, tp::maps::Legend::paper()));
        const auto si = tp::state_spaces::makeRoadSpaceInformation(map);
        for (const char *modelName : {"paper", "exact"})
        {
            auto opt = std::make_shared<tp::objectives::RoadCostObjective>(
                si, map, tp::objectives::costModelFromString(modelName));
            opt->latticeView();
            addCases(cases, modelName, si, opt, opt, terraplan::bench::paperQueries2d(), map->size(), landmarks);
        }
        const auto terrain = terraplan::bench::paperTerrain(dir);
        addCases(cases, "slope", terrain.si, terrain.objective, terrain.objective, terraplan::bench::paperQueries3d(),
                 terrain.roads->size(), landmarks);
        // The same roads without the terrain: what the slope itself costs per expansion (the wide
        // roads of 70934 give a cell more free neighbours than the thin roads of 70933).
        const auto flatSi = tp::state_spaces::makeRoadSpaceInformation(terrain.roads);
        auto flatOpt = std::make_shared<tp::objectives::RoadCostObjective>(flatSi, terrain.roads);
        flatOpt->latticeView();
        addCases(cases, "flat", flatSi, flatOpt, flatOpt, terraplan::bench::paperQueries3d(), terrain.roads->size(),
                 landmarks);
        if (const auto bigMap = terraplan::bench::upscaledRoads(*map, big))
        {
            // The 2D map upscaled by nearest neighbour to big x big cells (as tile_bench's
            // tiles), in the exact model; query 2D path 1 scaled to the centre of its block.
            const auto bigSi = tp::state_spaces::makeRoadSpaceInformation(bigMap);
            auto bigOpt = std::make_shared<tp::objectives::RoadCostObjective>(
                bigSi, bigMap, tp::objectives::costModelFromString("exact"));
            bigOpt->latticeView();
            static std::string name;
            name = std::to_string(big) + "^2 p1";
            const PaperQuery q = terraplan::bench::upscaledQuery(terraplan::bench::paperQueries2d()[0], map->width(),
                                                                 map->height(), big, name.c_str());
            addCases(cases, "exact", bigSi, bigOpt, bigOpt, {q}, bigMap->size(), landmarks);
        }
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

    /** The textbook case of the same query and model as \e c. */
    const Case *textbookOf(const std::vector<Case> &cases, const Case &c)
    {
        for (const auto &t : cases)
            if (t.isTextbook() && t.query == c.query && t.model == c.model)
                return &t;
        return nullptr;
    }

    /** One line per case; cost_exact is the cost to the last digit (%.17g); x_textbook: the
        median time over the textbook Dijkstra's on the same query. */
    void printCases(const std::vector<Case> &cases, int runs, int warmup)
    {
        std::printf(
            "%d runs per planner and query (each after %d untimed solves of the same case), round robin over "
            "all cases, median; solve() only\n",
            runs, warmup);
        std::printf("%-11s %-6s %-15s %12s %10s %10s %12s %10s %10s %24s\n", "query", "model", "planner", "cost",
                    "time_ms", "x_textbook", "expansions", "ns/exp", "bytes/cell", "cost_exact");
        for (const auto &c : cases)
        {
            const Case *t = textbookOf(cases, c);
            std::printf("%-11s %-6s %-15s %12.4f %10.3f %10.3f %12llu %10.1f %10.2f %24.17g\n", c.query.c_str(),
                        c.model.c_str(), c.name.c_str(), c.cost, median(c.ms), t ? median(c.ms) / median(t->ms) : 0.0,
                        static_cast<unsigned long long>(c.expansions()), c.nsPerExpansion(),
                        double(c.bytes()) / double(c.cells), c.cost);
        }
        std::printf("landmark preprocessing (once per map and objective, in setup()):\n");
        for (const auto &c : cases)
            if (c.planner && c.planner->landmarkBytes() > 0 && c.query.find("1") != std::string::npos)
                std::printf("%-6s %-11s %-15s %10.3f s %12.2f bytes/cell\n", c.model.c_str(), c.query.c_str(),
                            c.name.c_str(), c.planner->landmarkSeconds(),
                            double(c.planner->landmarkBytes()) / double(c.cells));
    }

    /** The median time per expansion per planner and model, and their ratios. */
    void printPerExpansion(const std::vector<Case> &cases)
    {
        std::printf("time per expansion, median over the three queries (ns):\n");
        std::printf("%-15s %8s %8s %8s %8s %12s\n", "planner", "2D", "3D", "3D flat", "3D/2D", "3D/3D flat");
        std::vector<std::string> names;
        for (const auto &c : cases)
            if (std::find(names.begin(), names.end(), c.name) == names.end())
                names.push_back(c.name);
        for (const auto &name : names)
        {
            const double ns2 = medianNs(cases, "exact", name), ns3 = medianNs(cases, "slope", name),
                         nsF = medianNs(cases, "flat", name);
            std::printf("%-15s %8.1f %8.1f %8.1f %8.2f %12.2f\n", name.c_str(), ns2, ns3, nsF, ns3 / ns2, ns3 / nsF);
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
    const int big = argc > 4 ? std::max(0, std::atoi(argv[4])) : 0;
    const int landmarks = argc > 5 ? std::max(0, std::atoi(argv[5])) : 16;
    const std::string map2d = dir + "/maps/70933_weighted.png";
    if (!std::ifstream(map2d))
    {
        std::printf("grid_bench: %s not found; skipped (give the paper folder as first argument)\n", map2d.c_str());
        return 0;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto cases = paperCases(dir, map2d, big, landmarks);
    runRoundRobin(cases, runs, warmup);
    printCases(cases, runs, warmup);
    printPerExpansion(cases);
    return 0;
}
