// The one escaper of terraplan's text formats (maps/TextEscape.h): what is kept and what is
// spelt \xHH.
#include <terraplan/maps/TextEscape.h>

#include <gtest/gtest.h>

#include <string>

namespace mp = terraplan::maps;

TEST(TextEscape, PrintableAsciiAndValidUtf8AreKept)
{
    EXPECT_EQ(mp::escapeText("time_limit = 3 # [s]"), "time_limit = 3 # [s]");
    EXPECT_EQ(mp::escapeText("a\\b"), "a\\b");
    EXPECT_EQ(mp::escapeText("H\xc3\xb6he \xe2\x82\xac \xf0\x9f\x97\xba"), "H\xc3\xb6he \xe2\x82\xac \xf0\x9f\x97\xba");
}

TEST(TextEscape, ControlBytesAreSpeltOut)
{
    EXPECT_EQ(mp::escapeText(std::string("ti\0me", 5)), "ti\\x00me");
    EXPECT_EQ(mp::escapeText("\x1b[31mred"), "\\x1b[31mred");
    EXPECT_EQ(mp::escapeText("a\tb\rc\nd\x7f"), "a\\tb\\rc\\nd\\x7f");
}

TEST(TextEscape, InvalidUtf8AndC1ControlsAreSpeltOut)
{
    EXPECT_EQ(mp::escapeText("\xff"), "\\xff");                    // never a UTF-8 byte
    EXPECT_EQ(mp::escapeText("\xc3"), "\\xc3");                    // a lead byte cut short
    EXPECT_EQ(mp::escapeText("\xc3("), "\\xc3(");                  // not followed by a continuation
    EXPECT_EQ(mp::escapeText("\xc0\xaf"), "\\xc0\\xaf");           // overlong '/'
    EXPECT_EQ(mp::escapeText("\xe0\x80\xaf"), "\\xe0\\x80\\xaf");  // overlong '/', three bytes
    EXPECT_EQ(mp::escapeText("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a UTF-16 surrogate
    EXPECT_EQ(mp::escapeText("\xc2\x9b"), "\\xc2\\x9b");           // C1 CSI, a terminal escape
}
