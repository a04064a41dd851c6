// SPDX-License-Identifier: MIT
#pragma once

// checks and input sampling shared by the engines

#include <stdexcept>
#include <string>

#include "kestrel/visualmesh/Image.hpp"
#include "kestrel/visualmesh/Lookup.hpp"
#include "kestrel/visualmesh/Model.hpp"

namespace kestrel::visualmesh::detail {

    inline void check_frame(const char* engine, const Model& model, const OnScreen& points, const ImageView& image) {
        if (points.slots != model.slots()) {
            throw std::invalid_argument(std::string(engine) + ": the points have " + std::to_string(points.slots) +
                                        " neighbour slots, the model expects " + std::to_string(model.slots()));
        }
        if (points.neighbours.size() != static_cast<std::size_t>(points.size() + 1) * points.slots ||
            points.pixels.size() != points.indices.size()) {
            throw std::invalid_argument(std::string(engine) + ": inconsistent OnScreen sizes");
        }
        if (std::string error = validate(image); !error.empty()) {
            throw std::invalid_argument(std::string(engine) + ": " + error);
        }
    }

    // input rows for the n points, then the null node's row of -1 (the null-node convention of Model.hpp)
    inline void sample_inputs(
        const ImageView& image, const OnScreen& points, int32_t begin, int32_t end, float* out, int stride) {
        const int32_t n    = points.size();
        const int32_t real = std::min(end, n);
        if (begin < real) {
            sample_rgb(image,
                       std::span(points.pixels)
                           .subspan(static_cast<std::size_t>(begin), static_cast<std::size_t>(real - begin)),
                       out + static_cast<std::size_t>(begin) * stride,
                       stride);
        }
        if (begin <= n && n < end) {
            float* row = out + static_cast<std::size_t>(n) * stride;
            for (int c = 0; c < 3; ++c) {
                row[c] = -1.0F;
            }
        }
    }

}  // namespace kestrel::visualmesh::detail
