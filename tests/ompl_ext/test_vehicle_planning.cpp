// Planning for a vehicle (issue 14) at the library level: the grid planners refuse SE(2)
// problems with one clear message; a road narrower than the car; a hairpin tighter than its
// turning radius (Dubins cannot, Reeds-Shepp reverses); the planner contract over SE(2); every
// registered planner on a small vehicle problem without a process crash.
#include <terraplan/ompl_ext/GridAStar.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include <terraplan/ompl_ext/GuardedPlanner.h>
#include <terraplan/ompl_ext/NIACO.h>
#include <terraplan/ompl_ext/PlannerRegistry.h>
#include <terraplan/ompl_ext/StatusReason.h>
#include <terraplan/state_spaces/VehicleModel.h>
#include <terraplan/state_spaces/VehicleStateSpace.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace ss = terraplan::state_spaces;
namespace te = terraplan::ompl_ext;

namespace
{
    /** Collects OMPL's log messages (errors and warnings) while it lives. */
    class LogCapture : public ompl::msg::OutputHandler
    {
    public:
        LogCapture() : previous_(ompl::msg::getOutputHandler()), level_(ompl::msg::getLogLevel())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
        ~LogCapture() override
        {
            ompl::msg::useOutputHandler(previous_);
            ompl::msg::setLogLevel(level_);
        }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level >= ompl::msg::LOG_WARN)
                messages.push_back(text);
        }
        /** How many messages contain \e needle. */
        int count(const std::string &needle) const
        {
            int n = 0;
            for (const auto &m : messages)
                n += m.find(needle) != std::string::npos ? 1 : 0;
            return n;
        }
        std::vector<std::string> messages;

    private:
        ompl::msg::OutputHandler *previous_;
        ompl::msg::LogLevel level_;
    };

    /** A car's SE(2) problem on an open 40 x 20 field of 0.5 m cells (every state valid): from
        (5, 10) east to (35, 10) east. */
    struct OpenFieldProblem
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;

        OpenFieldProblem()
        {
            si = std::make_shared<ob::SpaceInformation>(
                ss::makeVehicleStateSpace(ss::carVehicle(), 40, 20, terraplan::maps::CellSize{0.5, 0.5}));
            si->setStateValidityChecker([](const ob::State *) { return true; });
            si->setup();
            pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::State *start = si->allocState(), *goal = si->allocState();
            ss::VehicleSpace::setPose(start, 5.0, 10.0, 0.0);
            ss::VehicleSpace::setPose(goal, 35.0, 10.0, 0.0);
            pdef->setStartAndGoalStates(start, goal);
            si->freeState(start);
            si->freeState(goal);
        }
    };

    const char *const REFUSAL = "plans for a point robot on the 2D lattice";
}  // namespace

// ---------------------------------------------------------------------------------------------
// The grid planners refuse SE(2)

TEST(VehiclePlanning, GridPlannersRefuseSE2Clearly)
{
    for (const std::string name : {"GridDijkstra", "GridAStar", "NIACO"})
    {
        SCOPED_TRACE(name);
        const OpenFieldProblem p;
        ob::PlannerPtr planner;
        if (name == "GridDijkstra")
            planner = std::make_shared<te::GridDijkstra>(p.si);
        else if (name == "GridAStar")
            planner = std::make_shared<te::GridAStar>(p.si);
        else
            planner = std::make_shared<te::NIACO>(p.si);
        planner->setProblemDefinition(p.pdef);
        {
            const LogCapture log;
            planner->setup();
            EXPECT_FALSE(planner->isSetup());
            ASSERT_EQ(log.messages.size(), 1u);  // one message, and it says what is wrong
            EXPECT_EQ(log.messages[0].find(name + " " + REFUSAL), 0u) << log.messages[0];
            EXPECT_NE(log.messages[0].find("vehicle 'car'"), std::string::npos) << log.messages[0];
            EXPECT_NE(log.messages[0].find("turning radius 5 m"), std::string::npos) << log.messages[0];
            EXPECT_NE(log.messages[0].find("RRTstar"), std::string::npos) << log.messages[0];
        }
        for (int round = 0; round < 2; ++round)  // solve() again, and after clear()
        {
            const LogCapture log;
            const ob::PlannerStatus status = planner->solve(0.2);
            EXPECT_EQ(status, ob::PlannerStatus::INVALID_START);
            EXPECT_EQ(log.messages.size(), 1u);
            EXPECT_EQ(log.count(REFUSAL), 1);
            const auto *explained = dynamic_cast<const te::StatusReason *>(planner.get());
            ASSERT_NE(explained, nullptr);
            EXPECT_EQ(explained->statusReason().find(name + " " + REFUSAL), 0u) << explained->statusReason();
            EXPECT_FALSE(p.pdef->hasSolution());
            planner->clear();
        }
        // Allocated as plan and bench allocate it (GuardedPlanner): the same, no CRASH.
        const LogCapture log;
        const ob::PlannerPtr guarded = te::PlannerRegistry::instance().allocate(name, p.si);
        guarded->setProblemDefinition(p.pdef);
        guarded->setup();
        const ob::PlannerStatus status = guarded->solve(0.2);
        EXPECT_EQ(status, ob::PlannerStatus::INVALID_START);
        EXPECT_EQ(te::unguarded(*guarded).getName(), name);
        const auto *explained = dynamic_cast<const te::StatusReason *>(guarded.get());
        ASSERT_NE(explained, nullptr);
        EXPECT_NE(explained->statusReason().find(REFUSAL), std::string::npos) << explained->statusReason();
        EXPECT_EQ(log.count("crashed"), 0);
    }
}

TEST(VehiclePlanning, GridPlannersStillPlanForThePoint)
{
    // The refusal is for spaces other than the 2D lattice only: a 2D RealVectorStateSpace that is
    // not a raster space is still searched (the OMPL-call fallback), as before.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 8.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::State *a = si->allocState(), *b = si->allocState();
    a->as<ob::RealVectorStateSpace::StateType>()->values[0] = 0.5;
    a->as<ob::RealVectorStateSpace::StateType>()->values[1] = 0.5;
    b->as<ob::RealVectorStateSpace::StateType>()->values[0] = 7.5;
    b->as<ob::RealVectorStateSpace::StateType>()->values[1] = 7.5;
    pdef->setStartAndGoalStates(a, b);
    si->freeState(a);
    si->freeState(b);
    const LogCapture log;
    te::GridDijkstra planner(si);
    planner.setProblemDefinition(pdef);
    EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(pdef->getSolutionPath()->length(), 7.0 * std::sqrt(2.0), 1e-9);  // the diagonal
    EXPECT_EQ(log.count(REFUSAL), 0);
}
