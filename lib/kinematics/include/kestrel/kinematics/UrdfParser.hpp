// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "kestrel/kinematics/RobotModel.hpp"

namespace kestrel::kinematics {

    /// Reads a URDF file into a RobotModel. Supports revolute, continuous, prismatic, fixed and floating joints,
    /// joint origins, axes and limits, link inertials and collision boxes (`<collision>` with `<box>`, in the link
    /// frame). Collision cylinders, spheres and meshes, visual geometry, transmissions and vendor extensions (e.g.
    /// `<mujoco>`) are ignored. A `<limit>` without lower/upper leaves the joint unlimited.
    /// Throws ModelError naming the file, line and element on malformed input: missing or duplicate links, a
    /// joint whose parent or child does not exist, a link with two parents, a cycle, more than one root, an
    /// unknown joint type, a negative mass or an inertia that is not positive semi-definite, a `<collision>`
    /// without a shape, a box without a size or with a negative edge, an unparsable number.
    /// A path that is not a regular file (a directory, a device), a file over MAX_URDF_BYTES or a robot of more than
    /// MAX_URDF_LINKS links is a ModelError naming the path.
    RobotModel parse_urdf_file(const std::filesystem::path& path);

    /// The largest URDF read (bytes) and the most links a robot may have (a humanoid has a few dozen).
    inline constexpr std::size_t MAX_URDF_BYTES = std::size_t{16} << 20;
    inline constexpr std::size_t MAX_URDF_LINKS = 512;

    /// Same as parse_urdf_file for URDF text; `source` names it in error messages.
    RobotModel parse_urdf_string(std::string_view text, const std::string& source = "<urdf string>");

}  // namespace kestrel::kinematics
