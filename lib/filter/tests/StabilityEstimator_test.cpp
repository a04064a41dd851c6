// SPDX-License-Identifier: MIT
#include "kestrel/filter/StabilityEstimator.hpp"

#include <gtest/gtest.h>

namespace kestrel::filter {
    namespace {

        constexpr double DT = 0.01;  // s, the sensor period

        // n updates with the same readings; the stance after the last
        Stance hold(StabilityEstimator& e, int n, Balance balance, double tilt, double rate, bool left, bool right) {
            Stance s = e.stance();
            for (int i = 0; i < n; ++i) {
                s = e.update(DT, balance, tilt, rate, left, right);
            }
            return s;
        }

        TEST(StabilityEstimator, StillOnBothFeetIsStaticThenStandingAfterTheHoldTime) {
            StabilityEstimator e(StabilityConfig{0.25, 0.2, 0.3});
            EXPECT_EQ(hold(e, 1, Balance::UPRIGHT, 0.05, 0.01, true, true), Stance::STATIC);
            EXPECT_EQ(hold(e, 27, Balance::UPRIGHT, 0.05, 0.01, true, true), Stance::STATIC);   // 0.28 s
            EXPECT_EQ(hold(e, 3, Balance::UPRIGHT, 0.05, 0.01, true, true), Stance::STANDING);  // 0.31 s
        }

        TEST(StabilityEstimator, AnyConditionBrokenIsDynamicAndRestartsTheHold) {
            for (int broken = 0; broken < 4; ++broken) {
                StabilityEstimator e;
                ASSERT_EQ(hold(e, 50, Balance::UPRIGHT, 0.05, 0.01, true, true), Stance::STANDING);
                const double tilt = broken == 0 ? 0.6 : 0.05;  // leaning
                const double rate = broken == 1 ? 0.5 : 0.01;  // swaying
                const bool left   = broken != 2;               // a foot up
                const bool right  = broken != 3;
                EXPECT_EQ(hold(e, 1, Balance::UPRIGHT, tilt, rate, left, right), Stance::DYNAMIC) << broken;
                // back to still: STATIC first, not STANDING at once
                EXPECT_EQ(hold(e, 1, Balance::UPRIGHT, 0.05, 0.01, true, true), Stance::STATIC) << broken;
            }
        }

        TEST(StabilityEstimator, AFallOverridesAndStandingMustBeEarnedAgain) {
            StabilityEstimator e;
            ASSERT_EQ(hold(e, 50, Balance::UPRIGHT, 0.05, 0.01, true, true), Stance::STANDING);
            EXPECT_EQ(hold(e, 1, Balance::FALLING, 0.7, 2.0, true, false), Stance::FALLING);
            EXPECT_EQ(hold(e, 1, Balance::FALLEN, 1.5, 0.0, false, false), Stance::FALLEN);
            // lying still with both "feet down" (the touch sensors see the floor) is still FALLEN
            EXPECT_EQ(hold(e, 100, Balance::FALLEN, 1.5, 0.0, true, true), Stance::FALLEN);
            EXPECT_EQ(hold(e, 1, Balance::UPRIGHT, 0.05, 0.01, true, true), Stance::STATIC);
        }

        TEST(StabilityEstimator, Names) {
            EXPECT_EQ(to_string(Stance::STANDING), "STANDING");
            EXPECT_EQ(to_string(Stance::DYNAMIC), "DYNAMIC");
        }

    }  // namespace
}  // namespace kestrel::filter
