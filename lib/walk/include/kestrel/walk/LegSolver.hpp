// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include <Eigen/Geometry>

namespace kestrel::kinematics {
    class RobotModel;
}

namespace kestrel::walk {

    /// Outcome of solving both legs for one tick.
    struct LegSolution {
        bool converged = false;  ///< both legs reached their sole targets to the tolerance
        int iterations = 0;      ///< LM steps of both legs together
        double error   = 0.0;    ///< m, the larger sole position error of the two legs
    };

    /// Walk -> joints: turns sole targets in the torso frame (WalkGenerator::foot_pose) into the twelve leg joint
    /// angles with lib/kinematics' leg IK, warm-started from the previous tick (closed form on the first call or
    /// after a failure). Writes only the leg entries of a servo-ordered position array. solve() does not allocate.
    class LegSolver {
    public:
        /// servo_joints: the URDF joint of each servo, in servo order (e.g. nugus::SERVO_JOINTS).
        /// Throws kinematics::ModelError when a link or joint is missing.
        LegSolver(const kinematics::RobotModel& model,
                  std::span<const std::string_view> servo_joints,
                  std::string_view left_sole  = "left_foot_base",
                  std::string_view right_sole = "right_foot_base",
                  std::string_view torso      = "torso");
        ~LegSolver();
        LegSolver(LegSolver&&) noexcept;
        LegSolver& operator=(LegSolver&&) noexcept;

        /// Htl, Htr: left and right sole targets in the torso frame. servo_positions: rad, servo order; the leg
        /// entries are replaced, the others untouched.
        LegSolution solve(const Eigen::Isometry3d& Htl,
                          const Eigen::Isometry3d& Htr,
                          std::span<double> servo_positions);
        /// Forgets the warm start (the next solve starts from the closed form).
        void reset();

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };

}  // namespace kestrel::walk
