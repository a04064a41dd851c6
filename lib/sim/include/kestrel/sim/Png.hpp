// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "kestrel/sim/Renderer.hpp"

namespace kestrel::sim {

    /// Writes an 8-bit PNG (channels 1 = grey, 3 = RGB), rows top-down. Throws sim::Error naming the file.
    void write_png(
        const std::filesystem::path& file, int width, int height, int channels, std::span<const std::uint8_t> pixels);
    /// Writes a 16-bit grey PNG, rows top-down (depth in millimetres).
    void write_png16(const std::filesystem::path& file, int width, int height, std::span<const std::uint16_t> pixels);

    /// Label image as RGB for people: environment black, field green, line white, ball orange, goal yellow,
    /// robot magenta.
    std::vector<std::uint8_t> colour_labels(const CameraFrame& frame);
    /// Depth as millimetres (0 where nothing was hit, clamped at 65535).
    std::vector<std::uint16_t> depth_millimetres(const CameraFrame& frame);

}  // namespace kestrel::sim
