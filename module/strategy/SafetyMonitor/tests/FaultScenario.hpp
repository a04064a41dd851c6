// SPDX-License-Identifier: MIT
#pragma once
// The whole robot in the simulator for fault scenarios (servo faults, pushes): the simulated NUgus with the seed's
// realistic sensor noise and robot variation, the Director, the platform, the sensor filter, servo health, the
// safety monitor, the servos, scripts, the Walk and GetUp skills, the test-only Pusher, a Player that walks (or
// stands) and asks for a get-up when the sensors say FALLEN, and a Judge that watches the simulator's truth.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "GetUp.hpp"
#include "Lockstep.hpp"
#include "Pusher.hpp"
#include "SafetyMonitor.hpp"
#include "Script.hpp"
#include "SensorFilter.hpp"
#include "ServoHealth.hpp"
#include "Servos.hpp"
#include "Simulator.hpp"
#include "Walk.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/message/strategy.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/nugus/SimRobot.hpp"
#include "kestrel/sim/World.hpp"

namespace kestrel::scenario {

    using namespace std::chrono_literals;
    using message::behaviour::Stability;

    /// s of plant time as a string, for event lines
    inline std::string at(Clock::time_point t) {
        std::ostringstream s;
        s.precision(3);
        s << std::fixed << std::chrono::duration<double>(t.time_since_epoch()).count();
        return s.str();
    }

    /// What the robot itself did and said (no truth): its behaviour in the scenario and the events to assert on.
    class Player : public director::BehaviourReactor {
    public:
        /// Walks with `velocity` (m/s, m/s, rad/s; zero: stands) from the start; when the sensors say FALLEN it
        /// asks for a get-up above the walk (the walk resumes after it).
        Player(Environment env, Eigen::Vector3d velocity) : BehaviourReactor(std::move(env)) {
            // the walk from the first reading on (as skill/Walk's test): the servos then ramp from their encoders
            on<Trigger<message::platform::RawSensors>>().then([this, velocity](const message::platform::RawSensors&) {
                if (!walking_) {
                    walking_ = true;
                    emit<Task>(std::make_unique<message::motion::Walk>(message::motion::Walk{velocity}), 10);
                }
            });
            on<Trigger<Stability>>().then([this](const Stability& s) {
                events.push_back(at(powerplant.clock().now()) + " stability " + std::string(to_string(s)));
                if (s == Stability::FALLEN) {
                    ++falls;
                    if (!first_fall) {
                        first_fall = powerplant.clock().now();
                    }
                    emit<Task>(std::make_unique<message::motion::GetUp>(), 20);
                }
                if (s == Stability::STANDING && first_fall && !stood_after_fall) {
                    stood_after_fall = powerplant.clock().now();
                }
            });
            on<Trigger<message::motion::WalkState>>().then([this](const message::motion::WalkState& w) {
                static constexpr const char* NAMES[] = {"UNKNOWN", "STARTING", "WALKING", "STOPPING", "STOPPED"};
                walk                                 = w.state;
                events.push_back(at(powerplant.clock().now()) + " walk " + NAMES[static_cast<int>(w.state)]);
            });
            on<Trigger<message::input::ServoHealth>>().then(
                [this](const message::input::ServoHealth& h) { health = h; });
            on<Trigger<message::input::Sensors>>().then([this](const message::input::Sensors& s) {
                measured = s.stability;
                if (s.stability == Stability::FALLEN || s.stability == Stability::FALLING) {
                    ever_unstable = true;
                }
            });
            on<Trigger<LogMessage>>().then([this](const LogMessage& m) {
                // the decisions of the modules under test
                for (const char* who : {"ServoHealth", "SafetyMonitor", "GetUp", "Script", "Pusher"}) {
                    if (m.reactor.find(who) != std::string::npos) {
                        events.push_back(at(m.time) + " " + who + ": " + m.text);
                    }
                }
            });
        }
        std::vector<std::string> events;  ///< "t what", in order
        int falls          = 0;           ///< FALLEN reports of the sensor filter
        bool ever_unstable = false;       ///< the measured stability was FALLING or FALLEN at some reading
        std::optional<Clock::time_point> first_fall;
        std::optional<Clock::time_point> stood_after_fall;  ///< first STANDING measured after the first fall
        Stability measured;
        message::motion::WalkState::State walk = message::motion::WalkState::State::UNKNOWN;
        std::optional<message::input::ServoHealth> health;

    private:
        bool walking_ = false;

    public:
        /// the events as one text, for failure messages
        [[nodiscard]] std::string text() const {
            std::string out;
            for (const auto& e : events) {
                out += e + "\n";
            }
            return out;
        }
        /// whether some event line contains `what`
        [[nodiscard]] bool said(const std::string& what) const {
            return std::any_of(
                events.begin(), events.end(), [&](const std::string& e) { return e.find(what) != std::string::npos; });
        }
    };

    /// The truth, for the test's verdicts only: the torso's tilt and where it went.
    class Judge : public Reactor {
    public:
        explicit Judge(Environment env) : Reactor(std::move(env)) {
            on<Trigger<message::platform::GroundTruth>>().then([this](const message::platform::GroundTruth& g) {
                const double up = g.Hft.linear()(2, 2);  // world z of the torso's z axis: 1 upright
                lowest_up       = std::min(lowest_up, up);
                if (up < 0.5 && !fell) {
                    fell    = true;
                    fell_at = g.timestamp;
                }
                rTFf = g.Hft.translation();
                track.push_back({g.timestamp, rTFf});
            });
        }
        double lowest_up = 1.0;    ///< the smallest world z of the torso z axis seen
        bool fell        = false;  ///< the torso tilted more than 60 degrees at some point
        Clock::time_point fell_at{};
        Eigen::Vector3d rTFf = Eigen::Vector3d::Zero();  ///< (m) torso in the field, latest
        std::vector<std::pair<Clock::time_point, Eigen::Vector3d>> track;

        /// (m) how far the torso moved over the ground between `from` and the latest reading
        [[nodiscard]] double moved_since(Clock::time_point from) const {
            for (const auto& [t, r] : track) {
                if (t >= from) {
                    return (rTFf - r).head<2>().norm();
                }
            }
            return 0.0;
        }
    };

    /// The robot stack in a world, run in lock-step.
    struct Scenario {
        /// `seed` draws the robot's variations and sensor noise; `velocity` is the Player's walk (zero: stand).
        Scenario(std::uint64_t seed, const Eigen::Vector3d& velocity) : world(description(seed)), lockstep(world) {
            const std::filesystem::path source(KESTREL_SOURCE_DIR);
            auto& configuration = plant.extension<ConfigurationService>();
            configuration.set_layers(ConfigurationLayers{{}, "", "", "", 200ms});
            configuration.set_search_path({source / "module/platform/Simulator/config",
                                           source / "module/input/SensorFilter/config",
                                           source / "module/input/ServoHealth/config",
                                           source / "module/strategy/SafetyMonitor/config",
                                           source / "module/skill/Walk/config"});
            plant.install<director::Director>();
            plant.install<module::platform::Simulator>(world, 0, nullptr);
            plant.install<module::input::SensorFilter>();
            plant.install<module::input::ServoHealth>();
            plant.install<module::strategy::SafetyMonitor>();
            plant.install<module::actuation::Servos>();
            plant.install<module::actuation::Script>();
            plant.install<module::skill::Walk>();
            plant.install<module::skill::GetUp>();
            plant.install<module::platform::Pusher>(world, 0);
            player = &plant.install<Player>(velocity);
            judge  = &plant.install<Judge>();
            plant.start();
            lockstep.add(plant);
        }

        static sim::WorldDescription description(std::uint64_t seed) {
            sim::WorldDescription w;
            w.seed  = seed;
            w.robot = nugus::sim_robot();
            w.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(-2.0, 0.0, 0.0), nugus::stand_pose()});
            w.ball_position = Eigen::Vector3d(3.0, 2.5, w.ball.radius);
            return w;
        }

        /// Emits a message into the plant (a fault, a push) and runs what it causes.
        template <typename T>
        void emit(std::unique_ptr<T> message) {
            plant.emit(std::move(message));
            plant.run_until_idle();
        }
        void run_for(double seconds) { lockstep.run_for(seconds); }
        [[nodiscard]] Clock::time_point now() const { return module::platform::Lockstep::to_clock(world.time()); }

        sim::World world;
        PowerPlant plant{PowerPlant::stepped()};
        module::platform::Lockstep lockstep;
        Player* player = nullptr;
        Judge* judge   = nullptr;
    };

}  // namespace kestrel::scenario
