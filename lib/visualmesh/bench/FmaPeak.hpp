// SPDX-License-Identifier: MIT
#pragma once

// measures one core's fused multiply-add peak (GFLOP/s, 2 flops per lane per FMA) with independent FMA chains

namespace kestrel::visualmesh::bench {

    double fma_peak_avx2(double seconds);
    double fma_peak_avx512(double seconds);

}  // namespace kestrel::visualmesh::bench
