// SPDX-License-Identifier: MIT
#include "kestrel/sim/Mjcf.hpp"

#include <cstring>
#include <memory>
#include <regex>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "TestRobot.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/sim/Error.hpp"

namespace kestrel::sim {
    namespace {

        int count(const std::string& text, const std::string& what) {
            int n = 0;
            for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) {
                ++n;
            }
            return n;
        }

        // the texel's RGB at field point (x, y)
        std::array<int, 3> texel(const std::vector<std::uint8_t>& tex, const field::FieldModel& m, double x, double y) {
            int w = 0;
            std::memcpy(&w, tex.data(), 4);
            const Eigen::Vector2d half = m.ground_half_extents();
            const auto col             = static_cast<std::size_t>((x + half.x()) / FIELD_TEXEL);
            const auto row             = static_cast<std::size_t>((half.y() - y) / FIELD_TEXEL);
            const std::size_t i        = 8 + 3 * (row * static_cast<std::size_t>(w) + col);
            return {tex[i], tex[i + 1], tex[i + 2]};
        }

        TEST(Mjcf, FieldTexturePaintsTheLineModel) {
            const field::FieldModel m{field::FieldDescription{}};
            const auto tex = field_texture(m);
            int w = 0, h = 0;
            std::memcpy(&w, tex.data(), 4);
            std::memcpy(&h, tex.data() + 4, 4);
            EXPECT_EQ(w, 1100);  // (9 + 2) m at 1 cm
            EXPECT_EQ(h, 800);
            EXPECT_EQ(tex.size(), 8U + 3U * 1100U * 800U);
            // on lines: white; between lines: grass green
            EXPECT_EQ(texel(tex, m, 2.005, 3.005)[0], 245);   // touch line
            EXPECT_EQ(texel(tex, m, 0.005, 0.755)[0], 245);   // centre circle
            EXPECT_EQ(texel(tex, m, -3.005, 0.005)[0], 245);  // penalty mark
            EXPECT_EQ(texel(tex, m, 2.005, 2.005)[0], 34);    // grass
            EXPECT_EQ(texel(tex, m, 2.005, 2.005)[1], 110);
            EXPECT_EQ(texel(tex, m, 5.205, 3.605)[1], 110);  // border strip
        }

        TEST(Mjcf, EmptyWorldHasGoalsAndBall) {
            const std::string xml = build_mjcf(WorldDescription{});
            EXPECT_EQ(count(xml, "<geom name=\"goal_post_"), 4);
            EXPECT_EQ(count(xml, "<geom name=\"net_"), 8);
            EXPECT_EQ(count(xml, "<freejoint"), 1);  // the ball
            EXPECT_EQ(xml.find("<actuator>"), std::string::npos);
        }

        TEST(Mjcf, RobotsGetPrefixesServosAndSensors) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            WorldDescription w;
            w.robot = nugus_robot(urdf);
            w.robots.push_back({"red1_", Team::RED, Eigen::Vector3d::Zero(), {}});
            w.robots.push_back({"blue1_", Team::BLUE, Eigen::Vector3d(1, 0, 0), {}});
            const std::string xml = build_mjcf(w);
            EXPECT_EQ(count(xml, "<general name=\"red1_"), 20);
            EXPECT_EQ(count(xml, "<general name=\"blue1_"), 20);
            EXPECT_EQ(count(xml, "<touch name=\"blue1_"), 8);
            EXPECT_EQ(count(xml, "<camera name=\"red1_camera\""), 1);
            EXPECT_EQ(count(xml, "<accelerometer name=\"blue1_accelerometer\""), 1);
            // hip pitch: the XH540's mjlab PD gains and effort limit
            EXPECT_NE(xml.find("<general name=\"red1_R_HIP_PITCH\" joint=\"red1_right_hip_pitch\" gainprm=\"56.049999"),
                      std::string::npos);
            // every robot is its own contact class: it never collides with itself
            EXPECT_NE(xml.find("contype=\"8\" conaffinity=\"23\""), std::string::npos);
            EXPECT_NE(xml.find("contype=\"16\" conaffinity=\"15\""), std::string::npos);
        }

        TEST(Mjcf, BadWorldsAreRefusedWithTheCause) {
            WorldDescription w;
            w.timestep = 0.0;
            EXPECT_THROW(build_mjcf(w), Error);
            w                  = WorldDescription{};
            w.field.goal.width = 7.0;
            EXPECT_THROW(build_mjcf(w), field::InvalidField);
            w = WorldDescription{};
            w.robots.push_back({"a_", Team::RED, Eigen::Vector3d::Zero(), {}});
            try {
                build_mjcf(w);
                FAIL() << "a robot without a spec was accepted";
            } catch (const Error& e) {
                EXPECT_STREQ(e.what(), "world.robot: the robot has no servos (was a RobotSpec loaded?)");
            }
        }

        TEST(Mjcf, JointsWithoutAHingeAreRefused) {
            // the model reads prismatic joints, but a robot body chain in MJCF gets hinges only
            WorldDescription w;
            w.robot.model = std::make_shared<const kinematics::RobotModel>(kinematics::parse_urdf_string(
                R"(<robot name="slider"><link name="torso"/><link name="foot"/><link name="sole"/>
                <joint name="slide" type="prismatic"><parent link="torso"/><child link="foot"/>
                <limit lower="0" upper="0.1"/></joint>
                <joint name="sole_joint" type="fixed"><parent link="foot"/><child link="sole"/></joint></robot>)",
                "slider.urdf"));
            w.robot.servos.push_back({"S", "slide", {}, 0.0, 0.1});
            w.robot.imu_link    = "torso";
            w.robot.camera_link = "torso";
            w.robot.foot_links  = {"foot", "foot"};
            w.robot.sole_links  = {"sole", "sole"};
            w.robots.push_back({"a_", Team::RED, Eigen::Vector3d::Zero(), {}});
            try {
                build_mjcf(w);
                FAIL() << "a prismatic joint was accepted";
            } catch (const Error& e) {
                EXPECT_STREQ(e.what(),
                             "slider.urdf: joint 'slide' is prismatic; the simulator builds revolute, continuous and "
                             "fixed joints only");
            }
            w.robot.model = nullptr;
            EXPECT_THROW(build_mjcf(w), Error);
        }

        TEST(Mjcf, DuplicatePrefixIsRefused) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            WorldDescription w;
            w.robot = nugus_robot(urdf);
            w.robots.push_back({"r_", Team::RED, Eigen::Vector3d::Zero(), {}});
            w.robots.push_back({"r_", Team::BLUE, Eigen::Vector3d::Zero(), {}});
            EXPECT_THROW(build_mjcf(w), Error);
            w.robots.pop_back();
            w.robot.lens.projection = visualmesh::Projection::EQUIDISTANT;
            EXPECT_THROW(build_mjcf(w), Error);
        }

    }  // namespace
}  // namespace kestrel::sim
