// SPDX-License-Identifier: MIT
#pragma once

// The SIMD layer microkernel, included by the per-instruction-set translation units (compiled with -mavx2 -mfma or
// -mavx512*). Everything is in an anonymous namespace so each unit keeps its own copy: no inline function compiled
// for AVX-512 can be picked by the linker for the AVX2 path.
//
// A tile of P points keeps P x NV accumulator vectors; for every gathered source point and input channel it loads
// one weight row (NV vectors) and, per point, broadcasts the input value into NV fused multiply-adds. The inputs are
// read straight from the feature rows of the points and their neighbours, so nothing is copied for the gather.

#include <cmath>
#include <cstddef>
#include <limits>

#include <immintrin.h>

#include "FastKernels.hpp"

namespace kestrel::visualmesh::detail {
    namespace {

        // 8 float lanes (AVX2 + FMA; with AVX-512VL the compiler also gets 32 registers)
        struct Y8 {
            using type                 = __m256;
            using mask                 = __m256;
            static constexpr int WIDTH = 8;
            static type load(const float* p) { return _mm256_loadu_ps(p); }
            static void store(float* p, type v) { _mm256_storeu_ps(p, v); }
            static type set1(float v) { return _mm256_set1_ps(v); }
            static type fma(type a, type b, type c) { return _mm256_fmadd_ps(a, b, c); }
            static type add(type a, type b) { return _mm256_add_ps(a, b); }
            static type sub(type a, type b) { return _mm256_sub_ps(a, b); }
            static type mul(type a, type b) { return _mm256_mul_ps(a, b); }
            static type div(type a, type b) { return _mm256_div_ps(a, b); }
            static type max(type a, type b) { return _mm256_max_ps(a, b); }
            static type min(type a, type b) { return _mm256_min_ps(a, b); }
            static type round(type a) { return _mm256_round_ps(a, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
            static mask gt(type a, type b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
            static type select(mask m, type a, type b) { return _mm256_blendv_ps(b, a, m); }
            static mask lanes_below(int limit) {
                const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
                return _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(limit), lane));
            }
            // 2^n for integral float n in the normal range
            static type pow2(type n) {
                const __m256i e = _mm256_add_epi32(_mm256_cvtps_epi32(n), _mm256_set1_epi32(127));
                return _mm256_castsi256_ps(_mm256_slli_epi32(e, 23));
            }
            static float hmax(type v) {
                __m128 m = _mm_max_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
                m        = _mm_max_ps(m, _mm_movehl_ps(m, m));
                m        = _mm_max_ss(m, _mm_shuffle_ps(m, m, 1));
                return _mm_cvtss_f32(m);
            }
            static float hsum(type v) {
                __m128 s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
                s        = _mm_add_ps(s, _mm_movehl_ps(s, s));
                s        = _mm_add_ss(s, _mm_shuffle_ps(s, s, 1));
                return _mm_cvtss_f32(s);
            }
        };

#ifdef __AVX512F__
        // 16 float lanes
        struct Z16 {
            using type                 = __m512;
            using mask                 = __mmask16;
            static constexpr int WIDTH = 16;
            static type load(const float* p) { return _mm512_loadu_ps(p); }
            static void store(float* p, type v) { _mm512_storeu_ps(p, v); }
            static type set1(float v) { return _mm512_set1_ps(v); }
            static type fma(type a, type b, type c) { return _mm512_fmadd_ps(a, b, c); }
            static type add(type a, type b) { return _mm512_add_ps(a, b); }
            static type sub(type a, type b) { return _mm512_sub_ps(a, b); }
            static type mul(type a, type b) { return _mm512_mul_ps(a, b); }
            static type div(type a, type b) { return _mm512_div_ps(a, b); }
            static type max(type a, type b) { return _mm512_max_ps(a, b); }
            static type min(type a, type b) { return _mm512_min_ps(a, b); }
            static type round(type a) { return _mm512_roundscale_ps(a, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
            static mask gt(type a, type b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ); }
            static type select(mask m, type a, type b) { return _mm512_mask_blend_ps(m, b, a); }
            static mask lanes_below(int limit) {
                return limit >= 16 ? static_cast<mask>(0xFFFF) : static_cast<mask>((1U << limit) - 1U);
            }
            static type pow2(type n) {
                const __m512i e = _mm512_add_epi32(_mm512_cvtps_epi32(n), _mm512_set1_epi32(127));
                return _mm512_castsi512_ps(_mm512_slli_epi32(e, 23));
            }
            static float hmax(type v) { return _mm512_reduce_max_ps(v); }
            static float hsum(type v) { return _mm512_reduce_add_ps(v); }
        };
#endif

        // e^x: x = n ln2 + r with |r| <= ln2 / 2, e^r by a degree-7 Taylor polynomial (relative error < 3e-9
        // before float rounding), then scaled by 2^n; inputs are clamped to the finite float range
        template <class V>
        typename V::type vexp(typename V::type x) {
            x                        = V::min(V::max(x, V::set1(-87.0F)), V::set1(88.0F));
            const typename V::type n = V::round(V::mul(x, V::set1(1.4426950408889634F)));
            typename V::type r       = V::fma(n, V::set1(-0.693145751953125F), x);
            r                        = V::fma(n, V::set1(-1.428606765330187e-06F), r);
            typename V::type p       = V::set1(1.0F / 5040.0F);
            p                        = V::fma(p, r, V::set1(1.0F / 720.0F));
            p                        = V::fma(p, r, V::set1(1.0F / 120.0F));
            p                        = V::fma(p, r, V::set1(1.0F / 24.0F));
            p                        = V::fma(p, r, V::set1(1.0F / 6.0F));
            p                        = V::fma(p, r, V::set1(0.5F));
            p                        = V::fma(p, r, V::set1(1.0F));
            p                        = V::fma(p, r, V::set1(1.0F));
            return V::mul(p, V::pow2(n));
        }

        // the activations of one point's NV output vectors, then the store
        template <class V, int NV>
        void activate_store(const PackedLayer& L, typename V::type (&acc)[NV], float* out) {
            using T = typename V::type;
            switch (L.activation) {
                case Activation::IDENTITY:
                    break;
                case Activation::RELU:
                    for (int v = 0; v < NV; ++v) {
                        acc[v] = V::max(acc[v], V::set1(0.0F));
                    }
                    break;
                case Activation::SELU:
                    for (int v = 0; v < NV; ++v) {
                        const T lambda = V::set1(1.0507009873554805F);
                        const T neg    = V::mul(V::set1(1.0507009873554805F * 1.6732632423543772F),
                                             V::sub(vexp<V>(V::min(acc[v], V::set1(0.0F))), V::set1(1.0F)));
                        acc[v]         = V::select(V::gt(acc[v], V::set1(0.0F)), V::mul(lambda, acc[v]), neg);
                    }
                    break;
                case Activation::TANH:
                    // 1 - 2 / (e^2x + 1)
                    for (int v = 0; v < NV; ++v) {
                        const T e = vexp<V>(V::add(acc[v], acc[v]));
                        acc[v]    = V::sub(V::set1(1.0F), V::div(V::set1(2.0F), V::add(e, V::set1(1.0F))));
                    }
                    break;
                case Activation::SIGMOID:
                    for (int v = 0; v < NV; ++v) {
                        const T e = vexp<V>(V::sub(V::set1(0.0F), acc[v]));
                        acc[v]    = V::div(V::set1(1.0F), V::add(V::set1(1.0F), e));
                    }
                    break;
                case Activation::SOFTMAX: {
                    // over the real units only: padded lanes are -inf going in and 0 coming out
                    const T minus_inf = V::set1(-std::numeric_limits<float>::infinity());
                    float top         = -std::numeric_limits<float>::infinity();
                    for (int v = 0; v < NV; ++v) {
                        acc[v] = V::select(V::lanes_below(L.units - v * V::WIDTH), acc[v], minus_inf);
                        top    = std::max(top, V::hmax(acc[v]));
                    }
                    float sum = 0.0F;
                    for (int v = 0; v < NV; ++v) {
                        acc[v] = V::select(V::lanes_below(L.units - v * V::WIDTH),
                                           vexp<V>(V::sub(acc[v], V::set1(top))),
                                           V::set1(0.0F));
                        sum += V::hsum(acc[v]);
                    }
                    const T scale = V::set1(1.0F / sum);
                    for (int v = 0; v < NV; ++v) {
                        acc[v] = V::mul(acc[v], scale);
                    }
                    break;
                }
            }
            for (int v = 0; v < NV; ++v) {
                V::store(out + v * V::WIDTH, acc[v]);
            }
        }

        template <class V, int NV, int P>
        void tile(const LayerCall& c, int32_t p0) {
            using T              = typename V::type;
            const PackedLayer& L = *c.layer;
            const int32_t C      = L.inputs;
            const int32_t up     = L.padded_units;
            T acc[P][NV];
            for (int v = 0; v < NV; ++v) {
                const T b = V::load(L.biases + v * V::WIDTH);
                for (int p = 0; p < P; ++p) {
                    acc[p][v] = b;
                }
            }
            for (int32_t s = 0; s < L.sources; ++s) {
                // the rows of this source for every point of the tile: itself, then its neighbours in slot order
                const float* rows[P];
                for (int p = 0; p < P; ++p) {
                    const int32_t idx =
                        s == 0 ? p0 + p : c.neighbours[static_cast<std::size_t>(p0 + p) * c.slots + (s - 1)];
                    rows[p] = c.in + static_cast<std::size_t>(idx) * c.in_stride;
                }
                const float* w = L.weights + static_cast<std::size_t>(s) * C * up;
                for (int32_t ch = 0; ch < C; ++ch) {
                    T wv[NV];
                    for (int v = 0; v < NV; ++v) {
                        wv[v] = V::load(w + static_cast<std::size_t>(ch) * up + v * V::WIDTH);
                    }
                    for (int p = 0; p < P; ++p) {
                        const T x = V::set1(rows[p][ch]);
                        for (int v = 0; v < NV; ++v) {
                            acc[p][v] = V::fma(x, wv[v], acc[p][v]);
                        }
                    }
                }
            }
            for (int p = 0; p < P; ++p) {
                activate_store<V, NV>(L, acc[p], c.out + static_cast<std::size_t>(p0 + p) * c.out_stride);
            }
        }

        template <class V, int NV, int P>
        void run_range(const LayerCall& c) {
            int32_t p = c.begin;
            for (; p + P <= c.end; p += P) {
                tile<V, NV, P>(c, p);
            }
            for (; p < c.end; ++p) {
                tile<V, NV, 1>(c, p);
            }
        }

    }  // namespace
}  // namespace kestrel::visualmesh::detail
