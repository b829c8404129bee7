// RoadMap storage: 1-byte classes + a table when there are at most 255 distinct free weights,
// floats otherwise; both give the same weights, counts and bounds.
#include <terraplan/maps/MapError.h>
#include <terraplan/maps/RoadMap.h>
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <random>

namespace mp = terraplan::maps;

namespace
{
    /** \e n weights drawn from \e distinct values (some blocked), fixed seed. */
    std::vector<float> randomWeights(std::size_t n, int distinct, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::uniform_int_distribution<int> pick(0, distinct);
        std::vector<float> w(n);
        for (auto &v : w)
        {
            const int k = pick(rng);
            v = k == 0 ? mp::BLOCKED : 0.5f + 0.37f * static_cast<float>(k);
        }
        return w;
    }

    void expectSameMap(const mp::RoadMap &a, const mp::RoadMap &b)
    {
        ASSERT_EQ(a.width(), b.width());
        ASSERT_EQ(a.height(), b.height());
        for (int y = 0; y < a.height(); ++y)
            for (int x = 0; x < a.width(); ++x)
            {
                EXPECT_EQ(a.weight(x, y), b.weight(x, y)) << x << "," << y;
                EXPECT_EQ(a.isFree(x, y), b.isFree(x, y)) << x << "," << y;
            }
        EXPECT_EQ(a.freeCount(), b.freeCount());
        EXPECT_EQ(a.minWeight(), b.minWeight());
        EXPECT_EQ(a.maxWeight(), b.maxWeight());
        EXPECT_EQ(a.weightVector(), b.weightVector());
    }
}  // namespace

TEST(RoadMap, FewWeightsAreClassesAndEqualFloats)
{
    const int w = 41, h = 29;
    const auto weights = randomWeights(w * h, 255, 3);
    const mp::RoadMap classes(w, h, weights, 0.5, "c");
    const mp::RoadMap floats(w, h, weights, 0.5, "f", mp::RoadMap::Storage::FLOATS);
    ASSERT_NE(classes.weightClasses(), nullptr);
    ASSERT_NE(classes.weightTable(), nullptr);
    EXPECT_EQ(classes.floatWeights(), nullptr);
    ASSERT_NE(floats.floatWeights(), nullptr);
    EXPECT_EQ(floats.weightClasses(), nullptr);
    expectSameMap(classes, floats);
    EXPECT_EQ(classes.weightVector(), weights);
    // 1 byte per cell, not 4.
    EXPECT_LT(classes.storageBytes(), static_cast<std::size_t>(w * h) + 2048);
    for (std::size_t i = 0; i < weights.size(); ++i)
        EXPECT_EQ(classes.weightTable()[classes.weightClasses()[i]], weights[i]) << i;
}

TEST(RoadMap, MoreThan255DistinctWeightsFallBackToFloats)
{
    const int w = 50, h = 40;
    auto weights = randomWeights(w * h, 255, 4);
    // One more distinct value, at the very end.
    weights.back() = 1000.25f;
    const mp::RoadMap map(w, h, weights);
    EXPECT_EQ(map.weightClasses(), nullptr);
    ASSERT_NE(map.floatWeights(), nullptr);
    EXPECT_EQ(map.weightVector(), weights);
    EXPECT_EQ(map.maxWeight(), 1000.25f);
}

TEST(RoadMap, ClassConstructorChecksItsTable)
{
    using terraplan::test::mapErrorOf;
    const mp::RoadMap map(3, 2, std::vector<std::uint8_t>{0, 1, 2, 2, 1, 0}, {mp::BLOCKED, 2.f, 7.f}, 1.0, "t");
    EXPECT_EQ(map.weight(1, 0), 2.f);
    EXPECT_EQ(map.weight(0, 1), 7.f);
    EXPECT_FALSE(map.isFree(2, 1));
    EXPECT_EQ(map.freeCount(), 4u);
    EXPECT_EQ(map.minWeight(), 2.f);
    EXPECT_EQ(map.maxWeight(), 7.f);
    EXPECT_NE(mapErrorOf(
                  [] {
                      mp::RoadMap(2, 1, std::vector<std::uint8_t>{0, 3}, {mp::BLOCKED, 1.f}, 1.0, "t");
                  })
                  .find("class 3 at pixel (1, 0) has no weight"),
              std::string::npos);
    EXPECT_NE(mapErrorOf(
                  [] {
                      mp::RoadMap(2, 1, std::vector<std::uint8_t>{0, 1}, {mp::BLOCKED, -1.f}, 1.0, "t");
                  })
                  .find("weight at pixel (1, 0) is -1"),
              std::string::npos);
    EXPECT_NE(mapErrorOf(
                  [] {
                      mp::RoadMap(2, 1, std::vector<std::uint8_t>{0, 0}, {mp::BLOCKED, 1.f}, 1.0, "t");
                  })
                  .find("every cell is blocked"),
              std::string::npos);
}

TEST(RoadMap, FloatErrorsAreTheSameInBothStorages)
{
    using terraplan::test::mapErrorOf;
    for (auto storage : {mp::RoadMap::Storage::AUTO, mp::RoadMap::Storage::FLOATS})
        EXPECT_NE(mapErrorOf(
                      [&] {
                          mp::RoadMap(3, 1, {1.f, 0.f, NAN}, 1.0, "t", storage);
                      })
                      .find("weight at pixel (1, 0) is 0"),
                  std::string::npos);
}

TEST(RoadMap, WithBlockedKeepsTheStorage)
{
    const int w = 23, h = 17;
    const auto weights = randomWeights(w * h, 9, 5);
    for (auto storage : {mp::RoadMap::Storage::AUTO, mp::RoadMap::Storage::FLOATS})
    {
        const mp::RoadMap map(w, h, weights, 1.0, "m", storage);
        const auto out = map.withBlocked([](std::size_t i) { return i % 3 == 0; }, 2.0, "out");
        EXPECT_EQ(out.weightClasses() != nullptr, map.weightClasses() != nullptr);
        EXPECT_EQ(out.cell(), mp::CellSize(2.0));
        EXPECT_EQ(out.source(), "out");
        for (std::size_t i = 0; i < weights.size(); ++i)
            EXPECT_EQ(out.weightAt(static_cast<mp::CellIndex>(i)), i % 3 == 0 ? mp::BLOCKED : weights[i]) << i;
    }
    // A full table of 255 free classes still has a class for blocked cells.
    std::vector<float> full(256 * 2);
    for (std::size_t i = 0; i < full.size(); ++i)
        full[i] = 1.f + static_cast<float>(i % 255);
    const mp::RoadMap fullMap(32, 16, full);
    ASSERT_NE(fullMap.weightClasses(), nullptr);
    const auto blocked = fullMap.withBlocked([](std::size_t i) { return i == 7; }, 1.0, "b");
    EXPECT_FALSE(blocked.isFreeAt(7));
    EXPECT_EQ(blocked.freeCount(), full.size() - 1);
}
