// SPDX-License-Identifier: MIT
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "kestrel/kinematics/RobotModel.hpp"

namespace kestrel::kinematics {

    /// Maps between an external joint order (the ServoID order of scripts, sensors and servo targets) and the
    /// model's q order. Built once from the joint names in external order.
    class ServoMap {
    public:
        /// Throws ModelError when a name is not a 1-DOF joint of the model or appears twice.
        ServoMap(const RobotModel& model, std::span<const std::string_view> joint_names);

        /// Number of external entries.
        std::size_t size() const { return q_index_.size(); }
        /// q index of external entry i.
        int q_index(std::size_t i) const { return q_index_[i]; }
        /// External index of q entry j, or -1 when j is not mapped.
        int servo_index(int j) const { return servo_index_[static_cast<std::size_t>(j)]; }

        /// Writes the mapped joints of q from servo-ordered values; other q entries are left as they are.
        void to_model(const Eigen::Ref<const Eigen::VectorXd>& servo, Eigen::Ref<Eigen::VectorXd> q) const;
        /// Servo-ordered values from q.
        void to_servo(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> servo) const;

    private:
        std::vector<int> q_index_;
        std::vector<int> servo_index_;
    };

}  // namespace kestrel::kinematics
