// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// A Visual Mesh network and its file format (".vmm", documented in docs/visualmesh.md): the geometry and mesh
/// model it was trained for, a lens-independent list of graph-convolution layers and the class names.
///
/// A layer gathers, for every point, its own features and (when `gather`) those of its neighbours in the mesh's
/// slot order, concatenated as [self | slot 0 | ... | slot S-1], and applies a dense layer: out = act(x W + b) with W
/// stored row-major (rows = inputs x (1 + S) or inputs, columns = units).
///
/// Null-node convention (shared by both engines and the trainer): the point after the last real point is the null
/// node. Its input is -1 in every channel, all its neighbours are itself, and it goes through every layer like a real
/// point, so every output has n + 1 rows. Every missing neighbour (off the mesh or off the image) reads it.

#include <array>
#include <cstdint>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "kestrel/visualmesh/MeshSet.hpp"

namespace kestrel::visualmesh {

    /// Per-unit nonlinearity; the code is its value in the file.
    enum class Activation : uint8_t {
        IDENTITY = 0,
        RELU     = 1,
        SELU     = 2,  ///< lambda (x > 0 ? x : alpha (e^x - 1)), lambda 1.0507009873554805, alpha 1.6732632423543772
        TANH     = 3,
        SIGMOID  = 4,
        SOFTMAX  = 5,  ///< over the units of one point
    };

    /// Name of an activation ("selu", ...).
    const char* to_string(Activation activation);

    /// One graph-convolution (gather + dense) layer.
    struct Layer {
        int32_t inputs        = 0;     ///< features per point coming in
        int32_t units         = 0;     ///< features per point going out
        bool gather           = true;  ///< gather the neighbours (false: a pointwise dense layer)
        Activation activation = Activation::SELU;
        std::vector<float> weights;  ///< (rows x units) row-major, rows = inputs x (gather ? 1 + slots : 1)
        std::vector<float> biases;   ///< (units)

        /// Rows of the weight matrix for a mesh with `slots` neighbour slots.
        [[nodiscard]] int32_t rows(int slots) const { return inputs * (gather ? 1 + slots : 1); }
    };

    /// One output class: its name and the colour it is drawn (and labelled in training masks) with.
    struct ClassInfo {
        std::string name;
        std::array<uint8_t, 3> colour{0, 0, 0};  ///< RGB
    };

    /// A network with everything needed to build its meshes.
    struct Model {
        MeshSetParams mesh;          ///< geometry (shape, k), mesh model, height range, max_error, max_distance
        int32_t input_channels = 3;  ///< RGB
        std::vector<ClassInfo> classes;
        std::vector<Layer> layers;

        [[nodiscard]] int slots() const { return slot_count(mesh.model); }
    };

    /// A model file or model that is not usable; what() names the file, the element and what was expected.
    class ModelError : public std::runtime_error {
    public:
        using std::runtime_error::runtime_error;
    };

    /// Widest layer the engines accept (units and inputs).
    constexpr int32_t MAX_LAYER_WIDTH = 64;
    /// The largest model file read (bytes): 1024 layers of the widest gather layer fit easily.
    constexpr std::size_t MAX_MODEL_BYTES = std::size_t{256} << 20;
    /// Bounds on the mesh a model asks for; validate() checks them so a model file never asks for unbounded
    /// memory (MeshSet also bounds the number of meshes, Mesh the points of each).
    constexpr double MAX_MODEL_RADIUS   = 5.0;    ///< m, object radius
    constexpr double MAX_MODEL_K        = 50.0;   ///< samples across one object
    constexpr double MIN_MODEL_HEIGHT   = 0.01;   ///< m, camera height
    constexpr double MAX_MODEL_HEIGHT   = 10.0;   ///< m
    constexpr double MIN_MODEL_ERROR    = 0.01;   ///< samples per object the nearest mesh may be off by
    constexpr double MAX_MODEL_DISTANCE = 100.0;  ///< m, mesh reach

    /// Empty when the model is consistent (shapes chain, last layer matches the classes, geometry sane), otherwise
    /// the first problem found.
    std::string validate(const Model& model);
    /// Empty when the mesh is one this model was built for, otherwise what differs.
    std::string check_mesh(const Model& model, const Mesh& mesh);

    /// Reads and validates a model file; throws ModelError.
    Model load_model(const std::string& path);
    /// Parses a model from bytes; `name` is used in error messages. Throws ModelError.
    Model parse_model(std::span<const uint8_t> bytes, const std::string& name);
    /// The file bytes of a model (validated first; throws ModelError).
    std::vector<uint8_t> serialise_model(const Model& model);
    /// Writes a model file; throws ModelError.
    void save_model(const Model& model, const std::string& path);

    /// Multiply-adds per point of all layers.
    int64_t macs_per_point(const Model& model);
    /// Weights plus biases.
    int64_t parameter_count(const Model& model);

    /// A model with LeCun-normal weights (std 1/sqrt(rows)) and zero biases: the trainer's initial state, and a
    /// stand-in for benchmarks and tests. `units` lists every layer's width; the last must equal classes.size().
    /// Hidden layers use `hidden`, the last layer `output`.
    Model random_model(const MeshSetParams& mesh,
                       const std::vector<ClassInfo>& classes,
                       const std::vector<int32_t>& units,
                       Activation hidden,
                       Activation output,
                       std::mt19937& rng);

}  // namespace kestrel::visualmesh
