// GridAnyAngle against GridDijkstra on the paper's queries, exact model: the 2D road map 70933
// (line integral) and the 3D scene 70934 (weighted slope). Both planners solve each query in
// turn (interleaved, round robin over all cases); medians of the solve() times, their ratio,
// the costs (GridAnyAngle's against the lattice optimum and, in 2D, RRT*'s 20 s costs of issue
// 15, seed 1). Prints figures; asserts nothing.
//
// usage: anyangle_bench [PAPER_DIR] [RUNS] [NAME=VALUE ...]   (PAPER_DIR defaults to
// ../shared/paper, RUNS to 7 (at least 5); NAME=VALUE: GridAnyAngle parameters, e.g. rounds=3)
#include "bench/PaperScenes.h"
#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/ompl_ext/GridAnyAngle.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/state_spaces/RoadSpace.h>

#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
    namespace tp = terraplan;
    namespace ob = ompl::base;

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /** One planner on one query, set up once, solved many times. */
    struct Run
    {
        ob::PlannerPtr planner;
        ob::ProblemDefinitionPtr pdef;
        std::vector<double> ms;
        double cost{-1.0};
        std::size_t states{0};

        void solveOnce(const ob::OptimizationObjectivePtr &opt)
        {
            planner->clear();
            pdef->clearSolutionPaths();
            const auto t0 = std::chrono::steady_clock::now();
            planner->solve(ob::timedPlannerTerminationCondition(60.0));
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            const auto path = pdef->getSolutionPath();
            cost = path ? path->cost(opt).value() : -1.0;
            states = path ? path->as<ompl::geometric::PathGeometric>()->getStateCount() : 0;
        }
    };

    /** A query: GridDijkstra and GridAnyAngle on it, and the reference cost (RRT* 20 s) if any. */
    struct Case
    {
        std::string query, model;
        ob::OptimizationObjectivePtr opt;
        Run dijkstra, anyAngle;
        double rrtStar{NAN};
    };

    Case makeCase(const tp::bench::PaperQuery &q, const char *model, const ob::SpaceInformationPtr &si,
                  const ob::OptimizationObjectivePtr &opt, double rrtStar,
                  const std::vector<std::pair<std::string, std::string>> &settings)
    {
        Case c;
        c.query = q.name;
        c.model = model;
        c.opt = opt;
        c.rrtStar = rrtStar;
        c.dijkstra.planner = std::make_shared<tp::ompl_ext::GridDijkstra>(si);
        c.anyAngle.planner = std::make_shared<tp::ompl_ext::GridAnyAngle>(si);
        for (const auto &kv : settings)
            if (!c.anyAngle.planner->params().setParam(kv.first, kv.second))
            {
                std::fprintf(stderr, "anyangle_bench: GridAnyAngle rejects %s=%s\n", kv.first.c_str(),
                             kv.second.c_str());
                std::exit(2);
            }
        for (Run *r : {&c.dijkstra, &c.anyAngle})
        {
            r->pdef = tp::bench::paperProblem(si, opt, q);
            r->planner->setProblemDefinition(r->pdef);
            r->planner->setup();
        }
        return c;
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::string dir = argc > 1 ? argv[1] : "../shared/paper";
    const int runs = argc > 2 ? std::max(5, std::atoi(argv[2])) : 7;
    std::vector<std::pair<std::string, std::string>> settings;
    for (int k = 3; k < argc; ++k)
    {
        const std::string a = argv[k];
        const std::size_t eq = a.find('=');
        if (eq == std::string::npos)
        {
            std::fprintf(stderr, "anyangle_bench: '%s' is not NAME=VALUE\n", a.c_str());
            return 2;
        }
        settings.emplace_back(a.substr(0, eq), a.substr(eq + 1));
    }
    const std::string map2d = dir + "/maps/70933_weighted.png";
    if (!std::ifstream(map2d))
    {
        std::printf("anyangle_bench: %s not found; skipped (give the paper folder as first argument)\n", map2d.c_str());
        return 0;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::vector<Case> cases;
    const auto map = std::make_shared<tp::maps::RoadMap>(tp::maps::loadColourMap(map2d, tp::maps::Legend::paper()));
    const auto si = tp::state_spaces::makeRoadSpaceInformation(map);
    const auto opt = std::make_shared<tp::objectives::RoadCostObjective>(si, map, tp::objectives::CostModel::EXACT);
    opt->latticeView();
    const double rrt[3] = {2302.3, 870.0, 11803.1};  // issue 15: RRT* 20 s, seed 1
    const auto q2 = tp::bench::paperQueries2d();
    for (std::size_t k = 0; k < q2.size(); ++k)
        cases.push_back(makeCase(q2[k], "exact", si, opt, rrt[k], settings));
    const auto terrain = tp::bench::paperTerrain(dir);
    for (const auto &q : tp::bench::paperQueries3d())
        cases.push_back(makeCase(q, "slope", terrain.si, terrain.objective, NAN, settings));

    // Interleaved: every run solves every case with both planners, one after the other.
    for (int r = 0; r < runs; ++r)
        for (auto &c : cases)
        {
            c.dijkstra.solveOnce(c.opt);
            c.anyAngle.solveOnce(c.opt);
        }

    std::printf("%d runs per planner and query, interleaved (GridDijkstra then GridAnyAngle), median solve()\n", runs);
    std::printf("%-10s %-6s %12s %12s %9s %10s %10s %7s %9s %12s %7s\n", "query", "model", "lattice", "any-angle",
                "gain_%", "rrt*_20s", "dijk_ms", "aa_ms", "time_x", "evaluations", "states");
    for (const auto &c : cases)
    {
        const double td = median(c.dijkstra.ms), ta = median(c.anyAngle.ms);
        const auto *aa = static_cast<const tp::ompl_ext::GridAnyAngle *>(c.anyAngle.planner.get());
        std::printf("%-10s %-6s %12.2f %12.2f %9.2f %10.1f %10.2f %7.2f %9.2f %12llu %7zu\n", c.query.c_str(),
                    c.model.c_str(), c.dijkstra.cost, c.anyAngle.cost,
                    100.0 * (1.0 - c.anyAngle.cost / c.dijkstra.cost), c.rrtStar, td, ta, ta / td,
                    static_cast<unsigned long long>(aa->segmentEvaluations()), c.anyAngle.states);
    }
    std::printf("(lattice: GridDijkstra's cost; gain: any-angle below it; time_x: GridAnyAngle / GridDijkstra time)\n");
    return 0;
}
