// SPDX-License-Identifier: MIT
// Layer kernels for AVX-512 (F, VL, DQ, BW); this file alone is compiled with those flags and only called after a
// CPU check. Layers a multiple of 16 wide use zmm vectors, the others 8-lane code with 32 registers.
// GCC 12's own AVX-512 headers self-initialise _mm512_undefined_ps(), which -Wmaybe-uninitialized flags falsely
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "SimdKernel.hpp"

namespace kestrel::visualmesh::detail {

    void run_layer_avx512(const LayerCall& c) {
        const int32_t up = c.layer->padded_units;
        // 16 useful lanes per FMA from interleaved channel pairs (16 wide) or quads (8 wide), two FMAs per broadcast
        if (c.layer->interleaved_weights != nullptr && (up == 16 || (up == 8 && c.out_stride == 8))) {
            if (up == 16) {
                run_interleaved<16, 8>(c);
            } else {
                run_interleaved<8, 8>(c);
            }
            return;
        }
        if (up % Z16::WIDTH == 0) {
            switch (up / Z16::WIDTH) {
                case 1:
                    run_range<Z16, 1, 16>(c);
                    return;
                case 2:
                    run_range<Z16, 2, 8>(c);
                    return;
                case 3:
                    run_range<Z16, 3, 6>(c);
                    return;
                default:
                    run_range<Z16, 4, 4>(c);
                    return;
            }
        }
        switch (up / Y8::WIDTH) {
            case 1:
                run_range<Y8, 1, 16>(c);
                break;
            case 3:
                run_range<Y8, 3, 6>(c);
                break;
            case 5:
                run_range<Y8, 5, 4>(c);
                break;
            default:
                run_range<Y8, 7, 3>(c);
                break;
        }
    }

}  // namespace kestrel::visualmesh::detail
