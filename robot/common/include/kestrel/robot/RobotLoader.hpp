// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>

#include "kestrel/sim/RobotSpec.hpp"

/// Reading a robot folder into the simulator's robot spec.
///
/// A robot folder holds:
///
/// - `robot.yaml`: the robot's name, the file names below and the links the simulator needs
///   (`imu_link`, `foot_links`, `sole_links`, `foot_friction`);
/// - a URDF (links, joints, inertials, collision boxes), read by lib/kinematics;
/// - `servos.yaml`: the encoder, the servo models with their simulated PD gains (`models.<model>.sim`) and one
///   row per servo (name, URDF joint, model, range) in servo order;
/// - `camera.yaml`: the head camera's link (`frame`), its pose in its parent link (checked against the URDF) and
///   its lens (`lens`, the one the simulator renders).
///
/// robot/nugus/ is the NUgus; robot/common/tests/data/stilts/ is a deliberately different robot.
namespace kestrel::robot {

    /// The robot of `folder` for the simulator. Any problem is a config::Error naming the file and the key, e.g.
    /// "robot/x/servos.yaml: servos[3].joint: 'left_knee' is not a joint of x.urdf"; a URDF that cannot be read is
    /// reported under robot.yaml's `urdf` key with lib/kinematics' message (file:line, element).
    sim::RobotSpec load_robot(const std::filesystem::path& folder);

}  // namespace kestrel::robot
