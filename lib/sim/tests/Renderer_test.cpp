// SPDX-License-Identifier: MIT
#include "kestrel/sim/Renderer.hpp"

#include <gtest/gtest.h>

#include "TestRobot.hpp"
#include "kestrel/sim/Png.hpp"

namespace kestrel::sim {
    namespace {
        TEST(Renderer, Picture) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            WorldDescription w;
            w.robot = nugus_robot(urdf);
            w.robots.push_back({"red1_", Team::RED, Eigen::Vector3d(-1.0, 0.5, 0.0), nugus_stand_pose()});
            w.robots.push_back({"blue1_", Team::BLUE, Eigen::Vector3d(1.0, -0.5, 3.0), nugus_stand_pose()});
            w.ball_position = Eigen::Vector3d(0.0, 0.2, w.ball.radius);
            World world(w);
            Renderer renderer(world);
            auto f = renderer.render_camera(0);
            write_png("/tmp/simexp/rgb.png", f.width, f.height, 3, f.rgb);
            write_png("/tmp/simexp/labels.png", f.width, f.height, 3, colour_labels(f));
            auto o = renderer.render_overview();
            write_png("/tmp/simexp/overview.png", o.width, o.height, 3, o.rgb);
        }
    }  // namespace
}  // namespace kestrel::sim
