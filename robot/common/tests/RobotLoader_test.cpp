// SPDX-License-Identifier: MIT
#include "kestrel/robot/RobotLoader.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "kestrel/config/Config.hpp"
#include "kestrel/sim/Renderer.hpp"
#include "kestrel/sim/World.hpp"

namespace kestrel::robot {
    namespace {

        /// The test robot "Stilts": 7 servos, camera `eye`, 320 x 240 lens (tests/data/stilts/robot.yaml).
        const std::filesystem::path STILTS =
            std::filesystem::path(KESTREL_SOURCE_DIR) / "robot/common/tests/data/stilts";

        std::string read_text(const std::filesystem::path& file) {
            std::ifstream in(file);
            std::stringstream s;
            s << in.rdbuf();
            return s.str();
        }

        /// A copy of the Stilts folder in a temporary folder with `from` replaced by `to` in `file`; removed when done.
        struct EditedCopy {
            std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                           ("kestrel_robot_loader_" + std::to_string(::getpid())) / "stilts";

            EditedCopy(const std::string& file, const std::string& from, const std::string& to) {
                std::filesystem::remove_all(folder);
                std::filesystem::create_directories(folder);
                std::filesystem::copy(STILTS, folder, std::filesystem::copy_options::recursive);
                std::string text = read_text(folder / file);
                const auto at    = text.find(from);
                if (at == std::string::npos) {
                    throw std::logic_error(file + " does not contain '" + from + "'");
                }
                text.replace(at, from.size(), to);
                std::ofstream(folder / file) << text;
            }
            ~EditedCopy() { std::filesystem::remove_all(folder.parent_path()); }
            EditedCopy(const EditedCopy&)            = delete;
            EditedCopy& operator=(const EditedCopy&) = delete;
        };

        /// The message of the error load_robot throws for the edited copy ("" when it loads).
        std::string load_error(const std::string& file, const std::string& from, const std::string& to) {
            const EditedCopy copy(file, from, to);
            try {
                load_robot(copy.folder);
            } catch (const config::Error& e) {
                // the folder is a temporary one: report file names relative to it
                std::string what  = e.what();
                const auto prefix = copy.folder.string() + "/";
                for (auto at = what.find(prefix); at != std::string::npos; at = what.find(prefix)) {
                    what.erase(at, prefix.size());
                }
                return what;
            }
            return "";
        }

        TEST(RobotLoader, ReadsAnotherRobotFromItsFolder) {
            const sim::RobotSpec spec = load_robot(STILTS);
            ASSERT_NE(spec.model, nullptr);
            EXPECT_EQ(spec.model->name(), "stilts");
            ASSERT_EQ(spec.servos.size(), 7U);
            // servo order is the file's row order, names and joints as written
            const std::array<std::pair<const char*, const char*>, 7> expected{{{"NECK", "neck_pan"},
                                                                               {"LEFT_HIP", "l_hip"},
                                                                               {"LEFT_KNEE", "l_knee"},
                                                                               {"LEFT_ANKLE", "l_ankle"},
                                                                               {"RIGHT_HIP", "r_hip"},
                                                                               {"RIGHT_KNEE", "r_knee"},
                                                                               {"RIGHT_ANKLE", "r_ankle"}}};
            for (std::size_t i = 0; i < expected.size(); ++i) {
                EXPECT_EQ(spec.servos[i].name, expected[i].first);
                EXPECT_EQ(spec.servos[i].joint, expected[i].second);
                EXPECT_DOUBLE_EQ(spec.servos[i].parameters.kp, 25.0);
                EXPECT_DOUBLE_EQ(spec.servos[i].parameters.force_limit, 6.0);
            }
            EXPECT_DOUBLE_EQ(spec.servos[2].lower, 0.0);
            EXPECT_DOUBLE_EQ(spec.servos[2].upper, 2.0);
            EXPECT_EQ(spec.imu_link, "imu_board");
            EXPECT_EQ(spec.foot_links[0], "l_foot");
            EXPECT_EQ(spec.sole_links[1], "r_sole");
            EXPECT_DOUBLE_EQ(spec.foot_friction, 0.9);
            EXPECT_EQ(spec.camera_link, "eye");
            EXPECT_EQ(spec.lens.width, 320);
            EXPECT_EQ(spec.lens.height, 240);
            EXPECT_NEAR(spec.lens.focal_length, 160.0 / std::tan(std::numbers::pi / 6.0), 1e-9);
            // the resolution follows from the 10-bit encoder
            EXPECT_DOUBLE_EQ(spec.encoder_resolution, 2.0 * std::numbers::pi / 1024.0);
        }

        TEST(RobotLoader, AnotherRobotStandsSensesAndSees) {
            sim::WorldDescription w;
            w.robot = load_robot(STILTS);
            w.robots.push_back({"s_", sim::Team::RED, Eigen::Vector3d(-1.0, 0.0, 0.0), std::vector<double>(7, 0.0)});
            w.ball_position = Eigen::Vector3d(0.0, 0.0, w.ball.radius);  // 1 m in front of it
            sim::World world(w);
            EXPECT_EQ(world.servo_count(), 7);
            world.step(1000);  // 2 s

            // it stands upright on its soles where it was put
            const Eigen::Isometry3d Hft = world.Hft(0);
            EXPECT_GT(Hft.linear()(2, 2), 0.99);
            EXPECT_NEAR(Hft.translation().z(), 0.44, 0.01);
            EXPECT_LT((Hft.translation().head<2>() - Eigen::Vector2d(-1.0, 0.0)).norm(), 0.02);

            // its sensors: 7 joints counted by a 10-bit encoder, gravity, its 3.6 kg on the foot corners
            const sim::RawSensors s = world.read_sensors(0);
            ASSERT_EQ(s.joint_position.size(), 7U);
            const double resolution = 2.0 * std::numbers::pi / 1024.0;
            for (const double q : s.joint_position) {
                EXPECT_NEAR(q / resolution, std::round(q / resolution), 1e-6);
                EXPECT_LT(std::abs(q), 0.05);
            }
            EXPECT_LT((s.accelerometer - Eigen::Vector3d(0.0, 0.0, 9.81)).norm(), 0.2);
            double weight = 0.0;
            for (const double f : s.foot_touch) {
                weight += f;
            }
            // (the world's default noise draws link masses and load-cell gains a few percent off)
            EXPECT_NEAR(weight, 3.6 * 9.81, 0.15 * 3.6 * 9.81);

            // its camera: 320 x 240 from the eye, 0.3 rad down, seeing the ball where the lens puts it
            sim::Renderer renderer(world);
            const sim::CameraFrame frame = renderer.render_camera(0);
            EXPECT_EQ(frame.width, 320);
            EXPECT_EQ(frame.height, 240);
            EXPECT_TRUE(frame.Hfc.isApprox(world.Hfc(0), 1e-9));
            EXPECT_NEAR(frame.Hfc.translation().z(), 0.44 + 0.12 + 0.05, 0.01);
            EXPECT_NEAR(frame.Hfc.linear().col(0).z(), -std::sin(0.3), 0.01);
            const Eigen::Vector3d rBCc = frame.Hfc.inverse() * world.rBFf();
            const auto px              = visualmesh::project_visible(w.robot.lens, {rBCc.x(), rBCc.y(), rBCc.z()});
            ASSERT_TRUE(px.has_value());
            const auto at = static_cast<std::size_t>(std::floor((*px)[1])) * 320U + static_cast<std::size_t>((*px)[0]);
            EXPECT_EQ(static_cast<sim::Label>(frame.labels[at]), sim::Label::BALL);
        }

        TEST(RobotLoader, ErrorsNameTheFileAndTheKey) {
            EXPECT_EQ(load_error("robot.yaml", "imu_link: imu_board", "imu_link: imu_board\nimu: x"),
                      "robot.yaml: imu: unknown key 'imu' (known keys: camera, foot_friction, foot_links, imu_link, "
                      "servos, sole_links, urdf)");
            EXPECT_EQ(load_error("robot.yaml", "imu_link: imu_board", "imu_link: chest"),
                      "robot.yaml: imu_link: 'chest' is not a link of stilts.urdf");
            EXPECT_EQ(load_error("robot.yaml", "[l_sole, r_sole]", "[l_sole, r_foot_base]"),
                      "robot.yaml: sole_links[1]: 'r_foot_base' is not a link of stilts.urdf");
            EXPECT_EQ(load_error("robot.yaml", "urdf: stilts.urdf", "urdf: walker.urdf"),
                      "robot.yaml: urdf: walker.urdf: no such file, expected a URDF file");
            // lib/kinematics' message for a broken URDF (file:line, element) under robot.yaml's urdf key
            const std::string broken =
                load_error("stilts.urdf", "<child link=\"l_shank\"/>", "<child link=\"l_shin\"/>");
            EXPECT_EQ(broken.rfind("robot.yaml: urdf: stilts.urdf:", 0), 0U) << broken;
            EXPECT_NE(broken.find(": joint 'l_knee': child link 'l_shin' does not exist"), std::string::npos) << broken;
            EXPECT_EQ(load_error("servos.yaml", "joint: l_knee", "joint: l_kne"),
                      "servos.yaml: servos[2].joint: 'l_kne' is not a moving joint of stilts.urdf");
            EXPECT_EQ(load_error("servos.yaml", "joint: l_knee", "joint: l_hip"),
                      "servos.yaml: servos[2].joint: 'l_hip' is driven by more than one servo");
            EXPECT_EQ(load_error("servos.yaml",
                                 "LEFT_KNEE,   joint: l_knee,   model: toy-servo",
                                 "LEFT_KNEE,   joint: l_knee,   model: big-servo"),
                      "servos.yaml: servos[2].model: unknown servo model 'big-servo' (models: toy-servo)");
            EXPECT_EQ(load_error("servos.yaml",
                                 "lower: 0.0,  upper: 2.0, mirror: RIGHT_KNEE",
                                 "lower: 0.0,  upper: 2.5, mirror: RIGHT_KNEE"),
                      "servos.yaml: servos[2]: range 0.000000 .. 2.500000 rad lies outside the URDF limits of 'l_knee' "
                      "(0.000000 .. 2.000000)");
            EXPECT_EQ(load_error("servos.yaml", "mirror: RIGHT_HIP", "mirror: RIGHT_HIPS"),
                      "servos.yaml: servos[1].mirror: 'RIGHT_HIPS' is not a servo of this table");
            EXPECT_EQ(load_error("servos.yaml", "kp: 25.0", "kp: -1.0"),
                      "servos.yaml: models.toy-servo.sim.kp: expected 0 .. 10000 N m/rad, got -1");
            EXPECT_EQ(load_error("servos.yaml", "zero_count: 512", "zero_count: 512\n  resolution: 0.01"),
                      "servos.yaml: encoder.resolution: expected 2 pi / counts_per_revolution = 0.0061359231515425647 "
                      "rad, got 0.01");
            EXPECT_EQ(load_error("camera.yaml", "frame: eye", "frame: ear"),
                      "camera.yaml: frame: 'ear' is not a link of stilts.urdf");
            EXPECT_EQ(load_error("camera.yaml", "parent: head", "parent: pelvis"),
                      "camera.yaml: parent: 'eye' is fixed to 'head' in stilts.urdf, not to 'pelvis'");
            EXPECT_EQ(load_error("camera.yaml", "xyz: [0.04, 0.0, 0.05]", "xyz: [0.05, 0.0, 0.05]"),
                      "camera.yaml: pose_in_parent.xyz: stilts.urdf has (0.04, 0, 0.05) m, this file (0.05, 0, 0.05)");
            EXPECT_EQ(load_error("camera.yaml", "focal_length_px: 277.12812921102034", "focal_length_px: 300"),
                      "camera.yaml: lens.focal_length_px: expected (width / 2) / tan(horizontal_fov / 2) = 277.128129 "
                      "px, got 300.000000");
            EXPECT_EQ(
                load_error("camera.yaml", "projection: rectilinear", "projection: pinhole"),
                "camera.yaml: lens.projection: expected one of rectilinear, equidistant, equisolid, got 'pinhole'");
        }

        TEST(RobotLoader, TheFilesFollowTheConfigurationRules) {
            // every key the loader reads is given; the few optional ones are declared in the loader
            EXPECT_EQ(load_error("robot.yaml", "foot_friction: 0.9", ""),
                      "robot.yaml: foot_friction: missing; expected a number");
            EXPECT_EQ(load_error("servos.yaml", "zero_count: 512", "zero_count:"),
                      "servos.yaml: encoder.zero_count: no value; expected an integer");
            EXPECT_EQ(load_error("servos.yaml", "zero_count: 512", "zero_count: 0512"),
                      "servos.yaml: encoder.zero_count: expected a decimal integer (digits with an optional '-', no "
                      "leading zero, '+' or base prefix), got '0512'");
            EXPECT_EQ(load_error("servos.yaml", "zero_count: 512", "zero_count: 512\n  zero_count: 100"),
                      "servos.yaml: encoder.zero_count: given twice (lines 5 and 6); each key may appear once");
            // lens sizes are checked as integers in range before any use: no double-to-int cast in the message
            EXPECT_EQ(load_error("camera.yaml", "width: 320 ", "width: 1e10 "),
                      "camera.yaml: lens.width: expected a decimal integer (px) (digits with an optional '-', no "
                      "leading zero, '+' or base prefix), got '1e10'");
            EXPECT_EQ(load_error("camera.yaml", "width: 320 ", "width: 3000000000 "),
                      "camera.yaml: lens.width: expected an integer that fits its type, got 3000000000");
            EXPECT_EQ(load_error("camera.yaml", "height: 240 ", "height: 100000 "),
                      "camera.yaml: lens.height: expected 16 .. 4096 px, got 100000");
            EXPECT_EQ(load_error("camera.yaml", "lens:", "? [lens]\n:"),
                      "camera.yaml: at line 8, column 3: a key must be a plain name, got a sequence");
        }

        TEST(RobotLoader, AFolderAsAFileIsNamed) {
            const EditedCopy copy("robot.yaml", "servos: servos.yaml", "servos: .");
            try {
                load_robot(copy.folder);
                FAIL() << "a folder read as servos.yaml";
            } catch (const config::Error& e) {
                EXPECT_EQ(std::string(e.what()),
                          (copy.folder / ".").string() + ": is a directory, expected a YAML file");
            }
        }

        TEST(RobotLoader, AMissingFolderNamesRobotYaml) {
            try {
                load_robot("/nonexistent/robot");
                FAIL();
            } catch (const config::Error& e) {
                EXPECT_NE(std::string(e.what()).find("/nonexistent/robot/robot.yaml"), std::string::npos) << e.what();
            }
        }

    }  // namespace
}  // namespace kestrel::robot
