// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>

namespace kestrel::nugus {

    /// Absolute paths of the NUgus data files in the source tree (robot/nugus/).
    struct RobotFiles {
        std::filesystem::path urdf;         ///< nugus.urdf: links, joints, inertials, collision boxes, limits
        std::filesystem::path servo_table;  ///< servos.yaml: ServoID order, models, limits, mirror rules
        std::filesystem::path camera;       ///< camera.yaml: head camera frame and lenses
    };

    /// The data files of this checkout.
    RobotFiles robot_files();

}  // namespace kestrel::nugus
