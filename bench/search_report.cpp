// The search report of issue 15: on the paper's queries (2D in the paper and exact models, 3D
// with the weighted-slope cost) and optionally the 2D map upscaled to BIG x BIG cells (exact
// model, query 2D path 1 scaled), every search planner's cost, solve time, expansions and working
// memory, each time also as a ratio to a textbook binary-heap Dijkstra over the same 8-connected
// lattice (bench/TextbookDijkstra.h, 12 bytes per cell) timed in the same round robin:
// GridDijkstra, GridAStar, GridAStar with LANDMARKS ALT landmarks (one planner per scene: the
// landmarks are computed once, in setup(); their time and memory printed apart), GridDijkstra
// with connectivity 16 (not on the paper's step model, which refuses it), GridAnyAngle, and OMPL's RRT* given
// RRT_SECONDS once per query (seed 1, after the round robin). Prints figures; asserts nothing.
//
// usage: search_report [PAPER_DIR] [RUNS] [RRT_SECONDS] [BIG] [LANDMARKS]
//   PAPER_DIR ../shared/paper, RUNS 9 (timed solves per case, each after one untimed one),
//   RRT_SECONDS 20 (0: no RRT*), BIG 0 (none; e.g. 8192), LANDMARKS 16
#include "bench/PaperScenes.h"
#include "bench/TextbookDijkstra.h"

#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridAnyAngle.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/PlannerFigures.h>
#include <terraplan/state_spaces/RoadSpace.h>

#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

namespace
{
    namespace tp = terraplan;
    using tp::bench::PaperQuery;

    double median(std::vector<double> v)
    {
        if (v.empty())
            return 0.0;
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    double msSince(std::chrono::steady_clock::time_point t0)
    {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }

    /** One planner (or the textbook Dijkstra: no planner) on one query of one scene. */
    struct Case
    {
        std::string query, model, name;
        ompl::base::PlannerPtr planner;
        ompl::base::ProblemDefinitionPtr pdef;
        ompl::base::OptimizationObjectivePtr opt;
        tp::objectives::LatticeViewPtr view;  ///< the textbook's lattice
        std::uint32_t startCell{0}, goalCell{0};
        tp::bench::TextbookDijkstra textbook;
        std::size_t cells{0};
        double seconds{600.0};  ///< the planner's time limit
        bool roundRobin{true};  ///< false: solved once, after the round robin (RRT*)
        std::vector<double> ms;
        double cost{-1.0};
        std::string status;
        std::uint64_t expansions{0};
        std::size_t bytes{0};

        void solveOnce(bool timed)
        {
            if (!planner)
            {
                const auto t0 = std::chrono::steady_clock::now();
                cost = std::visit([&](const auto &k)
                                  { return textbook.run(k, view->width(), cells, startCell, goalCell); },
                                  view->kernel());
                if (timed)
                    ms.push_back(msSince(t0));
                status = "Exact solution";
                expansions = textbook.expansions;
                bytes = cells * 12 + textbook.heapBytes;
                return;
            }
            if (planner->getProblemDefinition() != pdef)
                planner->setProblemDefinition(pdef);  // a planner shared by a scene's queries
            planner->clear();
            pdef->clearSolutionPaths();
            const std::size_t heap0 = tp::ompl_ext::heapInUse();
            const auto t0 = std::chrono::steady_clock::now();
            const auto result = planner->solve(ompl::base::timedPlannerTerminationCondition(seconds));
            const double t = msSince(t0);
            if (timed)
                ms.push_back(t);
            const auto figures = tp::ompl_ext::plannerFigures(*planner, heap0, tp::ompl_ext::heapInUse());
            status = result.asString();
            cost = pdef->hasExactSolution() ? pdef->getSolutionPath()->cost(opt).value() : -1.0;
            expansions = figures.expansions.value_or(0);
            bytes = figures.memoryBytes;
        }
    };

    struct Scene
    {
        std::string model;
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<tp::objectives::LatticeObjective> lattice;
        ompl::base::OptimizationObjectivePtr opt;
        std::vector<PaperQuery> queries;
        std::size_t cells;
    };

    /** Every planner of the report on every query of \e s. */
    void addCases(std::vector<Case> &cases, const Scene &s, int landmarks, double rrtSeconds)
    {
        const auto view = s.lattice->latticeView();
        std::shared_ptr<tp::ompl_ext::GridAStar> alt;
        if (landmarks > 0)
        {
            alt = std::make_shared<tp::ompl_ext::GridAStar>(s.si);
            alt->setLandmarks(landmarks);
        }
        const std::string altName = "GridAStar+L" + std::to_string(landmarks);
        for (const auto &q : s.queries)
        {
            const std::vector<std::string> names{"textbook",         "GridDijkstra", "GridAStar", altName,
                                                 "GridDijkstra c16", "GridAnyAngle", "RRTstar"};
            for (const std::string &name : names)
            {
                Case c;
                c.query = q.name;
                c.model = s.model;
                c.name = name;
                c.pdef = tp::bench::paperProblem(s.si, s.opt, q);
                c.opt = s.opt;
                c.cells = s.cells;
                if (name == "textbook")
                {
                    c.view = view;
                    c.startCell = static_cast<std::uint32_t>(q.sy * view->width() + q.sx);
                    c.goalCell = static_cast<std::uint32_t>(q.gy * view->width() + q.gx);
                    cases.push_back(std::move(c));
                    continue;
                }
                if (name == "GridDijkstra")
                    c.planner = std::make_shared<tp::ompl_ext::GridDijkstra>(s.si);
                else if (name == "GridAStar")
                    c.planner = std::make_shared<tp::ompl_ext::GridAStar>(s.si);
                else if (name == altName)
                {
                    if (!alt)
                        continue;
                    c.planner = alt;
                }
                else if (name == "GridDijkstra c16")
                {
                    if (s.model == "paper")
                        continue;  // the paper's step model costs 8-connected steps only (refused)
                    c.planner = std::make_shared<tp::ompl_ext::GridDijkstra>(s.si);
                    if (!c.planner->params().setParam("connectivity", "16"))
                        continue;
                }
                else if (name == "GridAnyAngle")
                    c.planner = std::make_shared<tp::ompl_ext::GridAnyAngle>(s.si);
                else
                {
                    if (rrtSeconds <= 0.0)
                        continue;
                    c.planner = std::make_shared<ompl::geometric::RRTstar>(s.si);
                    c.seconds = rrtSeconds;
                    c.roundRobin = false;
                }
                c.planner->setProblemDefinition(c.pdef);
                if (c.planner != alt || &q == &s.queries.front())
                    c.planner->setup();  // the shared one once: its landmarks are computed there
                cases.push_back(std::move(c));
            }
        }
    }

    std::vector<Scene> paperScenes(const std::string &dir, int big)
    {
        std::vector<Scene> scenes;
        const auto map = std::make_shared<tp::maps::RoadMap>(
            tp::maps::loadColourMap(dir + "/maps/70933_weighted.png", tp::maps::Legend::paper()));
        const auto si = tp::state_spaces::makeRoadSpaceInformation(map);
        for (const char *model : {"paper", "exact"})
        {
            auto opt = std::make_shared<tp::objectives::RoadCostObjective>(si, map,
                                                                           tp::objectives::costModelFromString(model));
            scenes.push_back({model, si, opt, opt, tp::bench::paperQueries2d(), map->size()});
        }
        const auto terrain = tp::bench::paperTerrain(dir);
        scenes.push_back({"slope", terrain.si, terrain.objective, terrain.objective, tp::bench::paperQueries3d(),
                          terrain.roads->size()});
        if (const auto bigMap = tp::bench::upscaledRoads(*map, big))
        {
            const auto bigSi = tp::state_spaces::makeRoadSpaceInformation(bigMap);
            auto bigOpt =
                std::make_shared<tp::objectives::RoadCostObjective>(bigSi, bigMap, tp::objectives::CostModel::EXACT);
            static const std::string name = std::to_string(big) + "^2 p1";
            scenes.push_back({"exact",
                              bigSi,
                              bigOpt,
                              bigOpt,
                              {tp::bench::upscaledQuery(tp::bench::paperQueries2d()[0], map->width(), map->height(),
                                                        big, name.c_str())},
                              bigMap->size()});
        }
        return scenes;
    }

    const Case *textbookOf(const std::vector<Case> &cases, const Case &c)
    {
        for (const auto &t : cases)
            if (!t.planner && t.query == c.query && t.model == c.model)
                return &t;
        return nullptr;
    }

    void print(const std::vector<Case> &cases, int runs)
    {
        std::printf(
            "solve() times: median of %d timed solves per case (each after an untimed one), round robin over "
            "all cases; RRT*: one run each, seed 1; x_textbook = time / the textbook Dijkstra's on the same "
            "query in this run\n",
            runs);
        std::printf("%-11s %-6s %-17s %12s %11s %10s %11s %10s  %s\n", "query", "model", "planner", "cost", "time_ms",
                    "x_textbook", "expansions", "bytes/cell", "status");
        for (const auto &c : cases)
        {
            const Case *t = textbookOf(cases, c);
            const double m = median(c.ms);
            const double tm = t ? median(t->ms) : 0.0;
            std::printf("%-11s %-6s %-17s %12.4f %11.3f %10.3f %11llu %10.2f  %s\n", c.query.c_str(), c.model.c_str(),
                        c.name.c_str(), c.cost, m, tm > 0.0 ? m / tm : 0.0,
                        static_cast<unsigned long long>(c.expansions), double(c.bytes) / double(c.cells),
                        c.status.c_str());
        }
        std::printf("landmark preprocessing (once per map and objective, in setup()):\n");
        for (const auto &c : cases)
        {
            const auto *g = dynamic_cast<const tp::ompl_ext::GridPlanner *>(c.planner.get());
            if (g && g->landmarkBytes() > 0 &&
                &c == &*std::find_if(cases.begin(), cases.end(), [&](const Case &o) { return o.planner == c.planner; }))
                std::printf("%-6s %-11s %-17s %10.3f s %10.2f bytes/cell\n", c.model.c_str(), c.query.c_str(),
                            c.name.c_str(), g->landmarkSeconds(), double(g->landmarkBytes()) / double(c.cells));
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::string dir = argc > 1 ? argv[1] : "../shared/paper";
    const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 9;
    const double rrtSeconds = argc > 3 ? std::max(0.0, std::atof(argv[3])) : 20.0;
    const int big = argc > 4 ? std::max(0, std::atoi(argv[4])) : 0;
    const int landmarks = argc > 5 ? std::max(0, std::atoi(argv[5])) : 16;
    if (!std::ifstream(dir + "/maps/70933_weighted.png"))
    {
        std::printf(
            "search_report: %s/maps/70933_weighted.png not found; skipped (give the paper folder as first "
            "argument)\n",
            dir.c_str());
        return 0;
    }
    ompl::RNG::setSeed(1);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto scenes = paperScenes(dir, big);
    std::vector<Case> cases;
    for (const auto &s : scenes)
        addCases(cases, s, landmarks, rrtSeconds);
    for (int r = 0; r <= runs; ++r)  // run 0: the untimed warm-up round
        for (auto &c : cases)
            if (c.roundRobin)
            {
                if (r > 0)
                    c.solveOnce(false);
                c.solveOnce(r > 0);
            }
    for (auto &c : cases)
        if (!c.roundRobin)
            c.solveOnce(true);
    print(cases, runs);
    return 0;
}
