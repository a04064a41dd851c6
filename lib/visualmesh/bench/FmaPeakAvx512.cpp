// SPDX-License-Identifier: MIT
// compiled with -mavx512f -mfma; called only after a CPU check
#include <immintrin.h>
#include <time.h>

#include "FmaPeak.hpp"

namespace kestrel::visualmesh::bench {

    double fma_peak_avx512(double seconds) {
        // 12 independent chains hide the FMA latency on two pipes
        __m512 acc[12];
        for (int k = 0; k < 12; ++k) {
            acc[k] = _mm512_set1_ps(1.0F + 0.01F * k);
        }
        const __m512 b = _mm512_set1_ps(0.9999999F);
        const __m512 c = _mm512_set1_ps(1e-7F);
        // thread CPU time, so time slices lost to other processes on a shared machine do not count
        const auto now = [] {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
        };
        const double start = now();
        double elapsed     = 0.0;
        long long fmas     = 0;
        while (elapsed < seconds) {
            for (int i = 0; i < 100000; ++i) {
                for (int k = 0; k < 12; ++k) {
                    acc[k] = _mm512_fmadd_ps(acc[k], b, c);
                }
            }
            fmas += 100000LL * 12;
            elapsed = now() - start;
        }
        __m512 sum = acc[0];
        for (int k = 1; k < 12; ++k) {
            sum = _mm512_add_ps(sum, acc[k]);
        }
        volatile float sink = _mm512_cvtss_f32(sum);
        static_cast<void>(sink);
        return 2.0 * 16.0 * static_cast<double>(fmas) / elapsed * 1e-9;
    }

}  // namespace kestrel::visualmesh::bench
