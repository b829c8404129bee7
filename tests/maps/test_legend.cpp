#include <terraplan/maps/Legend.h>
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/Types.h>

#include <gtest/gtest.h>

using terraplan::maps::BLOCKED;
using terraplan::maps::Legend;
using terraplan::maps::MapError;

TEST(Legend, PaperToleranceBoundaries)
{
    const Legend p = Legend::paper();
    EXPECT_EQ(*p.classify(0, 255, 0), 1.f);
    EXPECT_EQ(*p.classify(9, 221, 9), 1.f);
    EXPECT_FALSE(p.classify(10, 255, 0));  // r < 10 only
    EXPECT_FALSE(p.classify(0, 220, 0));   // g > 220 only
    EXPECT_EQ(*p.classify(250, 250, 250), 100.f);
    EXPECT_EQ(*p.classify(255, 255, 255), 100.f);
    EXPECT_FALSE(p.classify(249, 255, 255));
    EXPECT_EQ(*p.classify(0, 0, 0), BLOCKED);
    EXPECT_FALSE(p.classify(128, 128, 128));
}

TEST(Legend, ParsesRulesGreyAndComments)
{
    const Legend l =
        Legend::parse("# comment\n0-9 221-255 0-9 1\n\ngrey 0-79 2.5  # dark\n255 255 255 blocked\n", "x.txt");
    ASSERT_EQ(l.rules().size(), 3u);
    EXPECT_EQ(*l.classify(0, 230, 0), 1.f);
    EXPECT_EQ(*l.classify(50, 50, 50), 2.5f);
    EXPECT_EQ(*l.classify(255, 255, 255), BLOCKED);
    EXPECT_EQ(*l.classify(200, 10, 10), 2.5f);  // no rgb rule; grey of (200,10,10) is 66: dark
    EXPECT_FALSE(l.classify(200, 200, 10));     // grey 180: no rule
}

TEST(Legend, GreyUsesOpenCvWeights)
{
    const Legend l = Legend::parse("grey 0-79 1\ngrey 80-255 100\n", "g");
    // grey(100, 80, 40) = 0.299*100 + 0.587*80 + 0.114*40 = 81.42 -> 81
    EXPECT_EQ(*l.classify(100, 80, 40), 100.f);
    // grey(90, 80, 30) = 26.91 + 46.96 + 3.42 = 77.29 -> 77
    EXPECT_EQ(*l.classify(90, 80, 30), 1.f);
}

TEST(Legend, BadLinesNameFileAndLine)
{
    try
    {
        Legend::parse("0-9 0-9 0-9 1\n0-300 0 0 1\n", "my.legend");
        FAIL();
    }
    catch (const MapError &e)
    {
        EXPECT_NE(std::string(e.what()).find("my.legend:2"), std::string::npos) << e.what();
    }
    EXPECT_THROW(Legend::parse("1 2 3\n", "a"), MapError);
    EXPECT_THROW(Legend::parse("1 2 3 0\n", "a"), MapError);  // weight must be > 0
    EXPECT_THROW(Legend::parse("1 2 3 nan\n", "a"), MapError);
    EXPECT_THROW(Legend::parse("9-1 2 3 1\n", "a"), MapError);  // lo > hi
    EXPECT_THROW(Legend::parse("# only a comment\n", "a"), MapError);
    EXPECT_THROW(Legend::fromFile("/nonexistent/legend.txt"), MapError);
}
