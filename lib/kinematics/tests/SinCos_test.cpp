// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/SinCos.hpp"

#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace kestrel::kinematics {
    namespace {

        TEST(SinCos, MatchesLibmToAFewUlp) {
            std::mt19937 rng(31);
            std::uniform_real_distribution<double> small(-4.0, 4.0), large(-2000.0, 2000.0);
            double worst = 0.0;
            for (int i = 0; i < 200000; ++i) {
                const double x = i % 2 == 0 ? small(rng) : large(rng);
                double s = 0.0, c = 0.0;
                sincos(x, s, c);
                worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
            }
            EXPECT_LT(worst, 1e-15);
            // quadrant boundaries and exact values
            for (const double x : {0.0,
                                   std::numbers::pi / 4,
                                   std::numbers::pi / 2,
                                   std::numbers::pi,
                                   -std::numbers::pi / 2,
                                   3 * std::numbers::pi / 4,
                                   1e5,
                                   -1e5}) {
                double s = 0.0, c = 0.0;
                sincos(x, s, c);
                EXPECT_NEAR(s, std::sin(x), 4e-16 * std::max(1.0, std::abs(x) / 1e3)) << x;
                EXPECT_NEAR(c, std::cos(x), 4e-16 * std::max(1.0, std::abs(x) / 1e3)) << x;
            }
        }

        TEST(SinCos, HugeAndNonFiniteFallBackToLibm) {
            double s = 0.0, c = 0.0;
            sincos(1e300, s, c);
            EXPECT_EQ(s, std::sin(1e300));
            EXPECT_EQ(c, std::cos(1e300));
            sincos(std::numeric_limits<double>::quiet_NaN(), s, c);
            EXPECT_TRUE(std::isnan(s) && std::isnan(c));
        }

    }  // namespace
}  // namespace kestrel::kinematics
