// RasterLimits: the size a header claims against the cells allowed or the memory available, with
// the memory given (so the answers do not depend on the machine), and the memory reading itself.

#include <terraplan/maps/MapError.h>
#include <terraplan/maps/RasterLimits.h>

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace
{
    using terraplan::maps::AvailableMemory;
    using terraplan::maps::RasterLimits;

    /** The message checkRasterSize throws, or "(accepted)". */
    std::string verdict(long long w, long long h, const RasterLimits &limits, std::optional<AvailableMemory> memory)
    {
        try
        {
            terraplan::maps::checkRasterSize("m.png", w, h, limits, memory);
        }
        catch (const terraplan::maps::MapError &e)
        {
            return e.what();
        }
        return "(accepted)";
    }

    const AvailableMemory FOUR_GB{4000000000ull, "test"};
}  // namespace

TEST(RasterLimits, AcceptsWhatFitsInMemory)
{
    RasterLimits limits;
    limits.bytesPerCell = 40.0;
    EXPECT_EQ(verdict(10000, 10000, limits, FOUR_GB), "(accepted)");  // exactly 4 GB
    EXPECT_EQ(verdict(10000, 10001, limits, FOUR_GB).rfind("m.png: raster claims 10000 x 10001", 0), 0u);
}

TEST(RasterLimits, RefusalNamesFileSizesBytesAndTheOverride)
{
    RasterLimits limits;
    limits.overrideHint = "--max-cells N";
    const std::string m = verdict(60000, 60000, limits, FOUR_GB);
    for (const char *part : {"m.png: ", "60000 x 60000 = 3600000000 cells", "144.0 GB", "40 bytes per cell",
                             "4.0 GB are available (test)", "--max-cells N allows more"})
        EXPECT_NE(m.find(part), std::string::npos) << "'" << part << "' not in " << m;
}

TEST(RasterLimits, MaxCellsReplacesTheMemoryEstimate)
{
    RasterLimits limits;
    limits.maxCells = 1200;
    EXPECT_EQ(verdict(40, 30, limits, AvailableMemory{1, "test"}), "(accepted)");
    EXPECT_NE(verdict(40, 31, limits, FOUR_GB).find("more than the limit of 1200 cells"), std::string::npos);
}

TEST(RasterLimits, MoreCellsThanIndicesAreRefusedWhateverTheLimits)
{
    RasterLimits limits;
    limits.maxCells = terraplan::maps::MAX_INDEXABLE_CELLS;
    const std::string m = verdict(100000, 100000, limits, std::nullopt);
    EXPECT_NE(m.find("10000000000 cells"), std::string::npos) << m;
    EXPECT_NE(m.find("at most 4294967295 cells"), std::string::npos) << m;
    EXPECT_EQ(verdict(65535, 65537, limits, std::nullopt), "(accepted)");  // 2^32 - 1 cells
}

TEST(RasterLimits, UnknownMemoryIsNotAReasonToRefuse)
{
    EXPECT_EQ(verdict(60000, 60000, RasterLimits{}, std::nullopt), "(accepted)");
}

TEST(RasterLimits, EmptyOrNegativeSizesAreRefused)
{
    EXPECT_NE(verdict(0, 5, RasterLimits{}, FOUR_GB).find("0 x 5"), std::string::npos);
    EXPECT_NE(verdict(5, -1, RasterLimits{}, FOUR_GB).find("5 x -1"), std::string::npos);
}

TEST(RasterLimits, AvailableMemoryHonoursTheAddressSpaceLimit)
{
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer's allocator maps memory on demand: under a lowered RLIMIT_AS its next
    // mmap fails and it aborts the child ("ERROR: Failed to mmap"), as CI saw once.
    GTEST_SKIP() << "needs an address-space limit, which AddressSanitizer cannot run under";
#endif
    const auto before = terraplan::maps::availableMemory();
    ASSERT_TRUE(before) << "no /proc/meminfo";
    EXPECT_GT(before->bytes, 0u);
    // A child process (so that this one keeps its limit) lowers RLIMIT_AS and reports.
    ASSERT_EXIT(
        {
            rlimit r{};
            getrlimit(RLIMIT_AS, &r);
            r.rlim_cur = 3ull << 30;  // 3 GiB
            setrlimit(RLIMIT_AS, &r);
            const auto m = terraplan::maps::availableMemory();
            const bool ok = m && m->bytes < (3ull << 30) && m->source.find("ulimit -v") != std::string::npos;
            std::_Exit(ok ? 0 : 1);  // not exit(): static destructors would remove the shared tempDir()
        },
        ::testing::ExitedWithCode(0), "");
}

TEST(RasterLimits, BytesTextUsesDecimalUnits)
{
    EXPECT_EQ(terraplan::maps::bytesText(40), "40 bytes");
    EXPECT_EQ(terraplan::maps::bytesText(1500), "1.5 kB");
    EXPECT_EQ(terraplan::maps::bytesText(4e11), "400.0 GB");
}
