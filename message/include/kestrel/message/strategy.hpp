// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Strategy tasks (Director tasks that purpose modules and roles emit).

#include <Eigen/Core>

namespace kestrel::message::strategy {

    /// Strategy task: walk to the ball, line up behind it facing `rGFf` and kick it there; provided by
    /// strategy/WalkToBallAndKick, Done after the kick.
    struct WalkToBallAndKick {
        Eigen::Vector2d rGFf = Eigen::Vector2d(-4.5, 0.0);  ///< (m) where to kick to (the goal centre), field {f}
    };

}  // namespace kestrel::message::strategy
