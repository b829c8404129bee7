// LoadProgress: the hook hears only rasters above PROGRESS_MIN_CELLS.
#include <terraplan/maps/LoadProgress.h>

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace mp = terraplan::maps;

TEST(LoadProgress, OnlyLargeRastersReachTheHook)
{
    std::vector<std::pair<std::string, double>> heard;
    mp::setLoadProgressHook([&](const std::string &path, double f) { heard.emplace_back(path, f); });
    mp::reportLoadProgress("small.tif", mp::PROGRESS_MIN_CELLS, 0.5);
    mp::reportLoadProgress("large.tif", mp::PROGRESS_MIN_CELLS + 1, 0.25);
    mp::reportLoadProgress("large.tif", mp::PROGRESS_MIN_CELLS + 1, 1.0);
    mp::setLoadProgressHook({});
    mp::reportLoadProgress("large.tif", mp::PROGRESS_MIN_CELLS + 1, 1.0);  // no hook: nothing
    ASSERT_EQ(heard.size(), 2u);
    EXPECT_EQ(heard[0], std::make_pair(std::string("large.tif"), 0.25));
    EXPECT_EQ(heard[1], std::make_pair(std::string("large.tif"), 1.0));
}
