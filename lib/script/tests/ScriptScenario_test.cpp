// SPDX-License-Identifier: MIT
// The NUgus scripts (robot/nugus/scripts) played on the simulated robot: Stand holds, the kicks send a ball
// forward and the robot stays up; and the files themselves: every script loads, KickLeft mirrors KickRight.
#include <array>
#include <iostream>

#include <gtest/gtest.h>

#include "SimWalker.hpp"
#include "kestrel/script/Script_config.hpp"

namespace kestrel::script {
    namespace {

        const std::filesystem::path SCRIPTS = std::filesystem::path(KESTREL_SOURCE_DIR) / "robot/nugus/scripts";

        const std::array<std::string_view, nugus::SERVO_COUNT>& names() {
            return nugus::SERVO_NAMES;
        }

        /// Plays a script from the robot's current joint angles, then holds its last frame for `settle` seconds.
        void play(walk::test::SimWalker& robot, const Script& s, double settle) {
            sim::World& world = robot.world();
            const Timeline tl(s, world.joint_positions(0));
            std::vector<Setpoint> sp(nugus::SERVO_COUNT);
            for (double t = 0.0; t < tl.duration() + settle; t += walk::test::SimWalker::CONTROL_DT) {
                tl.sample(t, sp);
                for (std::size_t i = 0; i < sp.size(); ++i) {
                    if (sp[i].active) {
                        world.set_servo(
                            0, static_cast<int>(i), sim::ServoTarget{sp[i].position, sp[i].gain, sp[i].torque > 0.0});
                    }
                }
                world.step(walk::test::SimWalker::SUBSTEPS);
            }
        }

        TEST(ScriptFiles, EveryNugusScriptLoads) {
            const auto n = names();
            for (const char* file : {"Stand", "Relax", "KickLeft", "KickRight"}) {
                const Script s = load_script(SCRIPTS / (std::string(file) + ".yaml"), n);
                EXPECT_FALSE(s.frames.empty()) << file;
                EXPECT_GT(s.duration(), 0.0) << file;
            }
        }

        TEST(ScriptFiles, KickLeftIsTheMirrorOfKickRight) {
            const auto n       = names();
            const Script right = load_script(SCRIPTS / "KickRight.yaml", n);
            const Script left  = load_script(SCRIPTS / "KickLeft.yaml", n);
            ASSERT_EQ(left.frames.size(), right.frames.size());
            for (std::size_t k = 0; k < right.frames.size(); ++k) {
                EXPECT_DOUBLE_EQ(left.frames[k].duration.count(), right.frames[k].duration.count());
                for (const Target& t : right.frames[k].targets) {
                    const nugus::ServoInfo& info = nugus::SERVO_TABLE[t.servo];
                    const auto it                = std::find_if(left.frames[k].targets.begin(),
                                                 left.frames[k].targets.end(),
                                                 [&](const Target& l) { return l.servo == nugus::index(info.mirror); });
                    ASSERT_NE(it, left.frames[k].targets.end()) << info.name << " frame " << k;
                    EXPECT_NEAR(it->position, info.mirror_sign * t.position, 1e-4) << info.name << " frame " << k;
                }
            }
        }

        TEST(ScriptScenario, StandHolds) {
            walk::test::SimWalker robot;
            const double start_z = robot.world().Hft(0).translation().z();
            play(robot, load_script(SCRIPTS / "Stand.yaml", names()), 5.0);
            EXPECT_FALSE(robot.fallen());
            EXPECT_NEAR(robot.world().Hft(0).translation().z(), start_z, 0.01);
        }

        class Kick : public ::testing::TestWithParam<int> {};

        TEST_P(Kick, SendsTheBallForwardAndStaysUp) {
            const int side = GetParam();  // 0 left foot, 1 right foot
            walk::test::SimWalker robot;
            ASSERT_TRUE(robot.run(1.0, Eigen::Vector3d::Zero()));
            // the ball 0.22 m in front of the kicking sole, on the ground
            sim::World& world            = robot.world();
            const Eigen::Isometry3d sole = world.Hfs(0)[static_cast<std::size_t>(side)];
            Eigen::Vector3d ball         = sole * Eigen::Vector3d(0.22, 0.0, 0.0);
            ball.z()                     = world.description().ball.radius;
            world.place_ball(ball);
            const Eigen::Matrix3d Rft = world.Hft(0).linear();
            play(robot, load_script(SCRIPTS / (side == 0 ? "KickLeft.yaml" : "KickRight.yaml"), names()), 3.0);
            const Eigen::Vector3d moved = Rft.transpose() * (world.rBFf() - ball);
            std::cout << (side == 0 ? "KickLeft" : "KickRight") << ": ball moved " << moved.head<2>().transpose()
                      << " m (torso frame at the start)\n";
            EXPECT_FALSE(robot.fallen());
            EXPECT_GT(moved.x(), 2.0);  // the issue asks for at least 2 m forward
            EXPECT_LT(std::abs(moved.y()), 0.5 * moved.x());
        }

        INSTANTIATE_TEST_SUITE_P(Feet, Kick, ::testing::Values(0, 1));

    }  // namespace
}  // namespace kestrel::script
