// SPDX-License-Identifier: MIT
#include "Simulator.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Lockstep.hpp"
#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/framework/LogLevel.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/nugus/SimRobot.hpp"

namespace kestrel::module::platform {
    namespace {

        using namespace std::chrono_literals;
        using message::input::SensorsHistory;
        using message::platform::CameraGroundTruth;
        using message::platform::GroundTruth;
        using message::platform::Image;
        using message::platform::RawSensors;
        using message::platform::ServoTargets;

        // records what the platform emits and, from 0.2 s on, turns the head to 0.6 rad (or makes every servo limp)
        class Controller : public Reactor {
        public:
            Controller(Environment env, bool limp) : Reactor(std::move(env)) {
                on<Trigger<RawSensors>>().then([this, limp](const RawSensors& s) {
                    sensors.push_back(s);
                    if (s.timestamp >= Clock::time_point(200ms) && !sent) {
                        auto targets  = std::make_unique<ServoTargets>();
                        targets->time = s.timestamp;
                        if (limp) {
                            for (int id = 0; id < 20; ++id) {
                                targets->targets.push_back({id, 0.0, 1.0, false});
                            }
                        } else {
                            targets->targets.push_back({18, 0.6, 1.0, true});
                        }
                        emit(std::move(targets));
                        sent = true;
                    }
                });
                on<Trigger<Image>>().then([this](const Image& i) { images.push_back(i); });
                on<Trigger<GroundTruth>>().then([this](const GroundTruth& g) { truth.push_back(g); });
                on<Trigger<CameraGroundTruth>>().then(
                    [this](const CameraGroundTruth& g) { camera_truth.push_back(g); });
            }
            std::vector<RawSensors> sensors;
            std::vector<Image> images;
            std::vector<GroundTruth> truth;
            std::vector<CameraGroundTruth> camera_truth;
            bool sent = false;
        };

        struct Run {
            std::unique_ptr<sim::World> world;
            std::unique_ptr<sim::Renderer> renderer;
            std::unique_ptr<PowerPlant> plant;
            Controller* controller = nullptr;
        };

        /// `config_path`: the configuration search path (the first folder holding Simulator.yaml is its root)
        Run start(const std::vector<std::filesystem::path>& config_path, bool limp, bool camera) {
            sim::WorldDescription w;
            w.robot = nugus::sim_robot();
            w.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(-1.0, 0.0, 0.0), nugus::stand_pose()});
            w.ball_position = Eigen::Vector3d(0.0, 0.0, w.ball.radius);
            Run r;
            r.world    = std::make_unique<sim::World>(w);
            r.renderer = camera ? std::make_unique<sim::Renderer>(*r.world) : nullptr;
            r.plant    = std::make_unique<PowerPlant>(PowerPlant::stepped());
            r.plant->extension<ConfigurationService>().set_search_path(config_path);
            r.controller = &r.plant->install<Controller>(limp);
            r.plant->install<Simulator>(*r.world, 0, r.renderer.get());
            r.plant->start();
            return r;
        }

        const std::filesystem::path CONFIG =
            std::filesystem::path(KESTREL_SOURCE_DIR) / "module/platform/Simulator/config";

        TEST(Simulator, SensorsAndImagesAtTheirRatesOnPhysicsTime) {
            auto r = start({CONFIG}, false, true);
            Lockstep lockstep(*r.world);
            lockstep.add(*r.plant);
            lockstep.run_for(1.0);
            lockstep.step();  // the plant sees t = 1 s
            const auto& sensors = r.controller->sensors;
            ASSERT_EQ(sensors.size(), 100U);
            for (std::size_t k = 0; k < sensors.size(); ++k) {
                EXPECT_EQ(sensors[k].timestamp, Clock::time_point(10ms * static_cast<int>(k + 1)));
                EXPECT_EQ(sensors[k].joint_position.size(), 20U);
            }
            EXPECT_EQ(r.controller->truth.size(), 100U);
            // 30 Hz camera over one second
            const auto& images = r.controller->images;
            ASSERT_GE(images.size(), 29U);
            ASSERT_LE(images.size(), 30U);
            const Image& last = images.back();
            EXPECT_EQ(last.width, 640);
            EXPECT_EQ(last.rgb.size(), 640U * 480U * 3U);
            EXPECT_EQ(last.lens.focal_length, r.world->description().robot.lens.focal_length);
            // no odometry in this plant: the image cannot say where the camera is in the world
            EXPECT_FALSE(last.Hcw.has_value());
            // the truth behind each image comes apart, with no labels or depth unless asked for
            ASSERT_EQ(r.controller->camera_truth.size(), images.size());
            const CameraGroundTruth& seen = r.controller->camera_truth.back();
            EXPECT_EQ(seen.timestamp, last.timestamp);
            EXPECT_TRUE(seen.labels.empty());
            EXPECT_TRUE(seen.depth.empty());
            // the camera pose at exposure from the encoders: the true torso pose times Htc is the true camera pose
            // up to the encoders' noise, play and quantisation (a few mrad)
            const auto truth_at = std::find_if(r.controller->truth.begin(),
                                               r.controller->truth.end(),
                                               [&](const GroundTruth& g) { return g.timestamp == last.timestamp; });
            ASSERT_NE(truth_at, r.controller->truth.end()) << "the last image and sensor reading are both at 1 s";
            const Eigen::Isometry3d Hfc = truth_at->Hft * last.Htc;
            EXPECT_LT((Hfc.translation() - seen.Hfc.translation()).norm(), 0.005);
            EXPECT_LT(Eigen::AngleAxisd(Hfc.linear().transpose() * seen.Hfc.linear()).angle(), 0.01);
            EXPECT_FALSE(Hfc.isApprox(seen.Hfc, 1e-9)) << "an exact pose can only have come from the truth";
            EXPECT_GT(last.Htc.translation().z(), 0.25);  // the head camera is above the torso origin
        }

        // a stand-in odometry: the world frame is the torso frame moved by a fixed pose, reported every reading
        class FixedOdometry : public Reactor {
        public:
            explicit FixedOdometry(Environment env) : Reactor(std::move(env)) {
                on<Trigger<RawSensors>>().then([this](const RawSensors& raw) {
                    samples_.push_back({raw.timestamp, HTW});
                    auto history     = std::make_unique<SensorsHistory>();
                    history->samples = samples_;
                    emit(std::move(history));
                });
            }
            static inline const Eigen::Isometry3d HTW =
                Eigen::Translation3d(0.1, -0.2, -0.45) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());

        private:
            std::vector<SensorsHistory::Sample> samples_;
        };

        TEST(Simulator, ImagesCarryTheCameraPoseFromTheOdometryAtExposure) {
            auto r = start({CONFIG}, false, true);
            r.plant->install<FixedOdometry>();
            Lockstep lockstep(*r.world);
            lockstep.add(*r.plant);
            lockstep.run_for(0.5);
            const auto& images = r.controller->images;
            ASSERT_GE(images.size(), 10U);
            for (const Image& image : images) {
                ASSERT_TRUE(image.Hcw.has_value()) << "at " << image.timestamp.time_since_epoch().count();
                EXPECT_TRUE(image.Hcw->isApprox(image.Htc.inverse() * FixedOdometry::HTW, 1e-12));
            }
        }

        // a renderer that cannot render (here: one made for a world without this robot, as a missing OpenGL driver
        // would fail it) darkens the camera once, with an error, and the physics and sensors carry on
        TEST(Simulator, ACameraThatCannotRenderLeavesThePhysicsRunning) {
            sim::WorldDescription two;
            two.robot = nugus::sim_robot();
            two.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(-1.0, 0.0, 0.0), nugus::stand_pose()});
            two.robots.push_back({"red2_", sim::Team::RED, Eigen::Vector3d(-1.0, 1.0, 0.0), nugus::stand_pose()});
            sim::WorldDescription one = two;
            one.robots.pop_back();
            sim::World world(two);
            sim::World other(one);
            sim::Renderer cannot_render_robot_1(other);
            PowerPlant plant(PowerPlant::stepped());
            plant.extension<ConfigurationService>().set_search_path({CONFIG});
            std::vector<std::string> errors;
            auto& controller = plant.install<Controller>(false);
            plant.install<Simulator>(world, 1, &cannot_render_robot_1);
            class Errors : public Reactor {
            public:
                Errors(Environment env, std::vector<std::string>& out) : Reactor(std::move(env)) {
                    on<Trigger<LogMessage>>().then([&out](const LogMessage& m) {
                        if (m.level >= ERROR) {
                            out.push_back(m.text);
                        }
                    });
                }
            };
            plant.install<Errors>(errors);
            plant.start();
            Lockstep lockstep(world);
            lockstep.add(plant);
            lockstep.run_for(0.5);
            EXPECT_GE(controller.sensors.size(), 49U);
            EXPECT_TRUE(controller.images.empty());
            ASSERT_EQ(errors.size(), 1U) << ::testing::PrintToString(errors);
            EXPECT_NE(errors[0].find("the head camera cannot render"), std::string::npos) << errors[0];
        }

        TEST(Simulator, ServoTargetsMoveTheRobot) {
            auto r = start({CONFIG}, false, false);
            Lockstep lockstep(*r.world);
            lockstep.add(*r.plant);
            lockstep.run_for(1.5);
            EXPECT_TRUE(r.controller->sent);
            EXPECT_NEAR(r.controller->sensors.back().joint_position[18], 0.6, 0.03);
            EXPECT_NEAR(r.controller->sensors.front().joint_position[18], 0.0, 0.01);
            EXPECT_GT(r.controller->truth.back().Hft.translation().z(), 0.4);  // still standing
        }

        TEST(Simulator, AnInjectedFaultReachesTheServoAndTheReadings) {
            auto r = start({CONFIG}, false, false);
            // the head yaw stops answering at 0.1 s, before the controller turns it (0.2 s); servo 25 does not exist
            auto silent   = std::make_unique<message::platform::InjectServoFault>();
            silent->servo = 18;
            silent->kind  = message::platform::InjectServoFault::Kind::NO_ANSWER;
            silent->at    = Clock::time_point(100ms);
            r.plant->emit(std::move(silent));
            auto nobody   = std::make_unique<message::platform::InjectServoFault>();
            nobody->servo = 25;
            nobody->kind  = message::platform::InjectServoFault::Kind::TORQUE_OFF;
            r.plant->emit(std::move(nobody));
            Lockstep lockstep(*r.world);
            lockstep.add(*r.plant);
            lockstep.run_for(1.0);
            const auto& sensors = r.controller->sensors;
            ASSERT_EQ(sensors.size(), 99U);  // 0.01 .. 0.99 s
            ASSERT_EQ(sensors.back().servo_status.size(), 20U);
            // answering until 0.09 s, then a timeout at every read from 0.1 s on, the last answer repeated
            EXPECT_EQ(sensors[8].servo_status[18].missed, 0);
            EXPECT_EQ(sensors.back().servo_status[18].missed, 90);
            EXPECT_EQ(sensors.back().joint_position[18], sensors[8].joint_position[18]);
            EXPECT_EQ(sensors.back().servo_status[19].missed, 0);
            EXPECT_DOUBLE_EQ(sensors.back().servo_status[19].temperature_celsius, 40.0);
            // the 0.6 rad goal never reached the servo: the head did not turn
            EXPECT_NEAR(r.world->joint_positions(0)[18], 0.0, 0.02);
        }

        TEST(Simulator, TorqueOffFalls) {
            auto r = start({CONFIG}, true, false);
            Lockstep lockstep(*r.world);
            lockstep.add(*r.plant);
            lockstep.run_for(3.0);
            EXPECT_LT(r.controller->truth.back().Hft.translation().z(), 0.3);
        }

        TEST(Simulator, RunsAreReproducible) {
            auto a = start({CONFIG}, false, false);
            auto b = start({CONFIG}, false, false);
            for (auto* r : {&a, &b}) {
                Lockstep lockstep(*r->world);
                lockstep.add(*r->plant);
                lockstep.run_for(0.8);
            }
            ASSERT_EQ(a.controller->sensors.size(), b.controller->sensors.size());
            for (std::size_t k = 0; k < a.controller->sensors.size(); ++k) {
                EXPECT_EQ(a.controller->sensors[k].joint_position, b.controller->sensors[k].joint_position);
                EXPECT_EQ(a.controller->sensors[k].accelerometer, b.controller->sensors[k].accelerometer);
            }
        }

        TEST(Simulator, BadConfigNamesFileAndKey) {
            const auto dir = std::filesystem::temp_directory_path() / "kestrel_simulator_config_test";
            std::filesystem::create_directories(dir);
            std::ofstream(dir / "Simulator.yaml") << "sensor_period: 5\n";
            try {
                // the bad file comes first on the search path, so it is read instead of the module's own
                start({dir, CONFIG}, false, false);
                FAIL() << "a 5 s sensor period was accepted";
            } catch (const config::Error& e) {
                EXPECT_NE(std::string(e.what()).find("sensor_period"), std::string::npos) << e.what();
            }
            std::filesystem::remove_all(dir);
        }

    }  // namespace
}  // namespace kestrel::module::platform
