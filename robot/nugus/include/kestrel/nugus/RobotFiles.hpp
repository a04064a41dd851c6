// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>

namespace kestrel::nugus {

    /// Absolute paths of the NUgus data files, in the folder kestrel::robot::find_robot("nugus") finds at run time
    /// ($KESTREL_ROBOT_DIR/nugus, share/kestrel/robot/nugus above the executable, or the source tree's robot/nugus).
    struct RobotFiles {
        std::filesystem::path folder;    ///< the robot folder
        std::filesystem::path manifest;  ///< robot.yaml: the file names, IMU, foot and sole links
        std::filesystem::path urdf;      ///< nugus.urdf: links, joints, inertials, collision boxes, limits
        std::filesystem::path
            servo_table;                ///< servos.yaml: ServoID order, models, simulated gains, limits, mirror rules
        std::filesystem::path camera;   ///< camera.yaml: head camera frame and lenses
        std::filesystem::path scripts;  ///< scripts/: keyframe scripts
    };

    /// The NUgus data files. Throws kestrel::robot::RobotNotFound, listing every place looked in, when no place
    /// holds the NUgus.
    RobotFiles robot_files();

}  // namespace kestrel::nugus
