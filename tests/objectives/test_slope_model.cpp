// The slope factor and its parameters (objectives/SlopeModel.h), against the definition
// (1 + k_up max(g,0) + k_down max(-g,0)) sqrt(1 + g^2).
#include <terraplan/objectives/SlopeModel.h>

#include "tests/support/TestTerrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace to = terraplan::objectives;

using terraplan::test::slopeParams;

TEST(SlopeModel, FactorIsTheDefinition)
{
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 1000; ++i)
    {
        const double g = 3 * u(rng), kUp = 5 * std::abs(u(rng)), kDown = 5 * std::abs(u(rng));
        const double expected = (1 + kUp * std::max(g, 0.0) + kDown * std::max(-g, 0.0)) * std::sqrt(1 + g * g);
        EXPECT_DOUBLE_EQ(to::slopeFactor(g, kUp, kDown), expected) << g << " " << kUp << " " << kDown;
        EXPECT_GE(to::slopeFactor(g, kUp, kDown), 1.0);  // the minimum the heuristics rely on
    }
}

TEST(SlopeModel, UpUsesKUpAndDownUsesKDown)
{
    EXPECT_EQ(to::slopeFactor(0.0, 7.0, 9.0), 1.0);
    EXPECT_DOUBLE_EQ(to::slopeFactor(0.5, 2.0, 0.0), 2.0 * std::sqrt(1.25));
    EXPECT_DOUBLE_EQ(to::slopeFactor(-0.5, 2.0, 0.0), std::sqrt(1.25));
    EXPECT_DOUBLE_EQ(to::slopeFactor(-0.5, 0.0, 2.0), 2.0 * std::sqrt(1.25));
    EXPECT_DOUBLE_EQ(to::slopeFactor(0.75, 1.5, 1.5), to::slopeFactor(-0.75, 1.5, 1.5));  // equal k: symmetric
    EXPECT_DOUBLE_EQ(to::slopeFactor(1.0, 0.0, 0.0), std::sqrt(2.0));  // only the surface length is left
}

TEST(SlopeModel, ParametersAreChecked)
{
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_NO_THROW(to::SlopeParams{}.check());
    EXPECT_NO_THROW(slopeParams(0, 0, inf).check());
    EXPECT_NO_THROW(slopeParams(10, 3, 0.01).check());
    for (const auto &p : {slopeParams(-1, 0, inf), slopeParams(0, -1, inf), slopeParams(NAN, 0, inf),
                          slopeParams(0, NAN, inf), slopeParams(inf, 0, inf), slopeParams(0, inf, inf),
                          slopeParams(1, 0, 0), slopeParams(1, 0, -0.5), slopeParams(1, 0, NAN)})
        EXPECT_THROW(p.check(), std::invalid_argument) << p.kUp << " " << p.kDown << " " << p.maxGrade;
}
