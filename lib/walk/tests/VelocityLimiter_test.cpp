// SPDX-License-Identifier: MIT
#include "kestrel/walk/VelocityLimiter.hpp"

#include <gtest/gtest.h>

namespace kestrel::walk {
    namespace {

        TEST(VelocityLimiter, RampsEachAxisAtItsOwnRate) {
            VelocityLimiter lim({0.2, 0.2, 0.5});
            const Eigen::Vector3d target(0.3, -0.1, 1.0);
            Eigen::Vector3d previous = lim.command();
            for (int i = 0; i < 300; ++i) {
                const Eigen::Vector3d now = lim.update(0.01, target);
                const Eigen::Vector3d dv  = (now - previous).cwiseAbs();
                EXPECT_LE(dv.x(), 0.2 * 0.01 + 1e-15);
                EXPECT_LE(dv.y(), 0.2 * 0.01 + 1e-15);
                EXPECT_LE(dv.z(), 0.5 * 0.01 + 1e-15);
                previous = now;
            }
            EXPECT_EQ(lim.command(), target);  // reached exactly, no overshoot
            // 0.3 m/s at 0.2 m/s^2 takes 1.5 s: after 1 s it is at 0.2
            lim.reset();
            for (int i = 0; i < 100; ++i) {
                lim.update(0.01, target);
            }
            EXPECT_NEAR(lim.command().x(), 0.2, 1e-12);
            EXPECT_NEAR(lim.command().y(), -0.1, 1e-12);
        }

        TEST(VelocityLimiter, IgnoresBadDtAndCapsLongGaps) {
            VelocityLimiter lim({0.2, 0.2, 0.5});
            lim.update(-1.0, {1, 1, 1});
            lim.update(0.0, {1, 1, 1});
            EXPECT_EQ(lim.command(), Eigen::Vector3d::Zero());
            lim.update(10.0, {1, 1, 1});
            EXPECT_NEAR(lim.command().x(), 0.2, 1e-12);
            EXPECT_NEAR(lim.command().z(), 0.5, 1e-12);
        }

    }  // namespace
}  // namespace kestrel::walk
