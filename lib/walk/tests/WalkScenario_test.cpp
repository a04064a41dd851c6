// SPDX-License-Identifier: MIT
#include <iostream>

#include <gtest/gtest.h>

#include "SimWalker.hpp"

namespace kestrel::walk {
    namespace {

        TEST(WalkScenario, Experiment) {
            test::SimWalker robot;
            ASSERT_TRUE(robot.run(2.0, Eigen::Vector3d::Zero())) << "fell while standing";
            const Eigen::Vector3d start = robot.world().Hft(0).translation();
            std::cout << "stand torso " << start.transpose() << "\n";
            const bool up             = robot.run(20.0, {0.2, 0.0, 0.0});
            const Eigen::Vector3d end = robot.world().Hft(0).translation();
            std::cout << "up " << up << " t " << robot.world().time() << " moved " << (end - start).transpose()
                      << " steps " << robot.walk().step_count() << "\n";
        }

    }  // namespace
}  // namespace kestrel::walk
