// SPDX-License-Identifier: MIT
#pragma once

// the pieces of the visualmesh_draw tool, kept out of main() so they can be tested

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kestrel/visualmesh/Lens.hpp"
#include "kestrel/visualmesh/Lookup.hpp"
#include "kestrel/visualmesh/Model.hpp"

namespace kestrel::visualmesh::tool {

    /// An 8-bit RGB image in memory.
    struct RgbImage {
        int width  = 0;
        int height = 0;
        std::vector<uint8_t> pixels;  ///< (height x width x 3)
    };

    /// Reads a lens YAML file (keys: projection, width, height, focal_length or horizontal_fov, centre, k, fov);
    /// throws std::runtime_error naming the file and key.
    Lens load_lens(const std::string& path);
    /// Parses lens YAML text; `name` is used in errors.
    Lens parse_lens(const std::string& text, const std::string& name);

    /// Hoc from a camera height (m) and yaw, pitch (positive looks down) and roll (rad).
    Eigen::Matrix4d pose_from_angles(double height, double yaw, double pitch, double roll);
    /// Hoc from 16 numbers, row-major; throws std::runtime_error unless it is a rigid transform.
    Eigen::Matrix4d pose_from_matrix(const std::vector<double>& values);

    RgbImage read_png(const std::string& path);
    void write_png(const RgbImage& image, const std::string& path);

    /// The input image at half brightness with a disc of radius_px at every point in the colour of its most likely
    /// class.
    RgbImage draw_classes(const RgbImage& image,
                          const OnScreen& points,
                          const float* scores,
                          const std::vector<ClassInfo>& classes,
                          int radius_px);

    /// A one-layer colour-prototype model (field, line, environment): each class scores how close a point's colour is
    /// to the class's prototype colour. A demonstration model for the tool, not a trained
    /// network.
    Model colour_prototype_model(const MeshSetParams& mesh);

}  // namespace kestrel::visualmesh::tool
