// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/KinematicsData.hpp"

namespace kestrel::kinematics {

    KinematicsData::KinematicsData(const RobotModel& model)
        : Rbl(static_cast<std::size_t>(model.n_links()), Eigen::Matrix3d::Identity()),
          rLBb(static_cast<std::size_t>(model.n_links()), Eigen::Vector3d::Zero()),
          M(Eigen::MatrixXd::Zero(model.n_v(), model.n_v())),
          tau(Eigen::VectorXd::Zero(model.n_v())),
          a(Eigen::VectorXd::Zero(model.n_v())),
          S(Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, model.n_v())),
          h(static_cast<std::size_t>(model.n_links()), Eigen::Vector3d::Zero()),
          Io(static_cast<std::size_t>(model.n_links()), Eigen::Matrix3d::Zero()),
          mc(static_cast<std::size_t>(model.n_links()), 0.0),
          hc(static_cast<std::size_t>(model.n_links()), Eigen::Vector3d::Zero()),
          Ic(static_cast<std::size_t>(model.n_links()), Eigen::Matrix3d::Zero()),
          V(static_cast<std::size_t>(model.n_links()), Vector6d::Zero()),
          A(static_cast<std::size_t>(model.n_links()), Vector6d::Zero()),
          f(static_cast<std::size_t>(model.n_links()), Vector6d::Zero()),
          bias(Eigen::VectorXd::Zero(model.n_v())),
          zero_v(Eigen::VectorXd::Zero(model.n_v())),
          ldlt(model.n_v()) {
        // factorise once here: sets the factorisation's status, which Eigen leaves unset until compute
        M.setIdentity();
        ldlt.compute(M);
        M.setZero();
    }

}  // namespace kestrel::kinematics
