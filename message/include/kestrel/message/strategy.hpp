// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Strategy tasks (Director tasks that purpose modules and roles emit).

#include <string>

#include <Eigen/Core>

namespace kestrel::message::strategy {

    /// Strategy task: walk to the ball, line up behind it facing `rGFf` and kick it there; provided by
    /// strategy/WalkToBallAndKick, Done after the kick.
    struct WalkToBallAndKick {
        Eigen::Vector2d rGFf = Eigen::Vector2d(-4.5, 0.0);  ///< (m) where to kick to (the goal centre), field {f}
    };

    /// Strategy task: a servo the robot stands on is failing: stop walking softly and stand still in the Stand
    /// script's pose, or lie still (Relax) when the robot is down; never Done (it holds while the task exists).
    /// strategy/SafetyMonitor emits it as a root task above the play while a leg servo is unhealthy and provides it.
    struct SafeStop {
        int servo = 0;       ///< the servo that failed first (ServoID)
        std::string reason;  ///< its health, e.g. "FAULT (no answer: 3 reads without a status packet), 40 degrees C"
    };

}  // namespace kestrel::message::strategy
