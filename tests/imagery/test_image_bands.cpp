#include <terraplan/imagery/ImageBands.h>
#include <terraplan/imagery/SurfaceFeatures.h>

#include "tests/imagery/SyntheticSurfaces.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace terraplan;

namespace
{
    maps::RasterFrame frameOf(const std::string &path)
    {
        return maps::readRasterFrame(path);
    }
}  // namespace

TEST(ImageBands, ReadsRgbScaledToOneOnTheMasksGrid)
{
    const auto scene = test::writeSurfaceScene("bands_rgb", test::utmGrid(), false);
    const auto bands = imagery::readImageBands(scene.image, {}, frameOf(scene.mask), scene.mask);
    EXPECT_EQ(bands.width, 150);
    EXPECT_EQ(bands.height, 96);
    EXPECT_FALSE(bands.hasNir());
    EXPECT_EQ(bands.bands.red, 1);
    EXPECT_EQ(bands.bands.blue, 3);
    // Row 12 is paved: grey 118 +- 3 in red.
    const float red = bands.red[12 * 150 + 40];
    EXPECT_GE(red, 115.f / 255.f - 1e-6f);
    EXPECT_LE(red, 121.f / 255.f + 1e-6f);
}

TEST(ImageBands, ReadsTheChosenNearInfraredBand)
{
    const auto scene = test::writeSurfaceScene("bands_nir", test::geographicGrid(), true);
    imagery::BandChoice c;
    c.nir = 4;
    const auto bands = imagery::readImageBands(scene.image, c, frameOf(scene.mask), scene.mask);
    ASSERT_TRUE(bands.hasNir());
    const float nir = bands.nir[76 * 150 + 10];  // vegetated: 200 +- 8
    EXPECT_GE(nir, 192.f / 255.f - 1e-6f);
    EXPECT_LE(nir, 208.f / 255.f + 1e-6f);
}

TEST(ImageBands, RefusesABandOutOfRangeNamingTheCount)
{
    const auto scene = test::writeSurfaceScene("bands_range", test::utmGrid(), false);
    imagery::BandChoice c;
    c.nir = 4;
    const std::string msg =
        test::mapErrorOf([&] { imagery::readImageBands(scene.image, c, frameOf(scene.mask), scene.mask); });
    EXPECT_NE(msg.find(scene.image), std::string::npos) << msg;
    EXPECT_NE(msg.find("no band 4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("3 bands"), std::string::npos) << msg;
}

TEST(ImageBands, RefusesAGreyImageWithoutChosenBands)
{
    const std::string grey = test::writeImage("bands_grey.png", 4, 3, 1, std::vector<std::uint8_t>(12, 100));
    const std::string mask = test::writeImage("bands_grey_mask.png", 4, 3, 1, std::vector<std::uint8_t>(12, 255));
    const std::string msg = test::mapErrorOf([&] { imagery::readImageBands(grey, {}, frameOf(mask), mask); });
    EXPECT_NE(msg.find("1 colour band"), std::string::npos) << msg;
    imagery::BandChoice c{1, 1, 1, 0};
    const auto bands = imagery::readImageBands(grey, c, frameOf(mask), mask);
    EXPECT_FLOAT_EQ(bands.green[5], 100.f / 255.f);
}

TEST(ImageBands, RefusesAnImageOfAnotherSizeExtentOrCrs)
{
    const auto scene = test::writeSurfaceScene("bands_grid", test::utmGrid(), false);
    const auto mask = frameOf(scene.mask);
    {
        auto g = test::utmGrid();
        g.width = 140;
        const auto other = test::writeSurfaceScene("bands_grid_size", g, false);
        const std::string msg = test::mapErrorOf([&] { imagery::readImageBands(other.image, {}, mask, scene.mask); });
        EXPECT_NE(msg.find("not on the mask's grid"), std::string::npos) << msg;
        EXPECT_NE(msg.find("140 x 96"), std::string::npos) << msg;
        EXPECT_NE(msg.find("150 x 96"), std::string::npos) << msg;
    }
    {
        auto g = test::utmGrid();
        g.geoTransform[0] += 10.0;  // shifted by 5 cells
        const auto other = test::writeSurfaceScene("bands_grid_extent", g, false);
        const std::string msg = test::mapErrorOf([&] { imagery::readImageBands(other.image, {}, mask, scene.mask); });
        EXPECT_NE(msg.find("not on the mask's grid"), std::string::npos) << msg;
    }
    {
        auto g = test::utmGrid();
        g.epsg = 32634;
        const auto other = test::writeSurfaceScene("bands_grid_crs", g, false);
        const std::string msg = test::mapErrorOf([&] { imagery::readImageBands(other.image, {}, mask, scene.mask); });
        EXPECT_NE(msg.find("EPSG:32634"), std::string::npos) << msg;
    }
}

TEST(ImageBands, NamesAMissingFile)
{
    const auto scene = test::writeSurfaceScene("bands_missing", test::utmGrid(), false);
    const std::string missing = test::tempDir() + "/no_such_image.tif";
    const std::string msg =
        test::mapErrorOf([&] { imagery::readImageBands(missing, {}, frameOf(scene.mask), scene.mask); });
    EXPECT_NE(msg.find(missing), std::string::npos) << msg;
}

TEST(ImageBands, NodataOffTheRoadIsFineOnTheRoadRefused)
{
    // 16 x 16, three bands, nodata 0 at pixel (0, 0); the road is the right half.
    const int n = 16 * 16;
    std::vector<double> v(3 * n, 100.0);
    for (int b = 0; b < 3; ++b)
        v[static_cast<std::size_t>(b * n)] = 0.0;
    const std::string image = test::writeTiledTiff("nodata_image.tif", 16, 16, 3, "Byte", v, 16, 0.0);
    std::vector<std::uint8_t> maskPixels(n, 0);
    std::vector<bool> road(n, false);
    for (int i = 0; i < n; ++i)
        if (i % 16 >= 8)
            maskPixels[static_cast<std::size_t>(i)] = 255, road[static_cast<std::size_t>(i)] = true;
    const std::string mask = test::writeImage("nodata_mask.png", 16, 16, 1, maskPixels);
    const auto bands = imagery::readImageBands(image, {}, frameOf(mask), mask);
    EXPECT_TRUE(std::isnan(bands.red[0]));
    EXPECT_FLOAT_EQ(bands.red[1], 100.f / 255.f);
    EXPECT_EQ(imagery::computeFeatures(bands, road, {}).roadCells.size(), 128u);
    road[0] = true;
    const std::string msg = test::mapErrorOf([&] { imagery::computeFeatures(bands, road, {}); });
    EXPECT_NE(
        msg.find(image + ": has no data (nodata or not finite) at 1 road pixel(s) of the mask, the first at (0, 0)"),
        std::string::npos)
        << msg;
}
