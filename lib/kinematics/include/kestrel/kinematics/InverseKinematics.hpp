// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kestrel/kinematics/KinematicsData.hpp"
#include "kestrel/kinematics/RobotModel.hpp"

namespace kestrel::kinematics {

    /// Settings of the Levenberg-Marquardt solver.
    struct IkOptions {
        double tolerance       = 1e-5;  ///< stop when position error (m) and orientation error (rad) are both below
        int max_iterations     = 100;   ///< cap on trial steps
        double initial_damping = 1e-3;  ///< LM damping lambda at the start (relative to diag(J^T J))
        bool respect_limits    = true;  ///< clamp every trial to the URDF position limits
    };

    /// Outcome of an IK call. The configuration always holds the best pose found (never NaN).
    struct IkResult {
        enum class Status {
            CONVERGED,       ///< within tolerance
            NOT_CONVERGED,   ///< iteration cap reached or no further progress: target unreachable (or limits in
                             ///< the way); the configuration is the closest pose found
            INVALID_TARGET,  ///< target not finite; configuration unchanged
        };
        Status status            = Status::NOT_CONVERGED;
        int iterations           = 0;    ///< trial steps taken
        double position_error    = 0.0;  ///< m, at the returned configuration
        double orientation_error = 0.0;  ///< rad, at the returned configuration
        bool converged() const { return status == Status::CONVERGED; }
    };

    /// Pose error between a current and a desired pose, both in the same frame: (translation difference;
    /// rotation vector of Rdesired Rcurrent^T), i.e. the twist that moves current to desired.
    Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& current, const Eigen::Isometry3d& desired);

    /// Levenberg-Marquardt inverse kinematics of one chain: the pose Hst of `target` in `source`, where source is
    /// an ancestor of target (e.g. torso -> left_foot_base). Workspace is allocated at construction; solve does not
    /// allocate. Only the chain's joints (1-DOF joints between source and target) change.
    class IkSolver {
    public:
        /// Throws ModelError when a link is missing, source is not an ancestor of target, or the chain holds a
        /// floating joint.
        IkSolver(const RobotModel& model, std::string_view target, std::string_view source);

        /// Solve for Hst starting from q (full n_q configuration, the warm start) and write the result into q.
        /// A non-finite start angle is replaced by the middle of its limits. LM is local: start it on the right
        /// side of a singularity (LegIk::solve uses the closed form; a straight or hyper-extended knee is a bad start).
        IkResult solve(const Eigen::Isometry3d& Hst, Eigen::Ref<Eigen::VectorXd> q, const IkOptions& options = {});

        /// Hst at configuration q (chain forward kinematics only).
        Eigen::Isometry3d chain_pose(const Eigen::Ref<const Eigen::VectorXd>& q);

        /// q indices of the chain's joints, source to target.
        const std::vector<int>& q_indices() const { return chain_q_; }
        int target() const { return target_; }
        int source() const { return source_; }

    private:
        /// chain FK into R_/r_ and the 6 x n Jacobian of the target in the source frame
        void chain_fk(const Eigen::Ref<const Eigen::VectorXd>& q, bool with_jacobian);

        const RobotModel* model_;
        int target_;
        int source_;
        std::vector<int> chain_links_;  ///< links after source up to target, in root-to-tip order
        std::vector<int> chain_q_;      ///< q index per chain dof
        std::vector<int> dof_slot_;     ///< per chain link: column in J or -1 for fixed joints
        std::vector<Eigen::Matrix3d> R_;
        std::vector<Eigen::Vector3d> r_;
        Eigen::Matrix<double, 6, Eigen::Dynamic> J_;
        Eigen::MatrixXd H_;
        Eigen::VectorXd g_;
        Eigen::VectorXd step_;
        Eigen::VectorXd q_trial_;
        Eigen::VectorXd lower_;
        Eigen::VectorXd upper_;
        Eigen::LDLT<Eigen::MatrixXd> ldlt_;
    };

}  // namespace kestrel::kinematics
