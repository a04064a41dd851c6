// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

/// Finding a robot's folder of files at run time.
///
/// A robot is a folder named after it (robot/nugus/) holding robot.yaml and the files it names. Robot folders are
/// looked for in these places, in order:
///
/// 1. the folder in the environment variable KESTREL_ROBOT_DIR, when it is set and not empty;
/// 2. `share/kestrel/robot` in the running executable's folder or the nearest folder above it: the installed
///    layout (`<prefix>/bin/x` next to `<prefix>/share/kestrel/robot`) and every build tree, where the build
///    links `<build>/share/kestrel/robot` to the source tree's robot/;
/// 3. the source tree's robot/ that this build was configured from (fixed at build time).
///
/// The first place holding `<name>/robot.yaml` wins.
namespace kestrel::robot {

    /// The environment variable that names a folder of robot folders.
    inline constexpr const char* ROBOT_DIR_VARIABLE = "KESTREL_ROBOT_DIR";

    /// A robot folder that none of the places holds. what() lists every place tried and why it did not do.
    class RobotNotFound : public std::runtime_error {
    public:
        using std::runtime_error::runtime_error;
    };

    /// One place robot folders are looked for.
    struct SearchPlace {
        std::filesystem::path folder;  ///< a folder of robot folders; empty when the place does not apply
        std::string origin;            ///< where it comes from, e.g. "$KESTREL_ROBOT_DIR" (for messages)
    };

    /// The places looked in, in order (see the file comment); a place that does not apply (variable unset, no
    /// share/kestrel/robot above the executable) has an empty folder.
    std::vector<SearchPlace> robot_search_path();

    /// The folder of robot `name`: `<place>/<name>` of the first place that holds `<name>/robot.yaml`.
    /// Throws RobotNotFound listing every place tried.
    std::filesystem::path find_robot(std::string_view name);

}  // namespace kestrel::robot
