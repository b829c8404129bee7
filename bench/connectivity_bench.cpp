// The lattice connectivity on the paper's three 2D queries (70933_weighted.png, exact model):
// GridDijkstra and GridAStar with connectivity 8, 16 and 32 in one program run, round robin over
// all cases: cost (the objective's cost of the returned path), median solve time, expansions and
// the planner's working memory per cell. Prints figures; asserts nothing.
//
// usage: connectivity_bench [PAPER_DIR] [RUNS] [WARMUP]   (defaults ../shared/paper, 15, 1)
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
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
    namespace tp = terraplan;

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
    }

    /** One planner with one connectivity on one query, set up once and solved many times. */
    struct Case
    {
        std::string query;
        int connectivity{8};
        std::shared_ptr<tp::ompl_ext::GridPlanner> planner;
        ompl::base::ProblemDefinitionPtr pdef;
        ompl::base::OptimizationObjectivePtr opt;
        std::size_t cells{0};
        std::vector<double> ms;
        double cost{-1.0};

        void solveOnce(bool warmUp)
        {
            planner->clear();
            pdef->clearSolutionPaths();
            const auto t0 = std::chrono::steady_clock::now();
            planner->solve(ompl::base::timedPlannerTerminationCondition(30.0));
            if (!warmUp)
                ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            cost = pdef->getSolutionPath() ? pdef->getSolutionPath()->cost(opt).value() : -1.0;
        }
    };
}  // namespace

int main(int argc, char **argv)
{
    const std::string dir = argc > 1 ? argv[1] : "../shared/paper";
    const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 15;
    const int warmup = argc > 3 ? std::max(0, std::atoi(argv[3])) : 1;
    const std::string map2d = dir + "/maps/70933_weighted.png";
    if (!std::ifstream(map2d))
    {
        std::printf("connectivity_bench: %s not found; skipped (give the paper folder as first argument)\n",
                    map2d.c_str());
        return 0;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto map = std::make_shared<tp::maps::RoadMap>(tp::maps::loadColourMap(map2d, tp::maps::Legend::paper()));
    const auto si = tp::state_spaces::makeRoadSpaceInformation(map);
    const auto opt = std::make_shared<tp::objectives::RoadCostObjective>(si, map, tp::objectives::CostModel::EXACT);
    opt->latticeView();
    std::vector<Case> cases;
    for (const auto &q : tp::bench::paperQueries2d())
        for (int n : {8, 16, 32})
            for (int which = 0; which < 2; ++which)
            {
                Case c;
                c.query = q.name;
                c.connectivity = n;
                if (which == 0)
                    c.planner = std::make_shared<tp::ompl_ext::GridDijkstra>(si);
                else
                    c.planner = std::make_shared<tp::ompl_ext::GridAStar>(si);
                c.planner->setConnectivity(n);
                c.pdef = tp::bench::paperProblem(si, opt, q);
                c.opt = opt;
                c.cells = map->size();
                c.planner->setProblemDefinition(c.pdef);
                c.planner->setup();
                cases.push_back(std::move(c));
            }
    // Round robin, each timed solve after the warm-up solves of the same case.
    for (int r = 0; r < runs; ++r)
        for (auto &c : cases)
        {
            for (int k = 0; k < warmup; ++k)
                c.solveOnce(true);
            c.solveOnce(false);
        }
    std::printf(
        "2D queries, exact model; %d runs per case (each after %d untimed), round robin, median; solve() only\n", runs,
        warmup);
    std::printf("%-10s %-13s %4s %12s %9s %10s %12s %8s %10s\n", "query", "planner", "conn", "cost", "vs_8", "time_ms",
                "expansions", "ns/exp", "bytes/cell");
    for (const auto &c : cases)
    {
        double cost8 = c.cost;
        for (const auto &o : cases)
            if (o.query == c.query && o.connectivity == 8 && o.planner->getName() == c.planner->getName())
                cost8 = o.cost;
        const double t = median(c.ms);
        std::printf("%-10s %-13s %4d %12.4f %8.2f%% %10.3f %12llu %8.1f %10.2f\n", c.query.c_str(),
                    c.planner->getName().c_str(), c.connectivity, c.cost, 100.0 * (c.cost / cost8 - 1.0), t,
                    static_cast<unsigned long long>(c.planner->expansions()),
                    1e6 * t / std::max<double>(1.0, double(c.planner->expansions())),
                    double(c.planner->memoryBytes()) / double(c.cells));
    }
    return 0;
}
