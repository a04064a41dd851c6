// SPDX-License-Identifier: MIT
// ./b bench visualmesh: mesh build, lookup (brute force vs cone tree), and inference (reference engine vs the fast
// engine on 1 and 2 threads) for a NUbots-sized and a narrow network on two cameras. Prints points per frame,
// GFLOP/s and the fraction of this core's measured FMA peak, and the fast/reference ratios.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include "FmaPeak.hpp"
#include "kestrel/visualmesh/FastEngine.hpp"
#include "kestrel/visualmesh/Lookup.hpp"
#include "kestrel/visualmesh/MeshSet.hpp"
#include "kestrel/visualmesh/ReferenceEngine.hpp"

namespace kestrel::visualmesh {
    namespace {

        const Shape BALL{ShapeKind::SPHERE, 0.095};
        constexpr double HEIGHT       = 0.47;  // m
        constexpr double PITCH        = 20.0 * std::numbers::pi / 180.0;
        constexpr double MAX_DISTANCE = 20.0;  // m: gives the issue's ~8.8k points on the 640x480 camera
        constexpr double K            = 6.0;

        const std::vector<ClassInfo> CLASSES{{"ball", {255, 0, 0}},
                                             {"goal", {255, 255, 0}},
                                             {"line", {255, 255, 255}},
                                             {"field", {0, 255, 0}},
                                             {"environment", {0, 0, 0}}};

        Eigen::Matrix4d camera_pose() {
            Eigen::Matrix4d Hoc       = Eigen::Matrix4d::Identity();
            Hoc.topLeftCorner<3, 3>() = Eigen::AngleAxisd(PITCH, Eigen::Vector3d::UnitY()).toRotationMatrix();
            Hoc(2, 3)                 = HEIGHT;
            return Hoc;
        }

        Lens camera(int which) {
            if (which == 0) {
                return rectilinear_lens(640, 480, std::numbers::pi / 2);
            }
            Lens lens;
            lens.projection   = Projection::EQUISOLID;
            lens.width        = 1280;
            lens.height       = 1024;
            lens.focal_length = 420.0;
            lens.fov          = 3.0;
            return lens;
        }

        const char* camera_name(int which) {
            return which == 0 ? "rect640x480" : "equisolid1280x1024";
        }

        // state shared by the benchmarks, built once
        struct Setup {
            Mesh mesh{MeshParams{BALL, HEIGHT, K, MAX_DISTANCE, MeshModel::RING6}};
            OnScreen points[2];
            std::vector<uint8_t> pixels[2];
            Model networks[2];
            double peak_gflops = 0.0;  // the widest vectors this core has
            double peak_avx2   = 0.0;  // 8-lane vectors

            Setup() {
                std::mt19937 rng(2026);
                const MeshSetParams params{BALL, 0.4, 0.6, K, 0.25, MAX_DISTANCE, MeshModel::RING6};
                networks[0] = random_model(params,
                                           CLASSES,
                                           {16, 16, 16, 16, 16, 16, 8, 8, 8, 8, 8, 8, 5},
                                           Activation::SELU,
                                           Activation::SOFTMAX,
                                           rng);
                networks[1] = random_model(
                    params, CLASSES, {4, 4, 4, 4, 4, 4, 4, 4, 5}, Activation::SELU, Activation::SOFTMAX, rng);
                Lookup lookup;
                for (int c = 0; c < 2; ++c) {
                    const Lens lens = camera(c);
                    lookup.lookup(mesh, camera_pose(), lens, points[c]);
                    pixels[c].resize(static_cast<std::size_t>(lens.width) * lens.height * 3);
                    std::uniform_int_distribution<int> byte(0, 255);
                    for (uint8_t& p : pixels[c]) {
                        p = static_cast<uint8_t>(byte(rng));
                    }
                }
                // this core's FMA peak, with the widest vectors it has
                // the best of 20 short runs, so time slices lost to other processes do not lower it
                for (int run = 0; run < 20; ++run) {
                    peak_avx2   = std::max(peak_avx2, bench::fma_peak_avx2(0.02));
                    peak_gflops = std::max(peak_gflops, peak_avx2);
                    if (isa_supported(Isa::AVX512)) {
                        peak_gflops = std::max(peak_gflops, bench::fma_peak_avx512(0.02));
                    }
                }
            }
        };

        Setup& setup() {
            static Setup instance;  // bench-only: built on first use, shared by every benchmark
            return instance;
        }

        // frames per second of each configuration, for the ratios printed at the end
        struct Result {
            double wall_fps = 0.0;  // frames per wall-clock second
            double cpu_ms   = 0.0;  // calling thread's CPU time per frame
            double best_ms  = 0.0;  // the fastest single frame, wall clock
        };

        std::map<std::string, Result>& results() {
            static std::map<std::string, Result> r;
            return r;
        }

        double thread_cpu_seconds() {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
        }

        ImageView image_of(int c) {
            const Lens lens = camera(c);
            return ImageView{setup().pixels[c].data(), lens.width, lens.height, 0, PixelFormat::RGB};
        }

        void BM_MeshBuild(benchmark::State& state) {
            for (auto _ : state) {
                Mesh mesh(MeshParams{BALL, HEIGHT, K, MAX_DISTANCE, MeshModel::RING6});
                benchmark::DoNotOptimize(mesh.size());
            }
            state.counters["nodes"] = setup().mesh.size();
        }
        BENCHMARK(BM_MeshBuild)->Unit(benchmark::kMillisecond);

        void BM_MeshSetNubots(benchmark::State& state) {
            for (auto _ : state) {
                MeshSet set(MeshSetParams{BALL, 0.5, 1.0, 6.0, 0.25, 15.0, MeshModel::RING6});
                benchmark::DoNotOptimize(set.size());
                state.counters["meshes"] = static_cast<double>(set.size());
            }
        }
        BENCHMARK(BM_MeshSetNubots)->Unit(benchmark::kMillisecond)->Iterations(1);

        void BM_Lookup(benchmark::State& state) {
            const int c     = static_cast<int>(state.range(0));
            const bool tree = state.range(1) == 1;
            const Lens lens = camera(c);
            Lookup lookup;
            OnScreen out;
            for (auto _ : state) {
                if (tree) {
                    lookup.lookup(setup().mesh, camera_pose(), lens, out);
                } else {
                    lookup.brute_force(setup().mesh, camera_pose(), lens, out);
                }
                benchmark::DoNotOptimize(out.indices.data());
            }
            state.SetLabel(std::string(camera_name(c)) + (tree ? " tree" : " brute-force"));
            state.counters["points"]    = out.size();
            state.counters["mesh"]      = setup().mesh.size();
            state.counters["projected"] = tree ? lookup.stats().rays_projected : setup().mesh.size();
        }
        BENCHMARK(BM_Lookup)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

        // engine: 0 reference, 1 fast; args: camera, network, engine, threads, isa
        void BM_Inference(benchmark::State& state) {
            const int c       = static_cast<int>(state.range(0));
            const int net     = static_cast<int>(state.range(1));
            const bool fast   = state.range(2) == 1;
            const int threads = static_cast<int>(state.range(3));
            const auto isa    = static_cast<Isa>(state.range(4));
            if (fast && !isa_supported(isa)) {
                state.SkipWithError("instruction set not supported on this CPU");
                return;
            }
            const Model& model     = setup().networks[net];
            const OnScreen& points = setup().points[c];
            const ImageView image  = image_of(c);
            const double flops     = 2.0 * static_cast<double>(macs_per_point(model)) * (points.size() + 1);
            double layer_seconds   = 0.0;
            double sample_seconds  = 0.0;
            double best_layers     = 1e9;  // the least-disturbed frame: robust on a shared machine
            double best_frame      = 1e9;
            double best_wall       = 1e9;
            std::unique_ptr<ReferenceEngine> reference;
            std::unique_ptr<FastEngine> engine;
            if (fast) {
                engine = std::make_unique<FastEngine>(model, FastEngineOptions{threads, isa});
                engine->run(points, image);
            } else {
                reference = std::make_unique<ReferenceEngine>(model);
                reference->run(points, image);
            }
            const auto start       = std::chrono::steady_clock::now();
            const double start_cpu = thread_cpu_seconds();
            double best_any        = 1e9;
            for (auto _ : state) {
                if (fast) {
                    benchmark::DoNotOptimize(engine->run(points, image).data());
                    layer_seconds += engine->timing().layers_cpu;
                    best_layers = std::min(best_layers, engine->timing().layers_cpu);
                    best_frame  = std::min(best_frame, engine->timing().sample_cpu + engine->timing().layers_cpu);
                    best_wall   = std::min(best_wall, engine->timing().total);
                    sample_seconds += engine->timing().sample_cpu;
                } else {
                    const auto t0 = std::chrono::steady_clock::now();
                    benchmark::DoNotOptimize(reference->run(points, image).data());
                    best_any = std::min(best_any,
                                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
                }
            }
            const double seconds   = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const std::string name = std::string(camera_name(c)) + (net == 0 ? " nubots13" : " narrow9") +
                                     (fast ? std::string(" fast-") + to_string(isa) : std::string(" reference")) +
                                     " threads=" + std::to_string(threads);
            state.SetLabel(name);
            state.SetItemsProcessed(state.iterations());  // items/s = frames per second
            state.counters["points"] = points.size();
            state.counters["GFLOP/s"] =
                benchmark::Counter(flops * 1e-9 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
            if (fast) {
                const double layer_gflops = flops * 1e-9 * static_cast<double>(state.iterations()) / layer_seconds;
                state.counters["layer_GFLOP/s"]  = layer_gflops;
                state.counters["peak_frac"]      = layer_gflops / (setup().peak_gflops * threads);
                state.counters["sample_cpu_ms"]  = sample_seconds * 1e3 / static_cast<double>(state.iterations());
                state.counters["best_layers_ms"] = best_layers * 1e3;
                state.counters["best_peak_frac"] = flops * 1e-9 / best_layers / (setup().peak_gflops * threads);
                state.counters["best_fps"]       = 1.0 / best_frame;
                state.counters["best_wall_fps"]  = 1.0 / best_wall;
                state.counters["layers_cpu_ms"]  = layer_seconds * 1e3 / static_cast<double>(state.iterations());
            }
            state.counters["peak_GFLOP/s"] = setup().peak_gflops;
            const double cpu_seconds       = thread_cpu_seconds() - start_cpu;
            const auto frames              = static_cast<double>(state.iterations());
            results()[name] = Result{frames / seconds, cpu_seconds * 1e3 / frames, (fast ? best_wall : best_any) * 1e3};
        }

        // where the dense-layer time goes: 12 SELU layers all 16 wide or all 8 wide, 640x480 camera, one thread
        void BM_DenseWidth(benchmark::State& state) {
            const auto width = static_cast<int32_t>(state.range(0));
            std::mt19937 rng(7);
            std::vector<ClassInfo> classes;
            for (int32_t c = 0; c < width; ++c) {
                classes.push_back({std::string(1, static_cast<char>('a' + c)), {0, 0, 0}});
            }
            const MeshSetParams params{BALL, 0.4, 0.6, K, 0.25, MAX_DISTANCE, MeshModel::RING6};
            const Model model =
                random_model(params, classes, std::vector<int32_t>(12, width), Activation::SELU, Activation::SELU, rng);
            FastEngine engine(model, FastEngineOptions{1, best_isa()});
            const OnScreen& points = setup().points[0];
            const ImageView image  = image_of(0);
            engine.run(points, image);
            double best = 1e9;
            for (auto _ : state) {
                benchmark::DoNotOptimize(engine.run(points, image).data());
                best = std::min(best, engine.timing().layers_cpu);
            }
            const double flops               = 2.0 * static_cast<double>(macs_per_point(model)) * (points.size() + 1);
            state.counters["best_GFLOP/s"]   = flops * 1e-9 / best;
            state.counters["best_peak_frac"] = flops * 1e-9 / best / setup().peak_gflops;
            state.SetLabel(std::to_string(width) + " units x 12 layers, " + to_string(best_isa()));
        }
        BENCHMARK(BM_DenseWidth)->Arg(16)->Arg(8)->Unit(benchmark::kMillisecond);

        void inference_args(benchmark::internal::Benchmark* b) {
            const auto best = static_cast<int64_t>(best_isa());
            for (int c : {0, 1}) {
                for (int net : {0, 1}) {
                    b->Args({c, net, 0, 1, 0});
                    b->Args({c, net, 1, 1, best});
                    b->Args({c, net, 1, 2, best});
                }
            }
            // the other instruction sets, one thread, network (a), 640x480
            b->Args({0, 0, 1, 1, static_cast<int64_t>(Isa::AVX2)});
            b->Args({0, 0, 1, 1, static_cast<int64_t>(Isa::SCALAR)});
        }
        BENCHMARK(BM_Inference)->Apply(inference_args)->Unit(benchmark::kMillisecond)->UseRealTime();

    }  // namespace
}  // namespace kestrel::visualmesh

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    using kestrel::visualmesh::setup;
    std::printf("mesh: ring6 sphere r=0.095 m k=6 h=0.47 m D=%.0f m, %d nodes; camera pitched 20 deg down\n",
                kestrel::visualmesh::MAX_DISTANCE,
                setup().mesh.size());
    std::printf("on-screen points: rect640x480 %d, equisolid1280x1024 %d\n",
                setup().points[0].size(),
                setup().points[1].size());
    std::printf("networks: nubots13 %lld MAC/point %lld params; narrow9 %lld MAC/point\n",
                static_cast<long long>(kestrel::visualmesh::macs_per_point(setup().networks[0])),
                static_cast<long long>(kestrel::visualmesh::parameter_count(setup().networks[0])),
                static_cast<long long>(kestrel::visualmesh::macs_per_point(setup().networks[1])));
    std::printf("measured FMA peak of one core: %.1f GFLOP/s (8-lane: %.1f); fast engine isa: %s\n",
                setup().peak_gflops,
                setup().peak_avx2,
                kestrel::visualmesh::to_string(kestrel::visualmesh::best_isa()));
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    // fast engine against the reference engine measured in the same run: wall clock, the calling thread's CPU time
    // per frame (robust when other processes share the cores), and the fastest single frame
    const std::string best = kestrel::visualmesh::to_string(kestrel::visualmesh::best_isa());
    std::printf("\n%-30s %-22s %10s %10s %10s %10s\n",
                "camera/network",
                "engine",
                "wall fps",
                "cpu ms",
                "best ms",
                "x ref cpu");
    for (const char* cam : {"rect640x480", "equisolid1280x1024"}) {
        for (const char* net : {" nubots13", " narrow9"}) {
            const std::string base = std::string(cam) + net;
            const auto& r          = kestrel::visualmesh::results();
            const auto ref         = r.find(base + " reference threads=1");
            if (ref == r.end()) {
                continue;
            }
            for (const std::string& engine :
                 {std::string("reference threads=1"), "fast-" + best + " threads=1", "fast-" + best + " threads=2"}) {
                const auto it = r.find(base + " " + engine);
                if (it == r.end()) {
                    continue;
                }
                std::printf("%-30s %-22s %10.1f %10.3f %10.3f %10.1f\n",
                            base.c_str(),
                            engine.c_str(),
                            it->second.wall_fps,
                            it->second.cpu_ms,
                            it->second.best_ms,
                            ref->second.cpu_ms / it->second.cpu_ms);
            }
        }
    }
    return 0;
}
