// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/Dynamics.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"

namespace kestrel::kinematics {
    namespace {

        TEST(Dynamics, MassMatrixIsSymmetricPositiveDefiniteAndMatchesRnea) {
            std::mt19937 rng(1);
            for (const RobotModel& m : {test::nugus(), test::mixed()}) {
                KinematicsData d(m);
                for (int s = 0; s < 50; ++s) {
                    const Eigen::VectorXd q = test::random_configuration(m, rng);
                    const Eigen::MatrixXd M = mass_matrix(m, d, q);
                    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15);
                    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
                    // column k of M is the torque for a unit acceleration of dof k, less gravity
                    const Eigen::VectorXd g = gravity_torques(m, d, q);
                    for (int k = 0; k < m.n_v(); ++k) {
                        const Eigen::VectorXd tau = inverse_dynamics(
                            m, d, q, Eigen::VectorXd::Zero(m.n_v()), Eigen::VectorXd::Unit(m.n_v(), k));
                        EXPECT_LT((tau - g - M.col(k)).cwiseAbs().maxCoeff(), 1e-12) << m.name() << " dof " << k;
                    }
                }
            }
        }

        TEST(Dynamics, KineticEnergyFromBodyVelocities) {
            // 1/2 v^T M v equals the sum of the bodies' translational and rotational energies
            std::mt19937 rng(2);
            for (const RobotModel& m : {test::nugus(), test::mixed()}) {
                KinematicsData d(m);
                Jacobian J(6, m.n_v());
                for (int s = 0; s < 50; ++s) {
                    const Eigen::VectorXd q = test::random_configuration(m, rng);
                    const Eigen::VectorXd v = test::random_vector(m.n_v(), rng, 2.0);
                    const double from_M     = 0.5 * v.dot(mass_matrix(m, d, q) * v);
                    double from_bodies      = 0.0;
                    for (int i = 0; i < m.n_links(); ++i) {
                        const Link& l = m.link(i);
                        jacobian(m, d, i, J, l.rCLl);
                        const Eigen::Vector3d vc = J.topRows<3>() * v;
                        const Eigen::Vector3d w  = J.bottomRows<3>() * v;
                        const Eigen::Matrix3d R  = d.Rbl[static_cast<std::size_t>(i)];
                        from_bodies += 0.5 * l.mass * vc.squaredNorm() + 0.5 * w.dot(R * l.inertia * R.transpose() * w);
                    }
                    EXPECT_NEAR(from_M, from_bodies, 1e-12 * std::max(1.0, from_M)) << m.name();
                }
            }
        }

        TEST(Dynamics, ForwardDynamicsInvertsInverseDynamics) {
            std::mt19937 rng(3);
            for (const RobotModel& m : {test::nugus(), test::mixed()}) {
                KinematicsData d(m);
                for (int s = 0; s < 50; ++s) {
                    const Eigen::VectorXd q   = test::random_configuration(m, rng);
                    const Eigen::VectorXd v   = test::random_vector(m.n_v(), rng, 2.0);
                    const Eigen::VectorXd a   = test::random_vector(m.n_v(), rng, 5.0);
                    const Eigen::VectorXd tau = inverse_dynamics(m, d, q, v, a);
                    ASSERT_TRUE(forward_dynamics(m, d, q, v, tau));
                    EXPECT_LT((d.a - a).cwiseAbs().maxCoeff(), 1e-8) << m.name();
                }
            }
        }

        TEST(Dynamics, FreeBodyFallsWithGravity) {
            // no torques on a floating robot at rest: its centre of mass accelerates at g whatever the joints do
            const RobotModel m = test::mixed();
            KinematicsData d(m);
            d.gravity = Eigen::Vector3d(0.3, -0.2, -9.81);
            PointJacobian Jc(3, m.n_v());
            std::mt19937 rng(4);
            for (int s = 0; s < 20; ++s) {
                const Eigen::VectorXd q = test::random_configuration(m, rng);
                ASSERT_TRUE(forward_dynamics(m, d, q, Eigen::VectorXd::Zero(m.n_v()), Eigen::VectorXd::Zero(m.n_v())));
                forward_kinematics(m, d, q);
                centre_of_mass_jacobian(m, d, Jc);
                EXPECT_LT((Jc * d.a - d.gravity).norm(), 1e-9);
            }
        }

        TEST(Dynamics, GravityTorquesHoldTheNugusArm) {
            // a horizontal arm (zero pose) needs a shoulder pitch torque of m g x_com of everything outboard
            const RobotModel m = test::nugus();
            KinematicsData d(m);
            const Eigen::VectorXd g = gravity_torques(m, d, m.neutral_configuration());
            const int shoulder      = m.joint_link("left_shoulder_pitch");
            double moment           = 0.0;
            for (int i = 0; i < m.n_links(); ++i) {
                if (m.is_ancestor(shoulder, i)) {
                    const Eigen::Vector3d c = d.rLBb[static_cast<std::size_t>(i)] +
                                              d.Rbl[static_cast<std::size_t>(i)] * m.link(i).rCLl -
                                              d.rLBb[static_cast<std::size_t>(shoulder)];
                    moment += m.link(i).mass * 9.81 * c.x();
                }
            }
            // gravity turns the arm down, positive about +y; holding it takes the opposite torque
            EXPECT_NEAR(g[m.q_index("left_shoulder_pitch")], -moment, 1e-12);
            EXPECT_GT(moment, 0.5);
        }

        TEST(Dynamics, SingularMassMatrixIsReported) {
            const RobotModel m = parse_urdf_string(R"(<robot name="s"><link name="a"/><link name="b"/>
  <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>)");
            KinematicsData d(m);
            EXPECT_FALSE(
                forward_dynamics(m, d, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)));
            EXPECT_EQ(d.a[0], 0.0);
        }

    }  // namespace
}  // namespace kestrel::kinematics
