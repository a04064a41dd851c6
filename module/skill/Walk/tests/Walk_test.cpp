// SPDX-License-Identifier: MIT
// The Walk skill on the simulated NUgus through the Director, with the seed's sensor noise: a walk task at 0.2 m/s
// for 3 s, then a walk at zero velocity. The walk announces DYNAMIC when it starts; STANDING comes only once the
// engine has stopped and the sensors measure the robot standing still on both feet, and the truth agrees then.
#include "Walk.hpp"

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Lockstep.hpp"
#include "SensorFilter.hpp"
#include "Servos.hpp"
#include "Simulator.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/nugus/SimRobot.hpp"

namespace kestrel::module::skill {
    namespace {

        using namespace std::chrono_literals;
        using message::behaviour::Stability;

        struct Event {
            double time = 0.0;   ///< s
            std::string what;    ///< "stability X" or "walk STATE"
            double speed = 0.0;  ///< m/s, true torso speed at that moment
            double gyro  = 0.0;  ///< rad/s, the gyro reading at that moment
        };

        /// Walks for 3 s, then stands (a walk at zero velocity); writes down the Stability and WalkState messages
        /// with the truth's torso speed at each.
        class Stroll : public director::BehaviourReactor {
        public:
            Stroll(Environment env, std::vector<Event>& events) : BehaviourReactor(std::move(env)) {
                on<Trigger<message::platform::RawSensors>>().then([this](const message::platform::RawSensors& s) {
                    gyro_ = s.gyroscope.norm();
                    if (!walking_) {
                        walking_ = true;
                        emit<Task>(std::make_unique<message::motion::Walk>(message::motion::Walk{{0.2, 0.0, 0.0}}), 10);
                    }
                    if (!stopped_ && s.timestamp >= Clock::time_point(3s)) {
                        stopped_ = true;
                        emit<Task>(std::make_unique<message::motion::Walk>(), 10);
                    }
                });
                on<Trigger<message::platform::GroundTruth>>().then(
                    [this](const message::platform::GroundTruth& g) { speed_ = g.vTf.head<2>().norm(); });
                on<Trigger<Stability>>().then([this, &events](const Stability& s) {
                    events.push_back(
                        {now(), "stability " + std::string(message::behaviour::to_string(s)), speed_, gyro_});
                });
                on<Trigger<message::motion::WalkState>>().then([this, &events](const message::motion::WalkState& w) {
                    static const char* names[] = {"UNKNOWN", "STARTING", "WALKING", "STOPPING", "STOPPED"};
                    events.push_back({now(), std::string("walk ") + names[static_cast<int>(w.state)], speed_, gyro_});
                });
                on<Trigger<message::input::Sensors>>().then(
                    [this](const message::input::Sensors& s) { measured = s.stability; });
            }
            Stability measured;

        private:
            double now() const {
                return std::chrono::duration<double>(powerplant.clock().now().time_since_epoch()).count();
            }
            bool walking_ = false;
            bool stopped_ = false;
            double speed_ = 0.0;
            double gyro_  = 0.0;
        };

        TEST(Walk, AnnouncesDynamicAndSaysStandingOnlyOnceStoppedAndMeasured) {
            sim::WorldDescription w;
            w.seed  = 31;
            w.robot = nugus::sim_robot();
            w.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(-1.0, -2.2, 0.0), nugus::stand_pose()});
            w.ball_position = Eigen::Vector3d(0.0, 2.5, w.ball.radius);
            sim::World world(w);

            std::vector<Event> events;
            PowerPlant plant(PowerPlant::stepped());
            const std::filesystem::path source(KESTREL_SOURCE_DIR);
            auto& configuration = plant.extension<ConfigurationService>();
            configuration.set_layers(ConfigurationLayers{{}, "", "", "", 200ms});
            configuration.set_search_path({source / "module/platform/Simulator/config",
                                           source / "module/input/SensorFilter/config",
                                           source / "module/skill/Walk/config"});
            plant.install<director::Director>();
            plant.install<platform::Simulator>(world, 0, nullptr);
            plant.install<input::SensorFilter>();
            plant.install<actuation::Servos>();
            plant.install<Walk>();
            auto& stroll = plant.install<Stroll>(events);
            plant.start();
            platform::Lockstep lockstep(world);
            lockstep.add(plant);
            const Eigen::Vector3d start = world.Hft(0).translation();
            lockstep.run_for(6.0);

            std::string all;
            for (const auto& e : events) {
                all += std::to_string(e.time) + " " + e.what + " (speed " + std::to_string(e.speed) + " m/s)\n";
            }
            // it walked, and stands again
            EXPECT_GT((world.Hft(0).translation() - start).x(), 0.3) << all;
            EXPECT_GT(world.Hft(0).linear()(2, 2), 0.9) << all;
            EXPECT_EQ(stroll.measured, Stability::STANDING) << all;
            // DYNAMIC while walking; after the stop the last word is STANDING, said only after the engine stopped,
            // and the truth agrees the robot was still then
            const auto dynamic = std::find_if(
                events.begin(), events.end(), [](const Event& e) { return e.what == "stability DYNAMIC"; });
            ASSERT_NE(dynamic, events.end()) << all;
            EXPECT_LT(dynamic->time, 1.0) << all;
            const auto stopped = std::find_if(
                events.begin(), events.end(), [](const Event& e) { return e.what == "walk STOPPED" && e.time > 3.0; });
            ASSERT_NE(stopped, events.end()) << all;
            ASSERT_EQ(events.back().what, "stability STANDING") << all;
            EXPECT_GT(events.back().time, stopped->time) << all;
            EXPECT_LT(events.back().speed, 0.05) << all;
            // nothing said STANDING while the robot walked
            for (const auto& e : events) {
                if (e.what == "stability STANDING" && e.time > dynamic->time) {
                    EXPECT_GT(e.time, stopped->time) << all;
                }
            }
        }

    }  // namespace
}  // namespace kestrel::module::skill
