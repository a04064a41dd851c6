// SPDX-License-Identifier: MIT
#include "kestrel/walk/VelocityLimiter.hpp"

#include <algorithm>

namespace kestrel::walk {

    const Eigen::Vector3d& VelocityLimiter::update(double dt, const Eigen::Vector3d& target) {
        if (!(dt > 0.0)) {
            return command_;
        }
        // a long gap (a paused plant) must not let the command jump, so cap the step at one second's worth
        const double h = std::min(dt, 1.0);
        for (int i = 0; i < 3; ++i) {
            const double dv = acceleration_[i] * h;
            command_[i] += std::clamp(target[i] - command_[i], -dv, dv);
        }
        return command_;
    }

}  // namespace kestrel::walk
