// SPDX-License-Identifier: MIT
#include "kestrel/walk/WalkConfig.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace kestrel::walk {
    namespace {

        std::string message_of(const WalkConfig& c) {
            try {
                validate(c);
            } catch (const std::invalid_argument& e) {
                return e.what();
            }
            return "";
        }

        TEST(WalkConfig, DefaultsAreTheReferenceValues) {
            const WalkConfig c;
            EXPECT_DOUBLE_EQ(c.period, 0.32);
            EXPECT_DOUBLE_EQ(c.step.height, 0.085);
            EXPECT_DOUBLE_EQ(c.step.width, 0.27);
            EXPECT_DOUBLE_EQ(c.step.apex_ratio, 0.4);
            EXPECT_DOUBLE_EQ(c.torso.height, 0.44);
            EXPECT_NEAR(c.torso.pitch, 12.0 * 3.14159265358979 / 180.0, 1e-9);
            EXPECT_EQ(c.step.limits, Eigen::Vector3d(0.5, 0.2, 0.4));
            EXPECT_EQ(c.torso.sway_offset, Eigen::Vector3d(0.0, 0.1, 0.0));
            EXPECT_EQ(c.acceleration, Eigen::Vector3d(0.2, 0.2, 0.5));
            EXPECT_EQ(message_of(c), "");
        }

        TEST(WalkConfig, NamesTheBadParameter) {
            WalkConfig c;
            c.step.apex_ratio = 1.0;
            EXPECT_NE(message_of(c).find("step.apex_ratio"), std::string::npos);
            c        = WalkConfig{};
            c.period = 0.0;
            EXPECT_NE(message_of(c).find("period"), std::string::npos);
            c                 = WalkConfig{};
            c.step.limits.y() = -0.1;
            EXPECT_NE(message_of(c).find("step.limits"), std::string::npos);
            c                  = WalkConfig{};
            c.torso.sway_ratio = 0.0;
            EXPECT_NE(message_of(c).find("torso.sway_ratio"), std::string::npos);
        }

    }  // namespace
}  // namespace kestrel::walk
