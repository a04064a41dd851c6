// SPDX-License-Identifier: MIT
// visualmesh_draw: runs a Visual Mesh model on one image and writes a PNG with every on-screen mesh point drawn in
// the colour of its most likely class.
//
//   visualmesh_draw --image in.png --lens lens.yaml --model net.vmm --out out.png
//                   [--height 0.47] [--pitch-deg 20] [--roll-deg 0] [--yaw-deg 0] | [--hoc "16 numbers"]
//                   [--threads 1] [--radius-px 2]
//   visualmesh_draw --write-colour-model net.vmm [--min-height 0.3 --max-height 1.2 --k 6 --max-distance 15]

#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "DrawTool.hpp"
#include "kestrel/visualmesh/FastEngine.hpp"
#include "kestrel/visualmesh/MeshSet.hpp"

namespace {

    using namespace kestrel::visualmesh;

    constexpr const char* USAGE =
        "usage: visualmesh_draw --image in.png --lens lens.yaml --model net.vmm --out out.png\n"
        "                       [--height m] [--pitch-deg d] [--roll-deg d] [--yaw-deg d] | [--hoc \"16 numbers\"]\n"
        "                       [--threads n] [--radius-px n]\n"
        "       visualmesh_draw --write-colour-model net.vmm [--min-height m] [--max-height m] [--k n]\n"
        "                       [--max-distance m]\n";

    double as_number(const std::map<std::string, std::string>& args, const std::string& key, double fallback) {
        const auto it = args.find(key);
        if (it == args.end()) {
            return fallback;
        }
        char* end      = nullptr;
        const double v = std::strtod(it->second.c_str(), &end);
        if (end == it->second.c_str() || *end != '\0') {
            throw std::runtime_error("--" + key + ": expected a number, got '" + it->second + "'");
        }
        return v;
    }

    std::string required(const std::map<std::string, std::string>& args, const std::string& key) {
        const auto it = args.find(key);
        if (it == args.end()) {
            throw std::runtime_error("--" + key + " is required\n" + USAGE);
        }
        return it->second;
    }

    int run(const std::map<std::string, std::string>& args) {
        // demo model: write it and stop
        if (args.count("write-colour-model") != 0) {
            const MeshSetParams mesh{Shape{ShapeKind::SPHERE, 0.095},
                                     as_number(args, "min-height", 0.3),
                                     as_number(args, "max-height", 1.2),
                                     as_number(args, "k", 6.0),
                                     0.25,
                                     as_number(args, "max-distance", 15.0),
                                     MeshModel::RING6};
            save_model(tool::colour_prototype_model(mesh), args.at("write-colour-model"));
            return 0;
        }
        const tool::RgbImage image = tool::read_png(required(args, "image"));
        const Lens lens            = tool::load_lens(required(args, "lens"));
        const Model model          = load_model(required(args, "model"));
        if (image.width != lens.width || image.height != lens.height) {
            throw std::runtime_error("the image is " + std::to_string(image.width) + "x" +
                                     std::to_string(image.height) + " but the lens is for " +
                                     std::to_string(lens.width) + "x" + std::to_string(lens.height));
        }
        // camera pose: a full matrix, or height and angles
        Eigen::Matrix4d Hoc;
        if (args.count("hoc") != 0) {
            std::istringstream in(args.at("hoc"));
            std::vector<double> values;
            for (double v = 0.0; in >> v;) {
                values.push_back(v);
            }
            Hoc = tool::pose_from_matrix(values);
        } else {
            constexpr double DEG = std::numbers::pi / 180.0;
            Hoc                  = tool::pose_from_angles(as_number(args, "height", 0.47),
                                         DEG * as_number(args, "yaw-deg", 0.0),
                                         DEG * as_number(args, "pitch-deg", 20.0),
                                         DEG * as_number(args, "roll-deg", 0.0));
        }
        // mesh for this height, on-screen points, inference, drawing
        const MeshSet meshes(model.mesh);
        const Mesh& mesh = meshes.select(Hoc(2, 3));
        if (std::string error = check_mesh(model, mesh); !error.empty()) {
            throw std::runtime_error(error);
        }
        Lookup lookup;
        OnScreen points;
        lookup.lookup(mesh, Hoc, lens, points);
        FastEngine engine(model, FastEngineOptions{static_cast<int>(as_number(args, "threads", 1)), std::nullopt});
        const ImageView view{image.pixels.data(), image.width, image.height, 0, PixelFormat::RGB};
        const auto scores          = engine.run(points, view);
        const tool::RgbImage drawn = tool::draw_classes(
            image, points, scores.data(), model.classes, static_cast<int>(as_number(args, "radius-px", 2)));
        tool::write_png(drawn, required(args, "out"));
        std::printf(
            "%d mesh points on screen (mesh at %.3f m, %d nodes), inference %.2f ms on %s (first, cold frame)\n",
            points.size(),
            mesh.params().height,
            mesh.size(),
            engine.timing().total * 1e3,
            to_string(engine.isa()));
        return 0;
    }

}  // namespace

int main(int argc, char** argv) {
    std::map<std::string, std::string> args;
    for (int i = 1; i < argc; ++i) {
        const std::string key = argv[i];
        if (key == "--help" || key == "-h") {
            std::fputs(USAGE, stdout);
            return 0;
        }
        if (key.rfind("--", 0) != 0 || i + 1 >= argc) {
            std::fprintf(stderr, "visualmesh_draw: unexpected argument '%s'\n%s", key.c_str(), USAGE);
            return 2;
        }
        args[key.substr(2)] = argv[++i];
    }
    try {
        return run(args);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "visualmesh_draw: %s\n", e.what());
        return 1;
    }
}
