// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// The object geometry a Visual Mesh is built for (reference visualmesh.md §2.2): closed forms in double precision
/// for the inclination phi(n, h) of the n-th object jump, its inverse n(phi, h), the angular width dtheta(n, h) of
/// one object around the vertical, the height ratio K(h0, h1) and the object's centre height c.
///
/// phi is measured from straight down (-z of the observation frame {o}); h is the camera height above the plane (m).

#include <string>

namespace kestrel::visualmesh {

    /// Kind of target object.
    enum class ShapeKind {
        SPHERE,  ///< a ball of the given radius resting on the plane, centre at c = r
        CIRCLE,  ///< a flat disc of the given radius lying on the plane, c = 0
    };

    /// A target object: the mesh places k samples across one object diameter at every distance.
    struct Shape {
        ShapeKind kind = ShapeKind::SPHERE;
        double radius  = 0.0;  ///< m

        /// Inclination (rad from straight down) of the ray n object-jumps out from the point below the camera.
        [[nodiscard]] double phi(double n, double h) const;
        /// Inverse of phi: the continuous number of object jumps to inclination phi (rad).
        [[nodiscard]] double n(double phi, double h) const;
        /// Angular width (rad) around the vertical axis of one object n jumps out; 2 pi / (1 + 2n) for n <= 0.5.
        [[nodiscard]] double delta_theta(double n, double h) const;
        /// The factor by which the number of samples across an object changes when a mesh built for height h0 is
        /// used at height h1.
        [[nodiscard]] double k_ratio(double h0, double h1) const;
        /// Height (m) of the object's centre above the plane.
        [[nodiscard]] double c() const;
        /// Empty when the shape is usable at camera height h, otherwise what is wrong.
        [[nodiscard]] std::string validate(double h) const;
    };

    /// Name used in files and messages: "sphere" or "circle".
    const char* to_string(ShapeKind kind);

}  // namespace kestrel::visualmesh
