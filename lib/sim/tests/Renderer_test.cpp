// SPDX-License-Identifier: MIT
#include "kestrel/sim/Renderer.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "TestRobot.hpp"
#include "kestrel/sim/Error.hpp"

namespace kestrel::sim {
    namespace {

        using visualmesh::Pixel;

        // one robot near the centre circle, head pitched down so lines, circle and ball are in view
        WorldDescription scene(const std::filesystem::path& urdf) {
            WorldDescription w;
            w.robot   = nugus_robot(urdf);
            auto pose = nugus_stand_pose();
            pose[19]  = 0.45;  // HEAD_PITCH: look down
            pose[18]  = 0.2;   // HEAD_YAW: a little to the left
            w.robots.push_back({"red1_", Team::RED, Eigen::Vector3d(-1.2, 0.4, -0.25), pose});
            w.ball_position = Eigen::Vector3d(-0.2, 0.25, w.ball.radius);
            return w;
        }

        struct Fixture : ::testing::Test {
            std::unique_ptr<World> world;
            std::unique_ptr<Renderer> renderer;
            CameraFrame frame;
            visualmesh::Lens lens;

            void SetUp() override {
                const auto urdf = test::nugus_urdf();
                if (!urdf) {
                    GTEST_SKIP() << "no NUgus robot folder (kestrel::robot::find_robot)";
                }
                world = std::make_unique<World>(scene(*urdf));
                world->step(250);  // settle onto the feet
                renderer = std::make_unique<Renderer>(*world);
                frame    = renderer->render_camera(0);
                lens     = world->description().robot.lens;
            }

            std::optional<Pixel> project(const Eigen::Vector3d& rPFf) const {
                const Eigen::Vector3d rPCc = frame.Hfc.inverse() * rPFf;
                return visualmesh::project_visible(lens, {rPCc.x(), rPCc.y(), rPCc.z()});
            }
            std::size_t index(const Pixel& px) const {
                return static_cast<std::size_t>(std::floor(px[1])) * static_cast<std::size_t>(lens.width) +
                       static_cast<std::size_t>(std::floor(px[0]));
            }
            Label label(const Pixel& px) const { return static_cast<Label>(frame.labels[index(px)]); }
            // the ground point (z = 0) that a continuous pixel position sees
            std::optional<Eigen::Vector2d> ground(const Pixel& px) const {
                const auto u              = visualmesh::unproject(lens, px);
                const Eigen::Vector3d uf  = frame.Hfc.linear() * Eigen::Vector3d(u[0], u[1], u[2]);
                const Eigen::Vector3d rCF = frame.Hfc.translation();
                if (uf.z() > -1e-6) {
                    return std::nullopt;
                }
                return (rCF + uf * (-rCF.z() / uf.z())).head<2>();
            }
        };

        TEST_F(Fixture, FrameShapeAndCameraPose) {
            EXPECT_EQ(frame.width, 640);
            EXPECT_EQ(frame.height, 480);
            EXPECT_EQ(frame.rgb.size(), 640U * 480U * 3U);
            EXPECT_EQ(frame.labels.size(), 640U * 480U);
            EXPECT_EQ(frame.depth.size(), 640U * 480U);
            EXPECT_NEAR(frame.time, 0.5, 1e-9);
            // the camera is on the head, about 0.45-0.5 m up, looking down
            EXPECT_GT(frame.Hfc.translation().z(), 0.35);
            EXPECT_LT(frame.Hfc.translation().z(), 0.8);
            EXPECT_LT(frame.Hfc.linear().col(0).z(), -0.3);
            EXPECT_TRUE(frame.Hfc.isApprox(world->Hfc(0)));
        }

        TEST_F(Fixture, BallPixelsAndDepth) {
            // several ball positions, each seen where the lens projects its centre
            for (const Eigen::Vector3d& rBFf : {Eigen::Vector3d(-0.2, 0.25, 0.075),
                                                Eigen::Vector3d(-0.5, 0.5, 0.075),
                                                Eigen::Vector3d(0.3, 0.0, 0.075)}) {
                world->place_ball(rBFf);
                const auto f  = renderer->render_camera(0);
                frame         = f;
                const auto px = project(rBFf);
                ASSERT_TRUE(px.has_value()) << rBFf.transpose();
                EXPECT_EQ(label(*px), Label::BALL) << rBFf.transpose();
                // depth at that pixel: where the pixel's own ray meets the sphere
                const Pixel centre{std::floor((*px)[0]) + 0.5, std::floor((*px)[1]) + 0.5};
                const auto u             = visualmesh::unproject(lens, centre);
                const Eigen::Vector3d uf = f.Hfc.linear() * Eigen::Vector3d(u[0], u[1], u[2]);
                const Eigen::Vector3d oc = f.Hfc.translation() - rBFf;
                const double b = oc.dot(uf), c = oc.squaredNorm() - 0.075 * 0.075;
                const double hit = -b - std::sqrt(b * b - c);
                const double d   = f.depth[index(*px)];
                EXPECT_NEAR(d, hit, 0.01) << rBFf.transpose();
                // and the true distance from the camera to the ball's surface
                EXPECT_NEAR(d, (rBFf - f.Hfc.translation()).norm() - 0.075, 0.01);
                // the RGB shows a white ball there
                const std::size_t i = index(*px);
                EXPECT_GT(f.rgb[3 * i + 0], 150);
                EXPECT_GT(f.rgb[3 * i + 2], 150);
            }
        }

        TEST_F(Fixture, LinePixelsWhereTheLensProjectsTheFieldModel) {
            const auto& model      = world->field();
            const double half_line = model.description().line_width / 2.0;
            int checked = 0, wrong = 0;
            // image distance (px) from `px` to the image of the ground line through q with direction t
            auto edge_distance = [&](const Pixel& px, const Eigen::Vector2d& q, const Eigen::Vector2d& t) {
                const auto a = project({q.x(), q.y(), 0.0});
                const auto b = project({q.x() + 0.02 * t.x(), q.y() + 0.02 * t.y(), 0.0});
                if (!a || !b) {
                    return 0.0;
                }
                const double dx = (*b)[0] - (*a)[0], dy = (*b)[1] - (*a)[1];
                return std::abs((px[0] - (*a)[0]) * dy - (px[1] - (*a)[1]) * dx) / std::hypot(dx, dy);
            };
            auto check = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& normal, const field::LineSegment* ends) {
                const auto px = project({p.x(), p.y(), 0.0});
                if (!px) {
                    return;
                }
                // a segment also ends half a line width beyond its end points
                if (ends != nullptr) {
                    const Eigen::Vector2d d = (ends->rBFf - ends->rAFf).normalized();
                    if (edge_distance(*px, ends->rAFf - half_line * d, normal) < 1.71 ||
                        edge_distance(*px, ends->rBFf + half_line * d, normal) < 1.71) {
                        return;
                    }
                }
                // only where both painted edges are more than 1 px from the pixel (centre within 0.71 px of px)
                const Eigen::Vector2d along(normal.y(), -normal.x());
                if (edge_distance(*px, p + half_line * normal, along) < 1.71 ||
                    edge_distance(*px, p - half_line * normal, along) < 1.71) {
                    return;
                }
                // not hidden by the robot or the ball
                const Eigen::Vector3d rPFf(p.x(), p.y(), 0.0);
                if (frame.depth[index(*px)] < (rPFf - frame.Hfc.translation()).norm() - 0.02) {
                    return;
                }
                ++checked;
                wrong += label(*px) == Label::LINE ? 0 : 1;
            };
            for (const auto& s : model.segments()) {
                const Eigen::Vector2d d = s.rBFf - s.rAFf;
                const Eigen::Vector2d n(-d.y() / d.norm(), d.x() / d.norm());
                const int samples = static_cast<int>(d.norm() / 0.01);
                for (int k = 0; k <= samples; ++k) {
                    check(s.rAFf + d * (k / static_cast<double>(samples)), n, &s);
                }
            }
            for (const auto& a : model.arcs()) {
                for (int k = 0; k < 1000; ++k) {
                    const double t = a.start_angle + (a.end_angle - a.start_angle) * k / 1000.0;
                    const Eigen::Vector2d n(std::cos(t), std::sin(t));
                    check(a.rCFf + a.radius * n, n, nullptr);
                }
            }
            EXPECT_GT(checked, 300);  // the halfway line, circle and touch line are in view
            EXPECT_EQ(wrong, 0) << "of " << checked;

            // the converse: grass points more than 1 px from every line are FIELD
            int grass = 0, wrong_grass = 0;
            for (double x = -2.0; x <= 1.5; x += 0.02) {
                for (double y = -1.0; y <= 3.2; y += 0.02) {
                    const auto px = project({x, y, 0.0});
                    if (!px || (*px)[0] < 1 || (*px)[1] < 1 || (*px)[0] >= lens.width - 1 ||
                        (*px)[1] >= lens.height - 1) {
                        continue;
                    }
                    bool clear = true;
                    for (const auto& o : {Pixel{-1, 0}, Pixel{1, 0}, Pixel{0, -1}, Pixel{0, 1}}) {
                        const auto g = ground({(*px)[0] + o[0], (*px)[1] + o[1]});
                        clear        = clear && g && model.distance_to_line(*g) > half_line;
                    }
                    const Eigen::Vector3d rPFf(x, y, 0.0);
                    if (!clear || frame.depth[index(*px)] < (rPFf - frame.Hfc.translation()).norm() - 0.02) {
                        continue;
                    }
                    ++grass;
                    wrong_grass += label(*px) == Label::FIELD ? 0 : 1;
                }
            }
            EXPECT_GT(grass, 1000);
            EXPECT_EQ(wrong_grass, 0) << "of " << grass;
        }

        TEST_F(Fixture, RgbAgreesWithLabels) {
            // MuJoCo's own picture (texture, camera intrinsics and pose) must show lines where the labels are
            const int w = frame.width, h = frame.height;
            int lines = 0, white = 0, fields = 0, green = 0;
            for (int j = 2; j < h - 2; ++j) {
                for (int i = 2; i < w - 2; ++i) {
                    const auto l = frame.labels[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                                                static_cast<std::size_t>(i)];
                    bool uniform = true;
                    for (int dj = -2; dj <= 2 && uniform; ++dj) {
                        for (int di = -2; di <= 2 && uniform; ++di) {
                            uniform = frame.labels[static_cast<std::size_t>(j + dj) * static_cast<std::size_t>(w) +
                                                   static_cast<std::size_t>(i + di)] == l;
                        }
                    }
                    if (!uniform) {
                        continue;
                    }
                    const std::uint8_t* c = &frame.rgb[3 * static_cast<std::size_t>(j * w + i)];
                    if (l == static_cast<std::uint8_t>(Label::LINE)) {
                        ++lines;
                        white += std::min({c[0], c[1], c[2]}) > 140 ? 1 : 0;
                    } else if (l == static_cast<std::uint8_t>(Label::FIELD)) {
                        ++fields;
                        green += (c[1] > c[0] + 30 && c[1] > c[2] + 30) ? 1 : 0;
                    }
                }
            }
            EXPECT_GT(lines, 500);
            EXPECT_GT(fields, 50000);
            EXPECT_GE(white, 0.98 * lines) << white << " of " << lines;
            EXPECT_GE(green, 0.999 * fields) << green << " of " << fields;
        }

        TEST_F(Fixture, ChannelsCanBeLeftOut) {
            const auto f = renderer->render_camera(0, Channels{true, false, false});
            EXPECT_EQ(f.rgb, frame.rgb);  // rendering is repeatable
            EXPECT_TRUE(f.labels.empty());
            EXPECT_TRUE(f.depth.empty());
            const auto g = renderer->render_camera(0, Channels{false, true, false});
            EXPECT_EQ(g.labels, frame.labels);
            EXPECT_TRUE(g.rgb.empty());
        }

        TEST_F(Fixture, Overview) {
            const auto o = renderer->render_overview();
            EXPECT_EQ(o.width, 1280);
            EXPECT_EQ(o.height, 720);
            ASSERT_EQ(o.rgb.size(), 1280U * 720U * 3U);
            // the centre of the picture is the field (green), near the centre circle
            const std::uint8_t* c = &o.rgb[3 * (static_cast<std::size_t>(430) * 1280 + 800)];
            EXPECT_GT(c[1], c[0] + 30);
        }

        TEST(Renderer, NoOpenGLContextUntilTheFirstPicture) {
            const auto urdf = test::nugus_urdf();
            if (!urdf) {
                GTEST_SKIP() << "no NUgus robot folder (kestrel::robot::find_robot)";
            }
            // a world with a renderer that is only stepped makes no OpenGL context (a machine without working
            // OpenGL can still simulate)
            const int before = Renderer::contexts_created();
            World world(scene(*urdf));
            Renderer renderer(world);
            world.step(100);
            world.reset();
            world.step(10);
            EXPECT_FALSE(renderer.has_context());
            EXPECT_EQ(Renderer::contexts_created(), before);
            // the first picture makes it, once
            EXPECT_THROW(renderer.render_camera(1), Error);  // no robot 1: refused before any OpenGL
            EXPECT_FALSE(renderer.has_context());
            static_cast<void>(renderer.render_overview());
            static_cast<void>(renderer.render_camera(0, Channels{true, false, false}));
            EXPECT_TRUE(renderer.has_context());
            EXPECT_EQ(Renderer::contexts_created(), before + 1);
        }

    }  // namespace
}  // namespace kestrel::sim
