// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Model.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

namespace kestrel::visualmesh {

    namespace {

        constexpr char MAGIC[4]       = {'K', 'V', 'M', 'M'};
        constexpr uint32_t VERSION    = 1;
        constexpr uint32_t MAX_LAYERS = 1024;

        std::string number(double v) {
            std::ostringstream s;
            s << v;
            return s.str();
        }

        // sequential little-endian reader that reports where the file ended
        class Reader {
        public:
            Reader(std::span<const uint8_t> bytes, const std::string& name) : bytes_(bytes), name_(name) {}

            template <typename T>
            T read(const std::string& what) {
                T value;
                need(sizeof(T), what);
                std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
                pos_ += sizeof(T);
                return value;
            }

            void read_floats(std::vector<float>& out, std::size_t count, const std::string& what) {
                need(count * sizeof(float), what);
                out.resize(count);
                std::memcpy(out.data(), bytes_.data() + pos_, count * sizeof(float));
                pos_ += count * sizeof(float);
            }

            std::string read_string(std::size_t length, const std::string& what) {
                need(length, what);
                std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), length);
                pos_ += length;
                return s;
            }

            [[noreturn]] void fail(const std::string& message) const {
                throw ModelError(name_ + ": " + message + " (at byte " + std::to_string(pos_) + ")");
            }

            [[nodiscard]] std::size_t left() const { return bytes_.size() - pos_; }

        private:
            void need(std::size_t count, const std::string& what) const {
                if (left() < count) {
                    fail("truncated file: " + what + " needs " + std::to_string(count) + " bytes, only " +
                         std::to_string(left()) + " left");
                }
            }

            std::span<const uint8_t> bytes_;
            const std::string& name_;
            std::size_t pos_ = 0;
        };

        template <typename T>
        void put(std::vector<uint8_t>& out, T value) {
            const auto* p = reinterpret_cast<const uint8_t*>(&value);
            out.insert(out.end(), p, p + sizeof(T));
        }

        bool all_finite(const std::vector<float>& v) {
            for (float x : v) {
                if (!std::isfinite(x)) {
                    return false;
                }
            }
            return true;
        }

    }  // namespace

    const char* to_string(Activation activation) {
        switch (activation) {
            case Activation::IDENTITY:
                return "identity";
            case Activation::RELU:
                return "relu";
            case Activation::SELU:
                return "selu";
            case Activation::TANH:
                return "tanh";
            case Activation::SIGMOID:
                return "sigmoid";
            case Activation::SOFTMAX:
                return "softmax";
        }
        return "unknown";
    }

    std::string validate(const Model& model) {
        // geometry and mesh
        const MeshSetParams& m = model.mesh;
        if (!(m.shape.radius > 0.0) || !std::isfinite(m.shape.radius)) {
            return "geometry: radius must be a positive number of metres, got " + number(m.shape.radius);
        }
        if (!(m.k >= 1.0) || !std::isfinite(m.k)) {
            return "geometry: intersections (samples across one object) must be at least 1, got " + number(m.k) +
                   (m.k == m.shape.radius ? " - the same as the radius, a copy-paste error" : "");
        }
        if (std::string e = m.shape.validate(m.min_height); !e.empty()) {
            return "mesh: min_height: " + e;
        }
        if (!(m.max_height >= m.min_height) || !std::isfinite(m.max_height)) {
            return "mesh: max_height " + number(m.max_height) + " must be at least min_height " + number(m.min_height);
        }
        // the bounds that keep the meshes a model asks for (count and points) in memory; docs/visualmesh.md
        if (!(m.shape.radius <= MAX_MODEL_RADIUS)) {
            return "geometry: radius must be at most " + number(MAX_MODEL_RADIUS) + " m, got " + number(m.shape.radius);
        }
        if (!(m.k <= MAX_MODEL_K)) {
            return "geometry: intersections must be at most " + number(MAX_MODEL_K) + ", got " + number(m.k);
        }
        if (!(m.min_height >= MIN_MODEL_HEIGHT && m.max_height <= MAX_MODEL_HEIGHT)) {
            return "mesh: heights must lie in " + number(MIN_MODEL_HEIGHT) + " .. " + number(MAX_MODEL_HEIGHT) +
                   " m, got " + number(m.min_height) + " .. " + number(m.max_height);
        }
        if (!(m.max_error >= MIN_MODEL_ERROR) || !std::isfinite(m.max_error)) {
            return "mesh: max_error must be at least " + number(MIN_MODEL_ERROR) + ", got " + number(m.max_error);
        }
        if (!(m.max_distance > 0.0) || !(m.max_distance <= MAX_MODEL_DISTANCE)) {
            return "mesh: max_distance must be in (0, " + number(MAX_MODEL_DISTANCE) + "] m, got " +
                   number(m.max_distance);
        }
        if (model.input_channels != 3) {
            return "input_channels: expected 3 (RGB), got " + std::to_string(model.input_channels);
        }
        // classes
        if (model.classes.empty()) {
            return "classes: expected at least one class";
        }
        std::set<std::string> names;
        for (std::size_t c = 0; c < model.classes.size(); ++c) {
            const std::string& name = model.classes[c].name;
            if (name.empty() || name.size() > 255) {
                return "classes[" + std::to_string(c) + "]: name must be 1..255 bytes";
            }
            if (!names.insert(name).second) {
                return "classes[" + std::to_string(c) + "]: duplicate name '" + name + "'";
            }
        }
        // layers chain from the input channels to the classes
        if (model.layers.empty()) {
            return "layers: expected at least one layer";
        }
        int32_t expected_inputs = model.input_channels;
        for (std::size_t l = 0; l < model.layers.size(); ++l) {
            const Layer& layer   = model.layers[l];
            const std::string at = "layers[" + std::to_string(l) + "]: ";
            if (layer.inputs != expected_inputs) {
                return at + "expects " + std::to_string(layer.inputs) + " inputs per point but the " +
                       (l == 0 ? std::string("image gives ") : "previous layer gives ") +
                       std::to_string(expected_inputs);
            }
            if (layer.units < 1 || layer.units > MAX_LAYER_WIDTH) {
                return at + "units must be 1.." + std::to_string(MAX_LAYER_WIDTH) + ", got " +
                       std::to_string(layer.units);
            }
            const std::size_t rows = static_cast<std::size_t>(layer.rows(model.slots()));
            if (layer.weights.size() != rows * static_cast<std::size_t>(layer.units)) {
                return at + "weights must be " + std::to_string(rows) + " x " + std::to_string(layer.units) + " = " +
                       std::to_string(rows * layer.units) + " values (" + std::to_string(layer.inputs) + " inputs x " +
                       std::to_string(layer.gather ? 1 + model.slots() : 1) + " gathered points), got " +
                       std::to_string(layer.weights.size());
            }
            if (layer.biases.size() != static_cast<std::size_t>(layer.units)) {
                return at + "biases must have " + std::to_string(layer.units) + " values, got " +
                       std::to_string(layer.biases.size());
            }
            if (!all_finite(layer.weights) || !all_finite(layer.biases)) {
                return at + "weights and biases must be finite";
            }
            if (static_cast<uint8_t>(layer.activation) > static_cast<uint8_t>(Activation::SOFTMAX)) {
                return at + "unknown activation code " + std::to_string(static_cast<int>(layer.activation));
            }
            expected_inputs = layer.units;
        }
        if (expected_inputs != static_cast<int32_t>(model.classes.size())) {
            return "layers[" + std::to_string(model.layers.size() - 1) + "]: the last layer has " +
                   std::to_string(expected_inputs) + " units but there are " + std::to_string(model.classes.size()) +
                   " classes";
        }
        return {};
    }

    std::string check_mesh(const Model& model, const Mesh& mesh) {
        const MeshSetParams& m = model.mesh;
        const MeshParams& p    = mesh.params();
        if (p.shape.kind != m.shape.kind || p.shape.radius != m.shape.radius) {
            return std::string("geometry mismatch: the model is for a ") + to_string(m.shape.kind) + " of radius " +
                   number(m.shape.radius) + " m, the mesh for a " + to_string(p.shape.kind) + " of radius " +
                   number(p.shape.radius) + " m";
        }
        if (p.k != m.k) {
            return "geometry mismatch: the model has " + number(m.k) + " intersections, the mesh " + number(p.k);
        }
        if (p.model != m.model) {
            return std::string("mesh mismatch: the model is for ") + (m.model == MeshModel::RING6 ? "RING6" : "RING4") +
                   ", the mesh is " + (p.model == MeshModel::RING6 ? "RING6" : "RING4");
        }
        if (p.height < m.min_height - 1e-12 || p.height > m.max_height + 1e-12) {
            return "mesh mismatch: the mesh height " + number(p.height) + " m is outside the model's range " +
                   number(m.min_height) + " .. " + number(m.max_height) + " m";
        }
        if (p.max_distance != m.max_distance) {
            return "mesh mismatch: the model has max_distance " + number(m.max_distance) + " m, the mesh " +
                   number(p.max_distance) + " m";
        }
        return {};
    }

    Model parse_model(std::span<const uint8_t> bytes, const std::string& name) {
        Reader in(bytes, name);
        Model model;
        // header
        const std::string magic = in.read_string(4, "the magic number");
        if (std::memcmp(magic.data(), MAGIC, 4) != 0) {
            in.fail("not a Visual Mesh model: the file must start with \"KVMM\"");
        }
        const auto version = in.read<uint32_t>("the version");
        if (version != VERSION) {
            in.fail("unsupported model version " + std::to_string(version) + ", expected " + std::to_string(VERSION));
        }
        // geometry and mesh
        const auto shape = in.read<uint8_t>("geometry.shape");
        const auto mesh  = in.read<uint8_t>("mesh.model");
        in.read<uint16_t>("reserved");
        if (shape > 1) {
            in.fail("geometry.shape: unknown code " + std::to_string(shape) + ", expected 0 (sphere) or 1 (circle)");
        }
        if (mesh > 1) {
            in.fail("mesh.model: unknown code " + std::to_string(mesh) + ", expected 0 (RING6) or 1 (RING4)");
        }
        model.mesh.shape.kind   = shape == 0 ? ShapeKind::SPHERE : ShapeKind::CIRCLE;
        model.mesh.model        = mesh == 0 ? MeshModel::RING6 : MeshModel::RING4;
        model.mesh.shape.radius = in.read<double>("geometry.radius");
        model.mesh.k            = in.read<double>("geometry.intersections");
        model.mesh.min_height   = in.read<double>("mesh.min_height");
        model.mesh.max_height   = in.read<double>("mesh.max_height");
        model.mesh.max_error    = in.read<double>("mesh.max_error");
        model.mesh.max_distance = in.read<double>("mesh.max_distance");
        model.input_channels    = static_cast<int32_t>(in.read<uint32_t>("input_channels"));
        // classes
        const auto class_count = in.read<uint32_t>("the class count");
        if (class_count == 0 || class_count > 255) {
            in.fail("class count must be 1..255, got " + std::to_string(class_count));
        }
        for (uint32_t c = 0; c < class_count; ++c) {
            const std::string at = "classes[" + std::to_string(c) + "]";
            ClassInfo info;
            info.colour[0]    = in.read<uint8_t>(at + ".colour");
            info.colour[1]    = in.read<uint8_t>(at + ".colour");
            info.colour[2]    = in.read<uint8_t>(at + ".colour");
            const auto length = in.read<uint8_t>(at + ".name length");
            info.name         = in.read_string(length, at + ".name");
            model.classes.push_back(std::move(info));
        }
        // layers
        const auto layer_count = in.read<uint32_t>("the layer count");
        if (layer_count == 0 || layer_count > MAX_LAYERS) {
            in.fail("layer count must be 1.." + std::to_string(MAX_LAYERS) + ", got " + std::to_string(layer_count));
        }
        for (uint32_t l = 0; l < layer_count; ++l) {
            const std::string at = "layers[" + std::to_string(l) + "]";
            Layer layer;
            const auto inputs = in.read<uint32_t>(at + ".inputs");
            const auto units  = in.read<uint32_t>(at + ".units");
            const auto gather = in.read<uint8_t>(at + ".gather");
            const auto act    = in.read<uint8_t>(at + ".activation");
            in.read<uint16_t>("reserved");
            if (inputs < 1 || inputs > MAX_LAYER_WIDTH || units < 1 || units > MAX_LAYER_WIDTH) {
                in.fail(at + ": inputs and units must be 1.." + std::to_string(MAX_LAYER_WIDTH) + ", got " +
                        std::to_string(inputs) + " and " + std::to_string(units));
            }
            if (gather > 1) {
                in.fail(at + ".gather: expected 0 or 1, got " + std::to_string(gather));
            }
            if (act > static_cast<uint8_t>(Activation::SOFTMAX)) {
                in.fail(at + ".activation: unknown activation code " + std::to_string(act) +
                        ", expected 0 identity, 1 relu, 2 selu, 3 tanh, 4 sigmoid or 5 softmax");
            }
            layer.inputs     = static_cast<int32_t>(inputs);
            layer.units      = static_cast<int32_t>(units);
            layer.gather     = gather == 1;
            layer.activation = static_cast<Activation>(act);
            const auto rows  = static_cast<std::size_t>(layer.rows(model.slots()));
            in.read_floats(layer.weights, rows * units, at + ".weights");
            in.read_floats(layer.biases, units, at + ".biases");
            model.layers.push_back(std::move(layer));
        }
        if (in.left() != 0) {
            in.fail(std::to_string(in.left()) + " unexpected bytes after the last layer");
        }
        if (std::string error = validate(model); !error.empty()) {
            throw ModelError(name + ": " + error);
        }
        return model;
    }

    Model load_model(const std::string& path) {
        std::error_code error;
        const auto type = std::filesystem::status(path, error).type();
        if (type == std::filesystem::file_type::directory) {
            throw ModelError(path + ": is a directory, expected a model file");
        }
        if (type != std::filesystem::file_type::regular) {
            throw ModelError(
                path + (type == std::filesystem::file_type::not_found ? ": no such file" : ": is not a regular file"));
        }
        if (const auto size = std::filesystem::file_size(path, error); error || size > MAX_MODEL_BYTES) {
            throw ModelError(path + ": is " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(MAX_MODEL_BYTES) + " a model file may hold");
        }
        std::ifstream file(path, std::ios::binary);
        if (!file) {
            throw ModelError(path + ": cannot open the model file");
        }
        const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        try {
            return parse_model(bytes, path);
        } catch (const std::bad_alloc&) {
            throw ModelError(path + ": too large to load (out of memory)");
        }
    }

    std::vector<uint8_t> serialise_model(const Model& model) {
        if (std::string error = validate(model); !error.empty()) {
            throw ModelError("serialise_model: " + error);
        }
        std::vector<uint8_t> out;
        out.reserve(64 + 4 * static_cast<std::size_t>(parameter_count(model)) + 64 * model.classes.size() +
                    16 * model.layers.size());
        for (char c : MAGIC) {
            out.push_back(static_cast<uint8_t>(c));
        }
        put<uint32_t>(out, VERSION);
        put<uint8_t>(out, model.mesh.shape.kind == ShapeKind::SPHERE ? 0 : 1);
        put<uint8_t>(out, model.mesh.model == MeshModel::RING6 ? 0 : 1);
        put<uint16_t>(out, 0);
        for (double v : {model.mesh.shape.radius,
                         model.mesh.k,
                         model.mesh.min_height,
                         model.mesh.max_height,
                         model.mesh.max_error,
                         model.mesh.max_distance}) {
            put<double>(out, v);
        }
        put<uint32_t>(out, static_cast<uint32_t>(model.input_channels));
        put<uint32_t>(out, static_cast<uint32_t>(model.classes.size()));
        for (const ClassInfo& c : model.classes) {
            out.insert(out.end(), c.colour.begin(), c.colour.end());
            put<uint8_t>(out, static_cast<uint8_t>(c.name.size()));
            out.insert(out.end(), c.name.begin(), c.name.end());
        }
        put<uint32_t>(out, static_cast<uint32_t>(model.layers.size()));
        for (const Layer& layer : model.layers) {
            put<uint32_t>(out, static_cast<uint32_t>(layer.inputs));
            put<uint32_t>(out, static_cast<uint32_t>(layer.units));
            put<uint8_t>(out, layer.gather ? 1 : 0);
            put<uint8_t>(out, static_cast<uint8_t>(layer.activation));
            put<uint16_t>(out, 0);
            for (float w : layer.weights) {
                put<float>(out, w);
            }
            for (float b : layer.biases) {
                put<float>(out, b);
            }
        }
        return out;
    }

    void save_model(const Model& model, const std::string& path) {
        const std::vector<uint8_t> bytes = serialise_model(model);
        std::ofstream file(path, std::ios::binary);
        file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!file) {
            throw ModelError(path + ": cannot write the model file");
        }
    }

    int64_t macs_per_point(const Model& model) {
        int64_t macs = 0;
        for (const Layer& layer : model.layers) {
            macs += static_cast<int64_t>(layer.rows(model.slots())) * layer.units;
        }
        return macs;
    }

    int64_t parameter_count(const Model& model) {
        int64_t count = 0;
        for (const Layer& layer : model.layers) {
            count += static_cast<int64_t>(layer.weights.size() + layer.biases.size());
        }
        return count;
    }

    Model random_model(const MeshSetParams& mesh,
                       const std::vector<ClassInfo>& classes,
                       const std::vector<int32_t>& units,
                       Activation hidden,
                       Activation output,
                       std::mt19937& rng) {
        Model model;
        model.mesh    = mesh;
        model.classes = classes;
        int32_t in    = model.input_channels;
        for (std::size_t l = 0; l < units.size(); ++l) {
            Layer layer;
            layer.inputs       = in;
            layer.units        = units[l];
            layer.gather       = true;
            layer.activation   = l + 1 == units.size() ? output : hidden;
            const int32_t rows = layer.rows(model.slots());
            std::normal_distribution<float> dist(0.0F, 1.0F / std::sqrt(static_cast<float>(rows)));
            layer.weights.resize(static_cast<std::size_t>(rows) * layer.units);
            for (float& w : layer.weights) {
                w = dist(rng);
            }
            layer.biases.assign(static_cast<std::size_t>(layer.units), 0.0F);
            model.layers.push_back(std::move(layer));
            in = units[l];
        }
        if (std::string error = validate(model); !error.empty()) {
            throw ModelError("random_model: " + error);
        }
        return model;
    }

}  // namespace kestrel::visualmesh
