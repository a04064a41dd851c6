// SPDX-License-Identifier: MIT
#include "kestrel/filter/SensorFusion.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "kestrel/math/Rotation.hpp"
#include "kestrel/walk/VelocityLimiter.hpp"
#include "kestrel/walk/WalkGenerator.hpp"

namespace kestrel::filter {
    namespace {

        /// Perfect proprioception of the walk engine: IMU from the true torso motion, legs from the engine.
        TEST(SensorFusion, FollowsAKinematicWalkWithoutTouchSensors) {
            walk::WalkGenerator g;
            walk::VelocityLimiter limiter(g.config().acceleration);
            SensorFusion fusion;
            Eigen::Isometry3d Hwp_true  = Eigen::Isometry3d::Identity();
            std::uint64_t steps         = 0;
            const double dt             = 0.01;
            Eigen::Isometry3d Hwt_prev  = Hwp_true * g.Hpt();
            Eigen::Isometry3d Hwt_start = Hwt_prev;
            Eigen::Isometry3d Hwt_true  = Hwt_prev;
            for (int i = 0; i < 2000; ++i) {
                g.update(dt, limiter.update(dt, {0.2, 0.0, 0.0}));
                if (g.step_count() != steps) {
                    Hwp_true = Hwp_true * g.Hps().inverse();
                    steps    = g.step_count();
                }
                Hwt_true = Hwp_true * g.Hpt();
                // gyro from the rotation between ticks; the engine's torso barely accelerates, so gravity dominates
                const Eigen::AngleAxisd turn(Hwt_prev.linear().transpose() * Hwt_true.linear());
                SensorFusionInput in;
                in.dt            = dt;
                in.gyroscope     = turn.axis() * turn.angle() / dt;
                in.accelerometer = Hwt_true.linear().transpose() * Eigen::Vector3d(0, 0, 9.81);
                in.Htl           = g.foot_pose(walk::Side::LEFT);
                in.Htr           = g.foot_pose(walk::Side::RIGHT);
                in.quasi_static  = g.state() == walk::WalkState::STOPPED;
                fusion.update(in);
                if (i == 0) {
                    Hwt_start = Hwt_true;
                }
                Hwt_prev = Hwt_true;
            }
            const double walked = (Hwt_true.translation() - Hwt_start.translation()).head<2>().norm();
            const double odom   = fusion.Hwt().translation().head<2>().norm();
            EXPECT_GT(walked, 3.0);
            // the kinematic foot-down rule with swing heights of 8.5 cm works on ideal kinematics
            EXPECT_NEAR(odom, walked, 0.01 * walked);
            EXPECT_EQ(fusion.balance(), Balance::UPRIGHT);
            EXPECT_NEAR(fusion.vTw().x(), 0.2, 0.05);
        }

        /// a 100 Hz tick of a robot with both soles flat under its hips (accelerometer and gyro left at zero)
        SensorFusionInput still_standing_input() {
            SensorFusionInput in;
            in.dt  = 0.01;
            in.Htl = math::pose_from_rpy({0, 0.135, -0.44}, {0, 0, 0});
            in.Htr = math::pose_from_rpy({0, -0.135, -0.44}, {0, 0, 0});
            return in;
        }

        TEST(SensorFusion, FreezesPositionWhenFallen) {
            SensorFusion fusion;
            SensorFusionInput in = still_standing_input();
            in.accelerometer     = {0, 0, 9.81};
            fusion.update(in);
            // lying on the back: +g on torso x
            in.accelerometer = {9.81, 0, 0};
            for (int i = 0; i < 500; ++i) {
                fusion.update(in);
            }
            EXPECT_EQ(fusion.balance(), Balance::FALLEN);
            const Eigen::Vector3d frozen = fusion.Hwt().translation();
            in.Htl                       = math::pose_from_rpy({0.3, 0.135, -0.2}, {0, 0, 0});
            fusion.update(in);
            EXPECT_EQ(fusion.Hwt().translation(), frozen);
            EXPECT_EQ(fusion.vTw(), Eigen::Vector3d::Zero());
        }

        TEST(SensorFusion, AttitudeOfATorsoLyingOnItsFrontOrBackKeepsItsAxes) {
            // a robot facing `heading` tips forward (front) or backward (back) a quarter turn and lies still; the
            // heading must not leak into the tilt: the axes' world z components must match the true pose
            for (const double heading : {0.0, 0.7, -2.0}) {
                for (const double pitch : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
                    SensorFusion fusion;
                    SensorFusionInput in           = still_standing_input();
                    const Eigen::Matrix3d Rwt_true = (Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
                                                      Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                                                         .toRotationMatrix();
                    in.accelerometer = Eigen::Vector3d(0, 0, 9.81);
                    in.quasi_static  = true;
                    fusion.update(in);
                    in.accelerometer = Rwt_true.transpose() * Eigen::Vector3d(0, 0, 9.81);
                    for (int i = 0; i < 300; ++i) {
                        fusion.update(in);
                    }
                    const Eigen::Matrix3d Rwt = fusion.Hwt().linear();
                    // lying on the front the torso x axis points down, on the back up; its z axis is horizontal
                    const double x_up = (Rwt * Eigen::Vector3d::UnitX()).z();
                    EXPECT_NEAR(x_up, pitch > 0 ? -1.0 : 1.0, 0.02) << "heading " << heading << " pitch " << pitch;
                    EXPECT_NEAR((Rwt * Eigen::Vector3d::UnitZ()).z(), 0.0, 0.02);
                    EXPECT_NEAR((Rwt * Eigen::Vector3d::UnitY()).z(), 0.0, 0.02);
                    EXPECT_EQ(fusion.balance(), Balance::FALLEN);
                }
            }
        }

        TEST(SensorFusion, TheGroundFrameOfATorsoLyingOnItsFrontKeepsTheFusedHeading) {
            // lying on the front tipped 0.05 rad to the side: the torso x axis is almost vertical, so its projection
            // on the ground points sideways; the ground frame must keep the fused heading (0 here) instead
            SensorFusion fusion;
            SensorFusionInput in           = still_standing_input();
            const Eigen::Matrix3d Rwt_true = (Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()) *
                                              Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()))
                                                 .toRotationMatrix();
            in.accelerometer = Rwt_true.transpose() * Eigen::Vector3d(0, 0, 9.81);
            in.quasi_static  = true;
            for (int i = 0; i < 10; ++i) {
                fusion.update(in);
            }
            const Eigen::Isometry3d Hwr = fusion.Hwr();
            EXPECT_NEAR(math::yaw_of(Hwr.linear()), 0.0, 0.1);
            EXPECT_TRUE((Hwr.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
        }

        TEST(SensorFusion, ARockingRobotLyingDownIsReseededFromGravityWithinASecond) {
            // stood up, then lies on its front while it still rocks (gyro never quiet): the gain-limited Mahony
            // correction would need seconds, so the held 1 g disagreement re-seeds roll and pitch
            SensorFusion fusion;
            SensorFusionInput in = still_standing_input();
            in.accelerometer     = {0, 0, 9.81};
            in.quasi_static      = true;
            fusion.update(in);
            in.quasi_static = false;
            const Eigen::Matrix3d Rwt_true =
                Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
            for (int i = 0; i < 80; ++i) {
                in.gyroscope     = Eigen::Vector3d(0.0, i % 2 == 0 ? 0.2 : -0.2, 0.0);
                in.accelerometer = Rwt_true.transpose() * Eigen::Vector3d(0, 0, 9.81) +
                                   Eigen::Vector3d(0.0, 0.0, i % 3 == 0 ? 2.0 : -1.0);  // contact jolts
                fusion.update(in);
            }
            const Eigen::Matrix3d Rwt = fusion.Hwt().linear();
            EXPECT_NEAR((Rwt * Eigen::Vector3d::UnitX()).z(), -1.0, 0.05)
                << "after 0.8 s (the low-pass settles, then the 0.2 s hold) the x axis points down";
        }

    }  // namespace
}  // namespace kestrel::filter
