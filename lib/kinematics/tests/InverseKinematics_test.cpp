// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/InverseKinematics.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"

namespace kestrel::kinematics {
    namespace {

        /// a 6R arm with skewed axes and offsets (nothing axis-aligned), limits +-2.5 rad
        RobotModel skew_arm() {
            // (an ostringstream: g++ 12 warns falsely about string concatenation here)
            std::ostringstream urdf;
            urdf << R"(<robot name="arm"><link name="base"/>)";
            const char* axes[] = {"0 0 1", "0 1 0.2", "1 0.3 0", "0 1 0", "0.2 0 1", "1 0 0.1"};
            const char* xyz[]  = {"0 0 0.1", "0 0.05 0.2", "0.25 0 0", "0.2 0 0.02", "0.1 0.03 0", "0.05 0 0"};
            for (int i = 0; i < 6; ++i) {
                urdf << "<link name=\"l" << i << "\"/><joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"";
                if (i == 0) {
                    urdf << "base";
                } else {
                    urdf << "l" << i - 1;
                }
                urdf << "\"/><child link=\"l" << i << "\"/><origin xyz=\"" << xyz[i]
                     << "\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"" << axes[i]
                     << "\"/><limit lower=\"-2.5\" upper=\"2.5\"/></joint>";
            }
            urdf << "</robot>";
            return parse_urdf_string(urdf.str(), "arm");
        }

        TEST(InverseKinematics, PoseError) {
            Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
            a.translation() << 1, 2, 3;
            EXPECT_EQ(pose_error(a, a), (Eigen::Matrix<double, 6, 1>::Zero()));
            Eigen::Isometry3d b = a;
            b.translation() += Eigen::Vector3d(0.1, 0, 0);
            b.linear()   = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
            const auto e = pose_error(a, b);
            EXPECT_TRUE(e.head<3>().isApprox(Eigen::Vector3d(0.1, 0, 0)));
            EXPECT_TRUE(e.tail<3>().isApprox(Eigen::Vector3d(0, 0.3, 0)));
            // a half turn is finite with magnitude pi
            b.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
            EXPECT_NEAR(pose_error(a, b).tail<3>().norm(), std::numbers::pi, 1e-12);
        }

        TEST(InverseKinematics, RoundTripOnAGeneralArm) {
            const RobotModel m = skew_arm();
            KinematicsData d(m);
            IkSolver ik(m, "l5", "base");
            std::mt19937 rng(17);
            int converged   = 0;
            long iterations = 0;
            for (int s = 0; s < 500; ++s) {
                const Eigen::VectorXd truth = test::random_configuration(m, rng, 2.0);
                forward_kinematics(m, d, truth);
                const Eigen::Isometry3d target = link_pose(d, m.link_index("l5"));
                Eigen::VectorXd q              = truth + test::random_vector(m.n_q(), rng, 0.2);
                const IkResult r               = ik.solve(target, q);
                forward_kinematics(m, d, q);
                const auto e = pose_error(link_pose(d, m.link_index("l5")), target);
                EXPECT_NEAR(e.head<3>().norm(), r.position_error, 1e-12);
                EXPECT_NEAR(e.tail<3>().norm(), r.orientation_error, 1e-12);
                if (r.converged()) {
                    ++converged;
                    iterations += r.iterations;
                    EXPECT_LT(r.position_error, 1e-5);
                    EXPECT_LT(r.orientation_error, 1e-5);
                }
                EXPECT_TRUE((q.array() >= -2.5).all() && (q.array() <= 2.5).all());
            }
            std::printf("general arm: %d/500 converged from truth +-0.2 rad, %.2f iterations mean\n",
                        converged,
                        static_cast<double>(iterations) / std::max(converged, 1));
            EXPECT_GE(converged, 490);
        }

        TEST(InverseKinematics, ChainBetweenTwoLinksOfTheTree) {
            // source need not be the root: solve the camera relative to the neck
            const RobotModel m = test::nugus();
            KinematicsData d(m);
            IkSolver ik(m, "left_camera", "neck");
            ASSERT_EQ(ik.q_indices().size(), 1U);  // head pitch only
            Eigen::VectorXd truth          = m.neutral_configuration();
            truth[m.q_index("head_pitch")] = 0.4;
            truth[m.q_index("neck_yaw")]   = 0.3;
            forward_kinematics(m, d, truth);
            const Eigen::Isometry3d target = relative_pose(d, m.link_index("neck"), m.link_index("left_camera"));
            Eigen::VectorXd q              = m.neutral_configuration();
            const IkResult r               = ik.solve(target, q);
            EXPECT_TRUE(r.converged());
            EXPECT_NEAR(q[m.q_index("head_pitch")], 0.4, 1e-5);
            EXPECT_EQ(q[m.q_index("neck_yaw")], 0.0);  // not on the chain: untouched
            EXPECT_TRUE(ik.chain_pose(q).isApprox(target, 1e-5));
        }

        TEST(InverseKinematics, BadInputs) {
            const RobotModel m = test::nugus();
            EXPECT_THROW(IkSolver(m, "torso", "left_foot_base"), ModelError);
            EXPECT_THROW(IkSolver(m, "left_foot_base", "right_foot_base"), ModelError);
            EXPECT_THROW(IkSolver(m, "nose", "torso"), ModelError);
            EXPECT_THROW(IkSolver(test::mixed(), "tool", "world"), ModelError);  // floating joint in the chain

            IkSolver ik(m, "left_foot_base", "torso");
            Eigen::VectorXd q     = m.neutral_configuration();
            Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
            bad.linear()(0, 0)    = std::numeric_limits<double>::infinity();
            EXPECT_EQ(ik.solve(bad, q).status, IkResult::Status::INVALID_TARGET);
            EXPECT_EQ(q, m.neutral_configuration());

            // a NaN warm start is replaced, not propagated
            q[m.q_index("left_knee_pitch")] = std::numeric_limits<double>::quiet_NaN();
            Eigen::Isometry3d target        = Eigen::Isometry3d::Identity();
            target.translation() << 0.0, 0.055, -0.42;
            const IkResult r = ik.solve(target, q);
            EXPECT_TRUE(q.allFinite());
            EXPECT_TRUE(r.converged());
        }

    }  // namespace
}  // namespace kestrel::kinematics
