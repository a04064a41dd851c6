// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>

#include "kestrel/sim/WorldDescription.hpp"

namespace kestrel::config {
    class Reader;
}

namespace kestrel::sim {

    /// YAML readers for the world description (lib/config). Keys mirror the struct fields; see
    /// roles/sim/config/World.yaml for a complete file. `robot` (the RobotSpec) is not read: the caller sets it.
    void read(config::Reader& reader, BallDescription& ball);
    void read(config::Reader& reader, NoiseDescription& noise);
    /// prefix, team (red | blue), pose [x, y, yaw] (m, m, rad), joints (rad, servo order; absent = caller's choice)
    void read(config::Reader& reader, RobotPlacement& robot);
    /// field (a field description mapping, validated), ball, ball_position, robots, timestep, solver_iterations,
    /// seed, noise, overview_width, overview_height
    void read(config::Reader& reader, WorldDescription& world);

    /// Reads a world file; throws config::Error naming the file and key.
    WorldDescription load_world(const std::filesystem::path& file);

}  // namespace kestrel::sim
