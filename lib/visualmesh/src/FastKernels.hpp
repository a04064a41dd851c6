// SPDX-License-Identifier: MIT
#pragma once

// the interface between the fast engine and its per-instruction-set layer kernels

#include <cstdint>

#include "kestrel/visualmesh/Model.hpp"

namespace kestrel::visualmesh::detail {

    // a layer with its weights packed as (rows x padded_units), zero in the padding, padded_units a multiple of 8
    struct PackedLayer {
        int32_t inputs        = 0;
        int32_t units         = 0;
        int32_t padded_units  = 0;
        int32_t sources       = 1;  // points gathered: 1 + slots, or 1
        Activation activation = Activation::IDENTITY;
        const float* weights  = nullptr;
        const float* biases   = nullptr;
        // 16- and 8-wide layers only, else null: the weights interleaved by channel, two vectors of 16 per group of
        // G adjacent input channels, G = 2 for 16 units (sources x ceil(inputs / 2) x 2 x 16, lane 2u + h of vector
        // g holding W[2k + h][8g + u]) and G = 4 for 8 units (sources x ceil(inputs / 4) x 2 x 16, lane 4u + j of
        // vector g holding W[4k + j][4g + u]); 0 past the last channel
        const float* interleaved_weights = nullptr;
    };

    // one call: points [begin, end) of `in` (rows of in_stride floats) into `out` (rows of out_stride floats)
    struct LayerCall {
        const PackedLayer* layer = nullptr;
        const float* in          = nullptr;
        int32_t in_stride        = 0;
        float* out               = nullptr;
        int32_t out_stride       = 0;
        // the neighbour table transposed, slot s of point i at s * column_stride + i, as byte offsets at a row
        // stride of 4 floats (index x 16): a layer with input stride S scales them by S / 4 inside the address
        const int32_t* columns = nullptr;
        int32_t column_stride  = 0;
        int32_t begin          = 0;
        int32_t end            = 0;
    };

    void run_layer_scalar(const LayerCall& call);
    void run_layer_avx2(const LayerCall& call);
    void run_layer_avx512(const LayerCall& call);

}  // namespace kestrel::visualmesh::detail
