// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "kestrel/kinematics/KinematicsData.hpp"
#include "kestrel/kinematics/RobotModel.hpp"

namespace kestrel::kinematics {

    /// Joint-space mass matrix M(q) (n_v x n_v) by the composite-rigid-body algorithm into data.M. Runs
    /// forward_kinematics first. The root link is fixed; give the model a floating joint for a free base.
    const Eigen::MatrixXd& mass_matrix(const RobotModel& model,
                                       KinematicsData& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q);

    /// Inverse dynamics by the recursive Newton-Euler algorithm: tau = M(q) a + C(q, v) v + g(q), with gravity
    /// data.gravity (base frame), into data.tau. Runs forward_kinematics first.
    const Eigen::VectorXd& inverse_dynamics(const RobotModel& model,
                                            KinematicsData& data,
                                            const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& v,
                                            const Eigen::Ref<const Eigen::VectorXd>& a);

    /// Gravity torques g(q) (inverse dynamics at rest) into data.tau.
    const Eigen::VectorXd& gravity_torques(const RobotModel& model,
                                           KinematicsData& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q);

    /// Forward dynamics: a = M(q)^-1 (tau - C(q, v) v - g(q)) into data.a. Returns false (data.a zero) when M is
    /// singular, e.g. a joint that moves no mass.
    bool forward_dynamics(const RobotModel& model,
                          KinematicsData& data,
                          const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v,
                          const Eigen::Ref<const Eigen::VectorXd>& tau);

}  // namespace kestrel::kinematics
