#include <terraplan/imagery/WeightRaster.h>

#include "tests/support/TestRasters.h"

#include <terraplan/maps/MapError.h>
#include <terraplan/maps/RasterWarp.h>
#include <terraplan/maps/RoadMapIO.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace terraplan;

namespace
{
    std::string bytesOf(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    imagery::SurfaceFeatures twoRoadPixels()
    {
        imagery::SurfaceFeatures f;
        f.width = 4;
        f.height = 3;
        f.roadCells = {1, 6};
        return f;
    }

    imagery::Classification twoClasses()
    {
        imagery::Classification c;
        c.classes = {{"paved", 1.f, {0, 200, 0}, ""}, {"mud", 7.5f, {255, 255, 255}, ""}};
        c.classOf = {1, 0};
        return c;
    }
}  // namespace

TEST(WeightRaster, GridHasClassWeightsOnRoadsAndNodataOrOffroadElsewhere)
{
    const auto f = twoRoadPixels();
    auto c = twoClasses();
    auto w = imagery::weightGrid(f, c);
    EXPECT_EQ(w, (std::vector<float>{0, 7.5f, 0, 0, 0, 0, 1.f, 0, 0, 0, 0, 0}));
    w = imagery::weightGrid(f, c, 50.f);
    EXPECT_EQ(w[0], 50.f);
    EXPECT_EQ(w[1], 7.5f);
    c.classes[1].weight = maps::BLOCKED;
    c.classOf[0] = 1;
    EXPECT_EQ(imagery::weightGrid(f, c, 50.f)[1], imagery::WEIGHT_NODATA);
}

TEST(WeightRaster, TiffKeepsGeoreferenceAndReadsBackAsARoadMap)
{
    for (int epsg : {4326, 32633})
    {
        maps::GeoReference geo;
        geo.geoTransform = epsg == 4326 ? std::array<double, 6>{{10.0, 2e-5, 0.0, 50.0, 0.0, -1e-5}}
                                        : std::array<double, 6>{{500000.0, 2.0, 0.0, 5000000.0, 0.0, -3.0}};
        geo.crsWkt = maps::epsgWkt(epsg);
        const std::string path = test::tempDir() + "/w" + std::to_string(epsg) + ".tif";
        const auto weights = imagery::weightGrid(twoRoadPixels(), twoClasses());
        imagery::writeWeightTiff(path, 4, 3, weights, geo);
        const auto frame = maps::readRasterFrame(path);
        EXPECT_EQ(frame.width, 4);
        EXPECT_EQ(frame.height, 3);
        ASSERT_TRUE(frame.geo);
        EXPECT_EQ(frame.geo->geoTransform, geo.geoTransform);
        EXPECT_TRUE(maps::sameCrs(frame.geo->crsWkt, geo.crsWkt));
        EXPECT_EQ(maps::crsText(frame.geo->crsWkt), "EPSG:" + std::to_string(epsg));
        const auto map = maps::loadWeightRaster(path);
        EXPECT_FALSE(map.isFree(0, 0));
        EXPECT_FLOAT_EQ(map.weight(1, 0), 7.5f);
        EXPECT_FLOAT_EQ(map.weight(2, 1), 1.f);
        // The same input gives the same bytes.
        const std::string again = test::tempDir() + "/w" + std::to_string(epsg) + "_again.tif";
        imagery::writeWeightTiff(again, 4, 3, weights, geo);
        EXPECT_EQ(bytesOf(path), bytesOf(again));
    }
}

TEST(WeightRaster, PreviewHasTheClassColours)
{
    const std::string path = test::tempDir() + "/preview.png";
    imagery::writePreviewPng(path, twoRoadPixels(), twoClasses(), false);
    int w = 0, h = 0;
    const auto road = maps::readMask(path, w, h);  // non-black pixels
    EXPECT_EQ(w, 4);
    EXPECT_EQ(h, 3);
    EXPECT_TRUE(road[1]);
    EXPECT_TRUE(road[6]);
    EXPECT_FALSE(road[0]);
    const auto colours =
        maps::loadColourMap(path, maps::Legend::parse("0 200 0 1\n255 255 255 7.5\n0 0 0 blocked\n", "l"));
    EXPECT_FLOAT_EQ(colours.weight(1, 0), 7.5f);
    EXPECT_FLOAT_EQ(colours.weight(2, 1), 1.f);
    EXPECT_THROW(
        imagery::writePreviewPng(test::tempDir() + "/no/such/folder.png", twoRoadPixels(), twoClasses(), false),
        maps::MapError);
}
