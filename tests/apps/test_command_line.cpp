// The command line's number readers (counts, seeds, shards, time limits) and the run limits that
// keep OMPL's time arithmetic in range.

#include "apps/CommandLine.h"
#include "apps/RunLimits.h"

#include <ompl/util/Time.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace
{
    std::string messageOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "(no error)";
    }
}  // namespace

using terraplan::apps::parseTimeLimit;
using terraplan::apps::parseWhole;

TEST(CommandLine, WholeNumbersAreDigitsInRange)
{
    EXPECT_EQ(parseWhole("0", 0, 10), 0u);
    EXPECT_EQ(parseWhole("10", 0, 10), 10u);
    EXPECT_EQ(parseWhole("18446744073709551615", 0, UINT64_MAX), UINT64_MAX);
    for (const char *bad :
         {"", "-1", "+1", " 1", "1 ", "1.0", "1e3", "0x10", "11", "18446744073709551616", "99999999999999999999999"})
        EXPECT_FALSE(parseWhole(bad, 0, 10)) << bad;
    EXPECT_FALSE(parseWhole("0", 1, 10));
}

TEST(CommandLine, WholeArgumentSaysWhatIsAccepted)
{
    EXPECT_EQ(messageOf([] { terraplan::apps::wholeArgument("--runs", "-1", 1, 4294967295u); }),
              "--runs must be a whole number from 1 to 4294967295, got '-1'");
}

TEST(CommandLine, TimeLimitsArePositiveAndMayBeInfinite)
{
    EXPECT_EQ(parseTimeLimit("1.5"), 1.5);
    EXPECT_EQ(parseTimeLimit("1e10"), 1e10);
    EXPECT_EQ(parseTimeLimit("inf"), std::numeric_limits<double>::infinity());
    EXPECT_EQ(parseTimeLimit("1e400"), std::numeric_limits<double>::infinity());  // too large: no limit
    for (const char *bad : {"", "0", "-1", "-inf", "nan", " 1", "1s", "1e-400"})
        EXPECT_FALSE(parseTimeLimit(bad)) << bad;
}

TEST(CommandLine, ShardsAreIOfNWithOneToN)
{
    const auto s = terraplan::apps::shardArgument("2/3");
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 3u);
    for (const char *bad : {"1/-2", "-1/2", "0/2", "3/2", "1/2/3", "1", "/2", "1/", "1/4294967296"})
        EXPECT_NE(messageOf([&] { terraplan::apps::shardArgument(bad); }).find("--shard must be I/N"),
                  std::string::npos)
            << bad;
}

TEST(RunLimits, UnlimitedTimeNeverFiresOnTime)
{
    for (double t : {1e10, 9e9, 1e308, std::numeric_limits<double>::infinity()})
    {
        EXPECT_TRUE(terraplan::apps::isUnlimitedTime(t)) << t;
        EXPECT_FALSE(terraplan::apps::timeLimitCondition(t)()) << t;
    }
    EXPECT_FALSE(terraplan::apps::isUnlimitedTime(1e9));
    EXPECT_FALSE(terraplan::apps::timeLimitCondition(1e9)());  // 31.7 years ahead, in range
}

TEST(RunLimits, BenchmarkTimeStaysInOmplsRange)
{
    // OMPL's Benchmark adds time::seconds(maxTime) to time::now(); the sum must lie ahead.
    const double t = terraplan::apps::benchmarkMaxTime(std::numeric_limits<double>::infinity());
    EXPECT_EQ(t, terraplan::apps::UNLIMITED_SECONDS);
    const auto now = ompl::time::now();
    EXPECT_GT(now + ompl::time::seconds(t), now + ompl::time::seconds(1e8));
    EXPECT_EQ(terraplan::apps::benchmarkMaxTime(2.5), 2.5);
    const double mb = terraplan::apps::benchmarkMaxMemory(1e308);
    EXPECT_LE(mb * 1024 * 1024, static_cast<double>(std::numeric_limits<std::size_t>::max()));
}
