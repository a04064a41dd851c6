// SPDX-License-Identifier: MIT
// The sensor filter pipeline on the simulated NUgus while it walks, against the simulator's ground truth:
// roll/pitch RMSE < 2 deg, odometry drift < 10 % of the distance, foot-down agreeing with true contact on > 95 %
// of ticks. Distance (KESTREL_ODOMETRY_WALK, m): 3 m in the default set, 10 m in the slow one.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <numbers>

#include <gtest/gtest.h>

#include "SimWalker.hpp"
#include "kestrel/filter/SensorFusion.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/KinematicsData.hpp"
#include "kestrel/kinematics/ServoMap.hpp"
#include "kestrel/math/Rotation.hpp"

#ifndef KESTREL_ODOMETRY_WALK
#define KESTREL_ODOMETRY_WALK 3.0
#endif

namespace kestrel::filter {
    namespace {

        constexpr double RAD_TO_DEG = 180.0 / std::numbers::pi;

        TEST(SensorFusionScenario, TracksGroundTruthWhileWalking) {
            walk::test::SimWalker robot(27);  // the seed's robot and its realistic sensor noise
            const kinematics::RobotModel model = kinematics::parse_urdf_file(nugus::robot_files().urdf);
            const auto joints                  = walk::test::nugus_joints();
            const kinematics::ServoMap map(model, joints);
            kinematics::KinematicsData data(model);
            Eigen::VectorXd q    = model.neutral_configuration();
            const int torso      = model.link_index("torso");
            const int left_sole  = model.link_index("left_foot_base");
            const int right_sole = model.link_index("right_foot_base");

            SensorFusion fusion;
            const double distance = KESTREL_ODOMETRY_WALK;
            const double speed    = 0.2;
            const Eigen::Vector3d command(speed, 0.0, 0.0);

            double sq_roll = 0.0, sq_pitch = 0.0;
            long ticks = 0, agree = 0;
            Eigen::Vector3d truth_start = Eigen::Vector3d::Zero();
            Eigen::Vector3d odom_start  = Eigen::Vector3d::Zero();
            const int stand_ticks       = 100;
            const int walk_ticks = static_cast<int>(distance / (0.9 * speed) / walk::test::SimWalker::CONTROL_DT);
            for (int i = 0; i < stand_ticks + walk_ticks + 150; ++i) {
                robot.tick(i < stand_ticks || i >= stand_ticks + walk_ticks ? Eigen::Vector3d::Zero() : command);
                ASSERT_FALSE(robot.fallen()) << "fell at tick " << i;

                // what the sensor filter module does each tick: forward kinematics, touch loads, fusion
                const sim::RawSensors s = robot.world().read_sensors(0);
                map.to_model(Eigen::Map<const Eigen::VectorXd>(s.joint_position.data(),
                                                               static_cast<Eigen::Index>(s.joint_position.size())),
                             q);
                kinematics::forward_kinematics(model, data, q);
                SensorFusionInput in;
                in.dt            = walk::test::SimWalker::CONTROL_DT;
                in.accelerometer = s.accelerometer;
                in.gyroscope     = s.gyroscope;
                in.Htl           = kinematics::relative_pose(data, torso, left_sole);
                in.Htr           = kinematics::relative_pose(data, torso, right_sole);
                std::array<double, 2> load{0.0, 0.0};
                for (std::size_t c = 0; c < 4; ++c) {
                    load[0] += s.foot_touch[c];
                    load[1] += s.foot_touch[c + 4];
                }
                in.foot_load    = load;
                in.quasi_static = robot.walk().state() == walk::WalkState::STOPPED;
                fusion.update(in);

                // attitude against the true torso orientation (roll and pitch only)
                const Eigen::Isometry3d Hft = robot.world().Hft(0);
                const Eigen::Vector3d truth = math::rotation_to_rpy(Hft.linear());
                const Eigen::Vector3d est   = math::rotation_to_rpy(fusion.Hwt().linear());
                if (i > 20) {
                    sq_roll += std::pow(math::wrap_angle(est.x() - truth.x()), 2);
                    sq_pitch += std::pow(math::wrap_angle(est.y() - truth.y()), 2);
                    // foot-down against the simulator's true foot-floor contacts
                    bool contact[2] = {false, false};
                    for (const sim::Contact& c : robot.world().contacts()) {
                        const bool floor         = c.geom1 == "floor" || c.geom2 == "floor";
                        const std::string& other = c.geom1 == "floor" ? c.geom2 : c.geom1;
                        if (floor && c.normal_force > 1.0) {
                            contact[0] = contact[0] || other.find("left_foot") != std::string::npos;
                            contact[1] = contact[1] || other.find("right_foot") != std::string::npos;
                        }
                    }
                    agree += (contact[0] == fusion.left_down() && contact[1] == fusion.right_down()) ? 1 : 0;
                    ++ticks;
                }
                if (i == stand_ticks) {
                    truth_start = Hft.translation();
                    odom_start  = fusion.Hwt().translation();
                }
            }
            const double roll_rmse  = std::sqrt(sq_roll / static_cast<double>(ticks)) * RAD_TO_DEG;
            const double pitch_rmse = std::sqrt(sq_pitch / static_cast<double>(ticks)) * RAD_TO_DEG;
            // the robot starts facing +x in both frames, so displacements compare directly
            const Eigen::Vector2d truth_moved = (robot.world().Hft(0).translation() - truth_start).head<2>();
            const Eigen::Vector2d odom_moved  = (fusion.Hwt().translation() - odom_start).head<2>();
            const double drift                = (odom_moved - truth_moved).norm();
            const double agreement            = static_cast<double>(agree) / static_cast<double>(ticks);
            std::cout << "walked " << truth_moved.transpose() << " m, odometry " << odom_moved.transpose()
                      << " m, drift " << drift << " m (" << 100.0 * drift / truth_moved.norm() << " %), roll RMSE "
                      << roll_rmse << " deg, pitch RMSE " << pitch_rmse << " deg, foot-down agreement "
                      << 100.0 * agreement << " %\n";
            EXPECT_GT(truth_moved.norm(), 0.8 * distance);
            EXPECT_LT(roll_rmse, 2.0);
            EXPECT_LT(pitch_rmse, 2.0);
            EXPECT_LT(drift, 0.1 * truth_moved.norm());
            EXPECT_GT(agreement, 0.95);
        }

    }  // namespace
}  // namespace kestrel::filter
