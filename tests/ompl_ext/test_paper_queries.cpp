// The paper's 2D queries on its weighted road map, paper legend and step model: the optimum the
// paper's Dijkstra found (it prints these plus w(start); ../shared/paper/README.md).
#include <terraplan/maps/Legend.h>
#include <terraplan/maps/RoadMapIO.h>
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/util/Console.h>

#include <gtest/gtest.h>

namespace to = terraplan::objectives;

namespace
{
    /** A paper query and its figures: printed = the paper's Dijkstra column = optimum + w(start). */
    struct PaperQuery
    {
        int sx, sy, gx, gy;
        double optimum, printed;
    };

    /** GridDijkstra and GridAStar reach each optimum exactly in the paper's step model. */
    void expectPaperOptima(const terraplan::maps::RoadMapPtr &map, const std::vector<PaperQuery> &queries)
    {
        for (const auto &q : queries)
            for (int which = 0; which < 2; ++which)
            {
                terraplan::test::PlanningProblem p(map, to::CostModel::PAPER, q.sx + 0.5, q.sy + 0.5, q.gx + 0.5,
                                                   q.gy + 0.5);
                ompl::base::PlannerPtr planner;
                if (which == 0)
                    planner = std::make_shared<terraplan::ompl_ext::GridDijkstra>(p.si);
                else
                    planner = std::make_shared<terraplan::ompl_ext::GridAStar>(p.si);
                planner->setProblemDefinition(p.pdef);
                ASSERT_EQ(planner->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
                const double cost = p.solutionCost();
                EXPECT_NEAR(cost, q.optimum, 1e-6) << planner->getName() << " from " << q.sx << "," << q.sy;
                EXPECT_NEAR(cost + map->weight(q.sx, q.sy), q.printed, 1e-6);
            }
    }
}  // namespace

TEST(PaperQueries, TwoDimensionalOptimaInThePaperModel)
{
    const std::string dir = terraplan::test::paperDir();
    if (dir.empty())
        GTEST_SKIP() << "../shared/paper not found (set TERRAPLAN_PAPER_DIR); paper queries skipped";
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto map = std::make_shared<terraplan::maps::RoadMap>(
        terraplan::maps::loadColourMap(dir + "/maps/70933_weighted.png", terraplan::maps::Legend::paper()));
    // printed = the paper's Dijkstra column (results/2D_Results{1,2,4}.csv) = optimum + w(start)
    expectPaperOptima(map, {{82, 176, 736, 478, 2469.8, 2470.8},
                            {590, 43, 679, 689, 910.8, 911.8},
                            {173, 414, 931, 195, 12392.0, 12492.0}});
}

TEST(PaperQueries, ThreeDimensionalOptimaWithTheGreyLegend)
{
    // The paper's "3D" cost is a legend on its grey elevation raster (grey < 80 -> 1, else 100),
    // restricted to the road mask, scored in the step model.
    const std::string dir = terraplan::test::paperDir();
    if (dir.empty())
        GTEST_SKIP() << "../shared/paper not found (set TERRAPLAN_PAPER_DIR); paper queries skipped";
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto legend = terraplan::maps::Legend::fromFile(TERRAPLAN_SOURCE_DIR "/legends/paper_grey80.legend");
    const auto grey = terraplan::maps::loadColourMap(dir + "/maps/70934_graymask.jpg", legend);
    const auto map =
        std::make_shared<terraplan::maps::RoadMap>(terraplan::maps::applyMask(grey, dir + "/maps/70934_mask.png"));
    // printed = the paper's Dijkstra column (results/3D_Results{1,2,3}.csv) = optimum + w(start)
    expectPaperOptima(
        map,
        {{670, 579, 646, 29, 804.6, 805.6}, {725, 640, 587, 124, 6085.8, 6185.8}, {588, 920, 644, 27, 1604.2, 1704.2}});
}
