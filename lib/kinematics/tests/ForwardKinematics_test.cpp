// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/ForwardKinematics.hpp"

#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::kinematics {
    namespace {

        /// Jacobian by central differences of FK along each velocity coordinate
        Jacobian numeric_jacobian(const RobotModel& m, const Eigen::VectorXd& q, int link) {
            constexpr double H = 1e-6;
            KinematicsData d(m);
            Jacobian J(6, m.n_v());
            Eigen::VectorXd qp(m.n_q()), qm(m.n_q());
            for (int k = 0; k < m.n_v(); ++k) {
                const Eigen::VectorXd e = Eigen::VectorXd::Unit(m.n_v(), k);
                integrate(m, q, e, H, qp);
                integrate(m, q, e, -H, qm);
                forward_kinematics(m, d, qp);
                const Eigen::Isometry3d Hp = link_pose(d, link);
                forward_kinematics(m, d, qm);
                const Eigen::Isometry3d Hm = link_pose(d, link);
                J.block<3, 1>(0, k)        = (Hp.translation() - Hm.translation()) / (2 * H);
                const Eigen::AngleAxisd w(Eigen::Matrix3d(Hp.linear() * Hm.linear().transpose()));
                J.block<3, 1>(3, k) = w.axis() * w.angle() / (2 * H);
            }
            return J;
        }

        TEST(ForwardKinematics, ZeroPoseNumbers) {
            // motion.md 1.4 / 9.1: soles at (-0.0348, +-0.055, -0.4987), camera at (0.0622, 0.034, 0.3212)
            const RobotModel m = test::nugus();
            KinematicsData d(m);
            forward_kinematics(m, d, m.neutral_configuration());
            for (const auto& [name, y] : {std::pair{"left_foot_base", 0.055}, std::pair{"right_foot_base", -0.055}}) {
                const Eigen::Isometry3d Hts = link_pose(d, m.link_index(name));
                EXPECT_NEAR(Hts.translation().x(), -0.0348, 5e-5) << name;
                EXPECT_NEAR(Hts.translation().y(), y, 1e-12) << name;
                EXPECT_NEAR(Hts.translation().z(), -0.4987, 5e-5) << name;
                EXPECT_TRUE(Hts.linear().isIdentity(1e-12)) << name;
            }
            const Eigen::Isometry3d Htc = link_pose(d, m.link_index("left_camera"));
            EXPECT_NEAR(Htc.translation().x(), 0.0622, 5e-5);
            EXPECT_NEAR(Htc.translation().y(), 0.0341, 5e-5);
            EXPECT_NEAR(Htc.translation().z(), 0.3212, 5e-5);
            // optical axis 2 degrees down
            EXPECT_NEAR(std::asin(-Htc.linear()(2, 0)), std::numbers::pi / 90.0, 1e-12);
            EXPECT_NEAR(m.total_mass(), 6.681, 5e-4);
            // hip points and the knee kink (motion.md 1.4)
            const Eigen::Vector3d hip  = link_pose(d, m.link_index("left_hip_roll")).translation();
            const Eigen::Vector3d knee = link_pose(d, m.link_index("left_lower_leg")).translation();
            EXPECT_NEAR((knee - hip).norm(), 0.21377, 1e-5);
            EXPECT_NEAR(std::atan2(hip.x() - knee.x(), hip.z() - knee.z()), 0.2697, 1e-4);
        }

        TEST(ForwardKinematics, RelativePoseAndWorld) {
            const RobotModel m = test::nugus();
            KinematicsData d(m);
            std::mt19937 rng(3);
            const Eigen::VectorXd q = test::random_configuration(m, rng);
            forward_kinematics(m, d, q);
            const int a = m.link_index("left_foot_base"), b = m.link_index("left_camera");
            const Eigen::Isometry3d Hab = relative_pose(d, a, b);
            EXPECT_TRUE(Hab.isApprox(link_pose(d, a).inverse() * link_pose(d, b), 1e-12));
            d.Hwb = Eigen::Translation3d(1, 2, 0.4) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized());
            EXPECT_TRUE(link_pose_world(d, b).isApprox(d.Hwb * link_pose(d, b), 1e-12));
            Jacobian Jb(6, m.n_v()), Jw(6, m.n_v());
            jacobian(m, d, b, Jb);
            jacobian_world(m, d, b, Jw);
            EXPECT_TRUE(Jw.topRows<3>().isApprox(d.Hwb.linear() * Jb.topRows<3>(), 1e-12));
            EXPECT_TRUE(Jw.bottomRows<3>().isApprox(d.Hwb.linear() * Jb.bottomRows<3>(), 1e-12));
        }

        TEST(ForwardKinematics, LegsAreMirrorSymmetric) {
            // the mirrored servo pose (yaw/roll negated, sides swapped) reflects every link through y = 0
            const RobotModel m = test::nugus();
            KinematicsData d(m), dm(m);
            std::mt19937 rng(11);
            std::array<double, nugus::SERVO_COUNT> servo{};
            for (int s = 0; s < 200; ++s) {
                const Eigen::VectorXd q = test::random_configuration(m, rng);
                for (const auto& row : nugus::SERVO_TABLE) {
                    servo[nugus::index(row.id)] = q[m.q_index(row.joint)];
                }
                const auto mirrored = nugus::mirror_positions(servo);
                Eigen::VectorXd qm(m.n_q());
                for (const auto& row : nugus::SERVO_TABLE) {
                    qm[m.q_index(row.joint)] = mirrored[nugus::index(row.id)];
                }
                forward_kinematics(m, d, q);
                forward_kinematics(m, dm, qm);
                const Eigen::Matrix3d F = Eigen::Vector3d(1, -1, 1).asDiagonal();
                for (const auto& [left, right] : {std::pair{"left_foot_base", "right_foot_base"},
                                                  std::pair{"left_ankle", "right_ankle"},
                                                  std::pair{"left_hip_roll", "right_hip_roll"}}) {
                    const Eigen::Isometry3d Hl  = link_pose(d, m.link_index(left));
                    const Eigen::Isometry3d Hrm = link_pose(dm, m.link_index(right));
                    EXPECT_LT((F * Hl.translation() - Hrm.translation()).norm(), 1e-12) << left;
                }
                // the sole frames (identical at zero pose) are reflections of each other: Rr = F Rl F
                const Eigen::Matrix3d Rl = link_pose(d, m.link_index("left_foot_base")).linear();
                const Eigen::Matrix3d Rr = link_pose(dm, m.link_index("right_foot_base")).linear();
                EXPECT_LT((F * Rl * F - Rr).norm(), 1e-12);
            }
        }

        TEST(ForwardKinematics, JacobianMatchesFiniteDifferences) {
            std::mt19937 rng(5);
            for (const RobotModel& m : {test::nugus(), test::mixed()}) {
                KinematicsData d(m);
                Jacobian J(6, m.n_v());
                for (int s = 0; s < 20; ++s) {
                    const Eigen::VectorXd q = test::random_configuration(m, rng);
                    forward_kinematics(m, d, q);
                    for (int link = 1; link < m.n_links(); ++link) {
                        jacobian(m, d, link, J);
                        const Jacobian Jn = numeric_jacobian(m, q, link);
                        EXPECT_LT((J - Jn).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, J.cwiseAbs().maxCoeff()))
                            << m.name() << " link " << m.link(link).name;
                    }
                }
            }
        }

        TEST(ForwardKinematics, PointJacobianAndCentreOfMassJacobian) {
            std::mt19937 rng(8);
            for (const RobotModel& m : {test::nugus(), test::mixed()}) {
                KinematicsData d(m), dp(m);
                PointJacobian Jc(3, m.n_v());
                Jacobian J(6, m.n_v());
                constexpr double H = 1e-6;
                const Eigen::Vector3d point(0.01, -0.02, 0.05);
                for (int s = 0; s < 20; ++s) {
                    const Eigen::VectorXd q = test::random_configuration(m, rng);
                    forward_kinematics(m, d, q);
                    centre_of_mass_jacobian(m, d, Jc);
                    const int link = m.n_links() - 1;
                    jacobian(m, d, link, J, point);
                    Eigen::VectorXd qp(m.n_q()), qm(m.n_q());
                    for (int k = 0; k < m.n_v(); ++k) {
                        integrate(m, q, Eigen::VectorXd::Unit(m.n_v(), k), H, qp);
                        integrate(m, q, Eigen::VectorXd::Unit(m.n_v(), k), -H, qm);
                        forward_kinematics(m, dp, qp);
                        const Eigen::Vector3d cp = centre_of_mass(m, dp);
                        const Eigen::Vector3d pp = link_pose(dp, link) * point;
                        forward_kinematics(m, dp, qm);
                        const Eigen::Vector3d cm = centre_of_mass(m, dp);
                        const Eigen::Vector3d pm = link_pose(dp, link) * point;
                        EXPECT_LT((Jc.col(k) - (cp - cm) / (2 * H)).norm(), 1e-8) << m.name() << " dof " << k;
                        EXPECT_LT((J.block<3, 1>(0, k) - (pp - pm) / (2 * H)).norm(), 1e-8) << m.name() << " dof " << k;
                    }
                }
            }
        }

        TEST(ForwardKinematics, FloatingJointPlacesTheBody) {
            const RobotModel m = test::mixed();
            KinematicsData d(m);
            Eigen::VectorXd q = m.neutral_configuration();
            const Eigen::Quaterniond rot(Eigen::AngleAxisd(0.5, Eigen::Vector3d(0, 0, 1)));
            q.head<3>() << 1, 2, 3;
            q.segment<4>(3) << rot.w(), rot.x(), rot.y(), rot.z();
            forward_kinematics(m, d, q);
            const Link& body               = m.link(m.link_index("body"));
            const Eigen::Isometry3d origin = Eigen::Translation3d(body.rJPp) * Eigen::Isometry3d(body.Rpj);
            const Eigen::Isometry3d expect = origin * Eigen::Translation3d(1, 2, 3) * rot;
            EXPECT_TRUE(link_pose(d, m.link_index("body")).isApprox(expect, 1e-12));
        }

        TEST(ForwardKinematics, WrongJacobianSizeIsRejected) {
            const RobotModel m = test::nugus();
            KinematicsData d(m);
            forward_kinematics(m, d, m.neutral_configuration());
            Jacobian J(6, 3);
            EXPECT_THROW(jacobian(m, d, 1, J), std::invalid_argument);
        }

    }  // namespace
}  // namespace kestrel::kinematics
