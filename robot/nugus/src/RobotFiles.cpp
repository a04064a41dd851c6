// SPDX-License-Identifier: MIT
#include "kestrel/nugus/RobotFiles.hpp"

namespace kestrel::nugus {

    RobotFiles robot_files() {
        // the folder is fixed at build time: data files live next to this library's sources
        const std::filesystem::path dir = KESTREL_NUGUS_DIR;
        return {dir / "nugus.urdf", dir / "servos.yaml", dir / "camera.yaml"};
    }

}  // namespace kestrel::nugus
