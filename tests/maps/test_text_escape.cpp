// The one escaper and the one text-file reader of terraplan's text formats (maps/TextEscape.h,
// maps/TextFile.h): what is kept, what is spelt \xHH, and the reasons a file is refused.
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/TextEscape.h>
#include <terraplan/maps/TextFile.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace mp = terraplan::maps;
namespace tt = terraplan::test;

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

TEST(TextFile, ReadsTheWholeFileNulsIncluded)
{
    const auto path = tt::writeTextFile("text_file.txt", std::string("a\0b\nc", 5));
    EXPECT_EQ(mp::readTextFile(path, "legend file"), std::string("a\0b\nc", 5));
}

TEST(TextFile, RefusesMissingDirectoriesAndEndlessFiles)
{
    const std::string dir = tt::tempDir() + "/text_file_dir";
    std::filesystem::create_directories(dir);
    EXPECT_EQ(tt::mapErrorOf([&] { mp::readTextFile(dir, "legend file"); }),
              dir + ": is a directory, not a legend file");
    EXPECT_EQ(tt::mapErrorOf([&] { mp::readTextFile(dir + "/nope", "config file"); }),
              dir + "/nope: cannot open the config file (No such file or directory)");
    EXPECT_EQ(tt::mapErrorOf([&] { mp::readTextFile("/dev/zero", "config file"); }),
              "/dev/zero: is over 16 MiB: not a config file");
}
