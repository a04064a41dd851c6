// SPDX-License-Identifier: MIT
// Single servos through the Director on a one-thread stepped plant: two servos driven at once by one parent each
// ramp from their encoder angle and arrive at their own goal times; each is Done once its goal time has passed; a
// re-emitted goal keeps its ramp, and a second install of the module sends nothing twice.
#include "Servo.hpp"

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/director/Director.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::module::actuation {
    namespace {

        using namespace std::chrono_literals;
        using Knee = message::motion::Servo<12>;  // R_KNEE
        using Head = message::motion::Servo<19>;  // HEAD_PITCH
        struct Root {};

        double now_s(PowerPlant& plant) {
            return std::chrono::duration<double>(plant.clock().now().time_since_epoch()).count();
        }

        /// Asks for both servos at once and writes down when each finished.
        class Parent : public director::BehaviourReactor {
        public:
            Parent(Environment env, std::vector<std::string>& done) : BehaviourReactor(std::move(env)) {
                on<Startup>().then([this] { emit<Task>(std::make_unique<Root>(), 1); });
                on<Provide<Root>, Needs<Knee>, Needs<Head>>().then(
                    [this, &done](const Root&, RunReason reason, const Uses<Knee>& knee, const Uses<Head>& head) {
                        if (reason == RunReason::NEW_TASK) {
                            emit<Task>(std::make_unique<Knee>(Knee{1.0, 0.9, 1.0, 0.4}));
                            emit<Task>(std::make_unique<Head>(Head{-0.3, 1.0, 0.0, 0.1}));
                            return;
                        }
                        if (reason == RunReason::SUBTASK_DONE) {
                            if (knee.done && !knee_done_) {
                                knee_done_ = true;
                                done.push_back("knee " + std::to_string(now_s(powerplant)));
                            }
                            if (head.done && !head_done_) {
                                head_done_ = true;
                                done.push_back("head " + std::to_string(now_s(powerplant)));
                            }
                            // keep both tasks (a done servo holds its target)
                            emit<Task>(std::make_unique<director::Continue>());
                        }
                    });
            }

        private:
            bool knee_done_ = false;
            bool head_done_ = false;
        };

        struct Sent {
            double time = 0.0;
            message::platform::ServoTarget target;
        };
        class Recorder : public Reactor {
        public:
            Recorder(Environment env, std::vector<Sent>& sent) : Reactor(std::move(env)) {
                on<Trigger<message::platform::ServoTargets>>().then(
                    [this, &sent](const message::platform::ServoTargets& t) {
                        for (const auto& s : t.targets) {
                            sent.push_back({now_s(powerplant), s});
                        }
                    });
            }
        };

        std::optional<message::platform::ServoTarget> at(const std::vector<Sent>& sent, int id, double t) {
            std::optional<message::platform::ServoTarget> found;
            for (const Sent& s : sent) {
                if (s.time <= t + 1e-9 && s.target.id == id) {
                    found = s.target;
                }
            }
            return found;
        }

        TEST(Servo, EachServoArrivesAtItsGoalTimeAndIsDoneAfterIt) {
            std::vector<std::string> done;
            std::vector<Sent> sent;
            PowerPlant plant(PowerPlant::stepped());
            plant.install<director::Director>();
            plant.install<Servo>();
            plant.install<Parent>(done);
            plant.install<Recorder>(sent);
            auto sensors                = std::make_unique<message::input::Sensors>();
            sensors->servo_position     = std::vector<double>(20, 0.0);
            sensors->servo_position[12] = 0.2;
            plant.emit(std::move(sensors));
            plant.start();
            plant.advance_to(Clock::time_point(1s));

            // the knee ramps from its encoder angle 0.2 to 1.0 over 0.4 s, with its gain
            ASSERT_TRUE(at(sent, 12, 0.2));
            EXPECT_NEAR(at(sent, 12, 0.2)->position, 0.6, 0.03);
            EXPECT_NEAR(at(sent, 12, 0.2)->gain, 0.9, 1e-12);
            EXPECT_NEAR(at(sent, 12, 0.4)->position, 1.0, 1e-9);
            EXPECT_NEAR(at(sent, 12, 0.9)->position, 1.0, 1e-9);
            // the head arrives at 0.1 s and is limp (torque 0)
            EXPECT_NEAR(at(sent, 19, 0.1)->position, -0.3, 1e-9);
            EXPECT_FALSE(at(sent, 19, 0.1)->torque_enabled);
            // Done in goal-time order, each within a tick after its goal time
            ASSERT_EQ(done.size(), 2U);
            EXPECT_EQ(done[0].substr(0, 4), "head");
            EXPECT_EQ(done[1].substr(0, 4), "knee");
            const double head_done = std::stod(done[0].substr(5));
            const double knee_done = std::stod(done[1].substr(5));
            EXPECT_GE(head_done, 0.1 - 1e-9);
            EXPECT_LE(head_done, 0.12);
            EXPECT_GE(knee_done, 0.4 - 1e-9);
            EXPECT_LE(knee_done, 0.42);
        }

        /// Sends the same goal for the knee on every run (as a parent re-emitting its pack does).
        class Repeater : public director::BehaviourReactor {
        public:
            explicit Repeater(Environment env) : BehaviourReactor(std::move(env)) {
                on<Startup>().then([this] { emit<Task>(std::make_unique<Root>(), 1); });
                on<Provide<Root>, Needs<Knee>, Needs<Head>, Every<100, Per<std::chrono::seconds>>>().then([this] {
                    emit<Task>(std::make_unique<Knee>(Knee{1.0, 1.0, 1.0, 0.2}));
                    emit<Task>(std::make_unique<Head>(Head{0.4, 1.0, 1.0, 0.2}));
                });
            }
        };

        TEST(Servo, TheSameGoalKeepsItsRampAndEachTargetGoesOutOncePerTick) {
            std::vector<Sent> sent;
            std::vector<double> batch_times;
            PowerPlant plant(PowerPlant::stepped());
            plant.install<director::Director>();
            plant.install<Servo>();
            plant.install<Servo>();  // a second install binds nothing: every target is sent once
            plant.install<Repeater>();
            plant.install<Recorder>(sent);
            auto sensors            = std::make_unique<message::input::Sensors>();
            sensors->servo_position = std::vector<double>(20, 0.0);
            plant.emit(std::move(sensors));
            plant.start();
            plant.advance_to(Clock::time_point(500ms));

            // one ramp from 0 s despite the task being re-emitted every tick
            EXPECT_NEAR(at(sent, 12, 0.1)->position, 0.5, 1e-9);
            EXPECT_NEAR(at(sent, 19, 0.1)->position, 0.2, 1e-9);
            EXPECT_NEAR(at(sent, 12, 0.2)->position, 1.0, 1e-9);
            // a target per servo and tick (no duplicates), nothing once both have arrived
            for (std::size_t i = 0; i < sent.size(); ++i) {
                for (std::size_t j = i + 1; j < sent.size(); ++j) {
                    EXPECT_FALSE(std::abs(sent[i].time - sent[j].time) < 1e-9 && sent[i].target.id == sent[j].target.id)
                        << "servo " << sent[i].target.id << " twice at " << sent[i].time;
                }
            }
            EXPECT_LE(sent.back().time, 0.2 + 1e-9);
        }

    }  // namespace
}  // namespace kestrel::module::actuation
