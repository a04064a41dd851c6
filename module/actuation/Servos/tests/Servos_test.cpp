// SPDX-License-Identifier: MIT
// The servo groups through the single servos on a one-thread stepped plant: a group's commands reach the platform
// only as Servo<id> subtasks, in the same tick as the group's task, batched into one message per tick and group;
// the group is Done once every member's goal time has passed; the same commands again change nothing; a servo
// outside the group is dropped.
#include "Servos.hpp"

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Servo.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::module::actuation {
    namespace {

        using namespace std::chrono_literals;
        using director::RunReason;
        using message::motion::BodyServos;
        using message::motion::HeadServos;
        using message::motion::ServoCommand;
        struct Root {};

        double now_s(PowerPlant& plant) {
            return std::chrono::duration<double>(plant.clock().now().time_since_epoch()).count();
        }

        /// What the platform received: each batch with its time.
        struct Batch {
            double time = 0.0;
            std::vector<message::platform::ServoTarget> targets;
        };
        class Platform : public Reactor {
        public:
            Platform(Environment env, std::vector<Batch>& batches) : Reactor(std::move(env)) {
                on<Trigger<message::platform::ServoTargets>>().then(
                    [this, &batches](const message::platform::ServoTargets& t) {
                        batches.push_back({now_s(powerplant), t.targets});
                    });
            }
        };

        /// The last target for a servo sent at or before t.
        std::optional<message::platform::ServoTarget> at(const std::vector<Batch>& batches, int id, double t) {
            std::optional<message::platform::ServoTarget> found;
            for (const Batch& b : batches) {
                for (const auto& s : b.targets) {
                    if (b.time <= t + 1e-9 && s.id == id) {
                        found = s;
                    }
                }
            }
            return found;
        }

        /// A parent holding both groups; `body` and `head` say what to emit on each run (nullopt: keep the pack).
        class Parent : public director::BehaviourReactor {
        public:
            using Make = std::function<std::optional<std::vector<ServoCommand>>(RunReason, double)>;
            Parent(Environment env, Make body, Make head, std::vector<std::string>& events)
                : BehaviourReactor(std::move(env)) {
                on<Startup>().then([this] { emit<Task>(std::make_unique<Root>(), 1); });
                on<Provide<Root>, Needs<BodyServos>, Needs<HeadServos>, Every<100, Per<std::chrono::seconds>>>().then(
                    [this, body, head, &events](
                        const Root&, RunReason reason, const Uses<BodyServos>& b, const Uses<HeadServos>& h) {
                        const double t = now_s(powerplant);
                        if (reason == RunReason::SUBTASK_DONE) {
                            if (b.done && !body_done_) {
                                body_done_ = true;
                                events.push_back("body done " + std::to_string(t));
                            }
                            if (h.done && !head_done_) {
                                head_done_ = true;
                                events.push_back("head done " + std::to_string(t));
                            }
                        }
                        auto bc = body(reason, t);
                        auto hc = head(reason, t);
                        if (!bc && !hc) {
                            emit<Task>(std::make_unique<Continue>());
                            return;
                        }
                        if (bc) {
                            body_      = *bc;
                            body_done_ = false;
                        }
                        if (hc) {
                            head_      = *hc;
                            head_done_ = false;
                        }
                        events.push_back("emit " + std::to_string(t));
                        emit<Task>(std::make_unique<BodyServos>(BodyServos{body_}));
                        emit<Task>(std::make_unique<HeadServos>(HeadServos{head_}));
                    });
            }

        private:
            std::vector<ServoCommand> body_;
            std::vector<ServoCommand> head_;
            bool body_done_ = false;
            bool head_done_ = false;
        };

        struct Outcome {
            std::vector<Batch> batches;
            std::vector<std::string> events;
        };
        Outcome run(Parent::Make body, Parent::Make head, double seconds, std::vector<double> joints) {
            Outcome r;
            PowerPlant plant(PowerPlant::stepped());
            plant.install<director::Director>();
            plant.install<Servos>();  // brings actuation::Servo with it
            plant.install<Parent>(std::move(body), std::move(head), r.events);
            plant.install<Platform>(r.batches);
            auto sensors            = std::make_unique<message::input::Sensors>();
            sensors->servo_position = std::move(joints);
            plant.emit(std::move(sensors));
            plant.start();
            plant.advance_to(
                Clock::time_point(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds))));
            return r;
        }

        double event_time(const std::vector<std::string>& events, const std::string& name) {
            for (const auto& e : events) {
                if (e.rfind(name, 0) == 0) {
                    return std::stod(e.substr(name.size() + 1));
                }
            }
            return -1.0;
        }

        TEST(Servos, GroupCommandsRampThroughSingleServosAndTheGroupIsDoneAfterItsLastGoal) {
            // once at start: the knee arrives at 0.4 s, the hip at 0.2 s; the head at 0.1 s, limp
            auto body = [](RunReason reason, double) -> std::optional<std::vector<ServoCommand>> {
                if (reason != RunReason::NEW_TASK) {
                    return std::nullopt;
                }
                return std::vector<ServoCommand>{{12, 1.0, 0.9, 1.0, 0.4}, {10, -0.5, 1.0, 1.0, 0.2}};
            };
            auto head = [](RunReason reason, double) -> std::optional<std::vector<ServoCommand>> {
                if (reason != RunReason::NEW_TASK) {
                    return std::nullopt;
                }
                return std::vector<ServoCommand>{{19, -0.3, 1.0, 0.0, 0.1}};
            };
            std::vector<double> joints(20, 0.0);
            joints[12]        = 0.2;
            const Outcome out = run(body, head, 1.0, joints);

            // the knee ramps from its encoder angle 0.2 to 1.0 over 0.4 s with its gain, the hip from 0
            ASSERT_TRUE(at(out.batches, 12, 0.2));
            EXPECT_NEAR(at(out.batches, 12, 0.2)->position, 0.6, 0.03);
            EXPECT_NEAR(at(out.batches, 12, 0.2)->gain, 0.9, 1e-12);
            EXPECT_NEAR(at(out.batches, 12, 0.4)->position, 1.0, 1e-9);
            EXPECT_NEAR(at(out.batches, 10, 0.1)->position, -0.25, 0.03);
            EXPECT_NEAR(at(out.batches, 10, 0.2)->position, -0.5, 1e-9);
            EXPECT_NEAR(at(out.batches, 19, 0.1)->position, -0.3, 1e-9);
            EXPECT_FALSE(at(out.batches, 19, 0.1)->torque_enabled);
            // each group Done once, after its last member's goal time, within a tick
            const double body_done = event_time(out.events, "body done");
            const double head_done = event_time(out.events, "head done");
            EXPECT_GE(body_done, 0.4 - 1e-9);
            EXPECT_LE(body_done, 0.42);
            EXPECT_GE(head_done, 0.1 - 1e-9);
            EXPECT_LE(head_done, 0.12);
            // nothing is sent once every ramp has arrived
            EXPECT_LE(out.batches.back().time, 0.4 + 1e-9);
            // the head and the body never share a message, and a tick sends at most one of each
            std::map<long, int> per_tick;
            for (const Batch& b : out.batches) {
                const bool head_batch = b.targets.front().id >= 18;
                for (const auto& s : b.targets) {
                    EXPECT_EQ(s.id >= 18, head_batch) << "at " << b.time;
                }
                EXPECT_EQ(++per_tick[std::lround(b.time * 1000.0) * 2 + (head_batch ? 1 : 0)], 1) << "at " << b.time;
            }
        }

        TEST(Servos, AWalkLikeStreamReachesThePlatformInTheTickItWasMadeAsOneBatch) {
            // a new pose for all 18 body servos every 10 ms, as the walk sends them (goal time 0)
            auto body = [](RunReason reason, double t) -> std::optional<std::vector<ServoCommand>> {
                if (reason != RunReason::NEW_TASK && reason != RunReason::OTHER_TRIGGER) {
                    return std::nullopt;
                }
                std::vector<ServoCommand> c;
                for (int id = 0; id < 18; ++id) {
                    c.push_back({id, t + 0.001 * id, 1.0, 1.0, 0.0});
                }
                return c;
            };
            auto head = [](RunReason reason, double) -> std::optional<std::vector<ServoCommand>> {
                if (reason != RunReason::NEW_TASK) {
                    return std::nullopt;
                }
                return std::vector<ServoCommand>{};
            };
            const Outcome out = run(body, head, 0.5, std::vector<double>(20, 0.0));

            // every pose arrives whole, in one message, at the time it was made: 0 ticks of latency
            int poses = 0;
            for (const std::string& e : out.events) {
                if (e.rfind("emit", 0) != 0) {
                    continue;
                }
                const double t  = std::stod(e.substr(5));
                int batches_now = 0;
                for (const Batch& b : out.batches) {
                    if (std::abs(b.time - t) < 1e-9) {
                        ++batches_now;
                        ASSERT_EQ(b.targets.size(), 18U) << "at " << t;
                        for (const auto& s : b.targets) {
                            EXPECT_NEAR(s.position, t + 0.001 * s.id, 1e-9) << "servo " << s.id << " at " << t;
                        }
                    }
                }
                EXPECT_EQ(batches_now, 1) << "at " << t;
                ++poses;
            }
            EXPECT_GE(poses, 49);
            EXPECT_EQ(out.batches.size(), static_cast<std::size_t>(poses));
        }

        TEST(Servos, TheSameCommandsAgainKeepTheRampAndSendNothingNew) {
            // re-emitted every tick with the same goal: one ramp from 0 s, as if emitted once
            auto body = [](RunReason, double) -> std::optional<std::vector<ServoCommand>> {
                return std::vector<ServoCommand>{{12, 1.0, 1.0, 1.0, 0.2}};
            };
            auto head = [](RunReason, double) -> std::optional<std::vector<ServoCommand>> {
                return std::vector<ServoCommand>{};
            };
            const Outcome out = run(body, head, 0.5, std::vector<double>(20, 0.0));
            EXPECT_NEAR(at(out.batches, 12, 0.1)->position, 0.5, 1e-9);
            EXPECT_NEAR(at(out.batches, 12, 0.2)->position, 1.0, 1e-9);
            EXPECT_LE(out.batches.back().time, 0.2 + 1e-9);
            EXPECT_GE(event_time(out.events, "body done"), 0.2 - 1e-9);
            EXPECT_LE(event_time(out.events, "body done"), 0.22);
        }

        TEST(Servos, AServoOutsideTheGroupIsDropped) {
            auto body = [](RunReason reason, double) -> std::optional<std::vector<ServoCommand>> {
                if (reason != RunReason::NEW_TASK) {
                    return std::nullopt;
                }
                return std::vector<ServoCommand>{{19, 0.5, 1.0, 1.0, 0.0}, {12, 0.7, 1.0, 1.0, 0.0}, {25, 0.1}};
            };
            auto head = [](RunReason reason, double) -> std::optional<std::vector<ServoCommand>> {
                if (reason != RunReason::NEW_TASK) {
                    return std::nullopt;
                }
                return std::vector<ServoCommand>{};
            };
            const Outcome out = run(body, head, 0.1, std::vector<double>(20, 0.0));
            EXPECT_FALSE(at(out.batches, 19, 0.1));
            ASSERT_TRUE(at(out.batches, 12, 0.1));
            EXPECT_NEAR(at(out.batches, 12, 0.1)->position, 0.7, 1e-12);
            // the group is still Done: its own members arrived
            EXPECT_GE(event_time(out.events, "body done"), 0.0);
        }

    }  // namespace
}  // namespace kestrel::module::actuation
