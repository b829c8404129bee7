#include <terraplan/imagery/SurfaceFeatures.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace terraplan;

TEST(SurfaceFeatures, IndicesMatchTheirDefinitions)
{
    EXPECT_FLOAT_EQ(imagery::ndvi(0.6f, 0.2f), 0.5f);
    EXPECT_FLOAT_EQ(imagery::ndvi(0.f, 0.f), 0.f);
    // ExG = 2g - r - b of the chromatic coordinates: (2 * 0.5 - 0.3 - 0.2) / 1.0
    EXPECT_FLOAT_EQ(imagery::excessGreen(0.3f, 0.5f, 0.2f), 0.5f);
    EXPECT_FLOAT_EQ(imagery::excessGreen(0.4f, 0.4f, 0.4f), 0.f);  // grey
    EXPECT_FLOAT_EQ(imagery::excessGreen(0.f, 0.f, 0.f), 0.f);
    // VARI = (G - R) / (G + R - B)
    EXPECT_FLOAT_EQ(imagery::vari(0.2f, 0.5f, 0.1f), 0.3f / 0.6f);
    EXPECT_FLOAT_EQ(imagery::vari(0.2f, 0.3f, 0.5f), 0.f);   // G + R - B = 0
    EXPECT_FLOAT_EQ(imagery::vari(0.1f, 0.9f, 0.95f), 1.f);  // clamped
    for (int f = 0; f < imagery::FEATURE_COUNT; ++f)
    {
        const auto feature = static_cast<imagery::Feature>(f);
        EXPECT_EQ(imagery::featureByName(imagery::featureName(feature)), feature);
    }
    EXPECT_FALSE(imagery::featureByName("greenness"));
}

TEST(SurfaceFeatures, WidthOfAStripOnRectangularCellsIsItsWidthInMetres)
{
    // A horizontal strip of 7 rows in a 40 x 15 grid of 2 m x 3 m cells: 21 m wide.
    const int w = 40, h = 15;
    std::vector<bool> road(static_cast<std::size_t>(w) * h, false);
    for (int y = 4; y <= 10; ++y)
        for (int x = 0; x < w; ++x)
            road[static_cast<std::size_t>(y) * w + x] = true;
    const auto width = imagery::roadWidth(w, h, road, maps::CellSize(2.0, 3.0));
    for (int y = 4; y <= 10; ++y)
        for (int x = 12; x < 28; ++x)  // away from the grid's edges, which count as the road's end
            EXPECT_FLOAT_EQ(width[static_cast<std::size_t>(y) * w + x], 21.f) << x << "," << y;
    EXPECT_EQ(width[2 * w + 5], 0.f);
    // A vertical strip of 3 columns: 6 m.
    std::vector<bool> col(static_cast<std::size_t>(w) * h, false);
    for (int y = 0; y < h; ++y)
        for (int x = 20; x <= 22; ++x)
            col[static_cast<std::size_t>(y) * w + x] = true;
    const auto cw = imagery::roadWidth(w, h, col, maps::CellSize(2.0, 3.0));
    for (int x = 20; x <= 22; ++x)
        EXPECT_FLOAT_EQ(cw[7 * w + x], 6.f);
}

TEST(SurfaceFeatures, WidthOfAWideningRoadReachesItsEdges)
{
    // A wedge: rows 15 - h .. 15 + h with h = 3 + x / 10 cells, 1 m cells. Its centre line is no
    // 8-neighbourhood maximum (the road widens along it), but a maximum across it.
    const int w = 80, h = 31;
    std::vector<bool> road(static_cast<std::size_t>(w) * h, false);
    for (int x = 0; x < w; ++x)
        for (int y = 15 - (3 + x / 10); y <= 15 + (3 + x / 10); ++y)
            road[static_cast<std::size_t>(y) * w + x] = true;
    const auto width = imagery::roadWidth(w, h, road, 1.0);
    // Column 45 holds 15 rows (8 .. 22); discs centred a little further on, where the road holds
    // 17 rows, reach it too: every cell of the column, edges included, is 15 to 17 cells wide
    // (not the 1 cell twice its own distance would give at the edge).
    for (int y = 8; y <= 22; ++y)
    {
        EXPECT_GE(width[static_cast<std::size_t>(y) * w + 45], 15.f) << y;
        EXPECT_LE(width[static_cast<std::size_t>(y) * w + 45], 17.f) << y;
    }
}

TEST(SurfaceFeatures, TextureIsTheStandardDeviationOverTheWindowsRoadPixels)
{
    // 9 x 9 image, road everywhere but column 8; brightness alternates 0.2 / 0.6 by column on
    // the road, and is 1.0 off it (which must not count).
    const int w = 9, h = 9;
    imagery::ImageBands bands;
    bands.width = w;
    bands.height = h;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    bands.red.resize(n);
    std::vector<bool> road(n, true);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            road[i] = x != 8;
            bands.red[i] = x == 8 ? 1.f : (x % 2 ? 0.6f : 0.2f);
        }
    bands.green = bands.red;
    bands.blue = bands.red;
    imagery::FeatureOptions o;
    o.window = 3;
    const auto f = imagery::computeFeatures(bands, road, o);
    ASSERT_EQ(f.roadCells.size(), n - h);
    EXPECT_FALSE(f.has(imagery::Feature::NDVI));
    EXPECT_FALSE(f.has(imagery::Feature::SLOPE));
    for (std::size_t k = 0; k < f.roadCells.size(); ++k)
    {
        const int x = static_cast<int>(f.roadCells[k] % w), y = static_cast<int>(f.roadCells[k] / w);
        if (x < 1 || x > 6 || y < 1 || y > 7)
            continue;
        // Three columns: two of one value, one of the other: sd = 0.4 * sqrt(2) / 3.
        EXPECT_NEAR(f.value(imagery::Feature::TEXTURE, k), 0.4 * std::sqrt(2.0) / 3.0, 1e-5) << x << "," << y;
        EXPECT_NEAR(f.value(imagery::Feature::BRIGHTNESS, k), x % 2 ? 0.6 : 0.2, 1e-6);
        EXPECT_FLOAT_EQ(f.value(imagery::Feature::EXG, k), 0.f);
    }
    // Column 7 sees columns 6 and 7 only (8 is off the road): sd = 0.2.
    EXPECT_NEAR(f.value(imagery::Feature::TEXTURE, 4 * 8 + 7), 0.2, 1e-5);
    o.window = 4;
    EXPECT_THROW(imagery::computeFeatures(bands, road, o), std::invalid_argument);
}

TEST(SurfaceFeatures, SlopeIsTakenPerRoadPixel)
{
    imagery::ImageBands bands;
    bands.width = 3;
    bands.height = 1;
    bands.red = bands.green = bands.blue = {0.1f, 0.2f, 0.3f};
    const std::vector<bool> road{true, false, true};
    const std::vector<float> slope{0.05f, 0.5f, 0.25f};
    const auto f = imagery::computeFeatures(bands, road, {}, &slope);
    ASSERT_TRUE(f.has(imagery::Feature::SLOPE));
    EXPECT_FLOAT_EQ(f.value(imagery::Feature::SLOPE, 0), 0.05f);
    EXPECT_FLOAT_EQ(f.value(imagery::Feature::SLOPE, 1), 0.25f);
}
