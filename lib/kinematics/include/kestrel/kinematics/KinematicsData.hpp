// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kestrel/kinematics/RobotModel.hpp"

namespace kestrel::kinematics {

    /// 6 x n_v geometric Jacobian: rows 0-2 linear velocity, rows 3-5 angular velocity.
    using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;
    /// 3 x n_v Jacobian of a point (centre of mass).
    using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic>;
    /// Spatial vector in Plücker coordinates, (angular; linear).
    using Vector6d = Eigen::Matrix<double, 6, 1>;

    /// Mutable workspace and results of the kinematics and dynamics calls for one RobotModel. Sized once at
    /// construction; no call on it allocates afterwards.
    struct KinematicsData {
        explicit KinematicsData(const RobotModel& model);

        /// Pose of the base (root link) in the world; used by the *_world functions. Identity by default.
        Eigen::Isometry3d Hwb = Eigen::Isometry3d::Identity();
        /// Gravity in the base frame (m/s^2); set it from the torso orientation for a tilted base.
        Eigen::Vector3d gravity{0.0, 0.0, -9.81};

        /// Per link (n_links): orientation Rbl and origin rLBb of each link in the base frame, set by
        /// forward_kinematics.
        std::vector<Eigen::Matrix3d> Rbl;
        std::vector<Eigen::Vector3d> rLBb;

        /// Joint-space mass matrix (n_v x n_v), set by mass_matrix.
        Eigen::MatrixXd M;
        /// Joint torques/forces (n_v), set by inverse_dynamics and gravity_torques.
        Eigen::VectorXd tau;
        /// Joint accelerations (n_v), set by forward_dynamics.
        Eigen::VectorXd a;

        // workspace of the dynamics algorithms (base-frame spatial quantities)
        Eigen::Matrix<double, 6, Eigen::Dynamic> S;  ///< motion subspace of each dof in the base frame (6 x n_v)
        std::vector<Eigen::Vector3d> h;              ///< per link: first mass moment m c (kg m), base frame
        std::vector<Eigen::Matrix3d> Io;             ///< per link: rotational inertia about the base origin
        std::vector<double> mc;                      ///< per link: composite mass (kg)
        std::vector<Eigen::Vector3d> hc;             ///< per link: composite first moment
        std::vector<Eigen::Matrix3d> Ic;             ///< per link: composite rotational inertia about the base origin
        std::vector<Vector6d> V;                     ///< per link: spatial velocity
        std::vector<Vector6d> A;                     ///< per link: spatial acceleration
        std::vector<Vector6d> f;                     ///< per link: spatial force
        Eigen::VectorXd bias;                        ///< n_v: Coriolis, centrifugal and gravity torques
        Eigen::VectorXd zero_v;                      ///< n_v zeros (velocity for gravity_torques)
        Eigen::LDLT<Eigen::MatrixXd> ldlt;           ///< factorisation of M for forward dynamics
    };

}  // namespace kestrel::kinematics
