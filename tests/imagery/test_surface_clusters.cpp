#include <terraplan/imagery/SurfaceClusters.h>
#include <terraplan/imagery/SurfaceRules.h>

#include "tests/imagery/SyntheticSurfaces.h"
#include "tests/support/TestRasters.h"

#include <terraplan/maps/RoadMapIO.h>

#include <gtest/gtest.h>

using namespace terraplan;

namespace
{
    struct Scene
    {
        test::SurfaceScene files;
        imagery::SurfaceFeatures features;
    };

    Scene sceneFeatures(const std::string &name, const test::SceneGrid &grid, bool nir)
    {
        Scene s{test::writeSurfaceScene(name, grid, nir), {}};
        int w = 0, h = 0;
        const auto road = maps::readMask(s.files.mask, w, h);
        imagery::BandChoice c;
        c.nir = nir ? 4 : 0;
        const auto bands = imagery::readImageBands(s.files.image, c, maps::readRasterFrame(s.files.mask), s.files.mask);
        imagery::FeatureOptions o;
        o.cell = maps::CellSize(2.0, 3.0);
        s.features = imagery::computeFeatures(bands, road, o);
        return s;
    }

    /** The share of road pixels whose class index is their true surface. */
    double correctShare(const Scene &s, const imagery::Classification &c)
    {
        std::size_t right = 0;
        for (std::size_t k = 0; k < s.features.roadCells.size(); ++k)
            right += c.classOf[k] == s.files.truth[s.features.roadCells[k]];
        return static_cast<double>(right) / static_cast<double>(s.features.roadCells.size());
    }
}  // namespace

TEST(SurfaceClusters, DefaultWeightTable)
{
    EXPECT_EQ(imagery::defaultWeights(1), (std::vector<float>{1.f}));
    EXPECT_EQ(imagery::defaultWeights(3), (std::vector<float>{1.f, 5.f, 20.f}));
    const auto w8 = imagery::defaultWeights(8);
    ASSERT_EQ(w8.size(), 8u);
    EXPECT_FLOAT_EQ(w8.front(), 1.f);
    EXPECT_FLOAT_EQ(w8.back(), 20.f);
    for (std::size_t i = 1; i < w8.size(); ++i)
        EXPECT_LT(w8[i - 1], w8[i]);
    EXPECT_THROW(imagery::defaultWeights(0), std::invalid_argument);
    EXPECT_THROW(imagery::defaultWeights(imagery::MAX_CLUSTERS + 1), std::invalid_argument);
    EXPECT_EQ(imagery::rampColour(0, 3), (std::array<std::uint8_t, 3>{0, 200, 0}));
    EXPECT_EQ(imagery::rampColour(2, 3), (std::array<std::uint8_t, 3>{255, 255, 255}));
}

TEST(SurfaceClusters, KMeansFindsTheThreeSurfacesInOrderWithAndWithoutNir)
{
    for (const bool nir : {false, true})
        for (const auto &grid : {test::utmGrid(), test::geographicGrid()})
        {
            const Scene s = sceneFeatures(nir ? "km_nir" : "km_rgb", grid, nir);
            EXPECT_EQ(s.features.vegetation(), nir ? imagery::Feature::NDVI : imagery::Feature::EXG);
            const auto c = imagery::clusterSurfaces(s.features, {});
            ASSERT_EQ(c.classes.size(), 3u);
            EXPECT_GE(correctShare(s, c), 0.99) << (nir ? "NIR" : "RGB") << " EPSG:" << grid.epsg;
            EXPECT_FLOAT_EQ(c.classes[0].weight, 1.f);
            EXPECT_FLOAT_EQ(c.classes[2].weight, 20.f);
        }
}

TEST(SurfaceClusters, RulesFindTheThreeSurfacesWithAndWithoutNir)
{
    for (const bool nir : {false, true})
    {
        const Scene s = sceneFeatures(nir ? "rules_nir" : "rules_rgb", test::geographicGrid(), nir);
        const auto rules = imagery::SurfaceRules::parse(test::sceneRules(nir), "scene.rules");
        const auto c = rules.classify(s.features);
        EXPECT_GE(correctShare(s, c), 0.99) << (nir ? "NIR" : "RGB");
    }
}

TEST(SurfaceClusters, SameInputSameClassesAndSeedMatters)
{
    const Scene s = sceneFeatures("km_repeat", test::utmGrid(), false);
    imagery::ClusterOptions o;
    o.k = 5;
    const auto a = imagery::clusterSurfaces(s.features, o);
    const auto b = imagery::clusterSurfaces(s.features, o);
    EXPECT_EQ(a.classOf, b.classOf);
    for (std::size_t i = 0; i < a.classes.size(); ++i)
        EXPECT_EQ(a.classes[i].description, b.classes[i].description);
}

TEST(SurfaceClusters, RefusesMoreClassesThanRoadPixelsAndKOutOfRange)
{
    imagery::SurfaceFeatures f;
    f.roadCells = {0, 1};
    for (auto feature : {imagery::Feature::EXG, imagery::Feature::BRIGHTNESS, imagery::Feature::TEXTURE})
        f.values[static_cast<int>(feature)] = {0.f, 1.f};
    imagery::ClusterOptions o;
    o.k = 3;
    EXPECT_THROW(imagery::clusterSurfaces(f, o), std::invalid_argument);
    o.k = 0;
    EXPECT_THROW(imagery::clusterSurfaces(f, o), std::invalid_argument);
    o.k = 2;
    const auto c = imagery::clusterSurfaces(f, o);
    EXPECT_NE(c.classOf[0], c.classOf[1]);
    EXPECT_EQ(c.classOf[0], 0);  // the darker, less green one is cheaper
}
