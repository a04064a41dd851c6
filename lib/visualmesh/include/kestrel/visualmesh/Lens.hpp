// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// Camera lens models shared by the Visual Mesh and the simulator: rectilinear, equidistant and equisolid
/// projections with focal length in pixels, an optical-centre offset, two radial distortion terms and a
/// field-of-view cut-off. Header-only, depends only on the standard library.
///
/// Camera frame {c}: x along the optical axis, y to the left, z up (ARCHITECTURE §5).
///
/// Pixel convention (the one convention of the whole project): continuous pixel coordinates with the origin at
/// the top-left *corner* of the image, x to the right, y down. Pixel (i, j) covers [i, i+1) x [j, j+1) and its
/// centre is at (i + 0.5, j + 0.5). The optical axis (1, 0, 0) lands exactly at
/// (width / 2 - centre[0], height / 2 - centre[1]); for an even-sized image with zero centre offset that is the
/// corner shared by the four middle pixels. A point is on the image when 0 <= x < width and 0 <= y < height; the
/// integer pixel that contains it is (floor(x), floor(y)).

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

namespace kestrel::visualmesh {

    /// The mapping from the angle theta off the optical axis to the ideal (undistorted) image radius r_u.
    enum class Projection {
        RECTILINEAR,  ///< r_u = f tan(theta); fov is the diagonal field of view, < pi
        EQUIDISTANT,  ///< r_u = f theta; fov is the image circle's field of view
        EQUISOLID,    ///< r_u = 2 f sin(theta / 2); fov is the image circle's field of view
    };

    /// A camera lens. Every length is in pixels of the full-resolution image.
    struct Lens {
        Projection projection = Projection::RECTILINEAR;
        int width             = 0;    ///< image width (px)
        int height            = 0;    ///< image height (px)
        double focal_length   = 0.0;  ///< f (px)
        /// offset (px) from the image centre to the optical axis, in *screen* axes (x to the left, y up), as in the
        /// Visual Mesh datasets: the optical axis lands at pixel (width/2 - centre[0], height/2 - centre[1]).
        std::array<double, 2> centre{0.0, 0.0};
        /// radial distortion, distorted -> ideal: r_u = r_d (1 + k[0] r_d^2 + k[1] r_d^4); k[0] in px^-2, k[1] in
        /// px^-4. Projection uses the 4-term inverse series of Drap & Lefevre (2016).
        std::array<double, 2> k{0.0, 0.0};
        double fov = 0.0;  ///< full field of view (rad): rays more than fov/2 off the optical axis are not visible
    };

    /// Continuous pixel coordinates (px), see the file comment for the convention.
    using Pixel = std::array<double, 2>;
    /// A direction in the camera frame {c}; need not be normalised.
    using Ray = std::array<double, 3>;

    /// The pixel where the optical axis lands.
    inline Pixel optical_axis_pixel(const Lens& lens) {
        return {0.5 * lens.width - lens.centre[0], 0.5 * lens.height - lens.centre[1]};
    }

    /// Ideal image radius r_u (px) of a ray theta (rad) off the optical axis, before distortion. Rectilinear clamps
    /// theta to [0, pi/2].
    inline double ideal_radius(const Lens& lens, double theta) {
        switch (lens.projection) {
            case Projection::RECTILINEAR:
                return lens.focal_length * std::tan(std::clamp(theta, 0.0, 0.5 * std::numbers::pi));
            case Projection::EQUIDISTANT:
                return lens.focal_length * theta;
            case Projection::EQUISOLID:
                return 2.0 * lens.focal_length * std::sin(0.5 * theta);
        }
        return 0.0;
    }

    /// Applies distortion to an ideal radius with the inverse series r_d = r_u (1 + b1 r_u^2 + ... + b4 r_u^8).
    inline double distort_radius(const Lens& lens, double r_u) {
        const double k1 = lens.k[0];
        const double k2 = lens.k[1];
        const double b1 = -k1;
        const double b2 = 3.0 * k1 * k1 - k2;
        const double b3 = -12.0 * k1 * k1 * k1 + 8.0 * k1 * k2;
        const double b4 = 55.0 * k1 * k1 * k1 * k1 - 55.0 * k1 * k1 * k2 + 5.0 * k2 * k2;
        const double r2 = r_u * r_u;
        return r_u * (1.0 + r2 * (b1 + r2 * (b2 + r2 * (b3 + r2 * b4))));
    }

    /// Removes distortion: r_u = r_d (1 + k1 r_d^2 + k2 r_d^4) (the forward model).
    inline double undistort_radius(const Lens& lens, double r_d) {
        const double r2 = r_d * r_d;
        return r_d * (1.0 + r2 * (lens.k[0] + r2 * lens.k[1]));
    }

    /// Distorted image radius r_d (px) of a ray theta (rad) off the optical axis.
    inline double image_radius(const Lens& lens, double theta) {
        return distort_radius(lens, ideal_radius(lens, theta));
    }

    /// Projects a camera-frame direction to continuous pixel coordinates, without any visibility test.
    inline Pixel project(const Lens& lens, const Ray& uPCc) {
        // angle off the optical axis and the direction around it, robust to non-unit input
        const double lateral = std::sqrt(uPCc[1] * uPCc[1] + uPCc[2] * uPCc[2]);
        const Pixel axis     = optical_axis_pixel(lens);
        if (lateral == 0.0) {
            return axis;
        }
        const double theta = std::atan2(lateral, uPCc[0]);
        const double r_d   = image_radius(lens, theta);
        // screen axes are (left, up); pixel axes are (right, down)
        return {axis[0] - r_d * uPCc[1] / lateral, axis[1] - r_d * uPCc[2] / lateral};
    }

    /// True when the direction is within the lens's field of view (theta <= fov / 2).
    inline bool in_fov(const Lens& lens, const Ray& uPCc) {
        const double lateral = std::sqrt(uPCc[1] * uPCc[1] + uPCc[2] * uPCc[2]);
        return std::atan2(lateral, uPCc[0]) <= 0.5 * lens.fov;
    }

    /// True when continuous pixel coordinates are on the image: 0 <= x < width and 0 <= y < height.
    inline bool on_image(const Lens& lens, const Pixel& px) {
        return px[0] >= 0.0 && px[0] < lens.width && px[1] >= 0.0 && px[1] < lens.height;
    }

    /// Projects a direction and returns its pixel when it is in the field of view and on the image.
    inline std::optional<Pixel> project_visible(const Lens& lens, const Ray& uPCc) {
        if (!in_fov(lens, uPCc)) {
            return std::nullopt;
        }
        const Pixel px = project(lens, uPCc);
        if (!on_image(lens, px)) {
            return std::nullopt;
        }
        return px;
    }

    /// Unprojects continuous pixel coordinates to a unit direction in the camera frame.
    inline Ray unproject(const Lens& lens, const Pixel& px) {
        // screen vector (left, up) from the optical axis
        const Pixel axis = optical_axis_pixel(lens);
        const double sx  = axis[0] - px[0];
        const double sy  = axis[1] - px[1];
        const double r_d = std::sqrt(sx * sx + sy * sy);
        if (r_d == 0.0) {
            return {1.0, 0.0, 0.0};
        }
        // undistort, then invert the projection
        const double r_u = undistort_radius(lens, r_d);
        double theta     = 0.0;
        switch (lens.projection) {
            case Projection::RECTILINEAR:
                theta = std::atan(r_u / lens.focal_length);
                break;
            case Projection::EQUIDISTANT:
                theta = r_u / lens.focal_length;
                break;
            case Projection::EQUISOLID:
                theta = 2.0 * std::asin(std::min(1.0, r_u / (2.0 * lens.focal_length)));
                break;
        }
        const double s = std::sin(theta);
        return {std::cos(theta), s * sx / r_d, s * sy / r_d};
    }

    /// A rectilinear lens without distortion from its horizontal field of view (rad); fov is set to the diagonal
    /// field of view so the cut-off never removes on-image rays. The simulator's head camera is
    /// rectilinear_lens(640, 480, pi / 2).
    inline Lens rectilinear_lens(int width, int height, double horizontal_fov) {
        Lens lens;
        lens.projection   = Projection::RECTILINEAR;
        lens.width        = width;
        lens.height       = height;
        lens.focal_length = 0.5 * width / std::tan(0.5 * horizontal_fov);
        lens.fov          = 2.0 * std::atan(0.5 * std::hypot(width, height) / lens.focal_length);
        return lens;
    }

    /// Converts NUbots-style lens parameters, normalised by the image width (f/W, centre/W, k1*W^2, k2*W^4), to
    /// pixel units: f_px = f W, centre_px = centre W, k1_px = k1 / W^2, k2_px = k2 / W^4.
    inline Lens lens_from_normalised(Projection projection,
                                     int width,
                                     int height,
                                     double focal_length_normalised,
                                     std::array<double, 2> centre_normalised,
                                     std::array<double, 2> k_normalised,
                                     double fov) {
        const double w = width;
        Lens lens;
        lens.projection   = projection;
        lens.width        = width;
        lens.height       = height;
        lens.focal_length = focal_length_normalised * w;
        lens.centre       = {centre_normalised[0] * w, centre_normalised[1] * w};
        lens.k            = {k_normalised[0] / (w * w), k_normalised[1] / (w * w * w * w)};
        lens.fov          = fov;
        return lens;
    }

    /// Checks a lens; returns an empty string when valid, otherwise what is wrong.
    inline std::string validate(const Lens& lens) {
        if (lens.width <= 0 || lens.height <= 0) {
            return "lens: width and height must be positive, got " + std::to_string(lens.width) + "x" +
                   std::to_string(lens.height);
        }
        if (!(lens.focal_length > 0.0) || !std::isfinite(lens.focal_length)) {
            return "lens: focal_length must be a positive number of pixels, got " + std::to_string(lens.focal_length);
        }
        const double max_fov = lens.projection == Projection::RECTILINEAR ? std::numbers::pi : 2.0 * std::numbers::pi;
        if (!(lens.fov > 0.0) || !(lens.fov < max_fov)) {
            return "lens: fov must be in (0, " +
                   std::string(lens.projection == Projection::RECTILINEAR ? "pi" : "2 pi") +
                   ") rad for this projection, got " + std::to_string(lens.fov);
        }
        if (lens.projection == Projection::EQUISOLID && lens.fov > 2.0 * std::numbers::pi - 1e-9) {
            return "lens: equisolid fov must be below 2 pi";
        }
        for (double v : {lens.centre[0], lens.centre[1], lens.k[0], lens.k[1]}) {
            if (!std::isfinite(v)) {
                return "lens: centre and k must be finite";
            }
        }
        return {};
    }

}  // namespace kestrel::visualmesh
