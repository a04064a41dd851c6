// SPDX-License-Identifier: MIT
#include "kestrel/robot/RobotFolder.hpp"

#include <cstdlib>
#include <system_error>

namespace kestrel::robot {

    namespace {

        // the nearest share/kestrel/robot at or above the running executable's folder; empty if none or no
        // /proc/self/exe (not Linux)
        std::filesystem::path beside_executable() {
            std::error_code ec;
            const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
            if (ec) {
                return {};
            }
            for (std::filesystem::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
                std::filesystem::path candidate = dir / "share" / "kestrel" / "robot";
                if (std::filesystem::is_directory(candidate, ec)) {
                    return candidate;
                }
                if (dir == dir.root_path()) {
                    break;
                }
            }
            return {};
        }

    }  // namespace

    std::vector<SearchPlace> robot_search_path() {
        const char* variable = std::getenv(ROBOT_DIR_VARIABLE);
        return {
            {variable != nullptr ? std::filesystem::path(variable) : std::filesystem::path(),
             std::string("$") + ROBOT_DIR_VARIABLE},
            {beside_executable(), "share/kestrel/robot above the executable"},
            {std::filesystem::path(KESTREL_ROBOT_SOURCE_DIR), "the source tree this build was configured from"},
        };
    }

    std::filesystem::path find_robot(std::string_view name) {
        // a robot name is one folder name: no separators, no "..", so it cannot point outside a place
        if (name.empty() || name == "." || name == ".." || name.find('/') != std::string_view::npos) {
            throw RobotNotFound("robot '" + std::string(name) + "': not a robot name (a folder name is expected)");
        }

        // the first place whose <name>/robot.yaml exists; remember why each other place did not do
        std::string tried;
        for (const SearchPlace& place : robot_search_path()) {
            tried += "\n  " + place.origin + ": ";
            if (place.folder.empty()) {
                tried += "not set";
                continue;
            }
            std::filesystem::path folder = place.folder / name;
            std::error_code ec;
            if (std::filesystem::is_regular_file(folder / "robot.yaml", ec)) {
                return folder;
            }
            tried += (folder / "robot.yaml").string() + " does not exist";
        }
        throw RobotNotFound("robot '" + std::string(name) + "' not found; looked in:" + tried);
    }

}  // namespace kestrel::robot
