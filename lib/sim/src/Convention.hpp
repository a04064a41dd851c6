// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace kestrel::sim::detail {

    /// Columns: the MuJoCo camera's axes (image right, image up, backwards) in the camera frame {c}
    /// (x optical axis, y left, z up). R_c_mj; its transpose maps {c} into MuJoCo camera axes.
    inline Eigen::Matrix3d mujoco_camera_in_c() {
        Eigen::Matrix3d R;
        R.col(0) = Eigen::Vector3d(0, -1, 0);
        R.col(1) = Eigen::Vector3d(0, 0, 1);
        R.col(2) = Eigen::Vector3d(-1, 0, 0);
        return R;
    }

}  // namespace kestrel::sim::detail
