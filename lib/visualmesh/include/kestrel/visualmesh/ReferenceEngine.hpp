// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// The reference inference engine: plain loops in the order the model format defines, one thread, float32. It is the
/// yardstick the fast engine is tested against, not a production path.

#include <vector>

#include "kestrel/visualmesh/Image.hpp"
#include "kestrel/visualmesh/Lookup.hpp"
#include "kestrel/visualmesh/Model.hpp"

namespace kestrel::visualmesh {

    /// Runs a model on the on-screen points of one frame.
    class ReferenceEngine {
    public:
        /// Validates the model; throws ModelError.
        explicit ReferenceEngine(Model model);

        /// Class scores ((n + 1) x classes, row-major; row n is the null node). Throws std::invalid_argument when
        /// the points' slot count does not match the model or the image is unusable.
        const std::vector<float>& run(const OnScreen& points, const ImageView& image);

        [[nodiscard]] const Model& model() const { return model_; }

    private:
        Model model_;
        std::vector<float> input_;
        std::vector<float> output_;
        std::vector<float> gathered_;
    };

    /// Applies an activation to one point's outputs in place (the scalar definition both engines follow).
    void activate(Activation activation, float* values, int count);

}  // namespace kestrel::visualmesh
