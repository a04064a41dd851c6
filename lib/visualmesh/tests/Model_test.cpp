// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Model.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace kestrel::visualmesh {
    namespace {

        const MeshSetParams MESH{Shape{ShapeKind::SPHERE, 0.095}, 0.4, 0.6, 6.0, 0.25, 10.0, MeshModel::RING6};
        const std::vector<ClassInfo> CLASSES{{"ball", {255, 0, 0}},
                                             {"goal", {255, 255, 0}},
                                             {"line", {255, 255, 255}},
                                             {"field", {0, 255, 0}},
                                             {"environment", {0, 0, 0}}};

        Model nubots_sized(std::mt19937& rng) {
            return random_model(MESH,
                                CLASSES,
                                {16, 16, 16, 16, 16, 16, 8, 8, 8, 8, 8, 8, 5},
                                Activation::SELU,
                                Activation::SOFTMAX,
                                rng);
        }

        std::string error_of(const std::vector<uint8_t>& bytes) {
            try {
                parse_model(bytes, "net.vmm");
            } catch (const ModelError& e) {
                return e.what();
            }
            return "";
        }

        TEST(Model, NubotsSizedNetworkCounts) {
            // 13 graph convolutions: 6 x 16, 6 x 8, 5-class softmax. The Fastcode export pads RGB to 4 channels,
            // giving 12,824 multiply-adds and 12,973 parameters; with 3 channels the 7 x 16 padded zeros are gone
            std::mt19937 rng(1);
            const Model m = nubots_sized(rng);
            EXPECT_EQ(m.layers.size(), 13U);
            EXPECT_EQ(macs_per_point(m), 12824 - 7 * 16);
            EXPECT_EQ(parameter_count(m), 12973 - 7 * 16);
        }

        TEST(Model, RoundTripsThroughTheFileFormat) {
            std::mt19937 rng(2);
            Model m            = nubots_sized(rng);
            m.layers[3].gather = false;
            m.layers[4].inputs = 16;
            m.layers[3].weights.resize(16 * 16);
            m.layers[3].activation = Activation::TANH;
            ASSERT_EQ(validate(m), "");
            const auto path = std::filesystem::temp_directory_path() / "kestrel_visualmesh_model_test.vmm";
            save_model(m, path.string());
            const Model back = load_model(path.string());
            std::filesystem::remove(path);
            EXPECT_EQ(back.mesh.shape.radius, m.mesh.shape.radius);
            EXPECT_EQ(back.mesh.k, m.mesh.k);
            EXPECT_EQ(back.mesh.max_distance, m.mesh.max_distance);
            ASSERT_EQ(back.classes.size(), 5U);
            EXPECT_EQ(back.classes[3].name, "field");
            EXPECT_EQ(back.classes[3].colour, (std::array<uint8_t, 3>{0, 255, 0}));
            ASSERT_EQ(back.layers.size(), m.layers.size());
            for (std::size_t l = 0; l < m.layers.size(); ++l) {
                EXPECT_EQ(back.layers[l].weights, m.layers[l].weights);
                EXPECT_EQ(back.layers[l].biases, m.layers[l].biases);
                EXPECT_EQ(back.layers[l].activation, m.layers[l].activation);
                EXPECT_EQ(back.layers[l].gather, m.layers[l].gather);
            }
        }

        TEST(Model, WrongLayerShapeIsNamed) {
            std::mt19937 rng(3);
            Model m            = nubots_sized(rng);
            m.layers[7].inputs = 9;
            EXPECT_EQ(validate(m), "layers[7]: expects 9 inputs per point but the previous layer gives 8");
            m = nubots_sized(rng);
            m.layers[2].weights.pop_back();
            EXPECT_NE(validate(m).find("layers[2]: weights must be 112 x 16 = 1792 values"), std::string::npos);
            m = nubots_sized(rng);
            m.classes.pop_back();
            EXPECT_EQ(validate(m), "layers[12]: the last layer has 5 units but there are 4 classes");
        }

        TEST(Model, UnknownActivationIsNamed) {
            std::mt19937 rng(4);
            std::vector<uint8_t> bytes = serialise_model(nubots_sized(rng));
            // the first layer header follows the classes: find it by its inputs/units values 3, 16
            const uint32_t header[2] = {3, 16};
            auto at                  = std::search(bytes.begin(),
                                  bytes.end(),
                                  reinterpret_cast<const uint8_t*>(header),
                                  reinterpret_cast<const uint8_t*>(header) + 8);
            ASSERT_NE(at, bytes.end());
            at[9]               = 9;  // activation byte
            const std::string e = error_of(bytes);
            EXPECT_NE(e.find("net.vmm: layers[0].activation: unknown activation code 9"), std::string::npos) << e;
        }

        TEST(Model, TruncatedFileIsReportedAtEveryLength) {
            std::mt19937 rng(5);
            const std::vector<uint8_t> bytes = serialise_model(nubots_sized(rng));
            for (std::size_t len = 0; len < bytes.size(); len += 1 + len / 8) {
                const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(len));
                const std::string e = error_of(cut);
                EXPECT_NE(e.find("truncated file"), std::string::npos) << "length " << len << ": " << e;
            }
            const std::string last = error_of(std::vector<uint8_t>(bytes.begin(), bytes.end() - 1));
            EXPECT_NE(last.find("layers[12].biases needs 20 bytes, only 19 left"), std::string::npos) << last;
            std::vector<uint8_t> longer = bytes;
            longer.push_back(0);
            EXPECT_NE(error_of(longer).find("1 unexpected bytes after the last layer"), std::string::npos);
        }

        TEST(Model, BadMagicAndVersion) {
            std::mt19937 rng(6);
            std::vector<uint8_t> bytes = serialise_model(nubots_sized(rng));
            bytes[0]                   = 'X';
            EXPECT_NE(error_of(bytes).find("not a Visual Mesh model"), std::string::npos);
            bytes[0] = 'K';
            bytes[4] = 7;
            EXPECT_NE(error_of(bytes).find("unsupported model version 7"), std::string::npos);
        }

        TEST(Model, GeometryIsValidatedAndCheckedAgainstTheMesh) {
            std::mt19937 rng(7);
            Model m  = nubots_sized(rng);
            m.mesh.k = 0.095;  // the Fastcode example's copy-paste of the radius
            EXPECT_NE(validate(m).find("intersections"), std::string::npos);
            EXPECT_NE(validate(m).find("copy-paste"), std::string::npos);
            m = nubots_sized(rng);
            const Mesh same(MeshParams{MESH.shape, 0.5, 6.0, 10.0, MeshModel::RING6});
            EXPECT_EQ(check_mesh(m, same), "");
            const Mesh other_k(MeshParams{MESH.shape, 0.5, 4.0, 10.0, MeshModel::RING6});
            EXPECT_EQ(check_mesh(m, other_k), "geometry mismatch: the model has 6 intersections, the mesh 4");
            const Mesh circle(MeshParams{Shape{ShapeKind::CIRCLE, 0.095}, 0.5, 6.0, 10.0, MeshModel::RING6});
            EXPECT_NE(check_mesh(m, circle).find("sphere of radius 0.095 m, the mesh for a circle"), std::string::npos);
            const Mesh high(MeshParams{MESH.shape, 0.9, 6.0, 10.0, MeshModel::RING6});
            EXPECT_NE(check_mesh(m, high).find("outside the model's range"), std::string::npos);
            const Mesh ring4(MeshParams{MESH.shape, 0.5, 6.0, 10.0, MeshModel::RING4});
            EXPECT_NE(check_mesh(m, ring4).find("RING6, the mesh is RING4"), std::string::npos);
        }

        TEST(Model, MissingFileIsNamed) {
            try {
                load_model("/nonexistent/net.vmm");
                FAIL() << "no error";
            } catch (const ModelError& e) {
                EXPECT_EQ(std::string(e.what()), "/nonexistent/net.vmm: no such file");
            }
            const auto dir = std::filesystem::temp_directory_path() / "kestrel_model_dir.vmm";
            std::filesystem::create_directories(dir);
            try {
                load_model(dir.string());
                ADD_FAILURE() << "a directory loaded as a model";
            } catch (const ModelError& e) {
                EXPECT_EQ(std::string(e.what()), dir.string() + ": is a directory, expected a model file");
            }
            std::filesystem::remove_all(dir);
        }

        TEST(Model, MeshParametersThatAskForUnboundedMemoryAreRefused) {
            std::mt19937 rng(7);
            const auto problem = [&](auto change) {
                Model m = nubots_sized(rng);
                change(m.mesh);
                return validate(m);
            };
            EXPECT_EQ(problem([](MeshSetParams& p) { p.max_error = 1e-9; }),
                      "mesh: max_error must be at least 0.01, got 1e-09");
            EXPECT_EQ(problem([](MeshSetParams& p) { p.max_height = 1e6; }),
                      "mesh: heights must lie in 0.01 .. 10 m, got 0.4 .. 1e+06");
            EXPECT_EQ(problem([](MeshSetParams& p) { p.max_distance = 1e4; }),
                      "mesh: max_distance must be in (0, 100] m, got 10000");
            EXPECT_EQ(problem([](MeshSetParams& p) { p.k = 1e4; }),
                      "geometry: intersections must be at most 50, got 10000");
            EXPECT_EQ(problem([](MeshSetParams& p) { p.max_error = std::nan(""); }),
                      "mesh: max_error must be at least 0.01, got nan");
            // the bounds hold on a file too: parse_model validates
            Model m           = nubots_sized(rng);
            auto bytes        = serialise_model(m);
            const double tiny = 1e-9;
            std::memcpy(bytes.data() + 12 + 8 * 4, &tiny, sizeof tiny);  // mesh.max_error
            EXPECT_EQ(error_of(bytes), "net.vmm: mesh: max_error must be at least 0.01, got 1e-09");
        }

    }  // namespace
}  // namespace kestrel::visualmesh
