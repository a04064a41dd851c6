// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace kestrel::walk {

    /// Per-axis slew limit of the walk command: each update moves the command towards the target by at most
    /// acceleration * min(dt, 1 s) on each axis, so a step change of command becomes a ramp.
    class VelocityLimiter {
    public:
        /// acceleration: (m/s^2, m/s^2, rad/s^2), each > 0.
        explicit VelocityLimiter(const Eigen::Vector3d& acceleration) : acceleration_(acceleration) {}

        void set_acceleration(const Eigen::Vector3d& acceleration) { acceleration_ = acceleration; }
        /// Moves the command towards `target` (m/s, m/s, rad/s) over dt seconds and returns it; dt <= 0 leaves it.
        const Eigen::Vector3d& update(double dt, const Eigen::Vector3d& target);
        /// The limited command (m/s, m/s, rad/s) in the torso frame.
        [[nodiscard]] const Eigen::Vector3d& command() const { return command_; }
        void reset(const Eigen::Vector3d& command = Eigen::Vector3d::Zero()) { command_ = command; }

    private:
        Eigen::Vector3d acceleration_;
        Eigen::Vector3d command_ = Eigen::Vector3d::Zero();
    };

}  // namespace kestrel::walk
