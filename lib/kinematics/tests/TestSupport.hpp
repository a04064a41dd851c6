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

    inline bool shared_available() {
        return std::filesystem::is_directory(std::filesystem::path(KESTREL_SHARED_DIR) / "reference" / "nugus");
    }

}  // namespace kestrel::kinematics::test
