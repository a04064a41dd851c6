// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "kestrel/script/Script.hpp"

namespace kestrel::config {
    class Document;
}

namespace kestrel::script {

    /// Reads a keyframe script from YAML:
    ///
    ///     frames:
    ///       - duration: 0.5            # s, time to reach this frame from the previous one
    ///         targets:
    ///           - { servo: R_HIP_PITCH, position: -0.5, gain: 0.8, torque: 1.0 }
    ///
    /// `servo` is a name from servo_names (index = servo index); gain is a fraction of the servo's nominal gain
    /// (default 1) and torque a fraction of full torque (default 1; 0 = limp).
    /// Any problem is a config::Error naming the file and key path (e.g. "frames[2].targets[0].servo").
    [[nodiscard]] Script read_script(const config::Document& document,
                                     std::span<const std::string_view> servo_names,
                                     std::string name);
    /// read_script of one file; the script is named after the file's stem.
    [[nodiscard]] Script load_script(const std::filesystem::path& file, std::span<const std::string_view> servo_names);

    /// The first `<dir>/<name>.yaml` that exists, trying the directories in order (most specific first, e.g.
    /// scripts/sim then scripts). Throws config::Error listing where it looked.
    [[nodiscard]] std::filesystem::path find_script(std::string_view name,
                                                    std::span<const std::filesystem::path> directories);

}  // namespace kestrel::script
