// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kestrel/kinematics/InverseKinematics.hpp"
#include "kestrel/kinematics/RobotModel.hpp"

namespace kestrel::kinematics {

    /// Result of the closed-form leg solver.
    struct LegIkClosedForm {
        bool reachable = false;  ///< false: the sole pose was out of reach or outside the joint limits; the angles
                                 ///< are the closest ones (straightened knee, clamped joints)
        int yaw_iterations = 0;  ///< fixed-point iterations on hip yaw (the hip-yaw offset couples yaw and position)
    };

    /// Inverse kinematics of a NUgus-type leg: hip yaw (z), hip roll (x), hip pitch (y), knee (y), ankle pitch (y),
    /// ankle roll (x), with the roll and pitch axes meeting at the hip and at the ankle, an offset between the yaw
    /// axis and the hip point, and any kink in the thigh. The geometry is read from the model at the zero
    /// configuration. solve_closed_form is exact for such a leg; solve refines it with Levenberg-Marquardt.
    class LegIk {
    public:
        /// Throws ModelError when the chain from `torso` to `sole` is not six 1-DOF joints of this shape.
        LegIk(const RobotModel& model, std::string_view sole, std::string_view torso);

        /// Closed-form joint angles for the sole pose Hts (sole in torso) written into the leg's entries of q.
        /// The knee bends forwards (the branch with positive flexion). Never writes NaN.
        LegIkClosedForm solve_closed_form(const Eigen::Isometry3d& Hts, Eigen::Ref<Eigen::VectorXd> q) const;

        /// Closed form as the start, then LM to options.tolerance; q's leg entries are replaced.
        IkResult solve(const Eigen::Isometry3d& Hts, Eigen::Ref<Eigen::VectorXd> q, const IkOptions& options = {});

        /// LM from the leg angles already in q (warm start from the previous solution).
        IkResult solve_warm(const Eigen::Isometry3d& Hts, Eigen::Ref<Eigen::VectorXd> q, const IkOptions& options = {});

        /// q indices of hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll.
        const std::array<int, 6>& q_indices() const { return q_index_; }
        /// Knee angle of the straight leg (the thigh kink), rad.
        double straight_knee() const { return kappa_; }
        /// Lengths hip-knee and knee-ankle (m).
        double thigh_length() const { return L1_; }
        double shin_length() const { return L2_; }

    private:
        IkSolver lm_;
        std::array<int, 6> q_index_{};
        std::array<double, 6> sign_{};  ///< +1 when the URDF axis points along +z/+x/+y, -1 when against
        std::array<double, 6> lower_{};
        std::array<double, 6> upper_{};
        Eigen::Vector3d rYTt_;  ///< a point on the hip-yaw axis (torso frame, zero configuration)
        Eigen::Vector3d rHYt_;  ///< hip point from the yaw point, before hip yaw
        Eigen::Vector3d t0_;    ///< hip -> knee at zero configuration (x-z plane)
        Eigen::Vector3d s0_;    ///< knee -> ankle at zero configuration (x-z plane)
        Eigen::Vector3d f0_;    ///< ankle -> sole origin at zero configuration
        Eigen::Matrix3d Rs0_;   ///< sole orientation at zero configuration
        double L1_    = 0.0;
        double L2_    = 0.0;
        double kappa_ = 0.0;
    };

}  // namespace kestrel::kinematics
