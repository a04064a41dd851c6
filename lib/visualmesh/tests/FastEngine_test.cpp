// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/FastEngine.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "kestrel/visualmesh/ReferenceEngine.hpp"

// counting allocator for the no-allocation-after-warm-up test (Drake's LimitMalloc idea); GCC cannot see that the
// replaced operator new pairs with free, hence the pragma
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
    std::atomic<int64_t> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) {
        return p;
    }
    throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t align) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    const std::size_t a = static_cast<std::size_t>(align);
    if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) {
        return p;
    }
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}

namespace kestrel::visualmesh {
    namespace {

        const Shape BALL{ShapeKind::SPHERE, 0.095};
        const std::vector<ClassInfo> CLASSES{{"ball", {255, 0, 0}},
                                             {"goal", {255, 255, 0}},
                                             {"line", {255, 255, 255}},
                                             {"field", {0, 255, 0}},
                                             {"environment", {0, 0, 0}}};

        Eigen::Matrix4d camera_pose(double pitch, double h, double yaw = 0.0) {
            Eigen::Matrix4d Hoc = Eigen::Matrix4d::Identity();
            Hoc.topLeftCorner<3, 3>() =
                (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                    .toRotationMatrix();
            Hoc(2, 3) = h;
            return Hoc;
        }

        // a smooth, seeded test picture with some noise
        std::vector<uint8_t> test_image(int w, int h, int channels, uint32_t seed) {
            std::mt19937 rng(seed);
            std::uniform_int_distribution<int> noise(-20, 20);
            std::vector<uint8_t> data(static_cast<std::size_t>(w) * h * channels);
            for (int y = 0; y < h; ++y) {
                for (int x = 0; x < w; ++x) {
                    for (int c = 0; c < channels; ++c) {
                        const double v = 127.0 + 90.0 * std::sin(0.02 * x * (c + 1) + 0.03 * y) + noise(rng);
                        data[(static_cast<std::size_t>(y) * w + x) * channels + c] =
                            static_cast<uint8_t>(std::clamp(v, 0.0, 255.0));
                    }
                }
            }
            return data;
        }

        struct Frame {
            std::unique_ptr<Mesh> mesh;
            OnScreen points;
        };

        Frame make_frame(MeshModel model, double max_distance) {
            Frame f;
            f.mesh = std::make_unique<Mesh>(MeshParams{BALL, 0.47, 6.0, max_distance, model});
            Lookup lookup;
            lookup.lookup(*f.mesh,
                          camera_pose(20.0 * std::numbers::pi / 180.0, 0.47),
                          rectilinear_lens(640, 480, std::numbers::pi / 2),
                          f.points);
            return f;
        }

        std::vector<Isa> supported_isas() {
            std::vector<Isa> out;
            for (Isa isa : {Isa::SCALAR, Isa::AVX2, Isa::AVX512}) {
                if (isa_supported(isa)) {
                    out.push_back(isa);
                }
            }
            return out;
        }

        void expect_matches_reference(const Model& model, const OnScreen& points, const ImageView& image) {
            ReferenceEngine reference(model);
            const std::vector<float> expected = reference.run(points, image);
            const auto classes                = static_cast<int>(model.classes.size());
            for (Isa isa : supported_isas()) {
                for (int threads : {1, 2}) {
                    FastEngine fast(model, FastEngineOptions{threads, isa});
                    const std::span<const float> got = fast.run(points, image);
                    ASSERT_EQ(got.size(), expected.size());
                    double worst    = 0.0;
                    int64_t agree   = 0;
                    const auto rows = static_cast<int64_t>(expected.size() / classes);
                    for (int64_t i = 0; i < rows; ++i) {
                        int best_e = 0, best_g = 0;
                        for (int c = 0; c < classes; ++c) {
                            worst = std::max(
                                worst, static_cast<double>(std::abs(got[i * classes + c] - expected[i * classes + c])));
                            best_e = expected[i * classes + c] > expected[i * classes + best_e] ? c : best_e;
                            best_g = got[i * classes + c] > got[i * classes + best_g] ? c : best_g;
                        }
                        agree += best_e == best_g ? 1 : 0;
                    }
                    EXPECT_LE(worst, 1e-5) << to_string(isa) << " threads " << threads;
                    EXPECT_GE(static_cast<double>(agree) / static_cast<double>(rows), 0.9999)
                        << to_string(isa) << " threads " << threads;
                }
            }
        }

        TEST(FastEngine, NubotsSizedNetworkMatchesReference) {
            const Frame f = make_frame(MeshModel::RING6, 15.0);
            ASSERT_GT(f.points.size(), 5000);
            const auto pixels = test_image(640, 480, 3, 11);
            const ImageView image{pixels.data(), 640, 480, 0, PixelFormat::RGB};
            std::mt19937 rng(100);
            const MeshSetParams mesh{BALL, 0.4, 0.6, 6.0, 0.25, 15.0, MeshModel::RING6};
            const Model model = random_model(mesh,
                                             CLASSES,
                                             {16, 16, 16, 16, 16, 16, 8, 8, 8, 8, 8, 8, 5},
                                             Activation::SELU,
                                             Activation::SOFTMAX,
                                             rng);
            expect_matches_reference(model, f.points, image);
        }

        /// non-zero biases in every layer (random_model leaves them 0), drawn in layer order from `rng`
        void randomise_biases(Model& model, std::mt19937& rng) {
            for (Layer& layer : model.layers) {
                for (float& b : layer.biases) {
                    b = std::uniform_real_distribution<float>(-0.5F, 0.5F)(rng);
                }
            }
        }

        TEST(FastEngine, EveryActivationWidthAndPointwiseLayerMatchesReference) {
            const Frame f     = make_frame(MeshModel::RING6, 6.0);
            const auto pixels = test_image(640, 480, 4, 12);
            const ImageView image{pixels.data(), 640, 480, 0, PixelFormat::BGRA};
            std::mt19937 rng(101);
            const MeshSetParams mesh{BALL, 0.4, 0.6, 6.0, 0.25, 6.0, MeshModel::RING6};
            // widths that exercise every kernel shape: 8, 16, 24, 32, 40, 64 and odd sizes
            Model model =
                random_model(mesh, CLASSES, {4, 24, 32, 40, 64, 12, 16, 5}, Activation::TANH, Activation::SIGMOID, rng);
            model.layers[1].activation = Activation::RELU;
            model.layers[2].activation = Activation::SELU;
            model.layers[3].activation = Activation::IDENTITY;
            // a pointwise dense layer in the middle
            model.layers[5].gather = false;
            model.layers[5].weights.resize(64 * 12);
            randomise_biases(model, rng);
            ASSERT_EQ(validate(model), "");
            expect_matches_reference(model, f.points, image);
            model.layers.back().activation = Activation::SOFTMAX;
            expect_matches_reference(model, f.points, image);
        }

        TEST(FastEngine, RingFourAndBayerMatchReference) {
            const Frame f     = make_frame(MeshModel::RING4, 8.0);
            const auto pixels = test_image(640, 480, 1, 13);
            const ImageView image{pixels.data(), 640, 480, 0, PixelFormat::BAYER_GRBG};
            std::mt19937 rng(102);
            const MeshSetParams mesh{BALL, 0.4, 0.6, 6.0, 0.25, 8.0, MeshModel::RING4};
            const Model model =
                random_model(mesh, CLASSES, {8, 8, 8, 8, 8, 8, 8, 8, 5}, Activation::SELU, Activation::SOFTMAX, rng);
            expect_matches_reference(model, f.points, image);
        }

        TEST(FastEngine, PartlyFilledChannelGroupsMatchReference) {
            // inputs that fill only part of the interleaved kernels' channel groups: 4 and 5 channels in rows of 8
            // into 8- and 16-wide layers, and an odd row count for the ends of the tiles
            const Frame f     = make_frame(MeshModel::RING6, 7.0);
            const auto pixels = test_image(640, 480, 3, 15);
            const ImageView image{pixels.data(), 640, 480, 0, PixelFormat::RGB};
            std::mt19937 rng(104);
            const MeshSetParams mesh{BALL, 0.4, 0.6, 6.0, 0.25, 7.0, MeshModel::RING6};
            Model model = random_model(mesh, CLASSES, {4, 8, 5, 16, 8, 5}, Activation::SELU, Activation::SOFTMAX, rng);
            randomise_biases(model, rng);
            ASSERT_EQ(validate(model), "");
            ASSERT_EQ((f.points.size() + 1) % 2, 1)
                << f.points.size() << " points: choose a distance for an odd row count";
            expect_matches_reference(model, f.points, image);
        }

        TEST(FastEngine, RepeatedCallsGiveIdenticalOutputs) {
            const Frame f     = make_frame(MeshModel::RING6, 10.0);
            const auto pixels = test_image(640, 480, 3, 14);
            const ImageView image{pixels.data(), 640, 480, 0, PixelFormat::RGB};
            std::mt19937 rng(103);
            const MeshSetParams mesh{BALL, 0.4, 0.6, 6.0, 0.25, 10.0, MeshModel::RING6};
            const Model model =
                random_model(mesh, CLASSES, {16, 16, 8, 8, 5}, Activation::SELU, Activation::SOFTMAX, rng);
            for (int threads : {1, 2}) {
                FastEngine fast(model, FastEngineOptions{threads, std::nullopt});
                const std::vector<float> first(fast.run(f.points, image).begin(), fast.run(f.points, image).end());
                for (int i = 0; i < 100; ++i) {
                    const auto again = fast.run(f.points, image);
                    ASSERT_TRUE(std::equal(again.begin(), again.end(), first.begin(), first.end())) << "call " << i;
                }
            }
            ReferenceEngine reference(model);
            const std::vector<float> first = reference.run(f.points, image);
            for (int i = 0; i < 5; ++i) {
                EXPECT_EQ(reference.run(f.points, image), first);
            }
        }

        TEST(FastEngine, LookupAndInferenceDoNotAllocateAfterWarmUp) {
            const Mesh mesh(MeshParams{BALL, 0.47, 6.0, 10.0, MeshModel::RING6});
            const auto pixels = test_image(640, 480, 3, 15);
            const ImageView image{pixels.data(), 640, 480, 0, PixelFormat::RGB};
            const Lens lens = rectilinear_lens(640, 480, std::numbers::pi / 2);
            std::mt19937 rng(104);
            const MeshSetParams params{BALL, 0.4, 0.6, 6.0, 0.25, 10.0, MeshModel::RING6};
            const Model model = random_model(params, CLASSES, {16, 8, 5}, Activation::SELU, Activation::SOFTMAX, rng);
            for (int threads : {1, 2}) {
                FastEngine fast(model, FastEngineOptions{threads, std::nullopt});
                Lookup lookup;
                OnScreen points;
                // one pass over the poses warms the buffers up to the largest frame; the second must not allocate
                int64_t before = 0;
                for (int pass = 0; pass < 2; ++pass) {
                    before = allocations.load();
                    for (int i = 0; i < 20; ++i) {
                        lookup.lookup(mesh, camera_pose(0.02 * i, 0.47, 0.1 * i), lens, points);
                        fast.run(points, image);
                    }
                }
                EXPECT_EQ(allocations.load(), before) << "threads " << threads;
            }
        }

        TEST(FastEngine, EmptyFrameGivesOnlyTheNullNode) {
            // looking at the sky: no points, one null row, the same in both engines
            OnScreen none;
            none.neighbours.assign(6, 0);
            const auto pixels = test_image(64, 48, 3, 16);
            const ImageView image{pixels.data(), 64, 48, 0, PixelFormat::RGB};
            std::mt19937 rng(106);
            const MeshSetParams params{BALL, 0.4, 0.6, 6.0, 0.25, 10.0, MeshModel::RING6};
            const Model model = random_model(params, CLASSES, {16, 8, 5}, Activation::SELU, Activation::SOFTMAX, rng);
            ReferenceEngine reference(model);
            const std::vector<float> expected = reference.run(none, image);
            ASSERT_EQ(expected.size(), 5U);
            for (int threads : {1, 2}) {
                FastEngine fast(model, FastEngineOptions{threads, std::nullopt});
                const auto got = fast.run(none, image);
                ASSERT_EQ(got.size(), 5U);
                for (int c = 0; c < 5; ++c) {
                    EXPECT_NEAR(got[c], expected[c], 1e-6F);
                }
            }
        }

        TEST(FastEngine, RejectsBadOptionsAndFrames) {
            std::mt19937 rng(105);
            const MeshSetParams params{BALL, 0.4, 0.6, 6.0, 0.25, 10.0, MeshModel::RING6};
            const Model model = random_model(params, CLASSES, {8, 5}, Activation::SELU, Activation::SOFTMAX, rng);
            EXPECT_THROW(FastEngine(model, FastEngineOptions{0, std::nullopt}), std::invalid_argument);
            FastEngine fast(model);
            OnScreen ring4;
            ring4.slots = 4;
            ring4.neighbours.assign(4, 0);
            const uint8_t px[3] = {0, 0, 0};
            EXPECT_THROW(fast.run(ring4, ImageView{px, 1, 1, 0, PixelFormat::RGB}), std::invalid_argument);
            EXPECT_EQ(fast.isa(), best_isa());
        }

    }  // namespace
}  // namespace kestrel::visualmesh
