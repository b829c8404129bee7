// Path simplification on a weighted road map: the cost under the objective of each planner's
// path, then after OMPL's default simplifier (SimpleSetup's: a PathSimplifier by length, what
// ompl::tools::Benchmark runs with Request::simplify), after OMPL's PathSimplifier given the
// objective (simplifyMax), and after ompl_ext::simplifyWithObjective. RRT* runs a fixed number of
// iterations from a fixed seed, so the figures are the same on any machine. Prints figures;
// asserts nothing.
//
// usage: simplify_bench [MAP LEGEND SX SY GX GY] [SEED] [ITERATIONS]
//        (defaults: maps/data/demo_roads.png, its legend, the demo's across_river query 8,30 ->
//        190,30, seed 1, 20000 RRT* iterations)
#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/objectives/RoadCostObjective.h>
#include <terraplan/ompl_ext/PathSimplification.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include <terraplan/state_spaces/RasterProblem.h>
#include <terraplan/state_spaces/RoadSpace.h>

#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <memory>
#include <string>

#ifndef TERRAPLAN_SOURCE_DIR
#define TERRAPLAN_SOURCE_DIR "."
#endif

int main(int argc, char **argv)
{
    namespace tp = terraplan;
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    const std::string src = TERRAPLAN_SOURCE_DIR;
    const std::string mapFile = argc > 6 ? argv[1] : src + "/maps/data/demo_roads.png";
    const std::string legendFile = argc > 6 ? argv[2] : src + "/maps/data/demo_roads.legend";
    const double sx = argc > 6 ? std::stod(argv[3]) : 8, sy = argc > 6 ? std::stod(argv[4]) : 30;
    const double gx = argc > 6 ? std::stod(argv[5]) : 190, gy = argc > 6 ? std::stod(argv[6]) : 30;
    const unsigned seed = argc > 7 ? std::stoul(argv[7]) : 1u;
    const unsigned iterations = argc > 8 ? std::stoul(argv[8]) : 20000u;
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);

    const auto map =
        std::make_shared<tp::maps::RoadMap>(tp::maps::loadColourMap(mapFile, tp::maps::Legend::fromFile(legendFile)));
    const auto si = tp::state_spaces::makeRoadSpaceInformation(map);
    const auto opt = std::make_shared<tp::objectives::RoadCostObjective>(si, map, tp::objectives::CostModel::EXACT);
    std::printf("%s (%g,%g) -> (%g,%g), seed %u, RRT* %u iterations; cost under the objective (states)\n",
                mapFile.c_str(), sx, sy, gx, gy, seed, iterations);
    std::printf("%-12s %22s %22s %22s %22s\n", "planner", "planned", "OMPL default (length)", "OMPL, objective",
                "simplifyWithObjective");
    for (const std::string name : {"GridAStar", "RRTstar"})
    {
        // Integer pixel coordinates mean the cell centre.
        const auto pdef = tp::state_spaces::makeRasterProblem(si, sx + 0.5, sy + 0.5, gx + 0.5, gy + 0.5, opt);
        auto planner = tp::ompl_ext::PlannerRegistry::instance().allocate(name, si);
        if (name == "RRTstar")
            tp::ompl_ext::applySettings(*planner, {"range=20"});  // as maps/demo.cfg
        planner->setProblemDefinition(pdef);
        planner->setup();
        ob::IterationTerminationCondition count(iterations);
        if (planner->solve(count) != ob::PlannerStatus::EXACT_SOLUTION)
        {
            std::printf("%-12s no exact solution\n", name.c_str());
            continue;
        }
        const auto &planned = *pdef->getSolutionPath()->as<og::PathGeometric>();
        og::PathGeometric byLength(planned), withObjective(planned), ours(planned);
        og::PathSimplifier(si, pdef->getGoal()).simplifyMax(byLength);
        og::PathSimplifier(si, pdef->getGoal(), opt).simplifyMax(withObjective);
        tp::ompl_ext::simplifyWithObjective(ours, opt, ob::plannerNonTerminatingCondition(), pdef->getGoal());
        const auto cell = [&](const og::PathGeometric &p)
        {
            char text[64];
            std::snprintf(text, sizeof text, "%.2f (%zu)", p.cost(opt).value(), p.getStateCount());
            return std::string(text);
        };
        std::printf("%-12s %22s %22s %22s %22s\n", name.c_str(), cell(planned).c_str(), cell(byLength).c_str(),
                    cell(withObjective).c_str(), cell(ours).c_str());
    }
    return 0;
}
