// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Lookup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace kestrel::visualmesh {

    namespace {

        constexpr double TWO_PI = 2.0 * std::numbers::pi;

        // Rco as three rows, so uNCc[i] = rows[i] . uNOo
        struct CameraRotation {
            std::array<std::array<double, 3>, 3> rows;
        };

        CameraRotation rotation_from(const Eigen::Matrix4d& Hoc) {
            CameraRotation R{};
            for (int i = 0; i < 3; ++i) {
                for (int j = 0; j < 3; ++j) {
                    R.rows[i][j] = Hoc(j, i);  // Rco = Roc^T
                }
            }
            return R;
        }

        Ray rotate(const CameraRotation& R, const std::array<double, 3>& v) {
            return {R.rows[0][0] * v[0] + R.rows[0][1] * v[1] + R.rows[0][2] * v[2],
                    R.rows[1][0] * v[0] + R.rows[1][1] * v[1] + R.rows[1][2] * v[2],
                    R.rows[2][0] * v[0] + R.rows[2][1] * v[1] + R.rows[2][2] * v[2]};
        }

        // the one exact on-screen test shared by both lookups
        bool visible_pixel(const Lens& lens, const CameraRotation& R, const std::array<float, 3>& ray, Pixel& px) {
            const Ray uNCc = rotate(R, {ray[0], ray[1], ray[2]});
            if (!in_fov(lens, uNCc)) {
                return false;
            }
            px = project(lens, uNCc);
            return on_image(lens, px);
        }

        void check_lens(const Lens& lens) {
            if (std::string error = validate(lens); !error.empty()) {
                throw std::invalid_argument("Lookup: " + error);
            }
        }

        // distance from the optical-axis pixel to the image border along direction psi (pixel axes)
        double border_distance(const Pixel& a, double width, double height, double psi) {
            const double c = std::cos(psi);
            const double s = std::sin(psi);
            double t       = std::numeric_limits<double>::infinity();
            if (c > 0.0) {
                t = std::min(t, (width - a[0]) / c);
            } else if (c < 0.0) {
                t = std::min(t, -a[0] / c);
            }
            if (s > 0.0) {
                t = std::min(t, (height - a[1]) / s);
            } else if (s < 0.0) {
                t = std::min(t, -a[1] / s);
            }
            return t;
        }

        // per-frame constants of the cone culling
        struct Culling {
            std::array<double, 3> camera_axis;  // uXCo, the optical axis in {o}
            double half_fov;
            bool radial;  // image-rectangle culling is valid (axis on the image, r_d monotone on [0, fov/2])
            Pixel axis_pixel;
            std::array<double, 4> corner_psi;
            double width;
            double height;

            double max_border_distance(double psi0, double psi1) const {
                double best = std::max(border_distance(axis_pixel, width, height, psi0),
                                       border_distance(axis_pixel, width, height, psi1));
                for (double corner : corner_psi) {
                    const double offset = std::fmod(std::fmod(corner - psi0, TWO_PI) + TWO_PI, TWO_PI);
                    if (offset <= psi1 - psi0) {
                        best = std::max(best, border_distance(axis_pixel, width, height, corner));
                    }
                }
                return best;
            }
        };

        Culling make_culling(const Lens& lens, const Eigen::Matrix4d& Hoc) {
            Culling c{};
            c.camera_axis  = {Hoc(0, 0), Hoc(1, 0), Hoc(2, 0)};
            c.half_fov     = 0.5 * lens.fov;
            c.width        = lens.width;
            c.height       = lens.height;
            c.axis_pixel   = optical_axis_pixel(lens);
            const Pixel& a = c.axis_pixel;
            c.radial       = a[0] >= 0.0 && a[0] <= c.width && a[1] >= 0.0 && a[1] <= c.height;
            // the radial bound needs r_d(theta) increasing over the field of view; check it densely
            constexpr int SAMPLES = 1024;
            double previous       = 0.0;
            for (int i = 1; i <= SAMPLES && c.radial; ++i) {
                const double r = image_radius(lens, c.half_fov * i / SAMPLES);
                c.radial       = std::isfinite(r) && r > previous;
                previous       = r;
            }
            c.corner_psi = {std::atan2(-a[1], -a[0]),
                            std::atan2(-a[1], c.width - a[0]),
                            std::atan2(c.height - a[1], c.width - a[0]),
                            std::atan2(c.height - a[1], -a[0])};
            return c;
        }

        // true when no ray inside the cone can be on screen
        bool culled(const Culling& c, const CameraRotation& R, const Lens& lens, const ConeNode& node) {
            const double cos_axis =
                node.axis[0] * c.camera_axis[0] + node.axis[1] * c.camera_axis[1] + node.axis[2] * c.camera_axis[2];
            const double theta_axis = std::acos(std::clamp(cos_axis, -1.0, 1.0));
            const double theta_min  = theta_axis - node.half_angle;
            // wholly outside the field-of-view cone
            if (theta_min > c.half_fov + 1e-9) {
                return true;
            }
            // wholly beyond the image border: its closest ray to the axis lands further out than the border
            // reaches anywhere in its azimuth range
            if (!c.radial || theta_min <= 0.0 || theta_axis + node.half_angle >= std::numbers::pi) {
                return false;
            }
            const Ray axis_c   = rotate(R, node.axis);
            const double psi   = std::atan2(-axis_c[2], -axis_c[1]);
            const double delta = std::asin(std::min(1.0, std::sin(node.half_angle) / std::sin(theta_axis)));
            const double r_min = image_radius(lens, theta_min);
            const double reach = c.max_border_distance(psi - delta, psi + delta);
            return r_min > reach * (1.0 + 1e-9) + 1e-6;
        }

    }  // namespace

    void Lookup::brute_force(const Mesh& mesh, const Eigen::Matrix4d& Hoc, const Lens& lens, OnScreen& out) {
        check_lens(lens);
        const CameraRotation R = rotation_from(Hoc);
        out.indices.clear();
        out.pixels.clear();
        const auto& rays = mesh.rays();
        for (int32_t i = 0; i < mesh.size(); ++i) {
            Pixel px;
            if (visible_pixel(lens, R, rays[i], px)) {
                out.indices.push_back(i);
                out.pixels.push_back({static_cast<float>(px[0]), static_cast<float>(px[1])});
            }
        }
        finish(mesh, out);
    }

    void Lookup::lookup(const Mesh& mesh, const Eigen::Matrix4d& Hoc, const Lens& lens, OnScreen& out) {
        check_lens(lens);
        const CameraRotation R = rotation_from(Hoc);
        const Culling culling  = make_culling(lens, Hoc);
        const LookupTree& tree = mesh.tree();
        stats_                 = {};

        // walk the cone tree, flagging the leaves that may hold on-screen rays
        leaf_selected_.assign(tree.leaves.size(), 0);
        stack_.clear();
        stack_.push_back(0);
        while (!stack_.empty()) {
            const ConeNode& node = tree.nodes[stack_.back()];
            stack_.pop_back();
            ++stats_.nodes_visited;
            if (culled(culling, R, lens, node)) {
                continue;
            }
            if (node.leaf >= 0) {
                leaf_selected_[node.leaf] = 1;
                ++stats_.leaves_selected;
            } else {
                stack_.push_back(node.children[1]);
                stack_.push_back(node.children[0]);
            }
        }

        // exact test of the rays of the flagged leaves, in ascending node order
        out.indices.clear();
        out.pixels.clear();
        const auto& rays = mesh.rays();
        for (std::size_t l = 0; l < tree.leaves.size(); ++l) {
            if (leaf_selected_[l] == 0) {
                continue;
            }
            for (int32_t i = tree.leaves[l][0]; i < tree.leaves[l][1]; ++i) {
                ++stats_.rays_projected;
                Pixel px;
                if (visible_pixel(lens, R, rays[i], px)) {
                    out.indices.push_back(i);
                    out.pixels.push_back({static_cast<float>(px[0]), static_cast<float>(px[1])});
                }
            }
        }
        finish(mesh, out);
    }

    void Lookup::finish(const Mesh& mesh, OnScreen& out) {
        // map mesh indices to local ones; everything unmapped (and the off-mesh sentinel) becomes the null node
        const int32_t n = out.size();
        const int slots = mesh.slots();
        out.slots       = slots;
        if (global_to_local_.size() != static_cast<std::size_t>(mesh.size()) + 1) {
            global_to_local_.assign(static_cast<std::size_t>(mesh.size()) + 1, -1);
        }
        for (int32_t i = 0; i < n; ++i) {
            global_to_local_[out.indices[i]] = i;
        }
        out.neighbours.resize(static_cast<std::size_t>(n + 1) * slots);
        for (int32_t i = 0; i < n; ++i) {
            const auto nb = mesh.neighbours(out.indices[i]);
            for (int s = 0; s < slots; ++s) {
                const int32_t local                                     = global_to_local_[nb[s]];
                out.neighbours[static_cast<std::size_t>(i) * slots + s] = local < 0 ? n : local;
            }
        }
        std::fill(out.neighbours.begin() + static_cast<std::ptrdiff_t>(n) * slots, out.neighbours.end(), n);
        // leave the map clean for the next frame, touching only what was set
        for (int32_t i = 0; i < n; ++i) {
            global_to_local_[out.indices[i]] = -1;
        }
    }

}  // namespace kestrel::visualmesh
