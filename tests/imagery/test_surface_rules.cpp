#include <terraplan/imagery/SurfaceRules.h>

#include "tests/imagery/SyntheticSurfaces.h"
#include "tests/support/TestRasters.h"

#include <gtest/gtest.h>

using namespace terraplan;

namespace
{
    std::string parseError(const std::string &text)
    {
        return test::mapErrorOf([&] { imagery::SurfaceRules::parse(text, "r.rules"); });
    }

    std::array<float, imagery::FEATURE_COUNT> point(float exg, float texture)
    {
        std::array<float, imagery::FEATURE_COUNT> v{};
        v[static_cast<int>(imagery::Feature::EXG)] = exg;
        v[static_cast<int>(imagery::Feature::TEXTURE)] = texture;
        return v;
    }
}  // namespace

TEST(SurfaceRules, ParsesTheScenesRules)
{
    const auto rules = imagery::SurfaceRules::parse(test::sceneRules(false), "scene.rules");
    ASSERT_EQ(rules.rules().size(), 3u);
    const auto &gravel = rules.rules()[1];
    EXPECT_EQ(gravel.surface.name, "gravel");
    EXPECT_FLOAT_EQ(gravel.surface.weight, 5.f);
    EXPECT_EQ(gravel.surface.colour, (std::array<std::uint8_t, 3>{230, 200, 0}));
    EXPECT_EQ(gravel.line, 3);
    EXPECT_EQ(rules.features(), (std::vector<imagery::Feature>{imagery::Feature::EXG, imagery::Feature::TEXTURE}));
    EXPECT_TRUE(gravel.matches(point(0.f, 0.05f)));   // [0.05, inf): the lower bound is in
    EXPECT_FALSE(gravel.matches(point(0.2f, 0.1f)));  // [-inf, 0.2): the upper bound is out
    EXPECT_TRUE(rules.rules()[2].matches(point(0.2f, 0.f)));
}

TEST(SurfaceRules, BlockedWeightAndRepeatedClass)
{
    const auto rules = imagery::SurfaceRules::parse(
        "road 2 0,200,0 slope=-inf..0.2\n"
        "steep blocked 255,0,0 slope=0.2..0.5\n"
        "road 2 0,200,0 slope=0.5..inf  # odd, but allowed\n",
        "s.rules");
    EXPECT_EQ(rules.rules()[1].surface.weight, maps::BLOCKED);
    EXPECT_EQ(rules.rules().size(), 3u);
    EXPECT_NE(parseError("a 1 0,0,0 slope=-inf..1\na 2 0,0,0 slope=1..inf\n").find("r.rules:2:"), std::string::npos);
}

TEST(SurfaceRules, RefusesAGapNamingTheFileTheLineAndThePlace)
{
    const std::string msg = parseError(
        "paved 1 0,200,0 exg=-inf..0.1 texture=-inf..0.05\n"
        "gravel 5 230,200,0 exg=-inf..0.1 texture=0.06..inf\n"
        "green 20 255,255,255 exg=0.1..inf\n");
    EXPECT_NE(msg.find("r.rules:3:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("no rule covers exg in [-1, 0.1) and texture in [0.05, 0.06)"), std::string::npos) << msg;
}

TEST(SurfaceRules, NoRuleNeedCoverValuesBelowAFeaturesLeast)
{
    // Widths and textures are >= 0, the indices >= -1: [0, ...) and [-1, ...) start the partition.
    EXPECT_EQ(parseError("narrow 9 0,0,0 width=0..4\nwide 1 0,0,0 width=4..inf\n"), "(no error)");
    EXPECT_EQ(parseError("bare 1 0,0,0 exg=-1..0.1\ngreen 9 0,0,0 exg=0.1..inf\n"), "(no error)");
    EXPECT_NE(parseError("bare 1 0,0,0 exg=-0.5..0.1\ngreen 9 0,0,0 exg=0.1..inf\n").find("exg in [-1, -0.5)"),
              std::string::npos);
    // ndvi can be exactly 1: a top range must end at inf.
    EXPECT_NE(parseError("bare 1 0,0,0 ndvi=-1..0.3\ngreen 9 0,0,0 ndvi=0.3..1\n").find("ndvi in [1, inf)"),
              std::string::npos);
}

TEST(SurfaceRules, RefusesAnOverlapNamingBothLines)
{
    const std::string msg = parseError(
        "# two rules\n"
        "paved 1 0,200,0 exg=-inf..0.1\n"
        "\n"
        "green 20 255,255,255 exg=0.05..inf\n");
    EXPECT_NE(msg.find("r.rules:4:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("overlaps rule 'paved' (line 2)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("exg in [0.05, 0.1)"), std::string::npos) << msg;
    // A rule without ranges takes everything: alone it is a partition, with another an overlap.
    EXPECT_EQ(parseError("all 1 0,0,0\n"), "(no error)");
    EXPECT_NE(parseError("all 1 0,0,0\nsome 2 0,0,0 width=0..1\n").find("overlaps"), std::string::npos);
}

TEST(SurfaceRules, RefusesMalformedLinesWithTheirLine)
{
    EXPECT_NE(parseError("paved 0 0,200,0\n").find("r.rules:1: weight must be"), std::string::npos);
    EXPECT_NE(parseError("paved 1 0,200\n").find("r.rules:1: colour"), std::string::npos);
    EXPECT_NE(parseError("paved 1 0,200,0,1\n").find("colour"), std::string::npos);
    EXPECT_NE(parseError("paved 1 0,300,0\n").find("colour"), std::string::npos);
    EXPECT_NE(parseError("\npaved 1 0,200,0 greenness=0..1\n").find("r.rules:2: unknown feature 'greenness'"),
              std::string::npos);
    EXPECT_NE(parseError("paved 1 0,200,0 exg=0.5..0.1\n").find("LO < HI"), std::string::npos);
    EXPECT_NE(parseError("paved 1 0,200,0 exg=0.5\n").find("FEATURE=LO..HI"), std::string::npos);
    EXPECT_NE(parseError("paved 1 0,200,0 exg=-inf..inf exg=-inf..inf\n").find("twice"), std::string::npos);
    EXPECT_NE(parseError("paved 1\n").find("expected NAME WEIGHT R,G,B"), std::string::npos);
    EXPECT_NE(parseError("# nothing\n").find("r.rules: has no rules"), std::string::npos);
}

TEST(SurfaceRules, ClassifyRefusesAFeatureTheInputLacks)
{
    const auto rules = imagery::SurfaceRules::parse(test::sceneRules(true), "nir.rules");
    imagery::SurfaceFeatures f;  // no NDVI
    f.values[static_cast<int>(imagery::Feature::TEXTURE)] = {0.f};
    f.values[static_cast<int>(imagery::Feature::EXG)] = {0.f};
    f.roadCells = {0};
    const std::string msg = test::mapErrorOf([&] { rules.classify(f); });
    EXPECT_NE(msg.find("nir.rules:2:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("--nir BAND"), std::string::npos) << msg;
}

TEST(SurfaceRules, FirstMatchAndNanGetsNoClass)
{
    const auto rules =
        imagery::SurfaceRules::parse("flat 1 0,200,0 slope=-inf..0.1\nsteep 9 255,0,0 slope=0.1..inf\n", "s.rules");
    imagery::SurfaceFeatures f;
    f.roadCells = {0, 1, 2};
    f.values[static_cast<int>(imagery::Feature::SLOPE)] = {0.05f, 0.3f, std::nanf("")};
    const auto c = rules.classify(f);
    ASSERT_EQ(c.classes.size(), 2u);
    EXPECT_EQ(c.classOf, (std::vector<std::uint8_t>{0, 1, imagery::Classification::NO_CLASS}));
    EXPECT_EQ(c.counts(), (std::vector<std::size_t>{1, 1, 1}));
}
