// SPDX-License-Identifier: MIT
#include "kestrel/sim/Renderer.hpp"

#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include <GL/osmesa.h>

#include <mujoco/mujoco.h>

#include "Mujoco.hpp"
#include "kestrel/sim/Error.hpp"
#include "kestrel/sim/Mjcf.hpp"

namespace kestrel::sim {

    namespace {

        // which line primitives can be within half a line width of each cell, so a ground point tests few
        class LineGrid {
        public:
            explicit LineGrid(const field::FieldModel& model) : model_(model) {
                const Eigen::Vector2d half = model.ground_half_extents();
                origin_                    = -half;
                // 0.25 m cells, larger on a ground so big that they would be more than MAX_CELLS
                cell_ = std::max(0.25, std::sqrt(4.0 * half.x() * half.y() / MAX_CELLS) * (1.0 + 1e-9));
                cols_ = static_cast<int>(std::ceil(2.0 * half.x() / cell_));
                rows_ = static_cast<int>(std::ceil(2.0 * half.y() / cell_));
                cells_.resize(static_cast<std::size_t>(cols_) * rows_);
                const double reach = cell_ * std::sqrt(0.5) + model.description().line_width / 2.0;
                for (int r = 0; r < rows_; ++r) {
                    for (int c = 0; c < cols_; ++c) {
                        const Eigen::Vector2d centre = origin_ + cell_ * Eigen::Vector2d(c + 0.5, r + 0.5);
                        auto& cell                   = cells_[static_cast<std::size_t>(r) * cols_ + c];
                        for (std::size_t s = 0; s < model.segments().size(); ++s) {
                            if (field::distance(model.segments()[s], centre) <= reach) {
                                cell.segments.push_back(s);
                            }
                        }
                        for (std::size_t a = 0; a < model.arcs().size(); ++a) {
                            if (field::distance(model.arcs()[a], centre) <= reach) {
                                cell.arcs.push_back(a);
                            }
                        }
                    }
                }
            }

            // exactly FieldModel::on_line, testing only the primitives near the point
            bool on_line(const Eigen::Vector2d& p) const {
                const double cx = std::floor((p.x() - origin_.x()) / cell_);
                const double cy = std::floor((p.y() - origin_.y()) / cell_);
                if (!(cx >= 0.0 && cy >= 0.0 && cx < cols_ && cy < rows_)) {
                    return false;  // off the ground (or a ray that meets it at infinity)
                }
                const int c = static_cast<int>(cx);
                const int r = static_cast<int>(cy);
                if (c < 0 || r < 0 || c >= cols_ || r >= rows_) {
                    return false;
                }
                const double half_width = model_.description().line_width / 2.0;
                const auto& cell        = cells_[static_cast<std::size_t>(r) * cols_ + c];
                for (const auto s : cell.segments) {
                    if (field::distance(model_.segments()[s], p) <= half_width) {
                        return true;
                    }
                }
                for (const auto a : cell.arcs) {
                    if (field::distance(model_.arcs()[a], p) <= half_width) {
                        return true;
                    }
                }
                return false;
            }

        private:
            static constexpr double MAX_CELLS = 1 << 20;
            double cell_                      = 0.25;  // m
            struct Cell {
                std::vector<std::size_t> segments;
                std::vector<std::size_t> arcs;
            };
            const field::FieldModel& model_;
            Eigen::Vector2d origin_;
            int cols_ = 0;
            int rows_ = 0;
            std::vector<Cell> cells_;
        };

    }  // namespace

    struct Renderer::Impl {
        static inline std::atomic<int> contexts_created{0};
        const World& world;
        OSMesaContext gl = nullptr;
        std::vector<unsigned char> gl_buffer;
        mjvScene scene{};
        mjvOption option{};
        mjvCamera camera{};
        mjrContext context{};
        LineGrid lines;
        std::vector<Eigen::Vector3f> rays;  // unit ray of every head-camera pixel in {c}
        std::vector<unsigned char> rgb_scratch;
        std::vector<float> depth_scratch;

        explicit Impl(const World& w) : world(w), lines(w.field()) {
            // a software OpenGL context; MuJoCo renders into its own offscreen framebuffer inside it
            gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
            if (gl == nullptr) {
                throw Error("OSMesa: cannot create an OpenGL context (is libosmesa6 installed?)");
            }
            gl_buffer.resize(std::size_t{64} * 64 * 4);
            make_current();
            mjv_defaultScene(&scene);
            mjv_defaultOption(&option);
            mjv_defaultCamera(&camera);
            mjr_defaultContext(&context);
            ++contexts_created;
            try {
                detail::guarded("renderer: MuJoCo's render context", [&] {
                    mjv_makeScene(w.model(), &scene, 4000);
                    mjr_makeContext(w.model(), &context, mjFONTSCALE_100);
                    mjr_setBuffer(mjFB_OFFSCREEN, &context);
                });
            } catch (...) {
                release();
                throw;
            }
            if (context.currentBuffer != mjFB_OFFSCREEN) {
                release();
                throw Error("MuJoCo: the offscreen framebuffer is not supported by this OpenGL context");
            }
            // no sites, no decorations: only what a camera would see
            for (int g = 0; g < mjNGROUP; ++g) {
                option.sitegroup[g] = 0;
            }
            camera.type = mjCAMERA_FIXED;

            // the head camera's pixel rays, from the same lens model vision uses
            if (w.robot_count() > 0) {
                const auto& lens = w.description().robot.lens;
                rays.resize(static_cast<std::size_t>(lens.width) * lens.height);
                for (int j = 0; j < lens.height; ++j) {
                    for (int i = 0; i < lens.width; ++i) {
                        const auto u = visualmesh::unproject(lens, {i + 0.5, j + 0.5});
                        rays[static_cast<std::size_t>(j) * lens.width + i] =
                            Eigen::Vector3d(u[0], u[1], u[2]).normalized().cast<float>();
                    }
                }
            }
        }

        ~Impl() { release(); }

        void release() {
            if (gl == nullptr) {
                return;
            }
            OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, 64, 64);
            mjr_freeContext(&context);
            mjv_freeScene(&scene);
            // release the context from this thread before destroying it, so OSMesa frees its framebuffer
            OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
            OSMesaDestroyContext(gl);
            gl = nullptr;
        }

        Impl(const Impl&)            = delete;
        Impl& operator=(const Impl&) = delete;

        void make_current() {
            if (!OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, 64, 64)) {
                throw Error("OSMesa: cannot make the OpenGL context current");
            }
        }

        // one pass of a fixed camera into the scratch buffers (rows bottom-up, as OpenGL reads them)
        void pass(int camera_id, int width, int height, bool segment, bool want_rgb, bool want_depth) {
            camera.fixedcamid           = camera_id;
            option.geomgroup[NET_GROUP] = segment ? 0 : 1;
            rgb_scratch.resize(static_cast<std::size_t>(width) * height * 3);
            depth_scratch.resize(static_cast<std::size_t>(width) * height);
            unsigned char* rgb_out = want_rgb ? rgb_scratch.data() : nullptr;
            float* depth_out       = want_depth ? depth_scratch.data() : nullptr;
            detail::guarded("renderer: rendering a frame", [&] {
                mjv_updateScene(world.model(), world.data(), &option, nullptr, &camera, mjCAT_ALL, &scene);
                scene.flags[mjRND_SEGMENT] = segment ? 1 : 0;
                scene.flags[mjRND_IDCOLOR] = segment ? 1 : 0;
                scene.flags[mjRND_SKYBOX]  = segment ? 0 : 1;
                const mjrRect viewport{0, 0, width, height};
                mjr_render(viewport, &scene, &context);
                mjr_readPixels(rgb_out, depth_out, viewport, &context);
            });
        }

        static void flip_rgb(const std::vector<unsigned char>& from,
                             int width,
                             int height,
                             std::vector<std::uint8_t>& to) {
            to.resize(static_cast<std::size_t>(width) * height * 3);
            const auto row = static_cast<std::size_t>(width) * 3;
            for (int j = 0; j < height; ++j) {
                std::memcpy(to.data() + static_cast<std::size_t>(j) * row,
                            from.data() + static_cast<std::size_t>(height - 1 - j) * row,
                            row);
            }
        }
    };

    Renderer::Renderer(const World& world) : world_(&world) {}

    Renderer::~Renderer() = default;

    int Renderer::contexts_created() {
        return Impl::contexts_created;
    }

    Renderer::Impl& Renderer::impl() {
        // the OpenGL context is made on the first picture, so a world that is only stepped needs no OpenGL
        if (!impl_) {
            impl_ = std::make_unique<Impl>(*world_);
        }
        return *impl_;
    }

    CameraFrame Renderer::render_camera(int robot, const Channels& channels) {
        if (robot < 0 || robot >= world_->robot_count()) {
            throw Error("render_camera: no robot " + std::to_string(robot) + " (the world has " +
                        std::to_string(world_->robot_count()) + ")");
        }
        auto& r = impl();
        r.make_current();
        r.world.sync();
        const auto& lens = r.world.description().robot.lens;
        const int w = lens.width, h = lens.height;
        CameraFrame frame;
        frame.width   = w;
        frame.height  = h;
        frame.time    = r.world.time();
        frame.Hfc     = r.world.Hfc(robot);
        const int cam = r.world.camera_id(robot);

        if (channels.rgb) {
            r.pass(cam, w, h, false, true, false);
            Impl::flip_rgb(r.rgb_scratch, w, h, frame.rgb);
        }
        if (!channels.labels && !channels.depth) {
            return frame;
        }

        // segmentation pass: each pixel's colour is the scene geom index + 1, and its depth is the surface's
        r.pass(cam, w, h, true, true, true);
        const mjModel* m           = r.world.model();
        const double near          = m->vis.map.znear * m->stat.extent;
        const double far           = m->vis.map.zfar * m->stat.extent;
        const auto& labels         = r.world.geom_labels();
        const Eigen::Matrix3f Rfc  = frame.Hfc.linear().cast<float>();
        const Eigen::Vector3d rCFf = frame.Hfc.translation();
        if (channels.labels) {
            frame.labels.assign(static_cast<std::size_t>(w) * h, static_cast<std::uint8_t>(Label::ENVIRONMENT));
        }
        if (channels.depth) {
            frame.depth.assign(static_cast<std::size_t>(w) * h, std::numeric_limits<float>::infinity());
        }
        for (int j = 0; j < h; ++j) {
            const int gl_row = h - 1 - j;
            for (int i = 0; i < w; ++i) {
                const auto src         = static_cast<std::size_t>(gl_row) * w + i;
                const auto dst         = static_cast<std::size_t>(j) * w + i;
                const unsigned char* c = &r.rgb_scratch[3 * src];
                const int segid        = c[0] + 256 * c[1] + 65536 * c[2] - 1;
                if (segid < 0 || segid >= r.scene.ngeom) {
                    continue;  // background
                }
                const mjvGeom& g            = r.scene.geoms[segid];
                const Eigen::Vector3f& uPCc = r.rays[dst];
                if (channels.depth) {
                    // linearise the z-buffer, then convert depth along the optical axis to distance along the ray
                    const double d   = r.depth_scratch[src];
                    const double z   = near * far / (far - d * (far - near));
                    frame.depth[dst] = static_cast<float>(z / uPCc.x());
                }
                if (!channels.labels || g.objtype != mjOBJ_GEOM || g.objid < 0) {
                    continue;
                }
                Label label = labels[static_cast<std::size_t>(g.objid)];
                if (g.objid == r.world.floor_geom()) {
                    // exact line labels: intersect the pixel's ray with the ground and test the field model
                    const Eigen::Vector3f uPCf = Rfc * uPCc;
                    if (uPCf.z() < -1e-6F) {
                        const double t          = -rCFf.z() / uPCf.z();
                        const Eigen::Vector2d p = rCFf.head<2>() + t * uPCf.head<2>().cast<double>();
                        label                   = r.lines.on_line(p) ? Label::LINE : Label::FIELD;
                    }
                }
                frame.labels[dst] = static_cast<std::uint8_t>(label);
            }
        }
        return frame;
    }

    CameraFrame Renderer::render_overview() {
        auto& r = impl();
        r.make_current();
        r.world.sync();
        const int w = r.world.description().overview_width, h = r.world.description().overview_height;
        CameraFrame frame;
        frame.width  = w;
        frame.height = h;
        frame.time   = r.world.time();
        r.pass(r.world.overview_camera_id(), w, h, false, true, false);
        Impl::flip_rgb(r.rgb_scratch, w, h, frame.rgb);
        return frame;
    }

}  // namespace kestrel::sim
