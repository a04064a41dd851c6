// SPDX-License-Identifier: MIT
#include "kestrel/filter/SensorFusion.hpp"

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

        TEST(SensorFusion, FreezesPositionWhenFallen) {
            SensorFusion fusion;
            SensorFusionInput in;
            in.dt            = 0.01;
            in.Htl           = math::pose_from_rpy({0, 0.135, -0.44}, {0, 0, 0});
            in.Htr           = math::pose_from_rpy({0, -0.135, -0.44}, {0, 0, 0});
            in.accelerometer = {0, 0, 9.81};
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

    }  // namespace
}  // namespace kestrel::filter
