// SPDX-License-Identifier: MIT
// The full walking scenario set (label slow): 100 steps at every speed of the issue, each without a fall, at least
// 70 % of the commanded distance and under 10 % drift across the walking direction; and the fastest speeds.
#include <iostream>

#include <gtest/gtest.h>

#include "SimWalker.hpp"

namespace kestrel::walk {
    namespace {

        struct Case {
            const char* name;
            Eigen::Vector3d command;
            std::uint64_t seed;
        };

        class WalkSpeeds : public ::testing::TestWithParam<Case> {};

        TEST_P(WalkSpeeds, HundredSteps) {
            const Case& c = GetParam();
            test::SimWalker robot(c.seed);  // each case its own robot and sensor noise
            const test::WalkOutcome out = test::walk_steps(robot, c.command, 100);
            std::cout << c.name << ": moved " << out.moved.transpose() << " m, turned " << out.turned << " rad in "
                      << out.seconds << " s\n";
            ASSERT_FALSE(out.fell) << c.name;
            const Eigen::Vector2d v = c.command.head<2>();
            if (v.norm() > 0.0) {
                // progress along the command and drift across it
                const Eigen::Vector2d along = v.normalized();
                const double progress       = out.moved.dot(along);
                const double drift          = std::abs(out.moved.x() * along.y() - out.moved.y() * along.x());
                EXPECT_GE(progress, 0.7 * v.norm() * out.seconds) << c.name;
                EXPECT_LT(drift, 0.1 * progress) << c.name;
            } else {
                EXPECT_GE(out.turned * (c.command.z() > 0 ? 1.0 : -1.0), 0.7 * std::abs(c.command.z()) * out.seconds)
                    << c.name;
                EXPECT_LT(out.moved.norm(), 0.5) << c.name;
            }
        }

        INSTANTIATE_TEST_SUITE_P(Issue,
                                 WalkSpeeds,
                                 ::testing::Values(Case{"forward_0.1", {0.1, 0.0, 0.0}, 201},
                                                   Case{"forward_0.2", {0.2, 0.0, 0.0}, 202},
                                                   Case{"forward_0.3", {0.3, 0.0, 0.0}, 203},
                                                   Case{"backward_0.2", {-0.2, 0.0, 0.0}, 204},
                                                   Case{"left_0.1", {0.0, 0.1, 0.0}, 205},
                                                   Case{"right_0.1", {0.0, -0.1, 0.0}, 206},
                                                   Case{"turn_left_0.5", {0.0, 0.0, 0.5}, 207},
                                                   Case{"turn_right_0.5", {0.0, 0.0, -0.5}, 208}),
                                 [](const ::testing::TestParamInfo<Case>& param) {
                                     std::string n = param.param.name;
                                     for (char& ch : n) {
                                         ch = ch == '.' ? '_' : ch;
                                     }
                                     return n;
                                 });

    }  // namespace
}  // namespace kestrel::walk
