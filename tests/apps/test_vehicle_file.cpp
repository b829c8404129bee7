// Vehicle files (apps/VehicleFile.h) and the headings of queries (apps/PointText.h): every key,
// the defaults, and one error naming FILE:LINE and the key for each bad input.

#include "apps/PointText.h"
#include "apps/VehicleFile.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace
{
    using terraplan::apps::parseIni;
    using terraplan::apps::vehicleFromSection;

    terraplan::state_spaces::VehicleModel vehicleOf(const std::string &text)
    {
        const auto sections = parseIni(text, "van.ini");
        return vehicleFromSection(sections.at(0), "van.ini", "van");
    }

    std::string errorOf(const std::string &text)
    {
        try
        {
            vehicleOf(text);
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "(no error)";
    }

    std::string poseError(const std::string &text)
    {
        try
        {
            terraplan::apps::parsePose(text, "start");
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "(no error)";
    }
}  // namespace

TEST(VehicleFile, RectangleWithEveryKey)
{
    const auto v = vehicleOf(
        "[vehicle]\nname = van\nlength = 5.2\nwidth = 2.0\nrear_overhang = 1.1\n"
        "turning_radius = 6\nreverse = true\nreverse_factor = 3\nmax_grade = 0.25\n"
        "max_roll = 0.15\n");
    EXPECT_EQ(v.name, "van");
    EXPECT_DOUBLE_EQ(v.length, 5.2);
    EXPECT_DOUBLE_EQ(v.width, 2.0);
    EXPECT_DOUBLE_EQ(v.turningRadius, 6.0);
    EXPECT_TRUE(v.reverse);
    EXPECT_DOUBLE_EQ(v.reverseFactor, 3.0);
    EXPECT_DOUBLE_EQ(v.maxGrade, 0.25);
    EXPECT_DOUBLE_EQ(v.maxRoll, 0.15);
    EXPECT_EQ(v.footprint, terraplan::state_spaces::rectangleFootprint(5.2, 2.0, 1.1));
    EXPECT_FALSE(v.isPoint());
    EXPECT_EQ(terraplan::state_spaces::vehicleProblem(v), "");
}

TEST(VehicleFile, Defaults)
{
    const auto v = vehicleOf("[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 5\n");
    EXPECT_EQ(v.name, "van");  // the caller's default: the file's stem
    EXPECT_EQ(v.footprint, terraplan::state_spaces::rectangleFootprint(4.0, 2.0, 1.0));  // rear overhang length / 4
    EXPECT_FALSE(v.reverse);
    EXPECT_DOUBLE_EQ(v.reverseFactor, 2.0);
    EXPECT_TRUE(std::isinf(v.maxGrade));
    EXPECT_TRUE(std::isinf(v.maxRoll));
}

TEST(VehicleFile, FootprintInsteadOfTheRectangle)
{
    const auto v = vehicleOf("[vehicle]\nfootprint = -1,-1 3,-1 4,0 3,1 -1,1\nturning_radius = 5\n");
    ASSERT_EQ(v.footprint.size(), 5u);
    EXPECT_DOUBLE_EQ(v.footprint[2][0], 4.0);
    EXPECT_DOUBLE_EQ(v.length, 5.0);  // its bounding box
    EXPECT_DOUBLE_EQ(v.width, 2.0);
}

TEST(VehicleFile, EachBadInputIsOneErrorNamingTheLineAndTheKey)
{
    const std::string base = "[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 5\n";
    struct Case
    {
        std::string text, expected;
    };
    const Case cases[] = {
        {"[vehicle]\nwidth = 2\nturning_radius = 5\n", "van.ini: [vehicle] length: missing"},
        {"[vehicle]\nlength = 4\nturning_radius = 5\n", "van.ini: [vehicle] width: missing"},
        {"[vehicle]\nlength = 4\nwidth = 2\n", "van.ini: [vehicle] turning_radius: missing"},
        {"[vehicle]\nlength = 0\nwidth = 2\nturning_radius = 5\n",
         "van.ini:2: [vehicle] length: '0' must be a number > 0"},
        {"[vehicle]\nlength = 4\nwidth = -2\nturning_radius = 5\n",
         "van.ini:3: [vehicle] width: '-2' must be a number > 0"},
        {"[vehicle]\nlength = 4\nwidth = 2\nturning_radius = -5\n",
         "van.ini:4: [vehicle] turning_radius: '-5' must be between 0.01 and 1e6 m"},
        {base + "colour = red\n", "van.ini:5: [vehicle] colour: unknown key"},
        {"[vehicle]\nlength = four\nwidth = 2\nturning_radius = 5\n",
         "van.ini:2: [vehicle] length: 'four' is not a number"},
        {"[vehicle]\nlength = nan\nwidth = 2\nturning_radius = 5\n",
         "van.ini:2: [vehicle] length: 'nan' is not a number"},
        {"[vehicle]\nfootprint = 0,0 2,0 1,1 2,2 0,2\nturning_radius = 5\n",
         "van.ini:2: [vehicle] footprint: '0,0 2,0 1,1 2,2 0,2': the footprint must be a convex polygon"},
        {"[vehicle]\nfootprint = 0,0 0,2 2,2 2,0\nturning_radius = 5\n",  // clockwise
         "van.ini:2: [vehicle] footprint: '0,0 0,2 2,2 2,0': the footprint must be a convex polygon"},
        {"[vehicle]\nfootprint = 0,0 2:0 2,2\nturning_radius = 5\n",
         "van.ini:2: [vehicle] footprint: '2:0' is not a vertex"},
        {base + "reverse_factor = 0.5\n", "van.ini:5: [vehicle] reverse_factor: '0.5' must be a number from 1 to 1000"},
        {base + "reverse = maybe\n", "van.ini:5: [vehicle] reverse: 'maybe' is not true or false"},
        {base + "max_grade = -0.1\n", "van.ini:5: [vehicle] max_grade: '-0.1' must be a number > 0"},
        {base + "rear_overhang = 5\n", "van.ini:5: [vehicle] rear_overhang: '5' puts the rear axle in front"},
        {"[vehicle]\nlength = 4\nwidth = 2\nfootprint = 0,0 2,0 2,2\nturning_radius = 5\n",
         "van.ini:2: [vehicle] length: give footprint or length, width and rear_overhang, not both"},
    };
    for (const auto &c : cases)
    {
        const std::string e = errorOf(c.text);
        EXPECT_EQ(e.rfind(c.expected, 0), 0u) << c.text << "\n -> " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
}

// OMPL's Dubins and Reeds-Shepp curves abort on a tiny radius: refused at the file's line, and by
// vehicleProblem for a library user who fills a VehicleModel in.
TEST(VehicleFile, TheTurningRadiusIsFrom1cmTo1000km)
{
    for (const char *r : {"1e-5", "1e-300", "0.0099", "1e7", "2e6"})
    {
        const std::string e = errorOf(std::string("[vehicle]\nlength = 4\nwidth = 2\nturning_radius = ") + r + "\n");
        EXPECT_EQ(e, std::string("van.ini:4: [vehicle] turning_radius: '") + r + "' must be between 0.01 and 1e6 m");
    }
    for (const char *r : {"0.01", "1e6"})
        EXPECT_NO_THROW(vehicleOf(std::string("[vehicle]\nlength = 4\nwidth = 2\nturning_radius = ") + r + "\n")) << r;
    auto v = terraplan::state_spaces::carVehicle();
    for (const double r : {1e-5, 1e-300, 0.0, 2e6})
    {
        v.turningRadius = r;
        EXPECT_EQ(terraplan::state_spaces::vehicleProblem(v), "the turning radius must be between 0.01 and 1e6 m") << r;
    }
    v.turningRadius = 0.01;
    EXPECT_EQ(terraplan::state_spaces::vehicleProblem(v), "");
}

// Sizes beyond 1000 m and reverse factors beyond 1000 are typos: refused, the message never
// printing a 1e300 back as a size.
TEST(VehicleFile, SizesAreAtMost1000mAndTheReverseFactorAtMost1000)
{
    const std::string base = "[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 5\n";
    struct Case
    {
        std::string text, expected;
    };
    const Case cases[] = {
        {base + "reverse_factor = 1e308\n",
         "van.ini:5: [vehicle] reverse_factor: '1e308' must be a number from 1 to 1000 (the cost factor of reversing)"},
        {"[vehicle]\nlength = 1e300\nwidth = 2\nturning_radius = 5\n",
         "van.ini:2: [vehicle] length: '1e300' must be at most 1000 m"},
        {"[vehicle]\nlength = 4\nwidth = 1001\nturning_radius = 5\n",
         "van.ini:3: [vehicle] width: '1001' must be at most 1000 m"},
        {"[vehicle]\nlength = 1000\nwidth = 2\nrear_overhang = 1e300\nturning_radius = 5\n",
         "van.ini:4: [vehicle] rear_overhang: '1e300' must be at most 1000 m"},
        {"[vehicle]\nfootprint = 0,0 1e300,0 0,2\nturning_radius = 5\n",
         "van.ini:2: [vehicle] footprint: '1e300,0': a vertex coordinate must be at most 1000 m"},
        {"[vehicle]\nfootprint = 0,-1e300 2,0 0,2\nturning_radius = 5\n",
         "van.ini:2: [vehicle] footprint: '0,-1e300': a vertex coordinate must be at most 1000 m"},
    };
    for (const auto &c : cases)
        EXPECT_EQ(errorOf(c.text), c.expected) << c.text;
    EXPECT_NO_THROW(vehicleOf(base + "reverse_factor = 1000\n"));
    EXPECT_NO_THROW(vehicleOf("[vehicle]\nlength = 1000\nwidth = 1000\nrear_overhang = 1000\nturning_radius = 5\n"));
    auto v = terraplan::state_spaces::carVehicle();
    v.reverseFactor = 1e308;
    EXPECT_EQ(terraplan::state_spaces::vehicleProblem(v), "the reverse cost factor must be between 1 and 1000");
}

// A grade or roll limit of 0 would refuse every move later, naming no file: refused here.
TEST(VehicleFile, GradeAndRollLimitsArePositive)
{
    const std::string base = "[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 5\n";
    EXPECT_EQ(errorOf(base + "max_grade = 0\n"), "van.ini:5: [vehicle] max_grade: '0' must be a number > 0 (rise/run)");
    EXPECT_EQ(errorOf(base + "max_roll = 0\n"), "van.ini:5: [vehicle] max_roll: '0' must be a number > 0 (rise/run)");
    EXPECT_EQ(errorOf(base + "max_roll = -1\n"), "van.ini:5: [vehicle] max_roll: '-1' must be a number > 0 (rise/run)");
    EXPECT_DOUBLE_EQ(vehicleOf(base + "max_grade = 0.01\n").maxGrade, 0.01);
}

// A byte-order mark (Windows editors) is not part of the first line.
TEST(VehicleFile, ALeadingByteOrderMarkIsSkipped)
{
    const std::string path =
        terraplan::test::writeTextFile("bom.ini", "\xEF\xBB\xBF[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 5\n");
    EXPECT_DOUBLE_EQ(terraplan::apps::readVehicleFile(path).length, 4.0);
}

// /dev/zero or a raster given by mistake is not read to the end of memory.
TEST(VehicleFile, AFileOver1MiBIsRefusedUnread)
{
    try
    {
        terraplan::apps::readVehicleFile("/dev/zero");
        ADD_FAILURE() << "no error";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), "/dev/zero: is over 1 MiB: not a vehicle file");
    }
    const std::string big =
        terraplan::test::writeTextFile("big.ini", "[vehicle]\n" + std::string(std::size_t(1) << 20, ';') + "\n");
    EXPECT_THROW(terraplan::apps::readVehicleFile(big), std::invalid_argument);
}

// What bench reports at its own vehicle = line: no option, no file name of the reader's own.
TEST(VehicleFile, AccessProblemsNameNoOption)
{
    EXPECT_EQ(terraplan::apps::vehicleFileProblem(""), "empty (give car, point or a vehicle file)");
    EXPECT_EQ(terraplan::apps::vehicleFileProblem(terraplan::test::tempDir()),
              "'" + terraplan::test::tempDir() + "' is a folder, not a vehicle file");
    const std::string missing = terraplan::apps::vehicleFileProblem(terraplan::test::tempDir() + "/missing.ini");
    EXPECT_EQ(missing.rfind("cannot read the vehicle file '", 0), 0u) << missing;
    EXPECT_EQ(missing.find("--vehicle"), std::string::npos) << missing;
    const std::string ok =
        terraplan::test::writeTextFile("ok.ini", "[vehicle]\nlength = 4\nwidth = 2\nturning_radius = 5\n");
    EXPECT_EQ(terraplan::apps::vehicleFileProblem(ok), "");
}

TEST(VehicleFile, ReadsAFileAndTheBuiltInsComeFirst)
{
    const std::string path = terraplan::test::writeTextFile(
        "truck.ini", "; a truck\n[vehicle]\nlength = 8\nwidth = 2.5\nturning_radius = 9\n");
    const auto truck = terraplan::apps::vehicleArgument(path);
    EXPECT_EQ(truck.name, "truck");
    EXPECT_DOUBLE_EQ(truck.turningRadius, 9.0);
    const auto car = terraplan::apps::vehicleArgument("car");
    EXPECT_EQ(car.name, "car");
    EXPECT_DOUBLE_EQ(car.length, 4.5);
    EXPECT_TRUE(terraplan::apps::vehicleArgument("point").isPoint());

    const std::string other = terraplan::test::writeTextFile("other.ini", "[car]\nlength = 4\n");
    EXPECT_THROW(terraplan::apps::vehicleArgument(other), std::invalid_argument);
    const std::string empty = terraplan::test::writeTextFile("empty.ini", "; nothing\n");
    EXPECT_THROW(terraplan::apps::vehicleArgument(empty), std::invalid_argument);
    EXPECT_THROW(terraplan::apps::vehicleArgument(terraplan::test::tempDir() + "/missing.ini"), std::invalid_argument);
}

TEST(QueryHeadings, ParsedInDegreesCounterClockwiseFromEast)
{
    using terraplan::apps::headingRadians;
    using terraplan::apps::parsePose;
    const auto plain = parsePose("3,4", "start");
    EXPECT_FALSE(plain.headingDegrees);
    EXPECT_DOUBLE_EQ(plain.point[0], 3.5);
    EXPECT_DOUBLE_EQ(plain.point[1], 4.5);
    for (const double h : {0.0, 90.0, -90.0, 360.0, 45.5, 720.25})
    {
        std::ostringstream text;
        text << "3,4," << h;
        const auto p = parsePose(text.str(), "start");
        ASSERT_TRUE(p.headingDegrees) << text.str();
        EXPECT_DOUBLE_EQ(*p.headingDegrees, h);
        EXPECT_DOUBLE_EQ(p.point[0], 3.5);  // integers: the cell centre, as without a heading
        EXPECT_NEAR(std::cos(headingRadians(h)), std::cos(h * M_PI / 180.0), 1e-12);
        EXPECT_NEAR(std::sin(headingRadians(h)), std::sin(h * M_PI / 180.0), 1e-12);
    }
    EXPECT_DOUBLE_EQ(headingRadians(360.0), 0.0);
    EXPECT_DOUBLE_EQ(headingRadians(90.0), M_PI / 2);
    EXPECT_DOUBLE_EQ(headingRadians(-90.0), -M_PI / 2);
    const auto decimal = parsePose("3.25,4.75,180", "goal");
    EXPECT_DOUBLE_EQ(decimal.point[0], 3.25);
    EXPECT_DOUBLE_EQ(*decimal.headingDegrees, 180.0);
}

TEST(QueryHeadings, NonFiniteOrMalformedHeadingsAreRefused)
{
    for (const char *bad : {"1,2,nan", "1,2,inf", "1,2,-inf", "1,2,", "1,2,east", "1,2,90,1"})
    {
        const std::string e = poseError(bad);
        EXPECT_NE(e.find("the heading"), std::string::npos) << bad << " -> " << e;
        EXPECT_NE(e.find("start"), std::string::npos) << e;
    }
    EXPECT_NE(poseError("1,x,90").find("is not X,Y"), std::string::npos);
}
