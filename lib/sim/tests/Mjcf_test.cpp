// SPDX-License-Identifier: MIT
#include "kestrel/sim/Mjcf.hpp"

#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <regex>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "TestRobot.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/sim/Error.hpp"
#include "kestrel/sim/World.hpp"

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

        // the NUgus with `n` more small links under its torso: a chain (each below the last) or all on the torso
        RobotSpec with_extra_links(const std::filesystem::path& urdf, int n, bool chain) {
            RobotSpec spec                      = nugus_robot(urdf);
            std::vector<kinematics::Link> links = spec.model->links();
            int parent                          = 0;
            for (int i = 0; i < n; ++i) {
                kinematics::Link l;
                l.name       = "extra" + std::to_string(i);
                l.joint_name = "extra_joint" + std::to_string(i);
                l.parent     = chain ? parent : 0;
                l.joint_type = kinematics::JointType::FIXED;
                l.rJPp       = Eigen::Vector3d(0.0, 0.0, 0.001);
                links.push_back(l);
                parent = static_cast<int>(links.size()) - 1;
            }
            spec.model = std::make_shared<const kinematics::RobotModel>("extra", links, "extra.urdf");
            return spec;
        }

        std::string error_of(const WorldDescription& w) {
            try {
                build_mjcf(w);
            } catch (const std::exception& e) {
                return e.what();
            }
            return "";
        }

        TEST(Mjcf, QuotesAndMarkupInNamesAreEscaped) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            WorldDescription w;
            w.robot = nugus_robot(urdf);
            for (const std::string prefix : {"r\"1_", "<b>_", "a&b_", "it's_", "x\"/><geom name=\"y_"}) {
                w.robots.push_back({prefix, Team::RED, Eigen::Vector3d::Zero(), {}});
                const std::string xml = build_mjcf(w);
                w.robots.clear();
                // MuJoCo reads it back with the names as they were
                char error[1000] = "";
                mjVFS vfs;
                mj_defaultVFS(&vfs);
                const auto tex = field_texture(field::FieldModel(w.field));
                ASSERT_EQ(mj_makeEmptyFileVFS(&vfs, "w.xml", static_cast<int>(xml.size())), 0);
                std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "w.xml")], xml.data(), xml.size());
                ASSERT_EQ(mj_makeEmptyFileVFS(&vfs, FIELD_TEXTURE_FILE, static_cast<int>(tex.size())), 0);
                std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, FIELD_TEXTURE_FILE)], tex.data(), tex.size());
                mjModel* m = mj_loadXML("w.xml", &vfs, error, sizeof(error));
                mj_deleteVFS(&vfs);
                ASSERT_NE(m, nullptr) << prefix << ": " << error;
                EXPECT_GE(mj_name2id(m, mjOBJ_JOINT, (prefix + "root").c_str()), 0) << prefix;
                EXPECT_GE(mj_name2id(m, mjOBJ_ACTUATOR, (prefix + "R_KNEE").c_str()), 0) << prefix;
                EXPECT_GE(mj_name2id(m, mjOBJ_SENSOR, (prefix + "gyro").c_str()), 0) << prefix;
                EXPECT_EQ(m->nu, 20) << prefix;
                mj_deleteModel(m);
            }
        }

        TEST(Mjcf, ControlCharactersInNamesAreRefused) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            WorldDescription w;
            w.robot = nugus_robot(urdf);
            for (const std::string& prefix : {std::string("a\nb_"), std::string("tab\t_"), std::string("z\x7f_")}) {
                w.robots               = {{prefix, Team::RED, Eigen::Vector3d::Zero(), {}}};
                const std::string what = error_of(w);
                EXPECT_NE(what.find("world.robots[0].prefix"), std::string::npos) << what;
                EXPECT_NE(what.find("control characters"), std::string::npos) << what;
            }
            w.robots               = {{"r_", Team::RED, Eigen::Vector3d::Zero(), {}}};
            w.robot.servos[4].name = "BAD\x01";
            const std::string what = error_of(w);
            EXPECT_NE(what.find("servo 'BAD\\x01'"), std::string::npos) << what;
        }

        TEST(Mjcf, RobotsTooLargeForMuJoCoAreRefusedAndTheLargestAllowedBuilds) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            WorldDescription w;
            w.robots = {{"r_", Team::RED, Eigen::Vector3d(1.0, 1.0, 0.0), {}}};
            // deeper than MuJoCo's XML reader nests
            w.robot          = with_extra_links(urdf, MAX_ROBOT_DEPTH + 1, true);
            std::string what = error_of(w);
            EXPECT_NE(what.find("extra.urdf: link 'extra64' is 65 joints below the root"), std::string::npos) << what;
            // more links than allowed
            w.robot = with_extra_links(urdf, MAX_ROBOT_LINKS, false);
            what    = error_of(w);
            EXPECT_NE(what.find("extra.urdf: "), std::string::npos) << what;
            EXPECT_NE(what.find("at most 256"), std::string::npos) << what;
            // the deepest robot allowed compiles (MuJoCo's XML reader takes it)
            w.robot = with_extra_links(urdf, MAX_ROBOT_DEPTH, true);
            w.noise = NoiseDescription::perfect();
            EXPECT_NO_THROW(World{w});
            // more robots than contact bits
            w.robot = nugus_robot(urdf);
            w.robots.clear();
            for (int i = 0; i <= MAX_ROBOTS; ++i) {
                w.robots.push_back({"r" + std::to_string(i) + "_", Team::RED, Eigen::Vector3d(0.0, i, 0.0), {}});
            }
            EXPECT_NE(error_of(w).find("at most 16 robots, got 17"), std::string::npos) << error_of(w);
        }

        TEST(Mjcf, UnboundedSizesAndNonFiniteValuesAreRefused) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            const double nan = std::numeric_limits<double>::quiet_NaN();
            WorldDescription base;
            base.robot  = nugus_robot(urdf);
            base.robots = {{"r_", Team::RED, Eigen::Vector3d::Zero(), {}}};
            std::vector<std::pair<std::function<void(WorldDescription&)>, std::string>> cases{
                {[](auto& w) { w.overview_width = 0; }, "overview_width x overview_height"},
                {[](auto& w) { w.overview_height = 100000; }, "expected 1 to 4096 px each, got 1280 x 100000"},
                {[](auto& w) { w.overview_width = -5; }, "got -5 x 720"},
                {[](auto& w) { w.robot.lens = visualmesh::rectilinear_lens(20000, 480, 1.5); }, "world.robot.lens"},
                {[&](auto& w) { w.ball_position.x() = nan; }, "world.ball_position"},
                {[&](auto& w) { w.robots[0].pose.z() = nan; }, "world.robots[r_].pose"},
                {[&](auto& w) { w.robot.servos[2].parameters.kp = nan; }, "servo R_SHOULDER_ROLL"},
                {[](auto& w) { w.robot.servos[2].upper = std::numeric_limits<double>::infinity(); }, "must be finite"},
                {[](auto& w) { w.solver_iterations = 0; }, "world.solver_iterations"},
                {[](auto& w) { w.solver_iterations = 1000000; }, "world.solver_iterations"},
                {[](auto& w) { w.timestep = 1.0; }, "world.timestep"},
            };
            for (const auto& [change, expected] : cases) {
                WorldDescription w = base;
                change(w);
                const std::string what = error_of(w);
                EXPECT_NE(what.find(expected), std::string::npos) << "'" << what << "' lacks '" << expected << "'";
            }
        }

        TEST(Mjcf, AHugeFieldGetsABoundedTexture) {
            // 1000 x 600 m at 1 cm texels would be 18 GB; the texture stays within its bounds instead
            field::FieldDescription f;
            f.length = 1000.0;
            f.width  = 600.0;
            const field::FieldModel m(f);
            const double texel = field_texel(m);
            EXPECT_GT(texel, FIELD_TEXEL);
            const auto tex = field_texture(m);
            int w = 0, h = 0;
            std::memcpy(&w, tex.data(), 4);
            std::memcpy(&h, tex.data() + 4, 4);
            EXPECT_LE(w, MAX_FIELD_TEXTURE_SIDE);
            EXPECT_LE(h, MAX_FIELD_TEXTURE_SIDE);
            EXPECT_LE(static_cast<long>(w) * h, MAX_FIELD_TEXELS);
            EXPECT_EQ(tex.size(), 8U + 3U * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
            EXPECT_LE(tex.size(), 8U + 3U * static_cast<std::size_t>(MAX_FIELD_TEXELS));
            // the standard field keeps its 1 cm texels
            EXPECT_EQ(field_texel(field::FieldModel(field::FieldDescription{})), FIELD_TEXEL);
        }

    }  // namespace
}  // namespace kestrel::sim
