// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/ForwardKinematics.hpp"

#include <cmath>
#include <stdexcept>

#include "JointMotion.hpp"

namespace kestrel::kinematics {

    namespace {

        void check_cols(const char* what, Eigen::Index cols, int n_v) {
            if (cols != n_v) {
                throw std::invalid_argument(std::string(what) + ": Jacobian must have n_v = " + std::to_string(n_v) +
                                            " columns, got " + std::to_string(cols));
            }
        }

    }  // namespace

    void forward_kinematics(const RobotModel& model, KinematicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
        const auto& links = model.links();
        data.Rbl[0].setIdentity();
        data.rLBb[0].setZero();
        Eigen::Matrix3d Rpl;
        // one sweep from the root: parents are always done before their children
        for (std::size_t i = 1; i < links.size(); ++i) {
            const Link& l              = links[i];
            const auto p               = static_cast<std::size_t>(l.parent);
            const Eigen::Matrix3d& Rbp = data.Rbl[p];
            Eigen::Vector3d rLPp;
            if (l.joint_type == JointType::FLOATING) {
                const auto qi = l.q_index;
                const Eigen::Quaterniond quat(q[qi + 3], q[qi + 4], q[qi + 5], q[qi + 6]);
                Rpl  = l.Rpj * quat.normalized().toRotationMatrix();
                rLPp = l.rJPp + l.Rpj * q.segment<3>(qi);
            } else {
                detail::joint_transform(l, l.nq == 1 ? q[l.q_index] : 0.0, Rpl, rLPp);
            }
            data.rLBb[i].noalias() = data.rLBb[p] + Rbp * rLPp;
            data.Rbl[i].noalias()  = Rbp * Rpl;
        }
    }

    Eigen::Isometry3d link_pose(const KinematicsData& data, int link) {
        Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
        H.linear()          = data.Rbl[static_cast<std::size_t>(link)];
        H.translation()     = data.rLBb[static_cast<std::size_t>(link)];
        return H;
    }

    Eigen::Isometry3d link_pose_world(const KinematicsData& data, int link) {
        return data.Hwb * link_pose(data, link);
    }

    Eigen::Isometry3d relative_pose(const KinematicsData& data, int a, int b) {
        const auto ia               = static_cast<std::size_t>(a);
        const auto ib               = static_cast<std::size_t>(b);
        Eigen::Isometry3d Hab       = Eigen::Isometry3d::Identity();
        Hab.linear().noalias()      = data.Rbl[ia].transpose() * data.Rbl[ib];
        Hab.translation().noalias() = data.Rbl[ia].transpose() * (data.rLBb[ib] - data.rLBb[ia]);
        return Hab;
    }

    void jacobian(const RobotModel& model,
                  const KinematicsData& data,
                  int link,
                  Eigen::Ref<Jacobian> J,
                  const Eigen::Vector3d& rPLl) {
        check_cols("jacobian", J.cols(), model.n_v());
        J.setZero();
        const auto& links = model.links();
        const Eigen::Vector3d rPBb =
            data.rLBb[static_cast<std::size_t>(link)] + data.Rbl[static_cast<std::size_t>(link)] * rPLl;
        // only joints between the link and the root move it
        for (int i = link; i > 0; i = links[static_cast<std::size_t>(i)].parent) {
            const Link& l              = links[static_cast<std::size_t>(i)];
            const auto& R              = data.Rbl[static_cast<std::size_t>(i)];
            const Eigen::Vector3d rPJb = rPBb - data.rLBb[static_cast<std::size_t>(i)];
            switch (l.joint_type) {
                case JointType::FIXED:
                    break;
                case JointType::REVOLUTE:
                case JointType::CONTINUOUS: {
                    const Eigen::Vector3d axis  = R * l.axis;
                    J.block<3, 1>(0, l.v_index) = axis.cross(rPJb);
                    J.block<3, 1>(3, l.v_index) = axis;
                    break;
                }
                case JointType::PRISMATIC:
                    J.block<3, 1>(0, l.v_index) = R * l.axis;
                    break;
                case JointType::FLOATING:
                    for (int k = 0; k < 3; ++k) {
                        J.block<3, 1>(0, l.v_index + k)     = R.col(k);
                        J.block<3, 1>(0, l.v_index + 3 + k) = R.col(k).cross(rPJb);
                        J.block<3, 1>(3, l.v_index + 3 + k) = R.col(k);
                    }
                    break;
            }
        }
    }

    void jacobian_world(const RobotModel& model,
                        const KinematicsData& data,
                        int link,
                        Eigen::Ref<Jacobian> J,
                        const Eigen::Vector3d& rPLl) {
        jacobian(model, data, link, J, rPLl);
        const Eigen::Matrix3d Rwb = data.Hwb.linear();
        for (Eigen::Index c = 0; c < J.cols(); ++c) {
            J.block<3, 1>(0, c) = Rwb * J.block<3, 1>(0, c);
            J.block<3, 1>(3, c) = Rwb * J.block<3, 1>(3, c);
        }
    }

    Eigen::Vector3d centre_of_mass(const RobotModel& model, const KinematicsData& data) {
        Eigen::Vector3d moment = Eigen::Vector3d::Zero();
        double mass            = 0.0;
        const auto& links      = model.links();
        for (std::size_t i = 0; i < links.size(); ++i) {
            moment += links[i].mass * (data.rLBb[i] + data.Rbl[i] * links[i].rCLl);
            mass += links[i].mass;
        }
        return mass > 0.0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();
    }

    void centre_of_mass_jacobian(const RobotModel& model, KinematicsData& data, Eigen::Ref<PointJacobian> J) {
        check_cols("centre_of_mass_jacobian", J.cols(), model.n_v());
        const auto& links = model.links();
        // subtree masses and first moments, children before parents
        for (std::size_t i = links.size(); i-- > 0;) {
            data.mc[i] = links[i].mass;
            data.hc[i] = links[i].mass * (data.rLBb[i] + data.Rbl[i] * links[i].rCLl);
        }
        for (std::size_t i = links.size(); i-- > 1;) {
            const auto p = static_cast<std::size_t>(links[i].parent);
            data.mc[p] += data.mc[i];
            data.hc[p] += data.hc[i];
        }
        const double total = data.mc[0];
        J.setZero();
        if (!(total > 0.0)) {
            return;
        }
        // a joint moves its whole subtree: column = axis x (subtree moment about the joint) / total mass
        for (std::size_t i = 1; i < links.size(); ++i) {
            const Link& l                = links[i];
            const auto& R                = data.Rbl[i];
            const Eigen::Vector3d moment = data.hc[i] - data.mc[i] * data.rLBb[i];
            switch (l.joint_type) {
                case JointType::FIXED:
                    break;
                case JointType::REVOLUTE:
                case JointType::CONTINUOUS:
                    J.col(l.v_index) = (R * l.axis).cross(moment) / total;
                    break;
                case JointType::PRISMATIC:
                    J.col(l.v_index) = (R * l.axis) * (data.mc[i] / total);
                    break;
                case JointType::FLOATING:
                    for (int k = 0; k < 3; ++k) {
                        J.col(l.v_index + k)     = R.col(k) * (data.mc[i] / total);
                        J.col(l.v_index + 3 + k) = R.col(k).cross(moment) / total;
                    }
                    break;
            }
        }
    }

}  // namespace kestrel::kinematics

namespace kestrel::kinematics {

    void integrate(const RobotModel& model,
                   const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& v,
                   double dt,
                   Eigen::Ref<Eigen::VectorXd> q_out) {
        q_out = q;
        for (const Link& l : model.links()) {
            if (l.nq == 1) {
                q_out[l.q_index] += v[l.v_index] * dt;
            } else if (l.joint_type == JointType::FLOATING) {
                // position in the joint origin frame, velocities in child axes
                const auto qi = l.q_index;
                const Eigen::Quaterniond quat(q[qi + 3], q[qi + 4], q[qi + 5], q[qi + 6]);
                const Eigen::Matrix3d R = quat.normalized().toRotationMatrix();
                q_out.segment<3>(qi) += R * v.segment<3>(l.v_index) * dt;
                const Eigen::Vector3d w       = v.segment<3>(l.v_index + 3) * dt;
                const double angle            = w.norm();
                const Eigen::Quaterniond dq   = angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle))
                                                            : Eigen::Quaterniond::Identity();
                const Eigen::Quaterniond next = (quat.normalized() * dq).normalized();
                q_out[qi + 3]                 = next.w();
                q_out[qi + 4]                 = next.x();
                q_out[qi + 5]                 = next.y();
                q_out[qi + 6]                 = next.z();
            }
        }
    }

}  // namespace kestrel::kinematics
