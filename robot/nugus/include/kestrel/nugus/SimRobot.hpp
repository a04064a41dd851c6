// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "kestrel/sim/RobotSpec.hpp"

namespace kestrel::nugus {

    /// The NUgus for the simulator: its robot folder (robot_files().folder) read by kestrel::robot::load_robot,
    /// i.e. nugus.urdf, the 20 servos of servos.yaml in ServoID order with their joints, ranges and simulated
    /// servo parameters, the encoder resolution, the `imu` frame, the feet, and the head camera `left_camera` with
    /// its default lens (640 x 480, 90 degree rectilinear, camera.yaml). Read once per call; throws
    /// kestrel::robot::RobotNotFound or config::Error naming the file and key.
    sim::RobotSpec sim_robot();

    /// The standing pose of the NUgus in ServoID order (rad): the mjlab stand keyframe with symmetric legs
    /// (hip roll +-0.163, hip pitch -0.904, knee 1.20, ankle pitch -0.51, ankle roll -+0.166, arms down).
    std::vector<double> stand_pose();

}  // namespace kestrel::nugus
