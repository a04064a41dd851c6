// SPDX-License-Identifier: MIT
#include "kestrel/sim/World.hpp"

#include <cstring>

#include <gtest/gtest.h>

#include "TestRobot.hpp"
#include "kestrel/sim/Error.hpp"

namespace kestrel::sim {
    namespace {

        WorldDescription one_robot(const std::filesystem::path& urdf) {
            WorldDescription w;
            w.robot = nugus_robot(urdf);
            w.robots.push_back({"red1_", Team::RED, Eigen::Vector3d(-1.0, 0.5, 0.3), nugus_stand_pose()});
            w.ball_position = Eigen::Vector3d(0.5, 0.0, w.ball.radius);
            return w;
        }

        TEST(World, StandsThirtySeconds) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            World world(one_robot(urdf));
            const double target = world.Hft(0).translation().z();
            double lowest = 1e9, highest = -1e9;
            for (int i = 0; i < 15000; ++i) {
                world.step();
                if (i % 50 == 0) {
                    const double z = world.Hft(0).translation().z();
                    lowest         = std::min(lowest, z);
                    highest        = std::max(highest, z);
                }
            }
            EXPECT_NEAR(world.time(), 30.0, 1e-9);
            const Eigen::Isometry3d Hft = world.Hft(0);
            std::cout << "target " << target << " final " << Hft.translation().transpose() << " range " << lowest
                      << " " << highest << "\n";
            EXPECT_NEAR(Hft.translation().z(), target, 0.01);
            EXPECT_GT(lowest, target - 0.01);
            EXPECT_LT(highest, target + 0.01);
            EXPECT_GT(Hft.linear()(2, 2), 0.9);  // torso z axis still up
        }

    }  // namespace
}  // namespace kestrel::sim
