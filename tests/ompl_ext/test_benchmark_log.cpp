// readBenchmarkLog against OMPL's own writer: a Benchmark's record, saved and read back, is the
// same record; malformed logs fail naming the file and line.
#include <terraplan/ompl_ext/BenchmarkGlue.h>
#include <terraplan/ompl_ext/BenchmarkLog.h>
#include <terraplan/ompl_ext/GridDijkstra.h>
#include "tests/support/PlanningProblem.h"
#include "tests/support/TestRasters.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>

using terraplan::test::PlanningProblem;

namespace
{
    std::string failureOf(const std::string &text)
    {
        const std::string path = terraplan::test::writeTextFile("bad.log", text);
        try
        {
            terraplan::ompl_ext::readBenchmarkLog(path);
        }
        catch (const std::runtime_error &e)
        {
            return e.what();
        }
        return "(no error)";
    }

    /** A Benchmark "tiny" on a 10 x 4 map, corner to corner, of GridDijkstra and \e T, with the
        experiment property map = \e map. */
    template <class T>
    struct TinyBenchmark
    {
        PlanningProblem p{terraplan::test::mapFromArt({"..........", ".####.....", "..........", "....2222.."}),
                          terraplan::objectives::CostModel::EXACT,
                          0.5,
                          0.5,
                          9.5,
                          3.5};
        ompl::geometric::SimpleSetup ss{p.si};
        ompl::tools::Benchmark bench{ss, "tiny"};

        explicit TinyBenchmark(const std::string &map)
        {
            bench.addExperimentParameter("map", "VARCHAR", map);
            bench.addPlanner(std::make_shared<terraplan::ompl_ext::GridDijkstra>(p.si));
            bench.addPlanner(std::make_shared<T>(p.si));
            ss.setStartAndGoalStates(
                ompl::base::ScopedState<>(p.si->getStateSpace(), p.pdef->getStartState(0)),
                ompl::base::ScopedState<>(p.si->getStateSpace(),
                                          p.pdef->getGoal()->as<ompl::base::GoalState>()->getState()));
            ss.setOptimizationObjective(p.opt);
        }
    };
}  // namespace

TEST(BenchmarkLog, ReadsBackWhatOmplWrites)
{
    TinyBenchmark<ompl::geometric::RRTConnect> tiny("art");
    auto &bench = tiny.bench;
    terraplan::ompl_ext::recordRunProperties(
        bench, [](const ompl::base::PlannerPtr &, ompl::tools::Benchmark::RunProperties &run)
        { run["path cost REAL"] = "12.5"; });
    bench.benchmark(ompl::tools::Benchmark::Request(0.2, 1024, 3, 0.05, false, false, false));
    const std::string path = terraplan::test::tempDir() + "/tiny.log";
    terraplan::ompl_ext::saveBenchmarkLog(bench, path);

    const auto &written = bench.getRecordedExperimentData();
    const auto read = terraplan::ompl_ext::readBenchmarkLog(path);
    EXPECT_EQ(read.name, "tiny");
    EXPECT_EQ(read.runCount, 3u);
    EXPECT_DOUBLE_EQ(read.maxTime, 0.2);
    ASSERT_EQ(read.planners.size(), written.planners.size());
    for (std::size_t i = 0; i < read.planners.size(); ++i)
    {
        const auto &w = written.planners[i];
        const auto &r = read.planners[i];
        EXPECT_EQ(r.name, w.name);
        EXPECT_EQ(r.common, w.common);
        ASSERT_EQ(r.runs.size(), 3u);
        for (std::size_t k = 0; k < r.runs.size(); ++k)
        {
            // OMPL writes every property; empty values are left out of the record read back.
            auto expected = w.runs[k];
            for (auto it = expected.begin(); it != expected.end();)
                it = it->second.empty() ? expected.erase(it) : std::next(it);
            EXPECT_EQ(r.runs[k], expected) << r.name << " run " << k;
            EXPECT_EQ(r.runs[k].at("path cost REAL"), "12.5");
        }
    }
}

TEST(BenchmarkLog, MalformedLogsNameTheFileAndLine)
{
    EXPECT_NE(failureOf("hello\n").find("bad.log: line 1: 'hello' is not 'Experiment <name>'"), std::string::npos)
        << failureOf("hello\n");
    const std::string head =
        "OMPL version 1.5.2\nExperiment e\nRunning on h\n<<<|\nx\n|>>>\n1 is the random seed\n"
        "1 seconds per run\n10 MB per run\n1 runs per planner\n0.1 seconds spent\n"
        "1 enum type\nstatus|a|b\n";
    EXPECT_NE(failureOf(head + "two planners\n").find("line 14: 'two planners' is not '<count> planners'"),
              std::string::npos)
        << failureOf(head + "two planners\n");
    EXPECT_NE(failureOf(head + "1 planners\np\n0 common properties\n1 properties for each run\ntime REAL\n1 runs\n")
                  .find("ends early"),
              std::string::npos);
    EXPECT_NE(failureOf(head + "1 planners\np\n0 common properties\n2 properties for each run\na\nb\n1 runs\n1; \n.\n")
                  .find("fewer values"),
              std::string::npos);
    EXPECT_NE(failureOf("").find("bad.log: line 0: ends early"), std::string::npos) << failureOf("");
}

TEST(BenchmarkLog, OurWriterWritesWhatOmplWrites)
{
    // OMPL's own writer is the reference: writeBenchmarkLog's text is Benchmark::saveResultsToStream's,
    // with the two names it fills in. RRT* reports progress properties.
    TinyBenchmark<ompl::geometric::RRTstar> tiny("art; with a semicolon");
    auto &bench = tiny.bench;
    bench.benchmark(ompl::tools::Benchmark::Request(0.2, 1024, 2, 0.05, false, false, false));
    std::ostringstream omplText;
    ASSERT_TRUE(bench.saveResultsToStream(omplText));
    std::string expected = omplText.str();
    const std::string version = "OMPL version \n";
    ASSERT_EQ(expected.find(version), 0u) << "Debian's OMPL_VERSION is no longer empty: drop the fix";
    expected.replace(0, version.size(), "OMPL version " + terraplan::ompl_ext::omplVersion() + "\n");
    const std::string abort = "|Crash|Unknown status\n";
    ASSERT_NE(expected.find(abort), std::string::npos);
    expected.replace(expected.find(abort), abort.size(), "|Crash|Aborted\n");
    ASSERT_NE(expected.find("progress properties for each run"), std::string::npos);

    const std::string path = terraplan::test::tempDir() + "/ours.log";
    terraplan::ompl_ext::writeBenchmarkLog(bench.getRecordedExperimentData(), path);
    std::ifstream in(path, std::ios::binary);
    const std::string ours((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(ours, expected);
}
