// SPDX-License-Identifier: MIT
// Walking on the simulated NUgus, the fast subset of the scenario tests (the full set is WalkScenario_slow_test):
// 100 steps forward at 0.2 m/s, turning on the spot, start/stop alternations, and two seeds (two robots with their
// own masses, friction, servo strength and sensor noise) walking apart.
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "SimWalker.hpp"

namespace kestrel::walk {
    namespace {

        TEST(WalkScenario, HundredStepsForward) {
            test::SimWalker robot(21);
            const Eigen::Vector3d v(0.2, 0.0, 0.0);
            const test::WalkOutcome out = test::walk_steps(robot, v, 100);
            std::cout << "0.2 m/s: walked " << out.moved.transpose() << " m in " << out.seconds << " s, turned "
                      << out.turned << " rad\n";
            ASSERT_FALSE(out.fell);
            EXPECT_GE(out.moved.x(), 0.7 * v.x() * out.seconds);
            EXPECT_LT(std::abs(out.moved.y()), 0.1 * out.moved.x());
        }

        TEST(WalkScenario, TurnsOnTheSpot) {
            test::SimWalker robot(22);
            const test::WalkOutcome out = test::walk_steps(robot, {0.0, 0.0, 0.5}, 100);
            std::cout << "0.5 rad/s: turned " << out.turned << " rad in " << out.seconds << " s, moved "
                      << out.moved.transpose() << " m\n";
            ASSERT_FALSE(out.fell);
            EXPECT_GE(out.turned, 0.7 * 0.5 * out.seconds);
            EXPECT_LT(out.moved.norm(), 0.5);  // stays roughly on the spot
        }

        TEST(WalkScenario, SeedsAreDifferentRobotsThatAllWalk) {
            // each seed draws the robot's masses, friction, servo strength and its sensor noise: the same command
            // takes two seeds to different places, and both forward
            std::vector<Eigen::Vector2d> ends;
            for (const std::uint64_t seed : {24U, 25U}) {
                test::SimWalker robot(seed);
                const test::WalkOutcome out = test::walk_steps(robot, {0.2, 0.0, 0.0}, 20);
                ASSERT_FALSE(out.fell) << "seed " << seed;
                EXPECT_GT(out.moved.x(), 0.5 * 0.2 * out.seconds) << "seed " << seed;
                ends.push_back(out.moved.head<2>());
            }
            EXPECT_GT((ends[0] - ends[1]).norm(), 1e-4);
        }

        TEST(WalkScenario, StartStopAlternations) {
            test::SimWalker robot(23);
            ASSERT_TRUE(robot.run(1.0, Eigen::Vector3d::Zero()));
            for (int k = 0; k < 20; ++k) {
                ASSERT_TRUE(robot.run(2.0, {0.2, 0.0, 0.0})) << "fell walking, alternation " << k;
                ASSERT_TRUE(robot.run(2.0, Eigen::Vector3d::Zero())) << "fell stopping, alternation " << k;
                // stopped: both feet carry weight and the torso is still
                EXPECT_EQ(robot.walk().state(), WalkState::STOPPED) << k;
                const sim::RawSensors s = robot.world().read_sensors(0);
                double left = 0.0, right = 0.0;
                for (int c = 0; c < 4; ++c) {
                    left += s.foot_touch[static_cast<std::size_t>(c)];
                    right += s.foot_touch[static_cast<std::size_t>(c + 4)];
                }
                EXPECT_GT(left, 10.0) << "left foot not down after stop " << k;
                EXPECT_GT(right, 10.0) << "right foot not down after stop " << k;
                // still: no more than the residual sway of PD servos (walking is 0.2 m/s and about 1 rad/s); the
                // gyro reading, bias and noise included, under the sensor filter's still_rate (0.2 rad/s)
                EXPECT_LT(robot.world().vTf(0).norm(), 0.05) << k;
                EXPECT_LT(s.gyroscope.norm(), 0.2) << k;
            }
        }

    }  // namespace
}  // namespace kestrel::walk
