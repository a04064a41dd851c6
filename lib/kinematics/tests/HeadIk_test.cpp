// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/HeadIk.hpp"

#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"

namespace kestrel::kinematics {
    namespace {

        TEST(HeadIk, CameraAxisPassesThroughTheTarget) {
            const RobotModel m = test::nugus();
            KinematicsData d(m);
            HeadIk head(m, "left_camera", "torso");
            EXPECT_EQ(head.yaw_index(), m.q_index("neck_yaw"));
            EXPECT_EQ(head.pitch_index(), m.q_index("head_pitch"));
            const int cam = m.link_index("left_camera");
            std::mt19937 rng(21);
            std::uniform_real_distribution<double> x(0.3, 4.0), y(-2.0, 2.0), h(0.0, 0.3);
            int inside = 0;
            for (int s = 0; s < 500; ++s) {
                // a point up to 0.3 m above the field (torso frame, torso 0.44 m above the ground)
                const Eigen::Vector3d target(x(rng), y(rng), -0.44 + h(rng));
                Eigen::VectorXd q         = m.neutral_configuration();
                const HeadIkResult result = head.look_at(target, q);
                EXPECT_TRUE(result.converged);
                EXPECT_TRUE(q.allFinite());
                forward_kinematics(m, d, q);
                const Eigen::Isometry3d Htc = link_pose(d, cam);
                const Eigen::Vector3d u     = (target - Htc.translation()).normalized();
                const double angle          = std::acos(std::clamp(Htc.linear().col(0).dot(u), -1.0, 1.0));
                EXPECT_NEAR(angle, result.error, 1e-9);
                if (result.within_limits) {
                    ++inside;
                    EXPECT_LT(angle, 1e-6);
                } else {
                    EXPECT_GT(angle, 0.0);
                }
                EXPECT_GE(result.yaw, m.link(m.joint_link("neck_yaw")).limits.lower);
                EXPECT_LE(result.yaw, m.link(m.joint_link("neck_yaw")).limits.upper);
                EXPECT_GE(result.pitch, m.link(m.joint_link("head_pitch")).limits.lower);
                EXPECT_LE(result.pitch, m.link(m.joint_link("head_pitch")).limits.upper);
            }
            EXPECT_GT(inside, 400);
        }

        TEST(HeadIk, LookAlongADirection) {
            const RobotModel m = test::nugus();
            KinematicsData d(m);
            HeadIk head(m, "left_camera", "torso");
            Eigen::VectorXd q         = m.neutral_configuration();
            const Eigen::Vector3d dir = Eigen::Vector3d(1.0, 0.5, -0.3).normalized();
            const HeadIkResult r      = head.look_along(dir, q);
            EXPECT_TRUE(r.within_limits);
            forward_kinematics(m, d, q);
            EXPECT_LT((link_pose(d, m.link_index("left_camera")).linear().col(0) - dir).norm(), 1e-9);
            // the 2 degree camera declination and offsets are compensated: the analytic guess alone is not exact
            const double naive_pitch = std::atan2(0.3, std::hypot(1.0, 0.5));
            EXPECT_GT(std::abs(r.pitch - naive_pitch), 0.01);
        }

        TEST(HeadIk, OutOfRangeAndBadTargets) {
            const RobotModel m = test::nugus();
            HeadIk head(m, "left_camera", "torso");
            Eigen::VectorXd q = m.neutral_configuration();
            // straight behind: yaw clamped to the limit, reported
            HeadIkResult r = head.look_at(Eigen::Vector3d(-2.0, 0.01, 0.0), q);
            EXPECT_FALSE(r.within_limits);
            EXPECT_NEAR(std::abs(r.yaw), m.link(m.joint_link("neck_yaw")).limits.upper, 1e-12);
            EXPECT_TRUE(q.allFinite());
            // NaN target: nothing written
            q = m.neutral_configuration();
            r = head.look_at(Eigen::Vector3d(std::nan(""), 0, 0), q);
            EXPECT_FALSE(r.converged);
            EXPECT_EQ(q, m.neutral_configuration());
            r = head.look_along(Eigen::Vector3d::Zero(), q);
            EXPECT_FALSE(r.converged);
            EXPECT_THROW(HeadIk(m, "left_foot_base", "torso"), ModelError);
        }

    }  // namespace
}  // namespace kestrel::kinematics
