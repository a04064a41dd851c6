// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kestrel/kinematics/KinematicsData.hpp"
#include "kestrel/kinematics/RobotModel.hpp"

namespace kestrel::kinematics {

    /// Poses of all links in the base (root link) frame for configuration q (size n_q) into data.Rbl / data.rLBb.
    void forward_kinematics(const RobotModel& model, KinematicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q);

    /// Hbl: pose of link l in the base frame (after forward_kinematics).
    Eigen::Isometry3d link_pose(const KinematicsData& data, int link);

    /// Hwl: pose of link l in the world, i.e. data.Hwb * Hbl.
    Eigen::Isometry3d link_pose_world(const KinematicsData& data, int link);

    /// Hab: pose of link b in the frame of link a (after forward_kinematics).
    Eigen::Isometry3d relative_pose(const KinematicsData& data, int a, int b);

    /// Geometric Jacobian of link l's origin (plus an optional point rPLl fixed in l) in the base frame:
    /// [v; w] = J qdot with v the point's linear and w the link's angular velocity. J must be 6 x n_v.
    void jacobian(const RobotModel& model,
                  const KinematicsData& data,
                  int link,
                  Eigen::Ref<Jacobian> J,
                  const Eigen::Vector3d& rPLl = Eigen::Vector3d::Zero());

    /// Same as jacobian, with both rows expressed in world axes (rotated by data.Hwb).
    void jacobian_world(const RobotModel& model,
                        const KinematicsData& data,
                        int link,
                        Eigen::Ref<Jacobian> J,
                        const Eigen::Vector3d& rPLl = Eigen::Vector3d::Zero());

    /// rMBb: whole-body centre of mass in the base frame (after forward_kinematics).
    Eigen::Vector3d centre_of_mass(const RobotModel& model, const KinematicsData& data);

    /// 3 x n_v Jacobian of the whole-body centre of mass in the base frame (after forward_kinematics).
    void centre_of_mass_jacobian(const RobotModel& model, KinematicsData& data, Eigen::Ref<PointJacobian> J);

}  // namespace kestrel::kinematics

namespace kestrel::kinematics {

    /// q_out = q "plus" v dt: joint positions advance by v dt; a floating joint's position moves by its
    /// child-axis linear velocity and its quaternion by the exponential of its child-axis angular velocity.
    void integrate(const RobotModel& model,
                   const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& v,
                   double dt,
                   Eigen::Ref<Eigen::VectorXd> q_out);

}  // namespace kestrel::kinematics
