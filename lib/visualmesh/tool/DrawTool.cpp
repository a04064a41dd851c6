// SPDX-License-Identifier: MIT
#include "DrawTool.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <png.h>

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

namespace kestrel::visualmesh::tool {

    namespace {

        double number_at(const YAML::Node& root, const std::string& key, const std::string& name) {
            try {
                return root[key].as<double>();
            } catch (const YAML::Exception&) {
                throw std::runtime_error(name + ": " + key + ": expected a number");
            }
        }

        // an image side: a whole number of pixels, range-checked before any cast (no -2147483648 in messages)
        int side_at(const YAML::Node& root, const std::string& key, const std::string& name) {
            constexpr double MAX_SIDE = 16384.0;  // px
            const double v            = number_at(root, key, name);
            if (!(v >= 1.0 && v <= MAX_SIDE) || v != std::floor(v)) {
                std::ostringstream s;
                s << name << ": " << key << ": expected a whole number of pixels in 1 .. " << MAX_SIDE << ", got "
                  << root[key].Scalar();
                throw std::runtime_error(s.str());
            }
            return static_cast<int>(v);
        }

        std::array<double, 2> pair_at(const YAML::Node& root, const std::string& key, const std::string& name) {
            const YAML::Node node = root[key];
            if (!node.IsSequence() || node.size() != 2) {
                throw std::runtime_error(name + ": " + key + ": expected a list of two numbers");
            }
            try {
                return {node[0].as<double>(), node[1].as<double>()};
            } catch (const YAML::Exception&) {
                throw std::runtime_error(name + ": " + key + ": expected a list of two numbers");
            }
        }

    }  // namespace

    Lens parse_lens(const std::string& text, const std::string& name) {
        YAML::Node root;
        try {
            root = YAML::Load(text);
        } catch (const YAML::Exception& e) {
            throw std::runtime_error(name + ": not valid YAML: " + e.what());
        }
        if (!root.IsMap()) {
            throw std::runtime_error(name + ": expected a map of lens parameters");
        }
        // every key is known; a typo is an error, not a silent default
        const std::set<std::string> known{
            "projection", "width", "height", "focal_length", "horizontal_fov", "centre", "k", "fov"};
        for (const auto& entry : root) {
            const auto key = entry.first.as<std::string>();
            if (known.count(key) == 0) {
                // NOLINTNEXTLINE(performance-inefficient-string-concatenation): the error path, run once
                throw std::runtime_error(name + ": " + key +
                                         ": unknown key (expected projection, width, height, focal_length or "
                                         "horizontal_fov, centre, k, fov)");
            }
        }
        for (const char* key : {"projection", "width", "height"}) {
            if (!root[key]) {
                throw std::runtime_error(name + ": " + key + ": missing");
            }
        }
        const auto projection = root["projection"].as<std::string>();
        Lens lens;
        if (projection == "rectilinear") {
            lens.projection = Projection::RECTILINEAR;
        } else if (projection == "equidistant") {
            lens.projection = Projection::EQUIDISTANT;
        } else if (projection == "equisolid") {
            lens.projection = Projection::EQUISOLID;
        } else {
            throw std::runtime_error(name + ": projection: expected rectilinear, equidistant or equisolid, got " +
                                     projection);
        }
        lens.width  = side_at(root, "width", name);
        lens.height = side_at(root, "height", name);
        if (root["horizontal_fov"]) {
            if (lens.projection != Projection::RECTILINEAR || root["focal_length"]) {
                throw std::runtime_error(name +
                                         ": horizontal_fov: only for rectilinear lenses, instead of focal_length");
            }
            const Lens r      = rectilinear_lens(lens.width, lens.height, number_at(root, "horizontal_fov", name));
            lens.focal_length = r.focal_length;
            lens.fov          = r.fov;
        } else {
            if (!root["focal_length"]) {
                throw std::runtime_error(name + ": focal_length: missing (px)");
            }
            lens.focal_length = number_at(root, "focal_length", name);
        }
        if (root["fov"]) {
            lens.fov = number_at(root, "fov", name);
        } else if (!root["horizontal_fov"]) {
            throw std::runtime_error(name + ": fov: missing (rad)");
        }
        if (root["centre"]) {
            lens.centre = pair_at(root, "centre", name);
        }
        if (root["k"]) {
            lens.k = pair_at(root, "k", name);
        }
        if (std::string error = validate(lens); !error.empty()) {
            throw std::runtime_error(name + ": " + error);
        }
        return lens;
    }

    Lens load_lens(const std::string& path) {
        std::ifstream file(path);
        if (!file) {
            throw std::runtime_error(path + ": cannot open the lens file");
        }
        std::stringstream text;
        text << file.rdbuf();
        return parse_lens(text.str(), path);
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
