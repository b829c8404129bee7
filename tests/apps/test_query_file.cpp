// The query file of plan --queries: columns by header name in any order, integers as cell centres,
// decimals as continuous coordinates, CRLF and comments, headings for vehicles, safe unique stems.

#include "apps/QueryFile.h"
#include "tests/support/TestRasters.h"

#include <terraplan/maps/MapError.h>

#include <gtest/gtest.h>

#include <string>

namespace ta = terraplan::apps;

namespace
{
    std::string messageOf(const std::string &name, const std::string &text, bool headings)
    {
        const std::string path = terraplan::test::writeTextFile(name, text);
        try
        {
            ta::readQueryFile(path, headings);
        }
        catch (const terraplan::maps::MapError &e)
        {
            return e.what();
        }
        return "(no error)";
    }
}  // namespace

TEST(QueryFile, ColumnsByNameCentresAndDecimals)
{
    const std::string path = terraplan::test::writeTextFile(
        "qf_any_order.csv",
        "# a comment\r\ngoal_y, goal_x ,name,start_x,start_y\r\n\r\n4,3,home,1,2\r\n5.25,6.5,,7,8\r\n");
    const auto qs = ta::readQueryFile(path, false);
    ASSERT_EQ(qs.size(), 2u);
    EXPECT_EQ(qs[0].line, 4u);
    EXPECT_EQ(qs[0].name, "home");
    EXPECT_EQ(qs[0].stem, "home");
    EXPECT_EQ(qs[0].start.point, (std::array<double, 2>{1.5, 2.5}));  // integers: the cell's centre
    EXPECT_EQ(qs[0].goal.point, (std::array<double, 2>{3.5, 4.5}));
    EXPECT_EQ(qs[0].startText, "1,2");
    EXPECT_EQ(qs[1].goal.point, (std::array<double, 2>{6.5, 5.25}));  // decimals: continuous
    EXPECT_EQ(qs[1].stem, "q2");
    EXPECT_EQ(qs[1].index, 1u);
    EXPECT_FALSE(qs[1].start.headingDegrees);
}

TEST(QueryFile, HeadingsForVehicles)
{
    const std::string path = terraplan::test::writeTextFile(
        "qf_headings.csv", "start_x,start_y,start_heading,goal_x,goal_y,goal_heading\n1,2,90,3,4,-45.5\n");
    const auto qs = ta::readQueryFile(path, true);
    ASSERT_EQ(qs.size(), 1u);
    EXPECT_EQ(*qs[0].start.headingDegrees, 90.0);
    EXPECT_EQ(*qs[0].goal.headingDegrees, -45.5);
    EXPECT_EQ(qs[0].goalText, "3,4,-45.5");
    EXPECT_NE(messageOf("qf_badheading.csv",
                        "start_x,start_y,start_heading,goal_x,goal_y,goal_heading\n1,2,north,3,4,0\n", true)
                  .find("qf_badheading.csv:2: start_heading 'north' is not a finite number"),
              std::string::npos);
}

TEST(QueryFile, SafeUniqueStems)
{
    EXPECT_EQ(ta::safeStem("a b/c\\d"), "a_b_c_d");
    EXPECT_EQ(ta::safeStem("../x"), "_._x");
    EXPECT_EQ(ta::safeStem(""), "");
    EXPECT_EQ(ta::safeStem(std::string(100, 'a')).size(), 64u);
    std::string text = "start_x,start_y,goal_x,goal_y\n";
    for (int i = 0; i < 12; ++i)
        text += "1,1,2,2\n";
    const auto qs = ta::readQueryFile(terraplan::test::writeTextFile("qf_twelve.csv", text), false);
    EXPECT_EQ(qs.front().stem, "q01");  // zero-padded to the count's width: listed in file order
    EXPECT_EQ(qs.back().stem, "q12");
    EXPECT_NE(messageOf("qf_clash.csv", "start_x,start_y,goal_x,goal_y,name\n1,1,2,2,q2\n1,1,2,2,\n", false)
                  .find("qf_clash.csv:3: query name '' gives the output name q2 of line 2"),
              std::string::npos);
}
