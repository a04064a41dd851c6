// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/ReferenceEngine.hpp"

#include <algorithm>
#include <cmath>

#include "EngineInput.hpp"

namespace kestrel::visualmesh {

    void activate(Activation activation, float* values, int count) {
        constexpr float SELU_LAMBDA = 1.0507009873554805F;
        constexpr float SELU_ALPHA  = 1.6732632423543772F;
        switch (activation) {
            case Activation::IDENTITY:
                break;
            case Activation::RELU:
                for (int i = 0; i < count; ++i) {
                    values[i] = std::max(values[i], 0.0F);
                }
                break;
            case Activation::SELU:
                for (int i = 0; i < count; ++i) {
                    const float x = values[i];
                    values[i]     = SELU_LAMBDA * (x > 0.0F ? x : SELU_ALPHA * (std::exp(x) - 1.0F));
                }
                break;
            case Activation::TANH:
                for (int i = 0; i < count; ++i) {
                    values[i] = std::tanh(values[i]);
                }
                break;
            case Activation::SIGMOID:
                for (int i = 0; i < count; ++i) {
                    values[i] = 1.0F / (1.0F + std::exp(-values[i]));
                }
                break;
            case Activation::SOFTMAX: {
                // shift by the maximum so exp never overflows
                const float top = *std::max_element(values, values + count);
                float sum       = 0.0F;
                for (int i = 0; i < count; ++i) {
                    values[i] = std::exp(values[i] - top);
                    sum += values[i];
                }
                for (int i = 0; i < count; ++i) {
                    values[i] /= sum;
                }
                break;
            }
        }
    }

    ReferenceEngine::ReferenceEngine(Model model) : model_(std::move(model)) {
        if (std::string error = validate(model_); !error.empty()) {
            throw ModelError("ReferenceEngine: " + error);
        }
    }

    const std::vector<float>& ReferenceEngine::run(const OnScreen& points, const ImageView& image) {
        detail::check_frame("ReferenceEngine", model_, points, image);
        const int32_t rows_total = points.size() + 1;
        const int slots          = points.slots;

        // input features: sampled RGB, and -1 for the null node
        int channels = model_.input_channels;
        input_.assign(static_cast<std::size_t>(rows_total) * channels, 0.0F);
        detail::sample_inputs(image, points, 0, rows_total, input_.data(), channels);

        // each layer: gather [self | neighbours in slot order], then out = act(x W + b)
        for (const Layer& layer : model_.layers) {
            const int32_t rows = layer.rows(slots);
            output_.assign(static_cast<std::size_t>(rows_total) * layer.units, 0.0F);
            gathered_.resize(static_cast<std::size_t>(rows));
            for (int32_t i = 0; i < rows_total; ++i) {
                const float* self = &input_[static_cast<std::size_t>(i) * channels];
                std::copy(self, self + channels, gathered_.begin());
                if (layer.gather) {
                    for (int s = 0; s < slots; ++s) {
                        const int32_t j  = points.neighbours[static_cast<std::size_t>(i) * slots + s];
                        const float* src = &input_[static_cast<std::size_t>(j) * channels];
                        std::copy(
                            src, src + channels, gathered_.begin() + static_cast<std::ptrdiff_t>(1 + s) * channels);
                    }
                }
                float* out = &output_[static_cast<std::size_t>(i) * layer.units];
                for (int32_t u = 0; u < layer.units; ++u) {
                    float sum = layer.biases[u];
                    for (int32_t r = 0; r < rows; ++r) {
                        sum += gathered_[r] * layer.weights[static_cast<std::size_t>(r) * layer.units + u];
                    }
                    out[u] = sum;
                }
                activate(layer.activation, out, layer.units);
            }
            std::swap(input_, output_);
            channels = layer.units;
        }
        std::swap(input_, output_);
        return output_;
    }

}  // namespace kestrel::visualmesh
