// SPDX-License-Identifier: MIT
// The walk-kick soft transition on the simulated NUgus through the Director: a kick task outranking a walk task
// waits until the walk has finished its step and reported STANDING, then kicks; afterwards the walk resumes.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "KickScenario.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/nugus/SimRobot.hpp"

namespace kestrel::module::skill {
    namespace {

        using namespace std::chrono_literals;
        using message::behaviour::Stability;
        using message::motion::WalkState;

        /// Emits the root tasks (walk from the start, kick at 3 s) and writes down what happens, in order.
        class Play : public director::BehaviourReactor {
        public:
            Play(Environment env, std::vector<std::string>& events) : BehaviourReactor(std::move(env)) {
                on<Trigger<message::platform::RawSensors>>().then([this,
                                                                   &events](const message::platform::RawSensors& s) {
                    if (!walking_) {
                        walking_ = true;
                        emit<Task>(std::make_unique<message::motion::Walk>(message::motion::Walk{{0.2, 0.0, 0.0}}), 10);
                        events.push_back("walk task");
                    }
                    if (!kicked_ && s.timestamp >= Clock::time_point(3s)) {
                        kicked_ = true;
                        emit<Task>(std::make_unique<message::motion::Kick>(), 20);
                        events.push_back("kick task");
                    }
                });
                on<Trigger<Stability>>().then([&events](const Stability& s) {
                    events.push_back("stability " + std::string(message::behaviour::to_string(s)));
                });
                on<Trigger<WalkState>>().then([&events](const WalkState& w) {
                    static const char* names[] = {"UNKNOWN", "STARTING", "WALKING", "STOPPING", "STOPPED"};
                    events.push_back(std::string("walk ") + names[static_cast<int>(w.state)]);
                });
                // the kick starts when the Kick provider says so; its swing (hip pitch beyond -1.6 rad, further
                // than any walking step) reaching the platform shows its servos went through
                on<Trigger<LogMessage>>().then([&events](const LogMessage& m) {
                    if (m.text.rfind("kicking with", 0) == 0) {
                        events.push_back("kick servos");
                    }
                });
                on<Trigger<message::platform::ServoTargets>>().then(
                    [this, &events](const message::platform::ServoTargets& t) {
                        const bool swing = std::any_of(t.targets.begin(), t.targets.end(), [](const auto& s) {
                            return (s.id == 10 || s.id == 11) && s.position < -1.6;
                        });
                        if (swing && !swung_) {
                            swung_ = true;
                            events.push_back("kick swing");
                        }
                    });
            }

        private:
            bool walking_ = false;
            bool kicked_  = false;
            bool swung_   = false;
        };

        std::size_t index_of(const std::vector<std::string>& events, const std::string& e, std::size_t from = 0) {
            for (std::size_t i = from; i < events.size(); ++i) {
                if (events[i] == e) {
                    return i;
                }
            }
            return events.size();
        }

        TEST(WalkKick, KickWaitsForTheStepToEndAndStandingThenKicks) {
            sim::WorldDescription w;
            w.robot = nugus::sim_robot();
            w.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(-1.0, -2.2, 0.0), nugus::stand_pose()});
            w.ball_position = Eigen::Vector3d(0.0, 2.5, w.ball.radius);
            sim::World world(w);

            std::vector<std::string> events;
            PowerPlant plant(PowerPlant::stepped());
            test::install_kick_stack(plant, world);
            plant.install<Play>(events);
            plant.start();
            platform::Lockstep lockstep(world);
            lockstep.add(plant);
            lockstep.run_for(12.0);

            std::string all;
            for (const auto& e : events) {
                all += e + "\n";
            }
            const std::size_t kick_task = index_of(events, "kick task");
            const std::size_t stopping  = index_of(events, "walk STOPPING", kick_task);
            const std::size_t stopped   = index_of(events, "walk STOPPED", kick_task);
            const std::size_t standing  = index_of(events, "stability STANDING", kick_task);
            const std::size_t kick      = index_of(events, "kick servos");
            const std::size_t swing     = index_of(events, "kick swing", kick);
            const std::size_t resumed   = index_of(events, "walk STARTING", swing);
            ASSERT_LT(kick_task, events.size()) << all;
            EXPECT_LT(index_of(events, "walk WALKING"), kick_task) << all;
            // the kick waited: the walk finished its step and stopped, reported STANDING, and only then the kick ran
            EXPECT_LT(kick_task, stopping) << all;
            EXPECT_LT(stopping, stopped) << all;
            EXPECT_LT(stopped, standing) << all;
            EXPECT_LT(stopped, kick) << all;
            EXPECT_LT(standing, swing) << all;
            ASSERT_LT(kick, events.size()) << all;
            EXPECT_LT(swing, events.size()) << all;
            // after the kick (Done) the walk task takes the legs back
            EXPECT_LT(resumed, events.size()) << all;
            EXPECT_GT(world.Hft(0).linear()(2, 2), 0.9) << "the robot fell\n" << all;
            std::cout << all;
        }

    }  // namespace
}  // namespace kestrel::module::skill
