// SPDX-License-Identifier: MIT
#include "DrawTool.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <png.h>

#include <Eigen/Geometry>

#include "kestrel/config/Config.hpp"

namespace kestrel::visualmesh::tool {

    namespace {

        constexpr int MAX_SIDE = 16384;  ///< px, a lens image's width and height

        // a lens file as written; focal_length or horizontal_fov, fov, centre and k are optional (see read())
        struct LensText {
            Projection projection = Projection::RECTILINEAR;
            int width             = 0;
            int height            = 0;
            std::optional<double> focal_length;
            std::optional<double> horizontal_fov;
            std::optional<double> fov;
            std::array<double, 2> centre{0.0, 0.0};  // left out: the image centre
            std::array<double, 2> k{0.0, 0.0};       // left out: no distortion
        };

        void read(config::Reader& r, LensText& l) {
            r.field("projection",
                    l.projection,
                    {{"rectilinear", Projection::RECTILINEAR},
                     {"equidistant", Projection::EQUIDISTANT},
                     {"equisolid", Projection::EQUISOLID}})
                .field("width", l.width, config::Range{1, MAX_SIDE}, "px")
                .field("height", l.height, config::Range{1, MAX_SIDE}, "px");
            // the alternatives: a rectilinear lens by its horizontal field of view, any lens by focal length + fov
            double value = 0.0;
            if (r.has("horizontal_fov")) {
                r.optional("horizontal_fov", value, config::Range{1e-3, 3.14159}, "rad");
                l.horizontal_fov = value;
            }
            if (r.has("focal_length")) {
                r.optional("focal_length", value, config::Range{1e-3, 1e6}, "px");
                l.focal_length = value;
            }
            if (r.has("fov")) {
                r.optional("fov", value, "rad");
                l.fov = value;
            }
            r.optional("centre", l.centre, config::Range{-1e5, 1e5}, "px").optional("k", l.k);
            if (l.horizontal_fov && (l.projection != Projection::RECTILINEAR || l.focal_length)) {
                r.fail("horizontal_fov", "only for rectilinear lenses, instead of focal_length");
            }
            if (!l.horizontal_fov && !l.focal_length) {
                r.fail("focal_length", "missing; expected a number (px), or horizontal_fov for a rectilinear lens");
            }
            if (!l.horizontal_fov && !l.fov) {
                r.fail("fov", "missing; expected a number (rad)");
            }
        }

    }  // namespace

    Lens parse_lens(const std::string& text, const std::string& name) {
        const auto doc = config::Document::from_string(text, name);
        const auto l   = config::read<LensText>(doc);
        Lens lens;
        lens.projection = l.projection;
        lens.width      = l.width;
        lens.height     = l.height;
        if (l.horizontal_fov) {
            const Lens r      = rectilinear_lens(lens.width, lens.height, *l.horizontal_fov);
            lens.focal_length = r.focal_length;
            lens.fov          = r.fov;
        } else {
            lens.focal_length = *l.focal_length;
        }
        if (l.fov) {
            lens.fov = *l.fov;
        }
        lens.centre = l.centre;
        lens.k      = l.k;
        if (std::string error = validate(lens); !error.empty()) {
            throw config::Error(name, "", error);
        }
        return lens;
    }

    Lens load_lens(const std::string& path) {
        const std::string text = config::read_text(path);
        return parse_lens(text, path);
    }

    Eigen::Matrix4d pose_from_angles(double height, double yaw, double pitch, double roll) {
        Eigen::Matrix4d Hoc = Eigen::Matrix4d::Identity();
        Hoc.topLeftCorner<3, 3>() =
            (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                .toRotationMatrix();
        Hoc(2, 3) = height;
        return Hoc;
    }

    Eigen::Matrix4d pose_from_matrix(const std::vector<double>& values) {
        if (values.size() != 16) {
            throw std::runtime_error("Hoc: expected 16 numbers (row-major 4x4), got " + std::to_string(values.size()));
        }
        Eigen::Matrix4d Hoc;
        for (int i = 0; i < 16; ++i) {
            Hoc(i / 4, i % 4) = values[i];
        }
        const Eigen::Matrix3d R = Hoc.topLeftCorner<3, 3>();
        if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0 ||
            (Hoc.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
            throw std::runtime_error("Hoc: expected a rigid transform (orthonormal rotation, last row 0 0 0 1)");
        }
        return Hoc;
    }

    RgbImage read_png(const std::string& path) {
        png_image png{};
        png.version = PNG_IMAGE_VERSION;
        if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
            throw std::runtime_error(path + ": cannot read PNG: " + png.message);
        }
        png.format = PNG_FORMAT_RGB;
        RgbImage image;
        image.width  = static_cast<int>(png.width);
        image.height = static_cast<int>(png.height);
        image.pixels.resize(PNG_IMAGE_SIZE(png));
        if (png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr) == 0) {
            const std::string message = png.message;
            png_image_free(&png);
            throw std::runtime_error(path + ": cannot decode PNG: " + message);
        }
        return image;
    }

    void write_png(const RgbImage& image, const std::string& path) {
        png_image png{};
        png.version = PNG_IMAGE_VERSION;
        png.width   = static_cast<png_uint_32>(image.width);
        png.height  = static_cast<png_uint_32>(image.height);
        png.format  = PNG_FORMAT_RGB;
        if (png_image_write_to_file(&png, path.c_str(), 0, image.pixels.data(), 0, nullptr) == 0) {
            throw std::runtime_error(path + ": cannot write PNG: " + png.message);
        }
    }

    RgbImage draw_classes(const RgbImage& image,
                          const OnScreen& points,
                          const float* scores,
                          const std::vector<ClassInfo>& classes,
                          int radius_px) {
        // dim the picture so the class colours stand out
        RgbImage out = image;
        for (uint8_t& p : out.pixels) {
            p = static_cast<uint8_t>(p / 2);
        }
        const auto k = static_cast<int>(classes.size());
        for (int32_t i = 0; i < points.size(); ++i) {
            const float* row = scores + static_cast<std::size_t>(i) * k;
            const auto best  = static_cast<std::size_t>(std::max_element(row, row + k) - row);
            const auto& rgb  = classes[best].colour;
            const int cx     = static_cast<int>(std::floor(points.pixels[i][0]));
            const int cy     = static_cast<int>(std::floor(points.pixels[i][1]));
            for (int dy = -radius_px; dy <= radius_px; ++dy) {
                for (int dx = -radius_px; dx <= radius_px; ++dx) {
                    const int x = cx + dx;
                    const int y = cy + dy;
                    if (dx * dx + dy * dy > radius_px * radius_px || x < 0 || y < 0 || x >= out.width ||
                        y >= out.height) {
                        continue;
                    }
                    uint8_t* p = &out.pixels[(static_cast<std::size_t>(y) * out.width + x) * 3];
                    p[0]       = rgb[0];
                    p[1]       = rgb[1];
                    p[2]       = rgb[2];
                }
            }
        }
        return out;
    }

    Model colour_prototype_model(const MeshSetParams& mesh) {
        // score_c = t (2 x . p_c - |p_c|^2) with x the point's own colour; the |x|^2 term common to all classes
        // cancels in the softmax, so this is a nearest-prototype classifier. The neighbour rows are zero: averaging
        // over the 7 points would blur 5 cm field lines into the grass
        struct Prototype {
            const char* name;
            std::array<uint8_t, 3> colour;
            std::array<float, 3> rgb;
        };
        const Prototype prototypes[] = {{"field", {0, 255, 0}, {0.15F, 0.45F, 0.15F}},
                                        {"line", {255, 255, 255}, {0.9F, 0.9F, 0.9F}},
                                        {"environment", {255, 0, 255}, {0.45F, 0.4F, 0.5F}}};
        constexpr float TEMPERATURE  = 20.0F;
        Model model;
        model.mesh = mesh;
        Layer layer;
        layer.inputs          = 3;
        layer.units           = 3;
        layer.gather          = true;
        layer.activation      = Activation::SOFTMAX;
        const int32_t sources = 1 + model.slots();
        layer.weights.assign(static_cast<std::size_t>(sources) * 3 * 3, 0.0F);
        layer.biases.assign(3, 0.0F);
        for (int c = 0; c < 3; ++c) {
            const auto& p = prototypes[c].rgb;
            model.classes.push_back({prototypes[c].name, prototypes[c].colour});
            for (int ch = 0; ch < 3; ++ch) {
                layer.weights[static_cast<std::size_t>(ch) * 3 + c] = TEMPERATURE * 2.0F * p[ch];
            }
            layer.biases[c] = -TEMPERATURE * (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        }
        model.layers.push_back(std::move(layer));
        if (std::string error = validate(model); !error.empty()) {
            throw ModelError("colour_prototype_model: " + error);
        }
        return model;
    }

}  // namespace kestrel::visualmesh::tool
