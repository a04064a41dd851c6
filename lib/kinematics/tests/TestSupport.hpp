// SPDX-License-Identifier: MIT
#pragma once

// Shared helpers of the kinematics tests: the project NUgus model and seeded random configurations.

#include <filesystem>
#include <random>

#include <Eigen/Core>

#include "kestrel/kinematics/RobotModel.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/nugus/RobotFiles.hpp"

namespace kestrel::kinematics::test {

    inline RobotModel nugus() {
        return parse_urdf_file(nugus::robot_files().urdf);
    }

    /// every coordinate uniform in [-range, range] (floating joints get a random unit quaternion)
    inline Eigen::VectorXd random_configuration(const RobotModel& model, std::mt19937& rng, double range = 1.0) {
        std::uniform_real_distribution<double> u(-range, range);
        std::normal_distribution<double> n(0.0, 1.0);
        Eigen::VectorXd q(model.n_q());
        for (Eigen::Index i = 0; i < q.size(); ++i) {
            q[i] = u(rng);
        }
        for (const Link& l : model.links()) {
            if (l.joint_type == JointType::FLOATING) {
                Eigen::Vector4d quat(n(rng), n(rng), n(rng), n(rng));
                q.segment<4>(l.q_index + 3) = quat.normalized();
            }
        }
        return q;
    }

    inline Eigen::VectorXd random_vector(Eigen::Index n, std::mt19937& rng, double range = 1.0) {
        std::uniform_real_distribution<double> u(-range, range);
        Eigen::VectorXd v(n);
        for (Eigen::Index i = 0; i < n; ++i) {
            v[i] = u(rng);
        }
        return v;
    }

    /// a model with every joint type, a general axis and a floating base
    inline const char* const MIXED = R"(<robot name="mixed">
  <link name="world"/>
  <link name="body"><inertial><origin xyz="0.01 0.02 0.03"/><mass value="2"/>
    <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0.002" izz="0.04"/></inertial></link>
  <link name="slider"><inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="arm"><inertial><origin xyz="0.2 0 0" rpy="0.1 0.2 0.3"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.025"/></inertial></link>
  <link name="tool"/>
  <joint name="free" type="floating"><parent link="world"/><child link="body"/><origin xyz="0 0 1" rpy="0.1 0 0"/></joint>
  <joint name="slide" type="prismatic"><parent link="body"/><child link="slider"/>
    <origin xyz="0.1 0 0" rpy="0 0.3 0"/><axis xyz="0 0.6 0.8"/><limit lower="-1" upper="1"/></joint>
  <joint name="elbow" type="continuous"><parent link="slider"/><child link="arm"/>
    <origin xyz="0 0.1 0" rpy="0.2 -0.1 0.4"/><axis xyz="1 2 3"/></joint>
  <joint name="weld" type="fixed"><parent link="arm"/><child link="tool"/><origin xyz="0.3 0 0.05" rpy="0 0 0.5"/></joint>
</robot>)";

    inline RobotModel mixed() {
        return parse_urdf_string(MIXED, "mixed");
    }

    inline bool shared_available() {
        return std::filesystem::is_directory(std::filesystem::path(KESTREL_SHARED_DIR) / "reference" / "nugus");
    }

}  // namespace kestrel::kinematics::test
