// SPDX-License-Identifier: MIT
#include "kestrel/filter/FallDetector.hpp"

#include <gtest/gtest.h>

#include "kestrel/math/Rotation.hpp"

namespace kestrel::filter {
    namespace {

        TEST(FallDetector, SlowLeanIsNotAFallButATopplingOneIs) {
            FallDetector d;
            const double dt = 0.01;
            // lean slowly to 0.5 rad: still upright
            for (int i = 0; i <= 100; ++i) {
                EXPECT_EQ(d.update(dt, math::rpy_to_rotation({0.0, 0.005 * i, 0.0})), Balance::UPRIGHT);
            }
            // topple at 2 rad/s: FALLING once past 0.6 rad, FALLEN past 1.0 rad
            Balance seen     = Balance::UPRIGHT;
            bool was_falling = false;
            for (int i = 0; i < 60; ++i) {
                const double pitch = 0.5 + 0.02 * i;
                seen               = d.update(dt, math::rpy_to_rotation({0.0, pitch, 0.0}));
                if (pitch > 0.62 && pitch < 0.98) {
                    EXPECT_EQ(seen, Balance::FALLING) << pitch;
                    was_falling = true;
                }
            }
            EXPECT_TRUE(was_falling);
            EXPECT_EQ(seen, Balance::FALLEN);
            // standing up again: upright only after recover_time below upright_angle
            int ticks = 0;
            while (d.update(dt, math::rpy_to_rotation({0.0, 0.1, 0.0})) != Balance::UPRIGHT) {
                ++ticks;
                ASSERT_LT(ticks, 1000);
            }
            EXPECT_NEAR(ticks * dt, 0.5, 0.015);
        }

        TEST(FallDetector, ClassifiesHowTheRobotLies) {
            using math::rpy_to_rotation;
            const double h = 1.5707963267948966;
            EXPECT_EQ(classify_lying(Eigen::Matrix3d::Identity()), Lying::UPRIGHT);
            EXPECT_EQ(classify_lying(rpy_to_rotation({0.0, h, 0.3})), Lying::FRONT);       // pitched forward: x down
            EXPECT_EQ(classify_lying(rpy_to_rotation({0.0, -h, -1.0})), Lying::BACK);      // x up
            EXPECT_EQ(classify_lying(rpy_to_rotation({h, 0.0, 0.0})), Lying::RIGHT_SIDE);  // rolled right: y up
            EXPECT_EQ(classify_lying(rpy_to_rotation({-h, 0.0, 2.0})), Lying::LEFT_SIDE);
            EXPECT_EQ(classify_lying(rpy_to_rotation({3.1, 0.0, 0.0})), Lying::UPSIDE_DOWN);
            EXPECT_EQ(classify_lying(rpy_to_rotation({0.0, 1.2, 0.0})), Lying::FRONT);  // mostly on the front
        }

        TEST(FallDetector, ClassifiesFromTheUpDirectionInTheTorsoFrameAtAnyLength) {
            // the world's up direction seen from the torso, as an accelerometer at rest measures it
            EXPECT_EQ(classify_lying_up({0.0, 0.0, 9.81}), Lying::UPRIGHT);
            EXPECT_EQ(classify_lying_up({-9.0, 0.5, 2.0}), Lying::FRONT);
            EXPECT_EQ(classify_lying_up({0.4, 0.0, -0.1}), Lying::BACK);
            EXPECT_EQ(classify_lying_up({0.1, 3.0, 1.0}), Lying::RIGHT_SIDE);
            EXPECT_EQ(classify_lying_up({0.1, -3.0, 1.0}), Lying::LEFT_SIDE);
            EXPECT_EQ(classify_lying_up({0.0, 0.2, -9.0}), Lying::UPSIDE_DOWN);
            for (const Eigen::Vector3d& rpy : {Eigen::Vector3d(0.3, 1.2, -2.0), Eigen::Vector3d(-1.4, 0.2, 0.7)}) {
                const Eigen::Matrix3d Rwt = math::rpy_to_rotation(rpy);
                EXPECT_EQ(classify_lying_up(Rwt.row(2).transpose() * 7.0), classify_lying(Rwt));
            }
        }

    }  // namespace
}  // namespace kestrel::filter
