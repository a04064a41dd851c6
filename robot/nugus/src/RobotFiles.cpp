// SPDX-License-Identifier: MIT
#include "kestrel/nugus/RobotFiles.hpp"

#include "kestrel/robot/RobotFolder.hpp"

namespace kestrel::nugus {

    RobotFiles robot_files() {
        // the folder is looked up at run time on every call, so a changed $KESTREL_ROBOT_DIR takes effect
        const std::filesystem::path dir = robot::find_robot("nugus");
        return {dir, dir / "robot.yaml", dir / "nugus.urdf", dir / "servos.yaml", dir / "camera.yaml", dir / "scripts"};
    }

}  // namespace kestrel::nugus
