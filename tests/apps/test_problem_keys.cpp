// The one table of problem keys (apps/ProblemKeys.h) that `plan` options and bench's [problem]
// keys are both made from: every key works in both commands, and bench reads each value as before.

#include "apps/ProblemKeys.h"
#include "tests/support/CliRunner.h"
#include "tests/support/JsonReader.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

using terraplan::apps::ProblemKey;
using terraplan::apps::problemKeys;
using terraplan::apps::ProblemValueKind;
using terraplan::test::runCli;

namespace
{
    /** A value each kind of key takes (what it names need not exist). */
    std::string sampleValue(ProblemValueKind kind)
    {
        switch (kind)
        {
            case ProblemValueKind::PATH:
                return "no_such_file.png";
            case ProblemValueKind::LEGEND:
                return "paper";
            case ProblemValueKind::COST:
                return "exact";
            case ProblemValueKind::CELLS:
                return "100";
            case ProblemValueKind::WARP:
                return "none";
            case ProblemValueKind::VEHICLE:
                return "car";
            default:
                return "1";
        }
    }

    /** bench's error for a config whose [problem] has just "KEY = VALUE". */
    std::string benchError(const std::string &key, const std::string &value)
    {
        const std::string cfg =
            terraplan::test::writeTextFile("problem_key.cfg", "[problem]\n" + key + " = " + value + "\n");
        return runCli(TERRAPLAN_BINARY, {"bench", cfg}).err;
    }

    /** plan's error for a query and just "--KEY VALUE". */
    std::string planError(const std::string &key, const std::string &value)
    {
        return runCli(TERRAPLAN_BINARY, {"plan", "--start", "1,1", "--goal", "2,2", "--" + key, value}).err;
    }

    bool has(const std::string &text, const std::string &needle)
    {
        return text.find(needle) != std::string::npos;
    }
}  // namespace

TEST(ProblemKeys, EveryKeyIsAcceptedByBothPlanAndBench)
{
    // What each command says of a key it does not know (so that the checks below can fail).
    EXPECT_TRUE(has(planError("no-such-key", "1"), "unrecognised option")) << planError("no-such-key", "1");
    EXPECT_TRUE(has(benchError("no_such_key", "1"), "[problem] no_such_key: unknown key"));
    for (const auto &key : problemKeys())
    {
        SCOPED_TRACE(key.ini);
        const std::string value = sampleValue(key.kind);
        const std::string plan = planError(key.cli, value);
        EXPECT_FALSE(has(plan, "unrecognised")) << plan;
        EXPECT_FALSE(has(plan, std::string("'--") + key.cli + "' is invalid")) << plan;  // nothing wrong with it
        const std::string bench = benchError(key.ini, value);
        EXPECT_FALSE(has(bench, "unknown key")) << bench;
        EXPECT_FALSE(has(bench, std::string("] ") + key.ini + ":")) << bench;  // nothing wrong with the key
    }
}

TEST(ProblemKeys, BothHelpsNameEveryKey)
{
    const auto plan = runCli(TERRAPLAN_BINARY, {"plan", "--help"});
    const auto bench = runCli(TERRAPLAN_BINARY, {"bench", "--help"});
    ASSERT_EQ(plan.code, 0) << plan.err;
    ASSERT_EQ(bench.code, 0) << bench.err;
    for (const auto &key : problemKeys())
    {
        EXPECT_TRUE(has(plan.out, std::string("--") + key.cli + " ")) << key.cli << " not in:\n" << plan.out;
        EXPECT_TRUE(has(bench.out, key.ini)) << key.ini << " not in:\n" << bench.out;
    }
}

TEST(ProblemKeys, EveryNumberKeyRefusesTextNamingItsKeyInBothCommands)
{
    for (const auto &key : problemKeys())
    {
        if (key.kind != ProblemValueKind::NUMBER && key.kind != ProblemValueKind::FLOAT &&
            key.kind != ProblemValueKind::CELLS && key.kind != ProblemValueKind::CELL)
            continue;
        SCOPED_TRACE(key.ini);
        const std::string plan = planError(key.cli, "abc");
        EXPECT_TRUE(has(plan, std::string("--") + key.cli)) << plan;
        const std::string bench = benchError(key.ini, "abc");
        EXPECT_TRUE(has(bench, std::string(":2: [problem] ") + key.ini + ": 'abc' is not a")) << bench;
    }
}

TEST(ProblemKeys, NamesAreUniqueAndEachDialectSpellsItsOwnWay)
{
    std::set<std::string> ini, cli;
    for (const auto &key : problemKeys())
    {
        EXPECT_TRUE(ini.insert(key.ini).second) << key.ini;
        EXPECT_TRUE(cli.insert(key.cli).second) << key.cli;
        // plan --cell-size, bench cell_size.
        std::string dashed = key.ini;
        for (char &c : dashed)
            if (c == '_')
                c = '-';
        EXPECT_EQ(dashed, key.cli);
        EXPECT_NE(std::string(key.help), "") << key.ini;
        EXPECT_EQ(terraplan::apps::findIniProblemKey(key.ini), &key);
    }
    EXPECT_EQ(terraplan::apps::findIniProblemKey("cell-size"), nullptr);
    // As bench's "unknown key" message has always listed them (roads is mask's synonym).
    EXPECT_EQ(terraplan::apps::iniProblemKeyList(),
              "map, legend, mask, weights, weight, nodata, cell_size, dem, "
              "z_scale, z_offset, k_up, k_down, max_grade, max_cells, cost, warp, vehicle");
}

TEST(ProblemKeys, BenchReadsValuesRelativeToTheConfigAndChecksThem)
{
    using terraplan::apps::iniProblemValue;
    const auto &key = [](const char *ini) -> const ProblemKey & { return *terraplan::apps::findIniProblemKey(ini); };
    EXPECT_EQ(std::get<std::string>(iniProblemValue(key("map"), "a/b.png", "cfg")), "cfg/a/b.png");
    EXPECT_EQ(std::get<std::string>(iniProblemValue(key("dem"), "/abs/d.tif", "cfg")), "/abs/d.tif");
    EXPECT_EQ(std::get<std::string>(iniProblemValue(key("legend"), "paper", "cfg")), "paper");
    EXPECT_EQ(std::get<std::string>(iniProblemValue(key("legend"), "l.txt", "cfg")), "cfg/l.txt");
    EXPECT_EQ(std::get<terraplan::maps::CellSize>(iniProblemValue(key("cell_size"), "0.5", "")),
              terraplan::maps::CellSize(0.5));
    EXPECT_EQ(std::get<terraplan::maps::CellSize>(iniProblemValue(key("cell_size"), "0.59,0.55", "")),
              terraplan::maps::CellSize(0.59, 0.55));
    EXPECT_EQ(std::get<float>(iniProblemValue(key("weight"), "2.5", "")), 2.5f);
    EXPECT_EQ(std::get<std::uint64_t>(iniProblemValue(key("max_cells"), "4096", "")), 4096u);
    const auto message = [&](const char *ini, const std::string &text)
    {
        try
        {
            iniProblemValue(key(ini), text, "");
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(message("z_scale", "nan"), "'nan' is not a number");  // plan passes nan on (to be refused)
    EXPECT_EQ(message("k_up", "inf"), "'inf' is not a number");
    EXPECT_EQ(message("max_cells", "0"), "'0' is not a whole number from 1 to 4294967295");
    EXPECT_EQ(message("max_cells", "-1"), "'-1' is not a whole number from 1 to 4294967295");
    EXPECT_EQ(message("cost", "fast"), "'fast' is not exact, paper or slope");
    EXPECT_EQ(message("cost", "slope"), "(no error)");
    EXPECT_EQ(message("cell_size", "1,2,3"), "'1,2,3' is not a cell size (DX or DX,DY, each a number > 0 [m])");
}

TEST(ProblemKeys, EachKeySetsItsField)
{
    terraplan::apps::ProblemSpec spec;
    const terraplan::apps::IniPlace place{"x.cfg", "problem"};  // the section; the line comes with the key
    for (const auto &key : problemKeys())
        terraplan::apps::readIniProblemKey(place, key, {key.ini, sampleValue(key.kind), 1}, "", spec);
    EXPECT_EQ(spec.map.map, "no_such_file.png");
    EXPECT_EQ(spec.map.legend, "paper");
    EXPECT_EQ(spec.map.mask, "no_such_file.png");
    EXPECT_EQ(spec.map.weights, "no_such_file.png");
    EXPECT_EQ(spec.map.weight, 1.f);
    EXPECT_EQ(spec.map.noData, 1.0);
    EXPECT_EQ(spec.map.cellSize, terraplan::maps::CellSize(1.0));
    EXPECT_EQ(spec.dem, "no_such_file.png");
    EXPECT_EQ(spec.map.limits.maxCells, 100u);
    EXPECT_EQ(spec.cost, "exact");
    EXPECT_EQ(spec.vehicle.name, "car");
    // The same again with other numbers, for the fields that had 1 as their default.
    for (const char *ini : {"z_scale", "z_offset", "k_up", "k_down", "max_grade"})
        terraplan::apps::readIniProblemKey(place, *terraplan::apps::findIniProblemKey(ini), {ini, "0.25", 1}, "", spec);
    EXPECT_EQ(spec.demOptions.zScale, 0.25);
    EXPECT_EQ(spec.demOptions.zOffset, 0.25);
    EXPECT_EQ(spec.slope.kUp, 0.25);
    EXPECT_EQ(spec.slope.kDown, 0.25);
    EXPECT_EQ(spec.slope.maxGrade, 0.25);
    // OMPL.app's objective after a cost: they must agree.
    try
    {
        terraplan::apps::readIniProblemKey(place, *terraplan::apps::findIniProblemKey("cost"),
                                           {"objective", "paper", 3}, "", spec);
        FAIL() << "no throw";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "x.cfg:3: [problem] objective: cost and objective disagree");
    }
}

TEST(ProblemKeys, CellSizeIsOneOrTwoPositiveNumbers)
{
    using terraplan::apps::parseCellSize;
    using terraplan::maps::CellSize;
    EXPECT_EQ(parseCellSize("2"), CellSize(2.0));
    EXPECT_TRUE(parseCellSize("2")->isSquare());
    EXPECT_EQ(parseCellSize("0.59,0.55"), CellSize(0.59, 0.55));
    EXPECT_EQ(parseCellSize("1e-3,30"), CellSize(0.001, 30.0));
    for (const char *bad :
         {"", "0", "-1", "nan", "inf", "1,", ",1", "1,2,3", "1,0", "0,1", "1,-2", "1;2", "a,b", "1,nan"})
        EXPECT_FALSE(parseCellSize(bad)) << "'" << bad << "'";
}

TEST(ProblemKeys, BadCellSizesAreRefusedInOneLineByBothCommands)
{
    for (const std::string bad : {"0", "-1", "nan", "1,2,3", "1,"})
    {
        SCOPED_TRACE(bad);
        const std::string plan = planError("cell-size", bad);
        EXPECT_TRUE(has(plan, "--cell-size '" + bad + "' is not a cell size (DX or DX,DY")) << plan;
        EXPECT_EQ(plan.find('\n'), plan.size() - 1) << plan;  // one line
        const std::string bench = benchError("cell_size", bad);
        EXPECT_TRUE(has(bench, ":2: [problem] cell_size: '" + bad + "' is not a cell size")) << bench;
        EXPECT_EQ(bench.find('\n'), bench.size() - 1) << bench;
    }
}

TEST(ProblemKeys, CellSizeReachesTheCostsOfPlan)
{
    // Weight 1 everywhere, no georeference: with --cell-size 1,2 a column is 1 m and a row 2 m.
    const std::string map =
        terraplan::test::writeFloatTiff("uniform_for_cell_size.tif", 12, 8, std::vector<float>(12 * 8, 1.f));
    const auto figure =
        [&](const std::string &cell, const std::string &goal, const std::string &model, const std::string &name)
    {
        const auto r = runCli(TERRAPLAN_BINARY, {"plan", "--map", map, "--start", "1,1", "--goal", goal, "--planner",
                                                 "GridDijkstra", "--cost", model, "--cell-size", cell, "--json"});
        EXPECT_EQ(r.code, 0) << r.err;
        return std::stod(terraplan::test::parseJsonObject(r.out)[name]);
    };
    EXPECT_NEAR(figure("1,2", "1,6", "exact", "cost"), 5 * 2.0, 1e-7);  // 5 rows north-south
    EXPECT_NEAR(figure("1,2", "6,1", "exact", "cost"), 5 * 1.0, 1e-7);  // 5 columns east-west
    EXPECT_NEAR(figure("1,2", "6,6", "exact", "cost"), 5 * std::sqrt(5.0), 1e-7);
    EXPECT_NEAR(figure("2", "6,1", "exact", "cost"), 5 * 2.0, 1e-7);
    // The step model stays unitless: 5 diagonal steps of 1.4 whatever the cell.
    EXPECT_NEAR(figure("1,2", "6,6", "paper", "paper_cost"), 5 * 1.4, 1e-7);
    EXPECT_NEAR(figure("3,0.5", "6,6", "paper", "paper_cost"), 5 * 1.4, 1e-7);
}
