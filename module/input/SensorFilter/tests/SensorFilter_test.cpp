// SPDX-License-Identifier: MIT
#include "SensorFilter.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "Lockstep.hpp"
#include "Simulator.hpp"
#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/math/Rotation.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/nugus/SimRobot.hpp"

namespace kestrel::module::input {
    namespace {

        using namespace std::chrono_literals;
        using message::behaviour::Stability;
        using message::input::Sensors;
        using message::input::SensorsHistory;

        class Recorder : public Reactor {
        public:
            explicit Recorder(Environment env) : Reactor(std::move(env)) {
                on<Trigger<Sensors>>().then([this](const Sensors& s) { sensors.push_back(s); });
                on<Trigger<SensorsHistory>>().then([this](const SensorsHistory& h) { history = h; });
                on<Trigger<Stability>>().then([this](const Stability& s) { stability.push_back(s); });
                // the test's own judge: the simulator's truth at each reading
                on<Trigger<message::platform::GroundTruth>>().then(
                    [this](const message::platform::GroundTruth& g) { truth = g; });
            }
            std::vector<Sensors> sensors;
            message::platform::GroundTruth truth;
            SensorsHistory history;
            std::vector<Stability> stability;
        };

        struct Run {
            std::unique_ptr<sim::World> world;
            std::unique_ptr<PowerPlant> plant;
            Recorder* recorder = nullptr;
        };

        // the NUgus standing, with the realistic sensor noise and robot variation of `seed`
        Run start(std::uint64_t seed) {
            sim::WorldDescription w;
            w.seed  = seed;
            w.robot = nugus::sim_robot();
            w.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(-1.0, 0.0, 0.0), nugus::stand_pose()});
            Run r;
            r.world = std::make_unique<sim::World>(w);
            r.plant = std::make_unique<PowerPlant>(PowerPlant::stepped());
            // each module's default layer from its own folder (a missing one is an error, not built-in values)
            const std::filesystem::path source(KESTREL_SOURCE_DIR);
            auto& configuration = r.plant->extension<ConfigurationService>();
            configuration.set_layers(ConfigurationLayers{{}, "", "", "", 200ms});
            configuration.set_search_path(
                {source / "module/input/SensorFilter/config", source / "module/platform/Simulator/config"});
            r.recorder = &r.plant->install<Recorder>();
            r.plant->install<SensorFilter>();
            r.plant->install<platform::Simulator>(*r.world, 0, nullptr);
            r.plant->start();
            return r;
        }

        TEST(SensorFilter, StandingRobotHasBothFeetDownAndTheTrueAttitude) {
            std::vector<double> roll_errors;
            for (const std::uint64_t seed : {11U, 12U}) {
                auto r = start(seed);
                platform::Lockstep lockstep(*r.world);
                lockstep.add(*r.plant);
                lockstep.run_for(1.5);
                const auto& sensors = r.recorder->sensors;
                ASSERT_GE(sensors.size(), 149U);
                const Sensors& last = sensors.back();
                EXPECT_TRUE(last.feet[0].down);
                EXPECT_TRUE(last.feet[1].down);
                EXPECT_EQ(last.planted_phase, message::input::PlantedPhase::DOUBLE);
                // roll and pitch against the simulator, the torso height above the soles against the true height;
                // a 2-sigma gyro bias (0.01 rad/s) against the standing Mahony gain (0.8/s) holds the attitude about
                // 0.0125 rad off until the bias integral has learnt it, and the accelerometer's bias adds 0.005 rad
                const Eigen::Isometry3d& Hft = r.recorder->truth.Hft;
                ASSERT_EQ(r.recorder->truth.timestamp, last.timestamp);
                const Eigen::Vector3d truth = math::rotation_to_rpy(Hft.linear());
                const Eigen::Vector3d est   = math::rotation_to_rpy(last.Htw.inverse().linear());
                EXPECT_NEAR(est.x(), truth.x(), 0.03) << "seed " << seed;
                EXPECT_NEAR(est.y(), truth.y(), 0.03) << "seed " << seed;
                EXPECT_NEAR(last.Htw.inverse().translation().z(), Hft.translation().z(), 0.01) << "seed " << seed;
                roll_errors.push_back(est.x() - truth.x());
                // standing still on both feet, measured: STANDING, announced once
                EXPECT_EQ(last.stability, Stability::STANDING) << "seed " << seed;
                ASSERT_EQ(r.recorder->stability.size(), 1U) << "seed " << seed;
                EXPECT_EQ(r.recorder->stability.front(), Stability::STANDING);
                if (seed != 11U) {
                    continue;
                }
                // history: the newest sample is the latest odometry, and an in-between time interpolates
                ASSERT_EQ(r.recorder->history.samples.size(), 100U);
                EXPECT_TRUE(r.recorder->history.Htw_at(last.timestamp)->isApprox(last.Htw));
                EXPECT_TRUE(r.recorder->history.Htw_at(last.timestamp - 15ms).has_value());
                EXPECT_FALSE(r.recorder->history.Htw_at(last.timestamp + 1ms).has_value());
            }
            // the seeds are different robots with different sensors: the estimates differ
            ASSERT_EQ(roll_errors.size(), 2U);
            EXPECT_NE(roll_errors[0], roll_errors[1]);
        }

        TEST(SensorFilter, StandingIsMeasuredAgainOnlyOnceTheRobotIsUpAndStill) {
            auto r = start(13);
            platform::Lockstep lockstep(*r.world);
            lockstep.add(*r.plant);
            lockstep.run_for(1.0);
            ASSERT_EQ(r.recorder->sensors.back().stability, Stability::STANDING);
            // laid on its back: FALLEN, and lying still is never STANDING
            Eigen::Isometry3d Hft = Eigen::Isometry3d::Identity();
            Hft.linear()          = Eigen::AngleAxisd(-1.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
            Hft.translation()     = Eigen::Vector3d(-1.0, 0.0, 0.15);
            r.world->place_robot(0, Hft, nugus::stand_pose());
            lockstep.run_for(2.0);
            EXPECT_EQ(r.recorder->sensors.back().stability, Stability::FALLEN);
            EXPECT_EQ(r.recorder->stability.back(), Stability::FALLEN);
            // stood up by hand: the fall ends after its recovery time, STANDING after the hold time on top
            r.world->place_robot(0, Eigen::Vector3d(-1.0, 0.0, 0.0), nugus::stand_pose());
            lockstep.run_for(0.4);
            EXPECT_NE(r.recorder->sensors.back().stability, Stability::STANDING);
            lockstep.run_for(1.0);
            EXPECT_EQ(r.recorder->sensors.back().stability, Stability::STANDING);
            EXPECT_EQ(r.recorder->stability.back(), Stability::STANDING);
        }

        TEST(SensorFilter, DetectsAFallWithinHalfASecond) {
            auto r = start(14);
            platform::Lockstep lockstep(*r.world);
            lockstep.add(*r.plant);
            lockstep.run_for(0.5);
            // the robot is laid on its back, at rest
            Eigen::Isometry3d Hft = Eigen::Isometry3d::Identity();
            Hft.linear()          = Eigen::AngleAxisd(-1.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
            Hft.translation()     = Eigen::Vector3d(-1.0, 0.0, 0.15);
            r.world->place_robot(0, Hft, nugus::stand_pose());
            lockstep.run_for(0.5);
            ASSERT_FALSE(r.recorder->stability.empty());
            EXPECT_EQ(r.recorder->stability.back(), Stability::FALLEN);
            EXPECT_EQ(r.recorder->sensors.back().stability, Stability::FALLEN);
        }

        TEST(SensorFilter, ConfigErrorsNameTheKey) {
            const auto doc = config::Document::partial_from_string("foot_down:\n  load_up: 20\n  load_down: 10\n",
                                                                   "SensorFilter.yaml");
            try {
                (void)config::read<SensorFilterConfig>(doc);
                FAIL() << "no error";
            } catch (const config::Error& e) {
                EXPECT_NE(std::string(e.what()).find("foot_down.load_up"), std::string::npos) << e.what();
            }
            // the shipped file reads
            EXPECT_NO_THROW((void)config::read_file<SensorFilterConfig>(
                std::filesystem::path(KESTREL_SOURCE_DIR) / "module/input/SensorFilter/config/SensorFilter.yaml"));
        }

    }  // namespace
}  // namespace kestrel::module::input
