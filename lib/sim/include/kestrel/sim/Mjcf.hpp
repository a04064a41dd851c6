// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kestrel/field/FieldModel.hpp"
#include "kestrel/sim/WorldDescription.hpp"

namespace kestrel::sim {

    /// The VFS file name the generated MJCF uses for the field texture.
    inline constexpr const char* FIELD_TEXTURE_FILE = "field.tex";
    /// m per texel of the generated field texture.
    inline constexpr double FIELD_TEXEL = 0.01;

    /// Contact bits: geoms collide when (contype_a & conaffinity_b) || (contype_b & conaffinity_a).
    /// Robots get one bit each, so a robot collides with the floor, the ball, the goals and other robots, never
    /// with itself.
    inline constexpr int CONTACT_FLOOR   = 1;
    inline constexpr int CONTACT_BALL    = 2;
    inline constexpr int CONTACT_GOAL    = 4;
    inline constexpr int FIRST_ROBOT_BIT = 3;
    inline constexpr int MAX_ROBOTS      = 16;
    /// geom group of the goal nets: rendered in RGB, left out of the label pass so what is behind a net is seen
    inline constexpr int NET_GROUP = 3;

    /// The MJCF text of the whole world: options, field plane with its texture, goals with posts, crossbar and
    /// net, the ball, every robot with its prefix, PD servo actuators, sensors and cameras, and the overview
    /// camera. Validates the description (throws field::InvalidField or sim::Error naming the cause).
    std::string build_mjcf(const WorldDescription& world);

    /// The field texture in MuJoCo's custom texture format (int32 width, int32 height, then RGB rows), one texel
    /// per FIELD_TEXEL metres over the field and border strip, lines painted from the line model with 4x4
    /// supersampling at their edges. Row 0 is at y = +half width, column 0 at x = -half length.
    std::vector<std::uint8_t> field_texture(const field::FieldModel& field);

}  // namespace kestrel::sim
