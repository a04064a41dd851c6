// SPDX-License-Identifier: MIT
#pragma once

// The SIMD layer microkernel, included by the per-instruction-set translation units (compiled with -mavx2 -mfma or
// -mavx512*). Everything is in an anonymous namespace so each unit keeps its own copy: no inline function compiled
// for AVX-512 can be picked by the linker for the AVX2 path.
//
// A tile of P points keeps P x NV accumulator vectors; for every gathered source point and input channel it loads
// one weight row (NV vectors) and, per point, broadcasts the input value into NV fused multiply-adds. The inputs are
// read straight from the feature rows of the points and their neighbours, so nothing is copied for the gather; the
// neighbours' row addresses come from the per-frame transposed offset table (LayerCall::columns).
// With AVX-512, 16-wide layers use channel pairs instead (one 64-bit broadcast feeds two FMAs) and 8-wide layers
// channel quads (one 128-bit broadcast feeds two FMAs), against weights interleaved by channel.

#include <cmath>
#include <cstddef>
#include <cstring>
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
            // p * 2^n for integral float n (n >= -126 without AVX-512VL: the callers clamp)
            static type ldexp(type p, type n) {
#ifdef __AVX512VL__
                return _mm256_scalef_ps(p, n);
#else
                const __m256i e = _mm256_add_epi32(_mm256_cvtps_epi32(n), _mm256_set1_epi32(127));
                return _mm256_mul_ps(p, _mm256_castsi256_ps(_mm256_slli_epi32(e, 23)));
#endif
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
            // p * 2^n in one instruction, exact, underflowing to 0 and overflowing to inf
            static type ldexp(type p, type n) { return _mm512_scalef_ps(p, n); }
            static float hmax(type v) { return _mm512_reduce_max_ps(v); }
            static float hsum(type v) { return _mm512_reduce_add_ps(v); }
        };
#endif

        // e^x: x = n ln2 + r with |r| <= ln2 / 2, e^r by a degree-6 Taylor polynomial (relative error < 1.3e-7,
        // about one float ulp), then scaled by 2^n; x must already be in the range the caller can afford
        template <class V>
        typename V::type vexp_unclamped(typename V::type x) {
            const typename V::type n = V::round(V::mul(x, V::set1(1.4426950408889634F)));
            typename V::type r       = V::fma(n, V::set1(-0.693145751953125F), x);
            r                        = V::fma(n, V::set1(-1.428606765330187e-06F), r);
            typename V::type p       = V::set1(1.0F / 720.0F);
            p                        = V::fma(p, r, V::set1(1.0F / 120.0F));
            p                        = V::fma(p, r, V::set1(1.0F / 24.0F));
            p                        = V::fma(p, r, V::set1(1.0F / 6.0F));
            p                        = V::fma(p, r, V::set1(0.5F));
            p                        = V::fma(p, r, V::set1(1.0F));
            p                        = V::fma(p, r, V::set1(1.0F));
            return V::ldexp(p, n);
        }

        // e^x with the input clamped to the finite float range
        template <class V>
        typename V::type vexp(typename V::type x) {
            return vexp_unclamped<V>(V::min(V::max(x, V::set1(-87.0F)), V::set1(88.0F)));
        }

        // e^x for the negative side of SELU, x <= 0: no upper clamp is needed, and with AVX-512 none at all (scalef
        // underflows to 0 cleanly)
        template <class V>
        typename V::type vexp_nonpositive(typename V::type x) {
#ifndef __AVX512F__
            x = V::max(x, V::set1(-87.0F));
#endif
            return vexp_unclamped<V>(x);
        }

        // the activations of one point's NV output vectors, then the store; the activation is a template argument so
        // the choice is made once per layer call, not once per point
        template <class V, int NV, Activation A>
        inline __attribute__((always_inline)) void activate_store(const PackedLayer& L,
                                                                  typename V::type (&acc)[NV],
                                                                  float* out) {
            using T = typename V::type;
            switch (A) {
                case Activation::IDENTITY:
                    break;
                case Activation::RELU:
                    for (int v = 0; v < NV; ++v) {
                        acc[v] = V::max(acc[v], V::set1(0.0F));
                    }
                    break;
                case Activation::SELU:
                    // lambda x above 0, lambda alpha (e^x - 1) below, as one FMA on e^x
                    for (int v = 0; v < NV; ++v) {
                        const T lambda       = V::set1(1.0507009873554805F);
                        const T lambda_alpha = V::set1(1.0507009873554805F * 1.6732632423543772F);
                        const T neg          = V::fma(vexp_nonpositive<V>(V::min(acc[v], V::set1(0.0F))),
                                             lambda_alpha,
                                             V::sub(V::set1(0.0F), lambda_alpha));
                        acc[v]               = V::select(V::gt(acc[v], V::set1(0.0F)), V::mul(lambda, acc[v]), neg);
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

        // the row of input point `offset` (a byte offset at a row stride of 4 floats, see LayerCall::columns) at
        // the layer's stride, as one scaled address
        template <int STRIDE>
        inline __attribute__((always_inline)) const float* row_at(const LayerCall& c, int32_t offset) {
            static_assert(STRIDE % 4 == 0);
            const std::ptrdiff_t scale = STRIDE != 0 ? STRIDE / 4 : c.in_stride / 4;
            // byte arithmetic keeps the address one scaled operand
            return reinterpret_cast<const float*>(reinterpret_cast<const char*>(c.in) + offset * scale);
        }

        // the byte offsets of one source for the tile from p0: the points themselves, then one column of the
        // transposed neighbour table, so the tile's offsets are adjacent in memory
        inline __attribute__((always_inline)) const int32_t* source_column(const LayerCall& c, int32_t s, int32_t p0) {
            return c.columns + static_cast<std::size_t>(s == 0 ? 0 : s - 1) * c.column_stride + p0;
        }

        template <int P, int STRIDE>
        inline __attribute__((always_inline)) void source_rows(const LayerCall& c,
                                                               int32_t p0,
                                                               int32_t s,
                                                               const float* (&rows)[P]) {
            const int32_t* column = source_column(c, s, p0);
            for (int p = 0; p < P; ++p) {
                rows[p] = row_at<STRIDE>(c, s == 0 ? (p0 + p) * 16 : column[p]);
            }
        }

        template <class V, int NV, int P, Activation A>
        inline __attribute__((always_inline)) void tile(const LayerCall& c, int32_t p0) {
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
                source_rows<P, 0>(c, p0, s, rows);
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
                activate_store<V, NV, A>(L, acc[p], c.out + static_cast<std::size_t>(p0 + p) * c.out_stride);
            }
        }

#ifdef __AVX512F__
        // 16-wide layers from channel pairs: two adjacent input channels are broadcast as one 64-bit pair, so even
        // lanes carry channel 2k and odd lanes channel 2k + 1, against two weight vectors per pair (vector g: lane
        // 2u + h holds W[2k + h][8g + u]). Every FMA does 16 useful lanes and each broadcast load feeds two FMAs,
        // which leaves load slots for the gather. The two partial sums of each unit are added once per point at the
        // end. STRIDE is the input row stride and GROUPS the number of channel pairs when known at compile time (0:
        // from the call), so the common shapes get fully unrolled loops.
        template <int P, int STRIDE, int GROUPS, Activation A>
        inline __attribute__((always_inline)) void tile_pairs16(const LayerCall& c, int32_t p0) {
            const PackedLayer& L = *c.layer;
            const int32_t pairs  = GROUPS != 0 ? GROUPS : (L.inputs + 1) / 2;
            __m512 acc[P][2];
            for (int p = 0; p < P; ++p) {
                acc[p][0] = _mm512_setzero_ps();
                acc[p][1] = _mm512_setzero_ps();
            }
            for (int32_t s = 0; s < L.sources; ++s) {
                const float* rows[P];
                source_rows<P, STRIDE>(c, p0, s, rows);
                const float* w = L.interleaved_weights + static_cast<std::size_t>(s) * pairs * 32;
                for (int32_t k = 0; k < pairs; ++k) {
                    const __m512 w0 = _mm512_loadu_ps(w + static_cast<std::size_t>(k) * 32);
                    const __m512 w1 = _mm512_loadu_ps(w + static_cast<std::size_t>(k) * 32 + 16);
                    for (int p = 0; p < P; ++p) {
                        double two;
                        std::memcpy(&two, rows[p] + 2 * k, sizeof(two));
                        const __m512 x = _mm512_castpd_ps(_mm512_set1_pd(two));
                        acc[p][0]      = _mm512_fmadd_ps(x, w0, acc[p][0]);
                        acc[p][1]      = _mm512_fmadd_ps(x, w1, acc[p][1]);
                    }
                }
            }
            // fold the odd lanes onto the even ones and gather the even lanes in unit order, one vector per point
            const __m512i evens = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
            const __m512 bias   = _mm512_loadu_ps(L.biases);
            for (int p = 0; p < P; ++p) {
                const __m512 a  = _mm512_add_ps(acc[p][0], _mm512_permute_ps(acc[p][0], 0xB1));
                const __m512 b  = _mm512_add_ps(acc[p][1], _mm512_permute_ps(acc[p][1], 0xB1));
                __m512 units[1] = {_mm512_add_ps(_mm512_permutex2var_ps(a, evens, b), bias)};
                activate_store<Z16, 1, A>(L, units, c.out + static_cast<std::size_t>(p0 + p) * c.out_stride);
            }
        }

        // softmax of two points of up to 8 units each, one per 256-bit half, over the real units only (padded lanes
        // are 0 coming out)
        inline __m512 softmax_two_points(__m512 x, int32_t units) {
            const auto one  = static_cast<uint32_t>((1U << units) - 1U);
            const auto real = static_cast<__mmask16>(one | (one << 8));
            x               = _mm512_mask_blend_ps(real, _mm512_set1_ps(-std::numeric_limits<float>::infinity()), x);
            // the maximum and later the sum of each half in all its lanes: swap neighbours, pairs, then 128-bit lanes
            __m512 top     = _mm512_max_ps(x, _mm512_permute_ps(x, 0xB1));
            top            = _mm512_max_ps(top, _mm512_permute_ps(top, 0x4E));
            top            = _mm512_max_ps(top, _mm512_shuffle_f32x4(top, top, 0xB1));
            const __m512 e = _mm512_maskz_mov_ps(real, vexp<Z16>(_mm512_sub_ps(x, top)));
            __m512 sum     = _mm512_add_ps(e, _mm512_permute_ps(e, 0xB1));
            sum            = _mm512_add_ps(sum, _mm512_permute_ps(sum, 0x4E));
            sum            = _mm512_add_ps(sum, _mm512_shuffle_f32x4(sum, sum, 0xB1));
            return _mm512_div_ps(e, sum);
        }

        // 8-wide layers from channel quads: four adjacent input channels are broadcast as one 128-bit group against
        // two weight vectors per quad (vector g: lane 4u + j holds W[4k + j][4g + u]), so each broadcast feeds two
        // FMAs of 16 useful lanes. The four partial sums of each unit are added at the end, two points per vector;
        // the output rows must be 8 floats apart.
        template <int P, int STRIDE, int GROUPS, Activation A>
        inline __attribute__((always_inline)) void tile_quads8(const LayerCall& c, int32_t p0) {
            const PackedLayer& L = *c.layer;
            const int32_t quads  = GROUPS != 0 ? GROUPS : (L.inputs + 3) / 4;
            __m512 acc[P][2];
            for (int p = 0; p < P; ++p) {
                acc[p][0] = _mm512_setzero_ps();
                acc[p][1] = _mm512_setzero_ps();
            }
            if constexpr (GROUPS != 0 && GROUPS <= 4) {
                // few quads: the source's weights stay in registers and each point's row is used at once, so only
                // one row address is live at a time
                for (int32_t s = 0; s < L.sources; ++s) {
                    const float* w = L.interleaved_weights + static_cast<std::size_t>(s) * GROUPS * 32;
                    __m512 wv[GROUPS][2];
                    for (std::size_t k = 0; k < GROUPS; ++k) {
                        wv[k][0] = _mm512_loadu_ps(w + k * 32);
                        wv[k][1] = _mm512_loadu_ps(w + k * 32 + 16);
                    }
                    const int32_t* column = source_column(c, s, p0);
                    for (int p = 0; p < P; ++p) {
                        const float* row = row_at<STRIDE>(c, s == 0 ? (p0 + p) * 16 : column[p]);
                        for (std::size_t k = 0; k < GROUPS; ++k) {
                            const __m512 x = _mm512_broadcast_f32x4(_mm_loadu_ps(row + 4 * k));
                            acc[p][0]      = _mm512_fmadd_ps(x, wv[k][0], acc[p][0]);
                            acc[p][1]      = _mm512_fmadd_ps(x, wv[k][1], acc[p][1]);
                        }
                    }
                }
            } else {
                for (int32_t s = 0; s < L.sources; ++s) {
                    const float* rows[P];
                    source_rows<P, STRIDE>(c, p0, s, rows);
                    const float* w = L.interleaved_weights + static_cast<std::size_t>(s) * quads * 32;
                    for (int32_t k = 0; k < quads; ++k) {
                        const __m512 w0 = _mm512_loadu_ps(w + static_cast<std::size_t>(k) * 32);
                        const __m512 w1 = _mm512_loadu_ps(w + static_cast<std::size_t>(k) * 32 + 16);
                        for (int p = 0; p < P; ++p) {
                            const __m512 x = _mm512_broadcast_f32x4(_mm_loadu_ps(rows[p] + 4 * k));
                            acc[p][0]      = _mm512_fmadd_ps(x, w0, acc[p][0]);
                            acc[p][1]      = _mm512_fmadd_ps(x, w1, acc[p][1]);
                        }
                    }
                }
            }
            // adjacent lanes summed twice: (unit, channel) -> (unit, half) for each point, then (unit) for two
            const __m512i lo  = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
            const __m512i hi  = _mm512_setr_epi32(1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31);
            const __m512 bias = _mm512_broadcast_f32x8(_mm256_loadu_ps(L.biases));
            const auto halves = [&](int p) {
                return _mm512_add_ps(_mm512_permutex2var_ps(acc[p][0], lo, acc[p][1]),
                                     _mm512_permutex2var_ps(acc[p][0], hi, acc[p][1]));
            };
            // two points share one vector for the activation: their output rows are adjacent (the caller
            // guarantees an output stride of 8)
            int p = 0;
            for (; p + 1 < P; p += 2) {
                const __m512 a = halves(p);
                const __m512 b = halves(p + 1);
                __m512 both[1] = {_mm512_add_ps(
                    _mm512_add_ps(_mm512_permutex2var_ps(a, lo, b), _mm512_permutex2var_ps(a, hi, b)), bias)};
                float* out     = c.out + static_cast<std::size_t>(p0 + p) * 8;
                if constexpr (A == Activation::SOFTMAX) {
                    _mm512_storeu_ps(out, softmax_two_points(both[0], L.units));
                } else {
                    activate_store<Z16, 1, A>(L, both, out);
                }
            }
            for (; p < P; ++p) {
                const __m512 a   = halves(p);
                const __m512 one = _mm512_add_ps(
                    _mm512_add_ps(_mm512_permutex2var_ps(a, lo, a), _mm512_permutex2var_ps(a, hi, a)), bias);
                __m256 units[1] = {_mm512_castps512_ps256(one)};
                activate_store<Y8, 1, A>(L, units, c.out + static_cast<std::size_t>(p0 + p) * 8);
            }
        }

        // 16- or 8-wide tiles of P points, then pairs and single points at the end of the range
        template <int WIDTH, int P, int STRIDE, int GROUPS, Activation A>
        inline __attribute__((always_inline)) void tile_interleaved(const LayerCall& c, int32_t p0) {
            if constexpr (WIDTH == 16) {
                tile_pairs16<P, STRIDE, GROUPS, A>(c, p0);
            } else {
                tile_quads8<P, STRIDE, GROUPS, A>(c, p0);
            }
        }

        template <int WIDTH, int P, int STRIDE, int GROUPS, Activation A>
        void run_interleaved_with(const LayerCall& c) {
            int32_t p = c.begin;
            for (; p + P <= c.end; p += P) {
                tile_interleaved<WIDTH, P, STRIDE, GROUPS, A>(c, p);
            }
            for (; p + 2 <= c.end; p += 2) {
                tile_interleaved<WIDTH, 2, STRIDE, GROUPS, A>(c, p);
            }
            for (; p < c.end; ++p) {
                tile_interleaved<WIDTH, 1, STRIDE, GROUPS, A>(c, p);
            }
        }

        // a compile-time stride, and channel-group count where the layer's inputs fill the stride's groups
        template <int WIDTH, int P, int STRIDE, Activation A>
        void run_interleaved_groups(const LayerCall& c) {
            constexpr int32_t G    = WIDTH == 16 ? 2 : 4;
            constexpr int32_t FULL = (STRIDE + G - 1) / G;
            if ((c.layer->inputs + G - 1) / G == FULL) {
                run_interleaved_with<WIDTH, P, STRIDE, FULL, A>(c);
            } else {
                run_interleaved_with<WIDTH, P, STRIDE, 0, A>(c);
            }
        }

        template <int WIDTH, int P, Activation A>
        void run_interleaved_stride(const LayerCall& c) {
            switch (c.in_stride) {
                case 4:
                    run_interleaved_groups<WIDTH, P, 4, A>(c);
                    break;
                case 8:
                    run_interleaved_groups<WIDTH, P, 8, A>(c);
                    break;
                case 16:
                    run_interleaved_groups<WIDTH, P, 16, A>(c);
                    break;
                default:
                    run_interleaved_with<WIDTH, P, 0, 0, A>(c);
                    break;
            }
        }

        template <int WIDTH, int P>
        void run_interleaved(const LayerCall& c) {
            switch (c.layer->activation) {
                case Activation::IDENTITY:
                    run_interleaved_stride<WIDTH, P, Activation::IDENTITY>(c);
                    break;
                case Activation::RELU:
                    run_interleaved_stride<WIDTH, P, Activation::RELU>(c);
                    break;
                case Activation::SELU:
                    run_interleaved_stride<WIDTH, P, Activation::SELU>(c);
                    break;
                case Activation::TANH:
                    run_interleaved_stride<WIDTH, P, Activation::TANH>(c);
                    break;
                case Activation::SIGMOID:
                    run_interleaved_stride<WIDTH, P, Activation::SIGMOID>(c);
                    break;
                case Activation::SOFTMAX:
                    run_interleaved_stride<WIDTH, P, Activation::SOFTMAX>(c);
                    break;
            }
        }

#endif

        template <class V, int NV, int P, Activation A>
        void run_range_with(const LayerCall& c) {
            int32_t p = c.begin;
            for (; p + P <= c.end; p += P) {
                tile<V, NV, P, A>(c, p);
            }
            for (; p < c.end; ++p) {
                tile<V, NV, 1, A>(c, p);
            }
        }

        template <class V, int NV, int P>
        void run_range(const LayerCall& c) {
            switch (c.layer->activation) {
                case Activation::IDENTITY:
                    run_range_with<V, NV, P, Activation::IDENTITY>(c);
                    break;
                case Activation::RELU:
                    run_range_with<V, NV, P, Activation::RELU>(c);
                    break;
                case Activation::SELU:
                    run_range_with<V, NV, P, Activation::SELU>(c);
                    break;
                case Activation::TANH:
                    run_range_with<V, NV, P, Activation::TANH>(c);
                    break;
                case Activation::SIGMOID:
                    run_range_with<V, NV, P, Activation::SIGMOID>(c);
                    break;
                case Activation::SOFTMAX:
                    run_range_with<V, NV, P, Activation::SOFTMAX>(c);
                    break;
            }
        }

    }  // namespace
}  // namespace kestrel::visualmesh::detail
