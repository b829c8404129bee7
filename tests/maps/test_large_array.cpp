// Per-cell arrays advised for huge pages (maps/LargeArray.h): a hint that changes no contents.
#include <terraplan/maps/LargeArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

namespace tpm = terraplan::maps;

TEST(LargeArray, ZeroedOfTheAskedSizeAboveAndBelowTheHugePageThreshold)
{
    for (const std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(4095), tpm::LARGE_ARRAY_MIN_BYTES - 1,
                                tpm::LARGE_ARRAY_MIN_BYTES + 4097, std::size_t(3) * tpm::LARGE_ARRAY_MIN_BYTES})
    {
        auto bytes = tpm::largeArray<std::uint8_t>(n);
        ASSERT_EQ(bytes.size(), n);
        EXPECT_TRUE(std::all_of(bytes.begin(), bytes.end(), [](std::uint8_t b) { return b == 0; })) << n;
        auto floats = tpm::largeArray<float>(n / 4);
        ASSERT_EQ(floats.size(), n / 4);
        EXPECT_TRUE(std::all_of(floats.begin(), floats.end(), [](float f) { return f == 0.f; })) << n;
        // Written and read back whole: the advice leaves the memory ordinary.
        for (std::size_t i = 0; i < n; ++i)
            bytes[i] = static_cast<std::uint8_t>(i * 7);
        for (std::size_t i = 0; i < n; i += 4093)
            ASSERT_EQ(bytes[i], static_cast<std::uint8_t>(i * 7)) << i;
    }
}

TEST(LargeArray, AdviceOnAnyRangeIsHarmless)
{
    // Unaligned, tiny, empty and null ranges: no effect, no failure.
    std::vector<std::uint8_t> v(tpm::LARGE_ARRAY_MIN_BYTES + 12345, 9);
    tpm::adviseHugePages(v.data() + 3, v.size() - 5);
    tpm::adviseHugePages(v.data(), 0);
    tpm::adviseHugePages(nullptr, tpm::LARGE_ARRAY_MIN_BYTES);
    EXPECT_TRUE(std::all_of(v.begin(), v.end(), [](std::uint8_t b) { return b == 9; }));
}
