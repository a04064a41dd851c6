// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/LegIk.hpp"

#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"

namespace kestrel::kinematics {
    namespace {

        constexpr int SAMPLES = 10000;

        /// a leg configuration in the walking envelope of motion.md 9.5
        void sample_leg(const LegIk& leg, std::mt19937& rng, Eigen::VectorXd& q) {
            std::uniform_real_distribution<double> other(-0.4, 0.4), hip(-1.5, 0.5), knee(0.3, 2.2);
            const auto& idx = leg.q_indices();
            q[idx[0]]       = other(rng);
            q[idx[1]]       = other(rng);
            q[idx[2]]       = hip(rng);
            q[idx[3]]       = knee(rng);
            q[idx[4]]       = other(rng);
            q[idx[5]]       = other(rng);
        }

        struct Errors {
            double position    = 0.0;
            double orientation = 0.0;
        };

        Errors pose_errors(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
            const auto e = pose_error(a, b);
            return {e.head<3>().norm(), e.tail<3>().norm()};
        }

        TEST(LegIk, GeometryFromTheModel) {
            const RobotModel m = test::nugus();
            const LegIk leg(m, "left_foot_base", "torso");
            EXPECT_NEAR(leg.straight_knee(), 0.2697, 1e-4);  // the 15.45 deg thigh kink
            EXPECT_NEAR(leg.thigh_length(), 0.21377, 1e-5);
            EXPECT_NEAR(leg.shin_length(), 0.200203, 1e-6);
            EXPECT_EQ(leg.q_indices()[0], m.q_index("left_hip_yaw"));
            EXPECT_EQ(leg.q_indices()[5], m.q_index("left_ankle_roll"));
            EXPECT_THROW(LegIk(m, "left_lower_arm", "torso"), ModelError);
        }

        TEST(LegIk, RoundTripInTheWalkingEnvelope) {
            // FK -> IK -> FK on 10 000 configurations per leg: closed form alone, cold LM, warm LM
            const RobotModel m = test::nugus();
            KinematicsData d(m);
            std::mt19937 rng(2026);
            std::normal_distribution<double> jitter(0.0, 0.05 / 3.0);
            for (const char* sole : {"left_foot_base", "right_foot_base"}) {
                LegIk leg(m, sole, "torso");
                const int s           = m.link_index(sole);
                Eigen::VectorXd truth = m.neutral_configuration();
                Eigen::VectorXd q(m.n_q());
                Errors worst_closed, worst_cold, worst_warm;
                double worst_joint = 0.0, worst_closed_vs_lm = 0.0;
                long cold_iterations = 0, warm_iterations = 0, closed_polish = 0;
                int cold_max = 0, warm_max = 0;
                const auto track = [](Errors& w, const Errors& e) {
                    w.position    = std::max(w.position, e.position);
                    w.orientation = std::max(w.orientation, e.orientation);
                };
                for (int i = 0; i < SAMPLES; ++i) {
                    sample_leg(leg, rng, truth);
                    forward_kinematics(m, d, truth);
                    const Eigen::Isometry3d target = link_pose(d, s);

                    // closed form: exact, and on the sampled knee branch the same joint angles
                    q                        = m.neutral_configuration();
                    const LegIkClosedForm cf = leg.solve_closed_form(target, q);
                    EXPECT_TRUE(cf.reachable);
                    forward_kinematics(m, d, q);
                    track(worst_closed, pose_errors(link_pose(d, s), target));
                    for (int k : leg.q_indices()) {
                        worst_joint = std::max(worst_joint, std::abs(q[k] - truth[k]));
                    }
                    const Eigen::VectorXd closed = q;
                    const IkResult polish        = leg.solve(target, q);
                    closed_polish += polish.iterations;

                    // cold LM from a crouch
                    q                   = m.neutral_configuration();
                    const auto& idx     = leg.q_indices();
                    q[idx[2]]           = -0.5;
                    q[idx[3]]           = 1.0;
                    q[idx[4]]           = -0.5;
                    const IkResult cold = leg.solve_warm(target, q);
                    ASSERT_TRUE(cold.converged()) << sole << " sample " << i;
                    forward_kinematics(m, d, q);
                    track(worst_cold, pose_errors(link_pose(d, s), target));
                    cold_iterations += cold.iterations;
                    cold_max = std::max(cold_max, cold.iterations);

                    // warm LM from the truth +-0.05 rad
                    q = truth;
                    for (int k : idx) {
                        q[k] += std::clamp(jitter(rng), -0.05, 0.05);
                    }
                    const IkResult warm = leg.solve_warm(target, q);
                    ASSERT_TRUE(warm.converged()) << sole << " sample " << i;
                    forward_kinematics(m, d, q);
                    track(worst_warm, pose_errors(link_pose(d, s), target));
                    warm_iterations += warm.iterations;
                    warm_max = std::max(warm_max, warm.iterations);
                    // LM from a nearby start, run to 1e-12, lands on the closed-form solution (at the default 1e-5
                    // pose tolerance the joints may still differ by ~1e-3 rad near the straight-knee singularity)
                    IkOptions tight;
                    tight.tolerance = 1e-12;
                    ASSERT_TRUE(leg.solve_warm(target, q, tight).converged()) << sole << " sample " << i;
                    for (int k : idx) {
                        worst_closed_vs_lm = std::max(worst_closed_vs_lm, std::abs(q[k] - closed[k]));
                    }
                }
                std::printf(
                    "%s: closed form worst %.2g m %.2g rad, joints %.2g rad from truth, LM polish %.3f it/solve\n",
                    sole,
                    worst_closed.position,
                    worst_closed.orientation,
                    worst_joint,
                    static_cast<double>(closed_polish) / SAMPLES);
                std::printf(
                    "%s: cold LM worst %.2g m %.2g rad, %.2f it mean, %d max; warm LM worst %.2g m %.2g rad, "
                    "%.2f it mean, %d max; warm LM vs closed form %.2g rad\n",
                    sole,
                    worst_cold.position,
                    worst_cold.orientation,
                    static_cast<double>(cold_iterations) / SAMPLES,
                    cold_max,
                    worst_warm.position,
                    worst_warm.orientation,
                    static_cast<double>(warm_iterations) / SAMPLES,
                    warm_max,
                    worst_closed_vs_lm);
                EXPECT_LT(worst_closed.position, 1e-9);
                EXPECT_LT(worst_closed.orientation, 1e-9);
                EXPECT_LT(worst_joint, 1e-8);
                EXPECT_LT(worst_cold.position, 1e-5);
                EXPECT_LT(worst_cold.orientation, 1e-5);
                EXPECT_LT(worst_warm.position, 1e-5);
                EXPECT_LT(worst_warm.orientation, 1e-5);
                EXPECT_LT(worst_closed_vs_lm, 1e-6);
            }
        }

        TEST(LegIk, UnreachableTargetsGiveTheClosestPoseWithoutNan) {
            const RobotModel m = test::nugus();
            KinematicsData d(m);
            LegIk leg(m, "left_foot_base", "torso");
            const int s = m.link_index("left_foot_base");
            for (const double z : {-0.60, -0.8, -2.0}) {
                Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
                target.translation() << 0.0, 0.055, z;
                Eigen::VectorXd q        = m.neutral_configuration();
                const LegIkClosedForm cf = leg.solve_closed_form(target, q);
                EXPECT_FALSE(cf.reachable) << z;
                EXPECT_TRUE(q.allFinite());
                // the knee is straight, never hyper-extended
                EXPECT_NEAR(q[leg.q_indices()[3]], leg.straight_knee(), 1e-9);
                const IkResult r = leg.solve(target, q);
                EXPECT_FALSE(r.converged());
                EXPECT_TRUE(q.allFinite());
                EXPECT_GE(q[leg.q_indices()[3]], leg.straight_knee() - 1e-3);
                // closest pose: the sole as far down as the leg reaches
                forward_kinematics(m, d, q);
                const double reached = -link_pose(d, s).translation().z();
                EXPECT_GT(reached, 0.49);
                EXPECT_NEAR(r.position_error, std::abs(z) - reached, 0.02);
            }
            // non-finite target: nothing written
            Eigen::VectorXd q     = m.neutral_configuration();
            Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
            bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
            EXPECT_EQ(leg.solve(bad, q).status, IkResult::Status::INVALID_TARGET);
            EXPECT_EQ(q, m.neutral_configuration());
        }

        TEST(LegIk, TargetsOutsideTheLimitsAreClampedAndReported) {
            const RobotModel m = test::nugus();
            LegIk leg(m, "left_foot_base", "torso");
            // a foot turned 1.5 rad needs more hip yaw than the 1.0 rad limit
            Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
            target.linear()          = Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            target.translation() << 0.0, 0.055, -0.42;
            Eigen::VectorXd q        = m.neutral_configuration();
            const LegIkClosedForm cf = leg.solve_closed_form(target, q);
            EXPECT_FALSE(cf.reachable);
            EXPECT_DOUBLE_EQ(q[leg.q_indices()[0]], 1.0);
            const IkResult r = leg.solve(target, q);
            EXPECT_FALSE(r.converged());
            // closest pose: hip yaw held at its limit, the other joints still put the sole exactly in place,
            // and the missing 0.5 rad of yaw is all that is left
            EXPECT_DOUBLE_EQ(q[leg.q_indices()[0]], 1.0);
            EXPECT_LT(r.position_error, 1e-6);
            EXPECT_NEAR(r.orientation_error, 0.5, 1e-6);
        }

    }  // namespace
}  // namespace kestrel::kinematics
