// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include <Eigen/Geometry>

#include "kestrel/math/QuinticSpline.hpp"

namespace kestrel::math {

    /// A pose waypoint: translation and intrinsic z-y-x Euler angles with their first and second derivatives.
    struct PoseWaypoint {
        double time                      = 0.0;                      ///< s
        Eigen::Vector3d position         = Eigen::Vector3d::Zero();  ///< m
        Eigen::Vector3d velocity         = Eigen::Vector3d::Zero();  ///< m/s
        Eigen::Vector3d acceleration     = Eigen::Vector3d::Zero();  ///< m/s^2
        Eigen::Vector3d rpy              = Eigen::Vector3d::Zero();  ///< (roll, pitch, yaw) rad
        Eigen::Vector3d rpy_velocity     = Eigen::Vector3d::Zero();  ///< rad/s of each angle
        Eigen::Vector3d rpy_acceleration = Eigen::Vector3d::Zero();  ///< rad/s^2 of each angle
    };

    /// Six independent piecewise quintic splines (x, y, z, roll, pitch, yaw) through pose waypoints. The pose at t
    /// is translation (x, y, z) and rotation Rz(yaw) Ry(pitch) Rx(roll); interpolating Euler angles per axis is
    /// sound while roll and pitch stay small (walking). Fixed capacity; set and evaluate never allocate.
    class Trajectory {
    public:
        static constexpr std::size_t MAX_WAYPOINTS = PiecewiseQuintic::MAX_KNOTS;

        Trajectory() = default;
        /// Throws std::invalid_argument for fewer than 2 or more than MAX_WAYPOINTS waypoints or times not
        /// increasing.
        explicit Trajectory(std::span<const PoseWaypoint> waypoints);
        void set(std::span<const PoseWaypoint> waypoints);

        /// Pose at time t (s), clamped to the waypoint times.
        [[nodiscard]] Eigen::Isometry3d pose(double t) const;
        /// Translation (m) and Euler angles (rad) at t.
        [[nodiscard]] Eigen::Vector3d position(double t) const;
        [[nodiscard]] Eigen::Vector3d rpy(double t) const;
        /// Derivatives of translation (m/s) and Euler angles (rad/s) at t.
        [[nodiscard]] Eigen::Vector3d velocity(double t) const;
        [[nodiscard]] Eigen::Vector3d rpy_velocity(double t) const;
        [[nodiscard]] Eigen::Vector3d acceleration(double t) const;
        [[nodiscard]] const PiecewiseQuintic& axis(std::size_t i) const { return axes_.at(i); }

    private:
        std::array<PiecewiseQuintic, 6> axes_{};
    };

}  // namespace kestrel::math
