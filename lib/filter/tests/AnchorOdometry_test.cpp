// SPDX-License-Identifier: MIT
#include "kestrel/filter/AnchorOdometry.hpp"

#include <gtest/gtest.h>

#include "kestrel/math/Rotation.hpp"
#include "kestrel/walk/VelocityLimiter.hpp"
#include "kestrel/walk/WalkGenerator.hpp"

namespace kestrel::filter {
    namespace {

        /// Runs the walk engine as perfect kinematics: true world poses of torso and feet, and the sole poses
        /// in the torso frame that leg encoders would give.
        TEST(AnchorOdometry, ReproducesAFlatFootedWalkExactly) {
            walk::WalkGenerator g;
            walk::VelocityLimiter limiter(g.config().acceleration);
            Eigen::Isometry3d Hwp_true = Eigen::Isometry3d::Identity();  // engine's planted foot in the world
            std::uint64_t steps        = 0;

            AnchorOdometry odom;
            odom.reset(Eigen::Isometry3d::Identity(), g.phase() == walk::Phase::LEFT);
            double distance          = 0.0;
            Eigen::Vector3d previous = (Hwp_true * g.Hpt()).translation();
            for (int i = 0; i < 3000; ++i) {
                const Eigen::Vector3d target =
                    i < 1500 ? Eigen::Vector3d(0.25, 0.0, 0.2) : Eigen::Vector3d(0.1, -0.08, -0.4);
                g.update(0.01, limiter.update(0.01, target));
                if (i == 0) {
                    // the engine picks its first planted foot from the command: anchor on that one
                    odom.reset(Eigen::Isometry3d::Identity(), g.phase() == walk::Phase::LEFT);
                }
                if (g.step_count() != steps) {
                    Hwp_true = Hwp_true * g.Hps().inverse();
                    steps    = g.step_count();
                }
                const Eigen::Isometry3d Hwt_true = Hwp_true * g.Hpt();
                const Eigen::Isometry3d Htl      = g.foot_pose(walk::Side::LEFT);
                const Eigen::Isometry3d Htr      = g.foot_pose(walk::Side::RIGHT);
                // the sensed phase is the engine's planted foot (the swing foot is in the air)
                const PlantedPhase phase =
                    g.swinging() ? (g.phase() == walk::Phase::LEFT ? PlantedPhase::LEFT : PlantedPhase::RIGHT)
                                 : PlantedPhase::DOUBLE;
                const Eigen::Isometry3d& Hwt = odom.update(phase, Htl, Htr, Hwt_true.linear());
                ASSERT_LT((Hwt.translation() - Hwt_true.translation()).norm(), 1e-9) << "tick " << i;
                distance += (Hwt_true.translation() - previous).norm();
                previous = Hwt_true.translation();
            }
            EXPECT_GT(odom.switches(), 80);  // about one per 0.32 s step
            EXPECT_GT(distance, 5.0);
        }

        TEST(AnchorOdometry, FlattensTheNewAnchorAndFreezesWhenFallen) {
            AnchorOdometry odom;
            odom.reset(Eigen::Isometry3d::Identity(), true);
            const Eigen::Isometry3d Htl = math::pose_from_rpy({0.0, 0.1, -0.44}, {0.0, 0.0, 0.0});
            // the right sole seen as 1 cm lower and tilted: after the switch the anchor is on the ground anyway
            const Eigen::Isometry3d Htr = math::pose_from_rpy({0.1, -0.1, -0.45}, {0.05, -0.03, 0.2});
            odom.update(PlantedPhase::RIGHT, Htl, Htr, Eigen::Matrix3d::Identity());
            EXPECT_EQ(odom.switches(), 1);
            EXPECT_FALSE(odom.left_anchor());
            EXPECT_NEAR(odom.Hwp().translation().z(), 0.0, 1e-15);
            EXPECT_TRUE((odom.Hwp().linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ()));
            EXPECT_NEAR(math::yaw_of(odom.Hwp().linear()), 0.2, 1e-9);
            EXPECT_NEAR(odom.Hwp().translation().x(), 0.1, 1e-9);
            // DOUBLE never moves the anchor
            odom.update(PlantedPhase::DOUBLE, Htl, Htr, Eigen::Matrix3d::Identity());
            EXPECT_EQ(odom.switches(), 1);
            // frozen: position stays whatever the legs do
            const Eigen::Vector3d before = odom.Hwt().translation();
            odom.update(
                PlantedPhase::LEFT, Htl, math::pose_from_rpy({2, 2, 2}, {0, 0, 0}), Eigen::Matrix3d::Identity(), true);
            EXPECT_EQ(odom.Hwt().translation(), before);
            EXPECT_EQ(odom.switches(), 1);
        }

    }  // namespace
}  // namespace kestrel::filter
