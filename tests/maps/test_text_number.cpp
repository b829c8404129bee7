// parseFiniteNumber: all of the text must be one finite number, as std::stod spells it.
#include <terraplan/maps/TextNumber.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using terraplan::maps::parseFiniteNumber;

namespace
{
    /** The value, or NaN when refused (so EXPECT_EQ prints both sides). */
    double read(const std::string &text)
    {
        const auto v = parseFiniteNumber(text);
        return v ? *v : std::nan("");
    }
}  // namespace

TEST(TextNumber, ReadsWhatStodReads)
{
    EXPECT_EQ(read("0"), 0.0);
    EXPECT_EQ(read("42"), 42.0);
    EXPECT_EQ(read("-3.25"), -3.25);
    EXPECT_EQ(read("+7"), 7.0);
    EXPECT_EQ(read(".5"), 0.5);
    EXPECT_EQ(read("5."), 5.0);
    EXPECT_EQ(read("1e3"), 1000.0);
    EXPECT_EQ(read("2.5E-2"), 0.025);
    EXPECT_EQ(read("0x10"), 16.0);                                      // strtod reads hexadecimal too
    EXPECT_EQ(read("1.7976931348623157e308"), 1.7976931348623157e308);  // the largest double
    EXPECT_EQ(read("0.1"), 0.1);  // the nearest double, as the compiler reads the literal
}

TEST(TextNumber, MinusZeroKeepsItsSign)
{
    const auto v = parseFiniteNumber("-0");
    ASSERT_TRUE(v);
    EXPECT_EQ(*v, 0.0);
    EXPECT_TRUE(std::signbit(*v));
}

TEST(TextNumber, LeadingWhiteSpaceOnly)
{
    EXPECT_EQ(read("  12"), 12.0);
    EXPECT_EQ(read("\t\n 12"), 12.0);
    EXPECT_FALSE(parseFiniteNumber("12 "));
    EXPECT_FALSE(parseFiniteNumber("12\n"));
    EXPECT_FALSE(parseFiniteNumber(" "));
}

TEST(TextNumber, RefusesAnythingButOneWholeNumber)
{
    for (const std::string text : {"", "abc", "1a", "1.2.3", "1,5", "--1", "+-1", "1e", "e5", "0x", ". 5", "12 13"})
        EXPECT_FALSE(parseFiniteNumber(text)) << '"' << text << '"';
    EXPECT_FALSE(
        parseFiniteNumber(std::string("1\0"
                                      "2",
                                      3)));  // an embedded NUL ends strtod early
}

TEST(TextNumber, RefusesNonFiniteAndOutOfRange)
{
    for (const std::string text :
         {"inf", "-inf", "INF", "infinity", "nan", "NaN", "-nan", "nan(1)", "1e400", "-1e400", "1e-400"})
        EXPECT_FALSE(parseFiniteNumber(text)) << '"' << text << '"';
}
