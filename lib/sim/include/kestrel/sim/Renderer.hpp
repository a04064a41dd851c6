// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/sim/World.hpp"

namespace kestrel::sim {

    /// One rendered camera frame. Pixel (i, j) is column i from the left, row j from the top, stored row-major
    /// at j * width + i (visualmesh::Lens convention: its centre is at continuous (i + 0.5, j + 0.5)).
    struct CameraFrame {
        int width             = 0;                              ///< px
        int height            = 0;                              ///< px
        double time           = 0.0;                            ///< s, simulated time at exposure
        Eigen::Isometry3d Hfc = Eigen::Isometry3d::Identity();  ///< camera frame {c} in the field frame at exposure
        std::vector<std::uint8_t> rgb;     ///< (height x width x 3) 8-bit RGB; empty when not asked for
        std::vector<std::uint8_t> labels;  ///< (height x width) sim::Label values; empty when not asked for
        /// (height x width) metres from the camera centre to the surface along each pixel's ray (not the
        /// z-buffer depth); +infinity where nothing is hit; empty when not asked for
        std::vector<float> depth;
    };

    /// What to render.
    struct Channels {
        bool rgb    = true;
        bool labels = true;
        bool depth  = true;
    };

    /// Headless offscreen rendering of a World with OSMesa (software OpenGL, no display, no GPU needed).
    /// The head camera renders through the robot's lens (RobotSpec::lens, a visualmesh::Lens), so vision and
    /// tests project with exactly the camera model the pictures were made with. One Renderer per thread: it owns
    /// an OpenGL context, made current on each call.
    class Renderer {
    public:
        /// A renderer of the world. The OpenGL context and MuJoCo's render context are made on the first picture
        /// (so a world that is only stepped, on a machine without working OpenGL, never needs them); that call
        /// throws sim::Error when OSMesa, the offscreen framebuffer or MuJoCo's render context is unavailable.
        explicit Renderer(const World& world);
        ~Renderer();
        Renderer(const Renderer&)            = delete;
        Renderer& operator=(const Renderer&) = delete;

        /// A robot's head camera. Labels: pixels on the floor are LINE when the ground point their ray hits lies on
        /// a painted line of the field model, else FIELD; other pixels take the class of the geom they see.
        CameraFrame render_camera(int robot, const Channels& channels = {});
        /// The overview camera (RGB only), description().overview_width x overview_height.
        CameraFrame render_overview();

        /// Whether this renderer has made its OpenGL context (it has rendered).
        bool has_context() const { return impl_ != nullptr; }
        /// How many OpenGL contexts renderers of this process have made.
        static int contexts_created();

    private:
        struct Impl;
        Impl& impl();
        const World* world_;
        std::unique_ptr<Impl> impl_;
    };

}  // namespace kestrel::sim
