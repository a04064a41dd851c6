// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// The fast CPU inference engine: weights packed per layer, every layer one fused gather + dense + activation
/// microkernel over tiles of points, SIMD chosen at run time (AVX-512, AVX2 + FMA, or a portable scalar path),
/// multi-threaded over contiguous point blocks with one barrier per layer. Buffers only grow, so after the first
/// frames of the largest size a frame allocates nothing. float32 throughout; results match ReferenceEngine within
/// float rounding (sums are reordered and exp is a polynomial).
///
/// Not thread-safe: one engine per camera stream (it owns its worker threads).

#include <memory>
#include <optional>
#include <span>

#include "kestrel/visualmesh/Image.hpp"
#include "kestrel/visualmesh/Lookup.hpp"
#include "kestrel/visualmesh/Model.hpp"

namespace kestrel::visualmesh {

    /// Instruction sets the engine has kernels for.
    enum class Isa {
        SCALAR,  ///< portable C++
        AVX2,    ///< AVX2 + FMA, 8 lanes
        AVX512,  ///< AVX-512 F/VL/DQ/BW, 16 lanes where a layer is 16 wide (8-lane VL code otherwise)
    };

    const char* to_string(Isa isa);
    /// True when this CPU can run the kernels of isa.
    bool isa_supported(Isa isa);
    /// The best instruction set this CPU supports.
    Isa best_isa();

    /// Engine options.
    struct FastEngineOptions {
        int threads = 1;         ///< threads running a frame (the caller's included); >= 1
        std::optional<Isa> isa;  ///< force an instruction set; default best_isa()
    };

    /// Split of the last frame (s): wall clock, and CPU time of the calling thread (which does not count time
    /// slices lost to other processes on a busy machine).
    struct EngineTiming {
        double sample     = 0.0;  ///< image sampling, wall clock
        double layers     = 0.0;  ///< all layers (gather + dense + activation), wall clock
        double total      = 0.0;  ///< wall clock
        double sample_cpu = 0.0;  ///< image sampling, calling thread's CPU time
        double layers_cpu = 0.0;  ///< all layers, calling thread's CPU time
    };

    class FastEngine {
    public:
        /// Validates the model (ModelError) and options (std::invalid_argument, also for an unsupported isa).
        explicit FastEngine(const Model& model, FastEngineOptions options = {});
        ~FastEngine();
        FastEngine(const FastEngine&)            = delete;
        FastEngine& operator=(const FastEngine&) = delete;

        /// Class scores ((n + 1) x classes, row-major; row n is the null node), valid until the next run.
        std::span<const float> run(const OnScreen& points, const ImageView& image);

        [[nodiscard]] Isa isa() const;
        [[nodiscard]] int threads() const;
        [[nodiscard]] const EngineTiming& timing() const;
        [[nodiscard]] const Model& model() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };

}  // namespace kestrel::visualmesh
