// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Geometry>

namespace kestrel::math {

    /// Rotation from intrinsic z-y-x Euler angles: R = Rz(yaw) Ry(pitch) Rx(roll); rpy = (roll, pitch, yaw) in rad.
    [[nodiscard]] Eigen::Matrix3d rpy_to_rotation(const Eigen::Vector3d& rpy);

    /// Inverse of rpy_to_rotation: roll = atan2(R21, R22), pitch = -asin(R20), yaw = atan2(R10, R00); rad.
    /// Pitch is in [-pi/2, pi/2]; at |pitch| = pi/2 roll and yaw are not unique.
    [[nodiscard]] Eigen::Vector3d rotation_to_rpy(const Eigen::Matrix3d& R);

    /// Homogeneous transform from a translation (m) and intrinsic z-y-x Euler angles (rad).
    [[nodiscard]] Eigen::Isometry3d pose_from_rpy(const Eigen::Vector3d& translation, const Eigen::Vector3d& rpy);

    /// Angle wrapped to (-pi, pi]; rad.
    [[nodiscard]] double wrap_angle(double angle);

    /// The rotation's yaw about z alone: the heading of its x axis projected on the x-y plane; rad.
    [[nodiscard]] double yaw_of(const Eigen::Matrix3d& R);

    /// The rotation's heading about the world z axis from its swing-twist decomposition R = Rz(heading) S, where
    /// the swing S turns about a horizontal axis only; rad. Unlike yaw_of and the z-y-x yaw it stays defined for a
    /// torso lying on its front or back (x axis vertical); only a half turn about a horizontal axis (upside down)
    /// has no heading (0 is returned). Equal to yaw_of when the z axis is vertical.
    [[nodiscard]] double heading_of(const Eigen::Matrix3d& R);

    /// R with its heading (heading_of) replaced by `heading`, its tilt kept: Rz(heading) Rz(-heading_of(R)) R.
    [[nodiscard]] Eigen::Matrix3d with_heading(const Eigen::Matrix3d& R, double heading);

    /// The transform flattened onto the ground plane: z = 0, roll = pitch = 0, keeping x, y and the heading.
    [[nodiscard]] Eigen::Isometry3d flatten_to_ground(const Eigen::Isometry3d& H);

}  // namespace kestrel::math
