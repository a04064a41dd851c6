// SPDX-License-Identifier: MIT
// Layer kernels for AVX2 + FMA; this file alone is compiled with -mavx2 -mfma and only called after a CPU check.
#include "SimdKernel.hpp"

namespace kestrel::visualmesh::detail {

    void run_layer_avx2(const LayerCall& c) {
        // tile sizes keep accumulators + weight rows within the 16 ymm registers
        switch (c.layer->padded_units / Y8::WIDTH) {
            case 1:
                run_range<Y8, 1, 8>(c);
                break;
            case 2:
                run_range<Y8, 2, 6>(c);
                break;
            case 3:
                run_range<Y8, 3, 4>(c);
                break;
            case 4:
                run_range<Y8, 4, 2>(c);
                break;
            case 5:
                run_range<Y8, 5, 1>(c);
                break;
            case 6:
                run_range<Y8, 6, 1>(c);
                break;
            case 7:
                run_range<Y8, 7, 1>(c);
                break;
            default:
                run_range<Y8, 8, 1>(c);
                break;
        }
    }

}  // namespace kestrel::visualmesh::detail
