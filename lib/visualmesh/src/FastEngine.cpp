// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/FastEngine.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <new>
#include <stdexcept>
#include <thread>
#include <vector>

#include <time.h>

#include "EngineInput.hpp"
#include "FastKernels.hpp"
#include "kestrel/visualmesh/ReferenceEngine.hpp"

namespace kestrel::visualmesh {

    namespace detail {

        void run_layer_scalar(const LayerCall& c) {
            // one point at a time: gather by reading the neighbour rows (the transposed table the vector kernels use,
            // in units of 16 bytes), accumulate into the padded output row
            const PackedLayer& L = *c.layer;
            const int32_t up     = L.padded_units;
            for (int32_t p = c.begin; p < c.end; ++p) {
                float* out = c.out + static_cast<std::size_t>(p) * c.out_stride;
                std::copy(L.biases, L.biases + up, out);
                for (int32_t s = 0; s < L.sources; ++s) {
                    const int32_t idx =
                        s == 0 ? p : c.columns[static_cast<std::size_t>(s - 1) * c.column_stride + p] / 16;
                    const float* row = c.in + static_cast<std::size_t>(idx) * c.in_stride;
                    const float* w   = L.weights + static_cast<std::size_t>(s) * L.inputs * up;
                    for (int32_t ch = 0; ch < L.inputs; ++ch) {
                        const float x = row[ch];
                        for (int32_t u = 0; u < up; ++u) {
                            out[u] += x * w[static_cast<std::size_t>(ch) * up + u];
                        }
                    }
                }
                activate(L.activation, out, L.units);
            }
        }

    }  // namespace detail

    namespace {

        // CPU time of the calling thread (s)
        double thread_cpu_seconds() {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
        }

        using detail::LayerCall;
        using detail::PackedLayer;
        using LayerKernel = void (*)(const LayerCall&);

        constexpr int32_t ALIGN_FLOATS = 16;  // 64-byte rows of blocks between threads
        constexpr int32_t INPUT_STRIDE = 4;   // RGB + one float of padding per input row

        int32_t round_up(int32_t v, int32_t m) {
            return (v + m - 1) / m * m;
        }

        // float storage aligned to 64 bytes that only ever grows
        class AlignedBuffer {
        public:
            AlignedBuffer()                                = default;
            AlignedBuffer(const AlignedBuffer&)            = delete;
            AlignedBuffer& operator=(const AlignedBuffer&) = delete;
            ~AlignedBuffer() { ::operator delete (data_, std::align_val_t{64}); }

            float* reserve(std::size_t count) {
                if (count > capacity_) {
                    ::operator delete (data_, std::align_val_t{64});
                    data_                   = nullptr;
                    const std::size_t bytes = (count * sizeof(float) + 63) / 64 * 64;
                    data_                   = static_cast<float*>(::operator new (bytes, std::align_val_t{64}));
                    capacity_               = bytes / sizeof(float);
                }
                return data_;
            }
            [[nodiscard]] float* data() const { return data_; }

        private:
            float* data_          = nullptr;
            std::size_t capacity_ = 0;
        };

        void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
            __builtin_ia32_pause();
#endif
        }

        // a barrier that spins briefly and then yields; frames are short and a sleeping wait would cost more
        class SpinBarrier {
        public:
            explicit SpinBarrier(int count) : count_(count) {}

            void arrive_and_wait() {
                const uint32_t generation = generation_.load(std::memory_order_acquire);
                if (arrived_.fetch_add(1, std::memory_order_acq_rel) == count_ - 1) {
                    arrived_.store(0, std::memory_order_relaxed);
                    generation_.fetch_add(1, std::memory_order_release);
                    return;
                }
                for (int spin = 0; generation_.load(std::memory_order_acquire) == generation; ++spin) {
                    if (spin > 4000) {
                        std::this_thread::yield();
                    } else {
                        cpu_relax();
                    }
                }
            }

        private:
            const int count_;
            std::atomic<int> arrived_{0};
            std::atomic<uint32_t> generation_{0};
        };

    }  // namespace

    const char* to_string(Isa isa) {
        switch (isa) {
            case Isa::SCALAR:
                return "scalar";
            case Isa::AVX2:
                return "avx2";
            case Isa::AVX512:
                return "avx512";
        }
        return "unknown";
    }

    bool isa_supported(Isa isa) {
#if defined(__x86_64__) || defined(__i386__)
        switch (isa) {
            case Isa::SCALAR:
                return true;
            case Isa::AVX2:
                return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
            case Isa::AVX512:
                return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                       __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
                       __builtin_cpu_supports("fma");
        }
        return false;
#else
        return isa == Isa::SCALAR;
#endif
    }

    Isa best_isa() {
        if (isa_supported(Isa::AVX512)) {
            return Isa::AVX512;
        }
        if (isa_supported(Isa::AVX2)) {
            return Isa::AVX2;
        }
        return Isa::SCALAR;
    }

    struct FastEngine::Impl {
        Model model;
        Isa isa;
        int thread_count;
        LayerKernel kernel = nullptr;

        // packed weights, one block per layer
        std::vector<PackedLayer> layers;
        AlignedBuffer packed;
        std::vector<int32_t> strides;  // row stride (floats) of the features going into each layer, and the output

        // per-frame state
        AlignedBuffer features[2];
        std::vector<int32_t> columns;  // the neighbour table transposed (slot-major), column_stride rows per slot
        int32_t column_stride = 0;
        std::vector<float> scores;
        const OnScreen* points = nullptr;
        const ImageView* image = nullptr;
        int32_t rows_total     = 0;
        EngineTiming timing;

        // workers: a frame counter wakes them; the barrier separates layers
        std::vector<std::thread> workers;
        std::mutex mutex;
        std::condition_variable wake;
        uint64_t frame = 0;                     // guarded by mutex
        std::atomic<uint64_t> frame_posted{0};  // the same counter, readable without the lock
        bool stopping = false;
        SpinBarrier barrier;
        std::chrono::steady_clock::time_point sampled_at;
        double sampled_at_cpu = 0.0;

        Impl(const Model& m, const FastEngineOptions& options)
            : model(m), isa(options.isa.value_or(best_isa())), thread_count(options.threads), barrier(options.threads) {
            pack();
            switch (isa) {
                case Isa::SCALAR:
                    kernel = &detail::run_layer_scalar;
                    break;
                case Isa::AVX2:
                    kernel = &detail::run_layer_avx2;
                    break;
                case Isa::AVX512:
                    kernel = &detail::run_layer_avx512;
                    break;
            }
            for (int t = 1; t < thread_count; ++t) {
                workers.emplace_back([this, t] { worker(t); });
            }
        }

        ~Impl() {
            {
                const std::lock_guard lock(mutex);
                stopping = true;
            }
            wake.notify_all();
            for (std::thread& w : workers) {
                w.join();
            }
        }

        Impl(const Impl&)            = delete;
        Impl& operator=(const Impl&) = delete;

        /// input channels per interleaved group of a layer padded to `padded_units` (0: not interleaved): only the
        /// AVX-512 kernels read interleaved weights, for 16- and 8-wide layers
        int32_t interleave_group(int32_t padded_units) const {
            if (isa != Isa::AVX512) {
                return 0;
            }
            return padded_units == 16 ? 2 : padded_units == 8 ? 4 : 0;
        }

        void pack() {
            // weights as (rows x padded_units) with zero padding, so every output row is whole vectors
            const int slots   = model.slots();
            std::size_t total = 0;
            for (const Layer& layer : model.layers) {
                const int32_t up = round_up(layer.units, 8);
                total += (static_cast<std::size_t>(layer.rows(slots)) + 1) * static_cast<std::size_t>(up);
                if (const int32_t group = interleave_group(up); group > 0) {
                    const std::size_t sources = layer.gather ? 1 + slots : 1;
                    total += sources * static_cast<std::size_t>((layer.inputs + group - 1) / group) * 32;
                }
            }
            float* out = packed.reserve(total);
            std::fill(out, out + total, 0.0F);
            strides.push_back(INPUT_STRIDE);
            for (const Layer& layer : model.layers) {
                PackedLayer p;
                p.inputs           = layer.inputs;
                p.units            = layer.units;
                p.padded_units     = round_up(layer.units, 8);
                p.sources          = layer.gather ? 1 + slots : 1;
                p.activation       = layer.activation;
                const int32_t rows = layer.rows(slots);
                for (int32_t r = 0; r < rows; ++r) {
                    std::copy_n(&layer.weights[static_cast<std::size_t>(r) * layer.units],
                                layer.units,
                                out + static_cast<std::size_t>(r) * p.padded_units);
                }
                p.weights = out;
                out += static_cast<std::size_t>(rows) * p.padded_units;
                std::copy(layer.biases.begin(), layer.biases.end(), out);
                p.biases = out;
                out += p.padded_units;
                // on AVX-512, 16- and 8-wide layers also get their weights interleaved by groups of 2 (16 wide) or 4 (8
                // wide) input channels, two vectors of 16 per group, for the AVX-512 kernels that broadcast a whole
                // group: lane g_size * u + j of vector v holds W[g_size * k + j][(16 / g_size) * v + u], zero past the
                // last channel
                if (const int32_t group = interleave_group(p.padded_units); group > 0) {
                    const int32_t per_vec = 16 / group;  // units per vector
                    const int32_t groups  = (layer.inputs + group - 1) / group;
                    p.interleaved_weights = out;
                    for (int32_t src = 0; src < p.sources; ++src) {
                        for (int32_t k = 0; k < groups; ++k) {
                            for (int32_t j = 0; j < group; ++j) {
                                const int32_t ch = group * k + j;
                                if (ch >= layer.inputs) {
                                    continue;
                                }
                                const std::size_t row = static_cast<std::size_t>(src) * layer.inputs + ch;
                                for (int32_t u = 0; u < layer.units; ++u) {
                                    const std::size_t vec =
                                        (static_cast<std::size_t>(src) * groups + k) * 2 + u / per_vec;
                                    out[vec * 16 + static_cast<std::size_t>(group * (u % per_vec) + j)] =
                                        layer.weights[row * layer.units + u];
                                }
                            }
                        }
                    }
                    out += static_cast<std::size_t>(p.sources) * groups * 32;
                }
                layers.push_back(p);
                strides.push_back(p.padded_units);
            }
        }

        void worker(int t) {
            uint64_t seen = 0;
            for (;;) {
                // frames often come back to back: look for the next one briefly before sleeping
                for (int spin = 0; spin < 20000 && frame_posted.load(std::memory_order_acquire) == seen; ++spin) {
                    cpu_relax();
                }
                {
                    std::unique_lock lock(mutex);
                    wake.wait(lock, [&] { return stopping || frame != seen; });
                    if (stopping) {
                        return;
                    }
                    seen = frame;
                }
                work(t);
            }
        }

        // this thread's block of rows, whole tiles of 16
        std::pair<int32_t, int32_t> block(int t) const {
            const int32_t per = round_up((rows_total + thread_count - 1) / thread_count, ALIGN_FLOATS);
            const int32_t b   = std::min(rows_total, per * t);
            return {b, std::min(rows_total, b + per)};
        }

        void work(int t) {
            const auto [begin, end] = block(t);
            // sample the image for this block; -1 for the null node
            detail::sample_inputs(*image, *points, begin, end, features[0].data(), INPUT_STRIDE);
            // the padding float of each input row is read (times a zero weight) by the pair and quad broadcasts: keep
            // it 0
            for (int32_t i = begin; i < end; ++i) {
                features[0].data()[static_cast<std::size_t>(i) * INPUT_STRIDE + 3] = 0.0F;
            }
            if (thread_count > 1) {
                barrier.arrive_and_wait();
            }
            if (t == 0) {
                sampled_at     = std::chrono::steady_clock::now();
                sampled_at_cpu = thread_cpu_seconds();
            }
            // this block's part of the transposed neighbour table, as byte offsets of 4-float rows: a tile's offsets
            // for one slot are then adjacent and each row address is one scaled operand. Each thread reads only its
            // own block's columns, so no barrier; it is gather work and counts in the layers' time
            const int32_t slots       = points->slots;
            const int32_t* neighbours = points->neighbours.data();
            for (int32_t s = 0; s < slots; ++s) {
                int32_t* column = columns.data() + static_cast<std::size_t>(s) * column_stride;
                for (int32_t i = begin; i < end; ++i) {
                    column[i] = neighbours[static_cast<std::size_t>(i) * slots + s] * 16;
                }
            }
            // layers, ping-ponging between the two feature buffers
            for (std::size_t l = 0; l < layers.size(); ++l) {
                LayerCall call;
                call.layer         = &layers[l];
                call.in            = features[l % 2].data();
                call.in_stride     = strides[l];
                call.out           = features[(l + 1) % 2].data();
                call.out_stride    = strides[l + 1];
                call.columns       = columns.data();
                call.column_stride = column_stride;
                call.begin         = begin;
                call.end           = end;
                kernel(call);
                if (thread_count > 1) {
                    barrier.arrive_and_wait();
                }
            }
            // compact scores for this block
            const float* last    = features[layers.size() % 2].data();
            const int32_t stride = strides.back();
            const auto classes   = static_cast<int32_t>(model.classes.size());
            for (int32_t i = begin; i < end; ++i) {
                std::copy_n(last + static_cast<std::size_t>(i) * stride,
                            classes,
                            scores.data() + static_cast<std::size_t>(i) * classes);
            }
            if (thread_count > 1) {
                barrier.arrive_and_wait();
            }
        }

        std::span<const float> run(const OnScreen& p, const ImageView& im) {
            detail::check_frame("FastEngine", model, p, im);
            if (p.size() >= std::numeric_limits<int32_t>::max() / 64) {
                throw std::invalid_argument("FastEngine: " + std::to_string(p.size()) +
                                            " points is beyond the neighbour table's 32-bit byte offsets");
            }
            const auto start       = std::chrono::steady_clock::now();
            const double start_cpu = thread_cpu_seconds();
            points                 = &p;
            image                  = &im;
            rows_total             = p.size() + 1;
            // buffers grow to the largest frame seen and stay
            const int32_t widest = *std::max_element(strides.begin(), strides.end());
            const auto rows      = static_cast<std::size_t>(round_up(rows_total, ALIGN_FLOATS));
            features[0].reserve(rows * widest);
            features[1].reserve(rows * widest);
            scores.resize(static_cast<std::size_t>(rows_total) * model.classes.size());
            column_stride = static_cast<int32_t>(rows);
            columns.resize(rows * static_cast<std::size_t>(std::max(p.slots, 1)));
            if (thread_count > 1) {
                {
                    const std::lock_guard lock(mutex);
                    ++frame;
                    frame_posted.store(frame, std::memory_order_release);
                }
                wake.notify_all();
            }
            work(0);
            const auto done       = std::chrono::steady_clock::now();
            timing.sample         = std::chrono::duration<double>(sampled_at - start).count();
            timing.layers         = std::chrono::duration<double>(done - sampled_at).count();
            timing.total          = std::chrono::duration<double>(done - start).count();
            const double done_cpu = thread_cpu_seconds();
            timing.sample_cpu     = sampled_at_cpu - start_cpu;
            timing.layers_cpu     = done_cpu - sampled_at_cpu;
            return {scores.data(), scores.size()};
        }
    };

    FastEngine::FastEngine(const Model& model, FastEngineOptions options) {
        if (std::string error = validate(model); !error.empty()) {
            throw ModelError("FastEngine: " + error);
        }
        if (options.threads < 1 || options.threads > 256) {
            throw std::invalid_argument("FastEngine: threads must be 1..256, got " + std::to_string(options.threads));
        }
        if (options.isa && !isa_supported(*options.isa)) {
            throw std::invalid_argument(std::string("FastEngine: this CPU does not support ") +
                                        to_string(*options.isa));
        }
        impl_ = std::make_unique<Impl>(model, options);
    }

    FastEngine::~FastEngine() = default;

    std::span<const float> FastEngine::run(const OnScreen& points, const ImageView& image) {
        return impl_->run(points, image);
    }

    Isa FastEngine::isa() const {
        return impl_->isa;
    }
    int FastEngine::threads() const {
        return impl_->thread_count;
    }
    const EngineTiming& FastEngine::timing() const {
        return impl_->timing;
    }
    const Model& FastEngine::model() const {
        return impl_->model;
    }

}  // namespace kestrel::visualmesh
