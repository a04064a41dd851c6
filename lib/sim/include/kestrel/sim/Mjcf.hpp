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
    /// m per texel of the generated field texture: the finest, used while the bounds below allow it.
    inline constexpr double FIELD_TEXEL = 0.01;
    /// The field texture's bounds: at most this many texels a side and in all (3 bytes each: 48 MiB, plus 64 MiB
    /// of line coverage while it is painted); a larger ground gets coarser texels (field_texel()). The label
    /// image does not depend on it (it comes from the line model).
    inline constexpr int MAX_FIELD_TEXTURE_SIDE = 8192;
    inline constexpr long MAX_FIELD_TEXELS      = 16L * 1024 * 1024;
    /// px, the largest side of a rendered image (the overview camera and the head camera's lens).
    inline constexpr int MAX_IMAGE_SIDE = 4096;
    /// The largest robot: links (and servos), and joints from the root to the deepest link (MuJoCo 2.2.2's XML
    /// reader, tinyxml2, refuses elements nested more than 100 deep; every link is a body inside its parent).
    inline constexpr int MAX_ROBOT_LINKS = 256;
    inline constexpr int MAX_ROBOT_DEPTH = 64;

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
    /// camera. Validates the description (throws field::InvalidField or sim::Error naming the cause): at most
    /// MAX_ROBOTS robots of at most MAX_ROBOT_LINKS links and MAX_ROBOT_DEPTH deep, images of at most
    /// MAX_IMAGE_SIDE px a side, finite placements, names without control characters. Every name and string
    /// written into the MJCF is escaped, so quotes, '<' and '&' in names are kept as they are.
    std::string build_mjcf(const WorldDescription& world);

    /// m per texel of the field texture for this field: FIELD_TEXEL, or coarser so the texture stays within
    /// MAX_FIELD_TEXTURE_SIDE and MAX_FIELD_TEXELS.
    double field_texel(const field::FieldModel& field);

    /// The field texture in MuJoCo's custom texture format (int32 width, int32 height, then RGB rows), one texel
    /// per field_texel() metres over the field and border strip, lines painted from the line model with 4x4
    /// supersampling at their edges. Row 0 is at y = +half width, column 0 at x = -half length.
    std::vector<std::uint8_t> field_texture(const field::FieldModel& field);

}  // namespace kestrel::sim
