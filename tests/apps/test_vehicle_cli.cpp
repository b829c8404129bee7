// `terraplan plan --vehicle` and bench's vehicles, run as a user runs them: vehicle file errors,
// headings, the point's byte-identical CSV, the grid planners' refusal, a car's path file and
// the start whose footprint collides.

#include "tests/support/CliRunner.h"
#include "tests/support/TestRasters.h"

#include <gdal.h>
#include <ogr_api.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using terraplan::test::CliResult;
using terraplan::test::describe;
using terraplan::test::filesIn;
using terraplan::test::readFile;
using terraplan::test::tempDir;
using terraplan::test::writeTextFile;

namespace
{
    CliResult run(const std::string &command, const std::vector<std::string> &args)
    {
        return terraplan::test::runCommand(TERRAPLAN_BINARY, command, args);
    }

    /** A fresh, empty folder for the current test's outputs. */
    std::string outDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        const std::string dir = tempDir() + "/vehicle_" + info->test_suite_name() + "_" + info->name();
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    /** 80 x 40 cells of 0.5 m (40 x 20 m), paper colours: green (weight 1) everywhere but a
        blocked block at columns 40-43, rows 0-9. */
    const std::string &openMap()
    {
        static const std::string path = []
        {
            std::vector<std::uint8_t> px;
            for (int y = 0; y < 40; ++y)
                for (int x = 0; x < 80; ++x)
                {
                    const bool blocked = x >= 40 && x < 44 && y < 10;
                    px.insert(px.end(), {0, static_cast<std::uint8_t>(blocked ? 0 : 255), 0});
                }
            return terraplan::test::writeImage("vehicle_open.png", 80, 40, 3, px);
        }();
        return path;
    }

    std::vector<std::string> mapArgs()
    {
        return {"--map", openMap(), "--legend", "paper", "--cell-size", "0.5"};
    }

    std::vector<std::string> planArgs(std::vector<std::string> extra)
    {
        auto args = mapArgs();
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    }

    std::vector<std::string> lines(const std::string &text)
    {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    }

    std::vector<std::string> fields(const std::string &line)
    {
        std::vector<std::string> out;
        std::istringstream in(line);
        for (std::string f; std::getline(in, f, ',');)
            out.push_back(f);
        return out;
    }
}  // namespace

TEST(VehicleCli, EachVehicleFileErrorIsOneLineExitTwoNothingWritten)
{
    const std::string base = "[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 5\n";
    struct Case
    {
        std::string name, text, expected;
    };
    const Case cases[] = {
        {"nolength.ini", "[vehicle]\nwidth = 2\nturning_radius = 5\n", "nolength.ini: [vehicle] length: missing"},
        {"zerowidth.ini", "[vehicle]\nlength = 4\nwidth = 0\nturning_radius = 5\n",
         "zerowidth.ini:3: [vehicle] width: '0' must be a number > 0"},
        {"noradius.ini", "[vehicle]\nlength = 4\nwidth = 2\n", "noradius.ini: [vehicle] turning_radius: missing"},
        {"negradius.ini", "[vehicle]\nlength = 4\nwidth = 2\nturning_radius = -1\n",
         "negradius.ini:4: [vehicle] turning_radius: '-1' must be between 0.01 and 1e6 m"},
        {"tinyradius.ini", "[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 1e-300\n",
         "tinyradius.ini:4: [vehicle] turning_radius: '1e-300' must be between 0.01 and 1e6 m"},
        {"hugefactor.ini", base + "reverse = true\nreverse_factor = 1e308\n",
         "hugefactor.ini:6: [vehicle] reverse_factor: '1e308' must be a number from 1 to 1000"},
        {"hugelength.ini", "[vehicle]\nlength = 1e300\nwidth = 2\nturning_radius = 5\n",
         "hugelength.ini:2: [vehicle] length: '1e300' must be at most 1000 m"},
        {"zerograde.ini", base + "max_grade = 0\n", "zerograde.ini:5: [vehicle] max_grade: '0' must be a number > 0"},
        {"unknown.ini", base + "wheels = 4\n", "unknown.ini:5: [vehicle] wheels: unknown key"},
        {"badnumber.ini", "[vehicle]\nlength = 4m\nwidth = 2\nturning_radius = 5\n",
         "badnumber.ini:2: [vehicle] length: '4m' is not a number"},
        {"concave.ini", "[vehicle]\nfootprint = 0,0 4,0 2,1 4,2 0,2\nturning_radius = 5\n",
         "concave.ini:2: [vehicle] footprint:"},
        {"factor.ini", base + "reverse = true\nreverse_factor = 0.9\n",
         "factor.ini:6: [vehicle] reverse_factor: '0.9' must be a number from 1 to 1000"},
    };
    for (const auto &c : cases)
    {
        const std::string dir = outDir();
        const std::string file = writeTextFile(c.name, c.text);
        const auto r = run("plan", planArgs({"--vehicle", file, "--start", "10,30,0", "--goal", "70,30,0", "--path",
                                             dir + "/p.csv", "--image", dir + "/p.png"}));
        EXPECT_EQ(r.code, 2) << describe(r);
        EXPECT_EQ(r.out, "") << describe(r);
        const auto err = lines(r.err);
        ASSERT_EQ(err.size(), 1u) << describe(r);
        EXPECT_NE(err[0].find(c.expected), std::string::npos) << c.name << ": " << err[0];
        EXPECT_NE(err[0].find(file), std::string::npos) << err[0];
        EXPECT_TRUE(filesIn(dir).empty()) << c.name;
    }
}

TEST(VehicleCli, HeadingsAreForVehiclesAndVehiclesNeedThem)
{
    const auto point = run("plan", planArgs({"--start", "10,30,90", "--goal", "70,30"}));
    EXPECT_EQ(point.code, 2) << describe(point);
    EXPECT_NE(point.err.find("--vehicle"), std::string::npos) << point.err;
    EXPECT_NE(point.err.find("start '10,30,90'"), std::string::npos) << point.err;

    const auto car = run("plan", planArgs({"--vehicle", "car", "--start", "10,30,0", "--goal", "70,30"}));
    EXPECT_EQ(car.code, 2) << describe(car);
    EXPECT_NE(car.err.find("goal '70,30': the car needs a heading"), std::string::npos) << car.err;

    for (const char *bad : {"nan", "inf", "-inf", "x"})
    {
        const auto r =
            run("plan", planArgs({"--vehicle", "car", "--start", std::string("10,30,") + bad, "--goal", "70,30,0"}));
        EXPECT_EQ(r.code, 2) << describe(r);
        EXPECT_NE(r.err.find("is not a finite number of degrees"), std::string::npos) << r.err;
        EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    }
}

TEST(VehicleCli, PointVehicleWritesTheSameBytesAsNoVehicle)
{
    const std::string dir = outDir();
    const auto plain = run("plan", planArgs({"--start", "10,30", "--goal", "70,5", "--path", dir + "/plain.csv"}));
    ASSERT_EQ(plain.code, 0) << describe(plain);
    const auto point = run(
        "plan", planArgs({"--vehicle", "point", "--start", "10,30", "--goal", "70,5", "--path", dir + "/point.csv"}));
    ASSERT_EQ(point.code, 0) << describe(point);
    const std::string a = readFile(dir + "/plain.csv"), b = readFile(dir + "/point.csv");
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b);
    EXPECT_EQ(a.rfind("x,y\n", 0), 0u) << a;  // no vehicle columns
    // The report is the same too, but for the time and memory figures.
    EXPECT_EQ(plain.out.substr(0, plain.out.find("time_s")), point.out.substr(0, point.out.find("time_s")));
}

TEST(VehicleCli, PlannersThatNeverStopOnTheVehicleSpacesAreRefused)
{
    // OMPL 1.5.2: AITstar ignores its time limit (and Ctrl-C) on the vehicle spaces; BITstar and
    // ABITstar do on a forward-only (Dubins) vehicle, and LBTRRT aborts there.
    const std::string forward = writeTextFile("forward.ini", "[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 5\n");
    const std::vector<std::pair<std::string, std::string>> refused = {
        {"AITstar", "car"}, {"AITstar", forward}, {"BITstar", forward}, {"ABITstar", forward}, {"LBTRRT", forward}};
    for (const auto &[planner, vehicle] : refused)
    {
        const std::string dir = outDir();
        const auto r = run("plan", planArgs({"--vehicle", vehicle, "--planner", planner, "--start", "10,30,0", "--goal",
                                             "70,30,0", "--path", dir + "/p.csv"}));
        EXPECT_EQ(r.code, 2) << planner << " " << describe(r);
        ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
        EXPECT_NE(r.err.find("OMPL 1.5.2's " + planner), std::string::npos) << r.err;
        EXPECT_TRUE(filesIn(dir).empty());
    }
    // BIT* plans for the car, which may reverse (Reeds-Shepp).
    const auto car = run("plan", planArgs({"--vehicle", "car", "--planner", "BITstar", "--start", "10,30,0", "--goal",
                                           "70,30,0", "--time", "0.5", "--seed", "1"}));
    EXPECT_NE(car.code, 2) << describe(car);
}

TEST(VehicleCli, GridPlannersRefuseAVehicle)
{
    for (const char *planner : {"GridDijkstra", "GridAStar", "NIACO"})
    {
        const std::string dir = outDir();
        const auto r = run("plan", planArgs({"--vehicle", "car", "--planner", planner, "--start", "10,30,0", "--goal",
                                             "70,30,0", "--path", dir + "/p.csv"}));
        EXPECT_EQ(r.code, 2) << describe(r);
        EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
        EXPECT_NE(r.err.find(std::string(planner) + " plans for a point robot on the 2D lattice; use --vehicle "
                                                    "point, or an OMPL planner (e.g. RRTstar, BITstar) for the car"),
                  std::string::npos)
            << r.err;
        EXPECT_TRUE(filesIn(dir).empty());
    }
    // The point keeps them.
    const auto point = run(
        "plan", planArgs({"--vehicle", "point", "--planner", "GridDijkstra", "--start", "10,30", "--goal", "70,30"}));
    EXPECT_EQ(point.code, 0) << describe(point);
}

TEST(VehicleCli, LatticePlansForTheCarAndRefusesThePoint)
{
    const std::string dir = outDir();
    const auto car = run("plan", planArgs({"--vehicle", "car", "--planner", "LatticeSE2", "--start", "10,30,0",
                                           "--goal", "70,30,0", "--path", dir + "/p.csv"}));
    EXPECT_EQ(car.code, 0) << describe(car);
    EXPECT_NE(car.out.find("Exact solution"), std::string::npos) << car.out;
    EXPECT_NE(car.out.find("expansions"), std::string::npos) << car.out;
    // Without a vehicle: one line, exit 2, nothing written.
    const std::string none = outDir();
    const auto point =
        run("plan",
            planArgs({"--planner", "LatticeSE2", "--start", "10,30", "--goal", "70,30", "--path", none + "/p.csv"}));
    EXPECT_EQ(point.code, 2) << describe(point);
    ASSERT_EQ(lines(point.err).size(), 1u) << point.err;
    EXPECT_NE(point.err.find("LatticeSE2 plans for a vehicle in SE(2)"), std::string::npos) << point.err;
    EXPECT_TRUE(filesIn(none).empty());
}

TEST(VehicleCli, BenchRefusesGridPlannersAndMixedVehiclesAtConfigReading)
{
    const std::string dir = outDir();
    const std::string head = "[problem]\nmap = " + openMap() + "\nlegend = paper\ncell_size = 0.5\n";
    const std::string query =
        "[query.q]\nstart = 10,30,0\ngoal = 70,30,0\n[benchmark]\ntime_limit = 0.2\n"
        "run_count = 1\n";
    const std::string grid = writeTextFile(
        "vgrid.cfg", head + "vehicle = car\n" + query + "[planner.RRTstar]\n[planner.astar]\ntype = GridAStar\n");
    auto r = run("bench", {grid, "--output", dir + "/grid", "--no-plots"});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_NE(r.err.find("vgrid.cfg: [planner.astar]: GridAStar plans for a point robot"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/grid"));

    const std::string both = writeTextFile("vboth.cfg", head + "vehicle = car\n" + query +
                                                            "[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 5\n"
                                                            "[planner.RRTstar]\n");
    r = run("bench", {both, "--output", dir + "/both", "--no-plots"});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_NE(r.err.find("vboth.cfg:5: [problem] vehicle: give vehicle = in [problem] or a [vehicle] section"),
              std::string::npos)
        << r.err;

    const std::string noHeading =
        writeTextFile("vnohead.cfg", head +
                                         "vehicle = car\n[query.q]\nstart = 10,30\ngoal = 70,30,0\n"
                                         "[planner.RRTstar]\n");
    r = run("bench", {noHeading, "--output", dir + "/nohead", "--no-plots"});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_NE(r.err.find("[query.q] start: '10,30': the car needs a heading"), std::string::npos) << r.err;

    const std::string badSection =
        writeTextFile("vbadsec.cfg", head + query + "[vehicle]\nlength = 4\nwidth = 2\n[planner.RRTstar]\n");
    r = run("bench", {badSection, "--output", dir + "/badsec", "--no-plots"});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_NE(r.err.find("vbadsec.cfg: [vehicle] turning_radius: missing"), std::string::npos) << r.err;
}

// bench's vehicle = names the config's line and key, never --vehicle; a file over 1 MiB is not
// read to the end (of /dev/zero, of memory); a byte-order mark is skipped.
TEST(VehicleCli, BenchVehicleFileProblemsNameTheConfigLine)
{
    const std::string dir = outDir();
    fs::create_directories(tempDir() + "/vsub");
    const std::string head = "[problem]\nmap = " + openMap() + "\nlegend = paper\ncell_size = 0.5\n";
    const std::string rest =
        "[query.q]\nstart = 10,30,0\ngoal = 70,30,0\n[benchmark]\ntime_limit = 0.2\nrun_count = 1\n"
        "[planner.RRTstar]\n";
    struct Case
    {
        std::string name, value, expected;
    };
    const Case cases[] = {
        {"vempty.cfg", "", "vempty.cfg:5: [problem] vehicle: empty (give car, point or a vehicle file)"},
        {"vfolder.cfg", "vsub",
         "vfolder.cfg:5: [problem] vehicle: '" + tempDir() + "/vsub' is a folder, not a vehicle file"},
        {"vmissing.cfg", "vmissing.ini", "vmissing.cfg:5: [problem] vehicle: cannot read the vehicle file '"},
        {"vzero.cfg", "/dev/zero", "/dev/zero: is over 1 MiB: not a vehicle file"},
    };
    for (const auto &c : cases)
    {
        const std::string cfg = writeTextFile(c.name, head + "vehicle = " + c.value + "\n" + rest);
        const auto r = run("bench", {cfg, "--output", dir + "/out", "--no-plots"});
        EXPECT_EQ(r.code, 2) << describe(r);
        const auto err = lines(r.err);
        ASSERT_EQ(err.size(), 1u) << describe(r);
        EXPECT_NE(err[0].find(c.expected), std::string::npos) << c.name << ": " << err[0];
        EXPECT_EQ(err[0].find("--vehicle"), std::string::npos) << err[0];
        EXPECT_FALSE(fs::exists(dir + "/out")) << c.name;
    }

    const auto zero =
        run("plan",
            planArgs({"--vehicle", "/dev/zero", "--start", "10,30,0", "--goal", "70,30,0", "--path", dir + "/p.csv"}));
    EXPECT_EQ(zero.code, 2) << describe(zero);
    ASSERT_EQ(lines(zero.err).size(), 1u) << describe(zero);
    EXPECT_NE(zero.err.find("/dev/zero: is over 1 MiB: not a vehicle file"), std::string::npos) << zero.err;
    EXPECT_FALSE(fs::exists(dir + "/p.csv"));

    const std::string bom =
        writeTextFile("vbom.ini", "\xEF\xBB\xBF[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 5\n");
    const auto ok = run("plan", planArgs({"--vehicle", bom, "--start", "10,30,0", "--goal", "70,30,0", "--planner",
                                          "RRTConnect", "--seed", "1", "--time", "1"}));
    EXPECT_EQ(ok.err.find("is not key = value"), std::string::npos) << describe(ok);
    EXPECT_NE(ok.code, 2) << describe(ok);
}

TEST(VehicleCli, StartWhoseFootprintCollidesSaysSoAndByHowMuch)
{
    const std::string dir = outDir();
    // The reference point (column 36) is on a free cell, 1.75 m before the block; the car's nose
    // reaches 3.5 m ahead, its rear 1 m behind.
    const auto r =
        run("plan", planArgs({"--vehicle", "car", "--start", "36,5,0", "--goal", "70,30,0", "--path", dir + "/p.csv"}));
    EXPECT_EQ(r.code, 2) << describe(r);
    ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find("start '36,5,0': the car's footprint overlaps "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("blocked cells (by up to "), std::string::npos) << r.err;
    EXPECT_TRUE(filesIn(dir).empty());
    // Turned round, the car's body is clear of the block.
    const auto clear = run("plan", planArgs({"--vehicle", "car", "--start", "36,5,180", "--goal", "10,5,180",
                                             "--planner", "RRTConnect", "--seed", "1", "--time", "2"}));
    EXPECT_NE(clear.code, 2) << describe(clear);
    // Leaving the map.
    const auto edge = run("plan", planArgs({"--vehicle", "car", "--start", "1,20,180", "--goal", "70,30,0"}));
    EXPECT_EQ(edge.code, 2) << describe(edge);
    EXPECT_NE(edge.err.find("footprint leaves the map"), std::string::npos) << edge.err;
}

TEST(VehicleCli, CarPathHasHeadingsAndDirectionsConsistentWithTheStates)
{
    const std::string forward =
        writeTextFile("forward.ini", "[vehicle]\nlength = 4.5\nwidth = 1.8\nrear_overhang = 1\nturning_radius = 5\n");
    for (const std::string &vehicle : {std::string("car"), forward})
    {
        const std::string dir = outDir();
        const auto r = run(
            "plan", planArgs({"--vehicle", vehicle, "--start", "10,30,0", "--goal", "60,30,180", "--seed", "1",
                              "--iterations", "500", "--path", dir + "/p.csv", "--json", "--image", dir + "/p.png"}));
        ASSERT_EQ(r.code, 0) << describe(r);
        EXPECT_NE(r.out.find("\"vehicle\": {\"name\": "), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("\"length_m\": "), std::string::npos) << r.out;
        EXPECT_TRUE(fs::exists(dir + "/p.png"));
        const auto rows = lines(readFile(dir + "/p.csv"));
        ASSERT_GE(rows.size(), 3u);
        EXPECT_EQ(rows[0], "x,y,heading_deg,direction");
        const auto first = fields(rows[1]), last = fields(rows.back());
        ASSERT_EQ(first.size(), 4u);
        EXPECT_NEAR(std::stod(first[0]), 10.5, 1e-9);
        EXPECT_NEAR(std::stod(first[1]), 30.5, 1e-9);
        EXPECT_NEAR(std::stod(first[2]), 0.0, 1e-9);
        EXPECT_NEAR(std::stod(last[0]), 60.5, 1e-9);
        EXPECT_NEAR(std::abs(std::stod(last[2])), 180.0, 1e-9);
        bool anyReverse = false;
        for (std::size_t i = 1; i < rows.size(); ++i)
        {
            const auto f = fields(rows[i]);
            ASSERT_EQ(f.size(), 4u) << rows[i];
            const double h = std::stod(f[2]);
            EXPECT_TRUE(h > -180.0 && h <= 180.0) << rows[i];
            EXPECT_TRUE(f[3] == "forward" || f[3] == "reverse") << rows[i];
            anyReverse = anyReverse || f[3] == "reverse";
        }
        if (vehicle == forward)
        {
            EXPECT_FALSE(anyReverse) << "a forward-only vehicle reversed";
        }
    }
}

TEST(VehicleCli, BenchWithAVehicleSectionRecordsItsParameters)
{
    const std::string dir = outDir();
    const std::string cfg = writeTextFile(
        "vbench.cfg", "[problem]\nmap = " + openMap() +
                          "\nlegend = paper\ncell_size = 0.5\n[vehicle]\nname = van\nlength = 5\nwidth = 2\n"
                          "turning_radius = 6\nreverse = true\nreverse_factor = 3\n"
                          "[query.q]\nstart = 10,30,0\ngoal = 70,30,90\n[benchmark]\ntime_limit = 1\n"
                          "iterations = 500\nrun_count = 2\nseed = 2\nsave_paths = all\n[planner.RRTstar]\n");
    const auto r = run("bench", {cfg, "--output", dir + "/out", "--no-plots"});
    ASSERT_EQ(r.code, 0) << describe(r);
    const std::string db = dir + "/out/benchmark.db";
    // ompl_benchmark_statistics makes a column of each "words TYPE" property without its spaces.
    EXPECT_EQ(terraplan::test::sqlite(db,
                                      "SELECT vehiclename, vehiclelength, vehiclewidth, vehicleturningradius, "
                                      "vehiclereverse, vehiclereversefactor FROM experiments"),
              "van|5.0|2.0|6.0|1|3.0");
    EXPECT_EQ(terraplan::test::sqlite(db, "SELECT count(*) FROM runs"), "2");
    EXPECT_TRUE(fs::exists(dir + "/out/q.png"));
    // OMPL.app's SE(2) path files: x y yaw per state, from the start to the goal (90 degrees).
    const auto path = lines(readFile(dir + "/out/paths/q_geometric_RRTstar_0.path"));
    ASSERT_GE(path.size(), 2u);
    std::istringstream first(path.front()), last(path.back());
    double x = 0, y = 0, yaw = 0;
    first >> x >> y >> yaw;
    EXPECT_NEAR(x, 10.5, 1e-9);
    EXPECT_NEAR(y, 30.5, 1e-9);
    EXPECT_NEAR(yaw, 0.0, 1e-9);
    last >> x >> y >> yaw;
    EXPECT_NEAR(x, 70.5, 1e-9);
    EXPECT_NEAR(yaw, M_PI / 2, 1e-9);
}

TEST(VehicleCli, VectorPathIsTheDrivenCurveWithTheVehiclesAttributes)
{
    const std::string dir = outDir();
    const auto r = run("plan", planArgs({"--vehicle", "car", "--start", "10,30,0", "--goal", "60,30,180", "--seed", "1",
                                         "--iterations", "300", "--path", dir + "/p.gpkg"}));
    ASSERT_EQ(r.code, 0) << describe(r);
    const auto csv = run("plan", planArgs({"--vehicle", "car", "--start", "10,30,0", "--goal", "60,30,180", "--seed",
                                           "1", "--iterations", "300", "--path", dir + "/p.csv"}));
    ASSERT_EQ(csv.code, 0) << describe(csv);
    const std::size_t states = lines(readFile(dir + "/p.csv")).size() - 1;

    GDALAllRegister();
    GDALDatasetH ds =
        GDALOpenEx((dir + "/p.gpkg").c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
    ASSERT_NE(ds, nullptr);
    OGRLayerH layer = GDALDatasetGetLayer(ds, 0);
    ASSERT_NE(layer, nullptr);
    OGRFeatureH f = OGR_L_GetNextFeature(layer);
    ASSERT_NE(f, nullptr);
    EXPECT_STREQ(OGR_F_GetFieldAsString(f, OGR_F_GetFieldIndex(f, "vehicle")), "car");
    EXPECT_DOUBLE_EQ(OGR_F_GetFieldAsDouble(f, OGR_F_GetFieldIndex(f, "veh_length")), 4.5);
    EXPECT_DOUBLE_EQ(OGR_F_GetFieldAsDouble(f, OGR_F_GetFieldIndex(f, "veh_width")), 1.8);
    EXPECT_DOUBLE_EQ(OGR_F_GetFieldAsDouble(f, OGR_F_GetFieldIndex(f, "turn_rad")), 5.0);
    EXPECT_EQ(OGR_F_GetFieldAsInteger(f, OGR_F_GetFieldIndex(f, "reverse")), 1);
    EXPECT_DOUBLE_EQ(OGR_F_GetFieldAsDouble(f, OGR_F_GetFieldIndex(f, "rev_factor")), 2.0);
    const double length = OGR_F_GetFieldAsDouble(f, OGR_F_GetFieldIndex(f, "length_m"));
    OGRGeometryH line = OGR_F_GetGeometryRef(f);
    ASSERT_NE(line, nullptr);
    const int n = OGR_G_GetPointCount(line);
    // The curve, sampled every 0.5 m at most (1 px of 0.5 m cells; no CRS: pixel coordinates),
    // from the start state to the goal state, as long as length_m says.
    EXPECT_GT(static_cast<std::size_t>(n), states);
    EXPECT_NEAR(OGR_G_GetX(line, 0), 10.5, 1e-9);
    EXPECT_NEAR(OGR_G_GetY(line, 0), 30.5, 1e-9);
    EXPECT_NEAR(OGR_G_GetX(line, n - 1), 60.5, 1e-9);
    EXPECT_NEAR(OGR_G_GetY(line, n - 1), 30.5, 1e-9);
    double polyline = 0.0;
    for (int i = 1; i < n; ++i)
    {
        const double step =
            std::hypot(OGR_G_GetX(line, i) - OGR_G_GetX(line, i - 1), OGR_G_GetY(line, i) - OGR_G_GetY(line, i - 1));
        EXPECT_LE(step, 1.0 + 1e-6) << i;
        polyline += 0.5 * step;  // [m]
    }
    EXPECT_LE(polyline, length + 1e-6);  // chords of the arcs are shorter than the arcs
    EXPECT_GT(polyline, 0.99 * length);
    OGR_F_Destroy(f);
    GDALClose(ds);
}

TEST(VehicleCli, GoalFacingWestIsSampledByBidirectionalPlanners)
{
    // 180 degrees is pi: the state must hold it as -pi, inside OMPL's SO2 bounds [-pi, pi), or a
    // planner that samples the goal (RRTConnect, PRM, BIT*) finds no valid goal state.
    for (const char *planner : {"RRTConnect", "PRMstar"})
    {
        const auto r = run("plan", planArgs({"--vehicle", "car", "--start", "10,30,0", "--goal", "60,30,180",
                                             "--planner", planner, "--seed", "1", "--iterations", "2000"}));
        EXPECT_EQ(r.code, 0) << planner << ": " << describe(r);
        EXPECT_EQ(r.err.find("valid"), std::string::npos) << planner << ": " << r.err;
    }
}

TEST(VehicleCli, OnTerrainTheSmallerGradeLimitWins)
{
    // A plane rising 0.05 m per metre eastwards under the open map (0.5 m cells, UTM 33N).
    std::vector<float> z;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 80; ++x)
            z.push_back(static_cast<float>(0.05 * 0.5 * x));
    const std::string dem = terraplan::test::writeFloatTiff(
        "vehicle_plane.tif", 80, 40, z, std::nullopt, std::array<double, 6>{500000, 0.5, 0, 5000000, 0, -0.5}, 32633);
    const std::string steep = writeTextFile("steep.ini",
                                            "[vehicle]\nlength = 4.5\nwidth = 1.8\nturning_radius = 5\n"
                                            "max_grade = 0.2\n");
    const auto grade = [&](const std::string &maxGrade)
    {
        const auto r = run("plan", {"--roads", openMap(), "--dem", dem, "--vehicle", steep, "--max-grade", maxGrade,
                                    "--start", "10,30,0", "--goal", "60,30,0", "--planner", "RRTConnect", "--seed", "1",
                                    "--iterations", "500", "--json"});
        EXPECT_EQ(r.code, 0) << describe(r);
        const auto at = r.out.find("\"max_grade\": ");
        return at == std::string::npos ? std::string("(none)") : r.out.substr(at + 13, r.out.find(',', at) - at - 13);
    };
    EXPECT_EQ(grade("0.5"), "0.2");  // the vehicle's
    EXPECT_EQ(grade("0.1"), "0.1");  // --max-grade's
}

TEST(VehicleCli, LatticeRefusesTerrainInOneLine)
{
    std::vector<float> z(80 * 40, 10.0f);
    const std::string dem = terraplan::test::writeFloatTiff(
        "vehicle_flat.tif", 80, 40, z, std::nullopt, std::array<double, 6>{500000, 0.5, 0, 5000000, 0, -0.5}, 32633);
    const std::string none = outDir();
    const auto r = run("plan", {"--roads", openMap(), "--dem", dem, "--vehicle", "car", "--planner", "LatticeSE2",
                                "--start", "10,30,0", "--goal", "60,30,0", "--path", none + "/p.csv"});
    EXPECT_EQ(r.code, 2) << describe(r);
    ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find("LatticeSE2 plans on road maps only"), std::string::npos) << r.err;
    EXPECT_TRUE(filesIn(none).empty());
}

TEST(VehicleCli, OmplAppThetaIsAVehiclesHeadingInRadians)
{
    const std::string dir = outDir();
    const std::string problem = "[problem]\nmap = " + openMap() +
                                "\nlegend = paper\ncell_size = 0.5\nname = turn\nstart.x = 10\nstart.y = 30\n"
                                "start.theta = 0\ngoal.x = 60\ngoal.y = 30\ngoal.theta = 3.14159265358979\n";
    const std::string bench = "[benchmark]\ntime_limit = 1\niterations = 300\nrun_count = 1\n[planner]\nrrtconnect=\n";
    // The point robot has no heading.
    auto r =
        run("bench", {writeTextFile("theta_point.cfg", problem + bench), "--output", dir + "/point", "--no-plots"});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_NE(r.err.find("theta_point.cfg:8: [problem] start.theta: not applicable: a heading needs an SE(2) "
                         "vehicle"),
              std::string::npos)
        << r.err;
    const std::string car = writeTextFile("theta_car.cfg", problem + "vehicle = car\n" + bench);
    r = run("bench", {car, "--output", dir + "/car", "--no-plots"});
    ASSERT_EQ(r.code, 0) << describe(r);
    // 3.14159265358979 rad = 179.99999999999983 degrees, 15 significant digits in the query text.
    EXPECT_EQ(terraplan::test::sqlite(dir + "/car/benchmark.db", "SELECT query FROM experiments"),
              "10,30,0 -> 60,30,180");
}
