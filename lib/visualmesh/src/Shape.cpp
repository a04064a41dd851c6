// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kestrel::visualmesh {

    namespace {
        // ln(h / (h - 2r)): the log of the ratio between successive ball tangent points for a sphere
        double sphere_jump_log(double r, double h) {
            return std::log(h) - std::log(h - 2.0 * r);
        }
    }  // namespace

    double Shape::phi(double n, double h) const {
        // closed forms of §2.2; the sphere's is the exact solution of the tangent recurrence
        if (kind == ShapeKind::SPHERE) {
            return std::atan(std::sinh(n * sphere_jump_log(radius, h)));
        }
        return std::atan(2.0 * n * radius / h);
    }

    double Shape::n(double phi_rad, double h) const {
        if (kind == ShapeKind::SPHERE) {
            return std::asinh(std::tan(phi_rad)) / sphere_jump_log(radius, h);
        }
        return h * std::tan(phi_rad) / (2.0 * radius);
    }

    double Shape::delta_theta(double n_jumps, double h) const {
        // near the origin the object covers the whole vertical axis; interpolate from 2 pi down to pi at n = 0.5
        if (n_jumps <= 0.5) {
            return 2.0 * std::numbers::pi / (1.0 + 2.0 * n_jumps);
        }
        const double s = radius / ((h - radius) * std::tan(phi(n_jumps, h)));
        return 2.0 * std::asin(std::min(1.0, s));
    }

    double Shape::k_ratio(double h0, double h1) const {
        if (kind == ShapeKind::SPHERE) {
            return (std::log(h1 - 2.0 * radius) - std::log(h1)) / (std::log(h0 - 2.0 * radius) - std::log(h0));
        }
        return h0 / h1;
    }

    double Shape::c() const {
        return kind == ShapeKind::SPHERE ? radius : 0.0;
    }

    std::string Shape::validate(double h) const {
        if (!(radius > 0.0) || !std::isfinite(radius)) {
            return "shape radius must be a positive number of metres, got " + std::to_string(radius);
        }
        if (!(h > 0.0) || !std::isfinite(h)) {
            return "camera height must be positive, got " + std::to_string(h);
        }
        if (kind == ShapeKind::SPHERE && !(h > 2.0 * radius)) {
            return "camera height " + std::to_string(h) + " m must be above the sphere's diameter " +
                   std::to_string(2.0 * radius) + " m";
        }
        return {};
    }

    const char* to_string(ShapeKind kind) {
        return kind == ShapeKind::SPHERE ? "sphere" : "circle";
    }

}  // namespace kestrel::visualmesh
