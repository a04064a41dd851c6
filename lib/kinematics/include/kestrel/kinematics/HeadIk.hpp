// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kestrel/kinematics/InverseKinematics.hpp"
#include "kestrel/kinematics/RobotModel.hpp"

namespace kestrel::kinematics {

    /// Result of a head look-at.
    struct HeadIkResult {
        bool within_limits = false;  ///< false: the target needs yaw or pitch beyond the limits (clamped)
        bool converged     = false;  ///< the camera axis points at the target to 1e-9 rad (before clamping)
        int iterations     = 0;
        double yaw         = 0.0;  ///< rad, written to q
        double pitch       = 0.0;  ///< rad, written to q
        double error       = 0.0;  ///< rad, angle between the camera x axis and the target at the result
    };

    /// Points a camera's x axis (optical axis) at a target with the two head joints (yaw then pitch) on the chain
    /// from the base link to the camera. Exact for any camera offset: Gauss-Newton on the pointing error, started
    /// from the analytic answer for a camera on the joint axes. Workspace is fixed at construction.
    class HeadIk {
    public:
        /// Throws ModelError unless the chain from `base` to `camera` has exactly two 1-DOF revolute joints.
        HeadIk(const RobotModel& model, std::string_view camera, std::string_view base);

        /// Point the camera at rTBb (target point in the base frame); writes yaw and pitch into q.
        HeadIkResult look_at(const Eigen::Vector3d& rTBb, Eigen::Ref<Eigen::VectorXd> q);

        /// Point the camera along the unit direction uTBb (target at infinity, base frame).
        HeadIkResult look_along(const Eigen::Vector3d& uTBb, Eigen::Ref<Eigen::VectorXd> q);

        int yaw_index() const { return yaw_q_; }
        int pitch_index() const { return pitch_q_; }

    private:
        HeadIkResult solve(const Eigen::Vector3d& target, bool at_infinity, Eigen::Ref<Eigen::VectorXd> q);
        /// pointing error (camera x axis minus unit direction to the target) at q
        Eigen::Vector3d pointing_error(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Vector3d& target,
                                       bool at_infinity);

        IkSolver chain_;
        int yaw_q_        = -1;
        int pitch_q_      = -1;
        double yaw_lower_ = 0.0, yaw_upper_ = 0.0, pitch_lower_ = 0.0, pitch_upper_ = 0.0;
        Eigen::Vector3d rNBb_;  ///< a point on the yaw axis (base frame)
        Eigen::VectorXd work_;  ///< n_q scratch configuration
    };

}  // namespace kestrel::kinematics
