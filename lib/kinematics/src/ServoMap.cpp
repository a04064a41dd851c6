// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/ServoMap.hpp"

namespace kestrel::kinematics {

    ServoMap::ServoMap(const RobotModel& model, std::span<const std::string_view> joint_names)
        : servo_index_(static_cast<std::size_t>(model.n_q()), -1) {
        for (std::size_t i = 0; i < joint_names.size(); ++i) {
            const int link = model.joint_link(joint_names[i]);
            const Link& l  = model.link(link);
            if (l.nq != 1) {
                throw ModelError(model.source() + ": servo map: joint '" + std::string(joint_names[i]) +
                                 "' must have exactly one coordinate");
            }
            if (servo_index_[static_cast<std::size_t>(l.q_index)] != -1) {
                throw ModelError(model.source() + ": servo map: joint '" + std::string(joint_names[i]) +
                                 "' is listed twice");
            }
            servo_index_[static_cast<std::size_t>(l.q_index)] = static_cast<int>(i);
            q_index_.push_back(l.q_index);
        }
    }

    void ServoMap::to_model(const Eigen::Ref<const Eigen::VectorXd>& servo, Eigen::Ref<Eigen::VectorXd> q) const {
        for (std::size_t i = 0; i < q_index_.size(); ++i) {
            q[q_index_[i]] = servo[static_cast<Eigen::Index>(i)];
        }
    }

    void ServoMap::to_servo(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> servo) const {
        for (std::size_t i = 0; i < q_index_.size(); ++i) {
            servo[static_cast<Eigen::Index>(i)] = q[q_index_[i]];
        }
    }

}  // namespace kestrel::kinematics
