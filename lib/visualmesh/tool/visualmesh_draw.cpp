// SPDX-License-Identifier: MIT
// visualmesh_draw: runs a Visual Mesh model on one image and writes a PNG with every on-screen mesh point drawn in
// the colour of its most likely class.
//
//   visualmesh_draw --image in.png --lens lens.yaml --model net.vmm --out out.png
//                   [--height 0.47] [--pitch-deg 20] [--roll-deg 0] [--yaw-deg 0] | [--hoc "16 numbers"]
//                   [--threads 1] [--radius-px 2]
//   visualmesh_draw --write-colour-model net.vmm [--min-height 0.3 --max-height 1.2 --k 6 --max-distance 15]
//
// Every number is checked against the bounds `--help` prints; the camera's height must lie inside the model's mesh
// heights (the mesh would otherwise be silently clamped to its nearest one). Exit status: lib/cli/README.md.

#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "DrawTool.hpp"
#include "kestrel/cli/Parser.hpp"
#include "kestrel/visualmesh/FastEngine.hpp"
#include "kestrel/visualmesh/MeshSet.hpp"

namespace {

    using namespace kestrel::visualmesh;
    namespace cli = kestrel::cli;

    constexpr double DEG = std::numbers::pi / 180.0;

    struct Options {
        // drawing
        std::filesystem::path image;
        std::filesystem::path lens;
        std::filesystem::path model;
        std::filesystem::path out;
        std::optional<double> height;     // m
        std::optional<double> pitch_deg;  // deg, positive looks down
        std::optional<double> roll_deg;   // deg
        std::optional<double> yaw_deg;    // deg
        std::string hoc;
        int threads   = 1;
        int radius_px = 2;
        // the demonstration model
        std::filesystem::path colour_model;
        std::optional<double> min_height;    // m
        std::optional<double> max_height;    // m
        std::optional<double> k;             // samples across one object
        std::optional<double> max_distance;  // m
    };

    void declare(cli::Parser& p, Options& o) {
        p.path("--image", o.image, cli::PathKind::INPUT_FILE, "the picture (PNG, the lens's size)");
        p.path("--lens", o.lens, cli::PathKind::INPUT_FILE, "the camera's lens (YAML)");
        p.path("--model", o.model, cli::PathKind::INPUT_FILE, "the Visual Mesh model (.vmm)");
        p.path("--out", o.out, cli::PathKind::OUTPUT_FILE, "the PNG to write");
        p.real("--height",
               o.height,
               cli::Range{0.0, 5.0, true, false},
               "m",
               "camera height above the field, inside the model's mesh heights")
            .default_text("0.47");
        p.real("--pitch-deg", o.pitch_deg, cli::Range{-90.0, 90.0}, "deg", "camera pitch, positive looks down")
            .default_text("20");
        p.real("--roll-deg", o.roll_deg, cli::Range{-180.0, 180.0}, "deg", "camera roll").default_text("0");
        p.real("--yaw-deg", o.yaw_deg, cli::Range{-180.0, 180.0}, "deg", "camera yaw").default_text("0");
        p.text("--hoc", o.hoc, "\"16 NUMBERS\"", "the camera pose Hoc, row-major, instead of height and angles");
        p.integer("--threads", o.threads, 1, 256, "inference threads").default_text("1");
        p.integer("--radius-px", o.radius_px, 0, 32, "radius of each drawn point, px").default_text("2");
        p.path("--write-colour-model",
               o.colour_model,
               cli::PathKind::OUTPUT_FILE,
               "write the demonstration colour model instead of drawing");
        p.real("--min-height", o.min_height, cli::Range{0.0, 3.0, true, false}, "m", "lowest mesh height")
            .default_text("0.3");
        p.real("--max-height", o.max_height, cli::Range{0.0, 3.0, true, false}, "m", "highest mesh height")
            .default_text("1.2");
        p.real("--k", o.k, cli::Range{1.0, 20.0}, "samples", "mesh samples across one object").default_text("6");
        p.real("--max-distance", o.max_distance, cli::Range{0.0, 50.0, true, false}, "m", "farthest mesh point")
            .default_text("15");
    }

    /// The options of the other mode must not be given.
    void refuse(const cli::Parser& p, const std::vector<std::string>& names, const std::string& mode) {
        for (const auto& n : names) {
            if (p.given(n)) {
                throw cli::UsageError(std::string(n).append(": not used ").append(mode));
            }
        }
    }

    /// --hoc's text as 16 finite numbers.
    std::vector<double> hoc_values(const std::string& text) {
        std::istringstream in(text);
        std::vector<double> values;
        for (std::string word; in >> word;) {
            try {
                values.push_back(cli::parse_real(word, cli::Range{}));
            } catch (const cli::UsageError& e) {
                throw cli::UsageError("--hoc: number " + std::to_string(values.size() + 1) + ": " + e.what());
            }
        }
        if (values.size() != 16) {
            throw cli::UsageError("--hoc: expected 16 numbers (row-major 4x4), got " + std::to_string(values.size()));
        }
        return values;
    }

    int write_colour_model(const cli::Parser& p, const Options& o) {
        refuse(p,
               {"--image",
                "--lens",
                "--model",
                "--out",
                "--height",
                "--pitch-deg",
                "--roll-deg",
                "--yaw-deg",
                "--hoc",
                "--threads",
                "--radius-px"},
               "with --write-colour-model");
        const MeshSetParams mesh{Shape{ShapeKind::SPHERE, 0.095},
                                 o.min_height.value_or(0.3),
                                 o.max_height.value_or(1.2),
                                 o.k.value_or(6.0),
                                 0.25,
                                 o.max_distance.value_or(15.0),
                                 MeshModel::RING6};
        if (!(mesh.min_height < mesh.max_height)) {
            throw cli::UsageError("--min-height, --max-height: expected min < max, got " +
                                  std::to_string(mesh.min_height) + " and " + std::to_string(mesh.max_height) + " m");
        }
        save_model(tool::colour_prototype_model(mesh), o.colour_model.string());
        return cli::EXIT_OK;
    }

    int draw(const cli::Parser& p, const Options& o) {
        refuse(p, {"--min-height", "--max-height", "--k", "--max-distance"}, "without --write-colour-model");
        for (const char* n : {"--image", "--lens", "--model", "--out"}) {
            if (!p.given(n)) {
                throw cli::UsageError(std::string(n) + ": required (or --write-colour-model)");
            }
        }
        if (p.given("--hoc")) {
            refuse(p, {"--height", "--pitch-deg", "--roll-deg", "--yaw-deg"}, "with --hoc");
        }
        const tool::RgbImage image = tool::read_png(o.image.string());
        const Lens lens            = tool::load_lens(o.lens.string());
        const Model model          = load_model(o.model.string());
        if (image.width != lens.width || image.height != lens.height) {
            throw std::runtime_error(o.image.string() + ": the image is " + std::to_string(image.width) + "x" +
                                     std::to_string(image.height) + " but the lens " + o.lens.string() + " is for " +
                                     std::to_string(lens.width) + "x" + std::to_string(lens.height));
        }
        // camera pose: a full matrix, or height and angles
        Eigen::Matrix4d Hoc;
        if (p.given("--hoc")) {
            try {
                Hoc = tool::pose_from_matrix(hoc_values(o.hoc));
            } catch (const cli::UsageError&) {
                throw;
            } catch (const std::exception& e) {
                throw cli::UsageError(std::string("--hoc: ") + e.what());
            }
        } else {
            Hoc = tool::pose_from_angles(o.height.value_or(0.47),
                                         DEG * o.yaw_deg.value_or(0.0),
                                         DEG * o.pitch_deg.value_or(20.0),
                                         DEG * o.roll_deg.value_or(0.0));
        }
        // the mesh for this height: the model has none outside its range, and the nearest one would be wrong
        const double h = Hoc(2, 3);
        if (h < model.mesh.min_height || h > model.mesh.max_height) {
            std::ostringstream message;
            message << (p.given("--hoc") ? "--hoc" : "--height") << ": expected a camera height inside the model's "
                    << "mesh heights [" << model.mesh.min_height << ", " << model.mesh.max_height << "] m ("
                    << o.model.string() << "), got " << h << " m";
            throw cli::UsageError(message.str());
        }
        const MeshSet meshes(model.mesh);
        const Mesh& mesh = meshes.select(h);
        if (std::string error = check_mesh(model, mesh); !error.empty()) {
            throw std::runtime_error(o.model.string() + ": " + error);
        }
        // on-screen points, inference, drawing
        Lookup lookup;
        OnScreen points;
        lookup.lookup(mesh, Hoc, lens, points);
        FastEngine engine(model, FastEngineOptions{o.threads, std::nullopt});
        const ImageView view{image.pixels.data(), image.width, image.height, 0, PixelFormat::RGB};
        const auto scores          = engine.run(points, view);
        const tool::RgbImage drawn = tool::draw_classes(image, points, scores.data(), model.classes, o.radius_px);
        tool::write_png(drawn, o.out.string());
        std::printf(
            "%d mesh points on screen (mesh at %.3f m, %d nodes), inference %.2f ms on %s (first, cold frame)\n",
            points.size(),
            mesh.params().height,
            mesh.size(),
            engine.timing().total * 1e3,
            to_string(engine.isa()));
        return cli::EXIT_OK;
    }

}  // namespace

int main(int argc, char** argv) {
    Options o;
    cli::Parser p("visualmesh_draw",
                  "Runs a Visual Mesh model on one image and writes a PNG with every on-screen mesh point drawn in the "
                  "colour of its most likely class; or writes the demonstration colour model.");
    declare(p, o);
    return cli::run_main(
        p, argc, argv, [&] { return p.given("--write-colour-model") ? write_colour_model(p, o) : draw(p, o); });
}
