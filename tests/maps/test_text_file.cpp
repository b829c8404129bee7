// The one text-file reader of terraplan's text formats (maps/TextFile.h): the whole file, and
// the reasons a file is refused.
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/TextFile.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace mp = terraplan::maps;
namespace tt = terraplan::test;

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
