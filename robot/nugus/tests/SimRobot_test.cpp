// SPDX-License-Identifier: MIT
#include "kestrel/nugus/SimRobot.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "kestrel/nugus/Camera.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/robot/RobotFolder.hpp"

namespace kestrel::nugus {
    namespace {

        TEST(SimRobot, TheFolderGivesTheServoTableCameraAndEncoder) {
            const sim::RobotSpec spec = sim_robot();
            ASSERT_NE(spec.model, nullptr);
            ASSERT_EQ(spec.servos.size(), SERVO_COUNT);
            for (std::size_t i = 0; i < SERVO_COUNT; ++i) {
                // servos.yaml and the C++ table agree row by row
                EXPECT_EQ(spec.servos[i].name, SERVO_NAMES[i]);
                EXPECT_EQ(spec.servos[i].joint, SERVO_JOINTS[i]);
                EXPECT_DOUBLE_EQ(spec.servos[i].lower, SERVO_TABLE[i].lower) << SERVO_NAMES[i];
                EXPECT_DOUBLE_EQ(spec.servos[i].upper, SERVO_TABLE[i].upper) << SERVO_NAMES[i];
                // the simulated servos are mjlab's per servo model (motion.md §1.7); XH540 = MX-106
                const bool mx64 = SERVO_TABLE[i].model == ServoModel::MX64;
                const auto& p   = spec.servos[i].parameters;
                EXPECT_DOUBLE_EQ(p.kp, mx64 ? 31.16 : 56.05) << SERVO_NAMES[i];
                EXPECT_DOUBLE_EQ(p.kd, mx64 ? 0.678 : 1.655) << SERVO_NAMES[i];
                EXPECT_DOUBLE_EQ(p.force_limit, mx64 ? 6.16 : 11.09) << SERVO_NAMES[i];
                EXPECT_DOUBLE_EQ(p.armature, mx64 ? 0.01195 : 0.0266) << SERVO_NAMES[i];
                EXPECT_DOUBLE_EQ(p.damping, 0.05) << SERVO_NAMES[i];
                EXPECT_DOUBLE_EQ(p.frictionloss, 0.0) << SERVO_NAMES[i];
            }
            EXPECT_DOUBLE_EQ(spec.encoder_resolution, ENCODER_RESOLUTION);
            EXPECT_EQ(spec.imu_link, "imu");
            EXPECT_EQ(spec.foot_links[0], "left_foot");
            EXPECT_EQ(spec.foot_links[1], "right_foot");
            EXPECT_EQ(spec.sole_links[0], "left_foot_base");
            EXPECT_EQ(spec.sole_links[1], "right_foot_base");
            EXPECT_DOUBLE_EQ(spec.foot_friction, 1.0);
            EXPECT_EQ(spec.camera_link, HEAD_CAMERA_FRAME);
            EXPECT_EQ(spec.lens.width, HEAD_CAMERA_RECTILINEAR.width);
            EXPECT_EQ(spec.lens.height, HEAD_CAMERA_RECTILINEAR.height);
            EXPECT_DOUBLE_EQ(spec.lens.focal_length, HEAD_CAMERA_RECTILINEAR.focal_length_px);
            EXPECT_NEAR(spec.model->total_mass(), 6.681, 1e-3);
        }

        TEST(SimRobot, StandPoseIsInServoIdOrderAndMirrored) {
            const auto q = stand_pose();
            ASSERT_EQ(q.size(), SERVO_COUNT);
            EXPECT_DOUBLE_EQ(q[index(ServoID::R_KNEE)], 1.20);
            std::array<double, SERVO_COUNT> a{};
            std::copy(q.begin(), q.end(), a.begin());
            EXPECT_EQ(mirror_positions(a), a);
            for (const auto& row : SERVO_TABLE) {
                EXPECT_GE(q[index(row.id)], row.lower) << row.name;
                EXPECT_LE(q[index(row.id)], row.upper) << row.name;
            }
        }

        TEST(SimRobot, ReadsTheFolderKestrelRobotDirPointsTo) {
            // a copy of robot/nugus with a stiffer MX-64 in a temporary folder of robots
            const std::filesystem::path robots =
                std::filesystem::temp_directory_path() / ("kestrel_nugus_sim_" + std::to_string(::getpid()));
            std::filesystem::remove_all(robots);
            std::filesystem::create_directories(robots / "nugus");
            const std::filesystem::path source = std::filesystem::path(KESTREL_SOURCE_DIR) / "robot/nugus";
            for (const char* file : {"robot.yaml", "nugus.urdf", "camera.yaml"}) {
                std::filesystem::copy_file(source / file, robots / "nugus" / file);
            }
            std::stringstream servos;
            servos << std::ifstream(source / "servos.yaml").rdbuf();
            std::string text = servos.str();
            text.replace(text.find("kp: 31.16"), 9, "kp: 40.00");
            std::ofstream(robots / "nugus/servos.yaml") << text;

            ::setenv(robot::ROBOT_DIR_VARIABLE, robots.c_str(), 1);
            const RobotFiles files    = robot_files();
            const sim::RobotSpec spec = sim_robot();
            ::unsetenv(robot::ROBOT_DIR_VARIABLE);
            std::filesystem::remove_all(robots);

            EXPECT_EQ(files.folder, robots / "nugus");
            EXPECT_EQ(files.urdf, robots / "nugus/nugus.urdf");
            EXPECT_EQ(spec.model->source(), (robots / "nugus/nugus.urdf").string());
            EXPECT_DOUBLE_EQ(spec.servos[index(ServoID::HEAD_YAW)].parameters.kp, 40.0);
            EXPECT_DOUBLE_EQ(spec.servos[index(ServoID::R_KNEE)].parameters.kp, 56.05);
            // without the variable: the build's own folder again
            EXPECT_DOUBLE_EQ(sim_robot().servos[index(ServoID::HEAD_YAW)].parameters.kp, 31.16);
        }

    }  // namespace
}  // namespace kestrel::nugus
