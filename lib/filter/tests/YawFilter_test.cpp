// SPDX-License-Identifier: MIT
#include "kestrel/filter/YawFilter.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "kestrel/math/Rotation.hpp"

namespace kestrel::filter {
    namespace {

        TEST(YawFilter, LearnsTheGyroBiasFromKinematics) {
            YawFilter f;
            f.reset(0.0, 0.0);
            double yaw           = 0.0;
            const double dt      = 0.01;
            const double bias    = 0.05;
            double error_at_half = 0.0;
            for (int i = 0; i < 60000; ++i) {
                const double rate = 0.3 * std::sin(i * dt * 0.5);
                yaw               = math::wrap_angle(yaw + rate * dt);
                f.update(dt, rate + bias, yaw);
                if (i == 30000) {
                    error_at_half = math::wrap_angle(f.yaw() - yaw);
                }
            }
            EXPECT_NEAR(f.bias(), bias, 2e-3);
            // the error made while the bias was being learned stays, but once learned the heading stops drifting
            // (a raw gyro integration would drift 0.05 rad/s * 300 s = 15 rad)
            EXPECT_NEAR(math::wrap_angle(f.yaw() - yaw), error_at_half, 0.01);
        }

        TEST(YawFilter, ClampsTheBiasAndRunsGyroOnlyWhenAsked) {
            YawFilter f;
            f.reset(0.0, 0.0);
            for (int i = 0; i < 100000; ++i) {
                f.update(0.01, 1.0, 0.0);  // kinematics say "still", gyro says 1 rad/s
            }
            EXPECT_NEAR(f.bias(), 0.1, 1e-12);
            YawFilter g;
            g.reset(0.0, 0.0);
            for (int i = 0; i < 100; ++i) {
                g.update(0.01, 0.5, 3.0, true);  // kinematic yaw is ignored
            }
            EXPECT_NEAR(g.yaw(), 0.5, 1e-9);
        }

    }  // namespace
}  // namespace kestrel::filter
