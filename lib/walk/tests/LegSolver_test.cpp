// SPDX-License-Identifier: MIT
#include "kestrel/walk/LegSolver.hpp"

#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/KinematicsData.hpp"
#include "kestrel/kinematics/ServoMap.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/walk/VelocityLimiter.hpp"
#include "kestrel/walk/WalkGenerator.hpp"

namespace kestrel::walk {
    namespace {

        const std::array<std::string_view, nugus::SERVO_COUNT>& joints() {
            return nugus::SERVO_JOINTS;
        }

        TEST(LegSolver, TracksTheWalkTargetsExactly) {
            const kinematics::RobotModel model = kinematics::parse_urdf_file(nugus::robot_files().urdf);
            const auto names                   = joints();
            LegSolver solver(model, names);
            const kinematics::ServoMap map(model, names);
            kinematics::KinematicsData data(model);
            const int torso = model.link_index("torso");
            const int left  = model.link_index("left_foot_base");
            const int right = model.link_index("right_foot_base");

            WalkGenerator g;
            VelocityLimiter limiter(g.config().acceleration);
            std::vector<double> servo(nugus::SERVO_COUNT, 0.0);
            servo[0]          = 1.7;  // an arm entry the solver must not touch
            Eigen::VectorXd q = model.neutral_configuration();
            int converged     = 0;
            for (int i = 0; i < 600; ++i) {
                g.update(0.01, limiter.update(0.01, {0.3, 0.05, 0.3}));
                const LegSolution s = solver.solve(g.foot_pose(Side::LEFT), g.foot_pose(Side::RIGHT), servo);
                converged += s.converged ? 1 : 0;
                // forward kinematics of the written angles reproduce the targets
                map.to_model(Eigen::Map<const Eigen::VectorXd>(servo.data(), static_cast<Eigen::Index>(servo.size())),
                             q);
                kinematics::forward_kinematics(model, data, q);
                const Eigen::Isometry3d Htl = kinematics::relative_pose(data, torso, left);
                const Eigen::Isometry3d Htr = kinematics::relative_pose(data, torso, right);
                ASSERT_LT((Htl.translation() - g.foot_pose(Side::LEFT).translation()).norm(), 1e-4) << i;
                ASSERT_LT((Htr.translation() - g.foot_pose(Side::RIGHT).translation()).norm(), 1e-4) << i;
            }
            EXPECT_EQ(converged, 600);
            EXPECT_DOUBLE_EQ(servo[0], 1.7);
        }

    }  // namespace
}  // namespace kestrel::walk
