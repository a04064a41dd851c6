// SPDX-License-Identifier: MIT
// Script playback through the Director on a one-thread stepped plant: a parent asks for a two-frame script; the
// servo batches reach each frame's target at the frame's end, the head goes in its own group, and the parent hears
// Done once the last frame has ended. A script that does not exist is reported and Fails at once, naming it.
#include "Script.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Servos.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::module::actuation {
    namespace {

        using namespace std::chrono_literals;
        struct Root {};

        /// Parent of the script task; writes down when its subtask finished.
        class Parent : public director::BehaviourReactor {
        public:
            /// keep: the parent holds on to the played script's task (Continue) instead of dropping it
            /// failures: the failure reasons the parent heard (one per SUBTASK_DONE that was a Failed)
            Parent(Environment env,
                   std::string name,
                   std::vector<double>& done,
                   std::vector<std::string>& failures,
                   bool keep)
                : BehaviourReactor(std::move(env)) {
                on<Startup>().then([this] { emit<Task>(std::make_unique<Root>(), 1); });
                on<Provide<Root>, Needs<message::motion::PlayScript>>().then(
                    [this, name, &done, &failures, keep](
                        const Root&, RunReason reason, const Uses<message::motion::PlayScript>& script) {
                        if (reason == RunReason::NEW_TASK) {
                            emit<Task>(
                                std::make_unique<message::motion::PlayScript>(message::motion::PlayScript{name, 1.0}));
                        } else if (reason == RunReason::SUBTASK_DONE) {
                            if (script.failed) {
                                failures.push_back(script.failure);
                            }
                            done.push_back(
                                std::chrono::duration<double>(powerplant.clock().now().time_since_epoch()).count());
                            if (keep) {
                                emit<Task>(std::make_unique<director::Continue>());
                            }
                        }
                    });
            }
        };

        /// Records every batch the platform would receive, with the time it was sent.
        struct Batch {
            double time = 0.0;
            message::platform::ServoTargets targets;
        };
        class Recorder : public Reactor {
        public:
            Recorder(Environment env, std::vector<Batch>& batches) : Reactor(std::move(env)) {
                on<Trigger<message::platform::ServoTargets>>().then(
                    [this, &batches](const message::platform::ServoTargets& t) {
                        batches.push_back(
                            {std::chrono::duration<double>(powerplant.clock().now().time_since_epoch()).count(), t});
                    });
            }
        };

        std::filesystem::path script_dir() {
            const auto dir = std::filesystem::temp_directory_path() / "kestrel_actuation_script_test";
            std::filesystem::create_directories(dir);
            std::ofstream(dir / "Nod.yaml")
                << "frames:\n"
                   "  - duration: 0.2\n"
                   "    targets:\n"
                   "      - { servo: HEAD_PITCH, position: 0.5, gain: 0.8 }\n"
                   "      - { servo: R_KNEE, position: 1.0, gain: 1.0 }\n"
                   "  - duration: 0.3\n"
                   "    targets:\n"
                   "      - { servo: HEAD_PITCH, position: -0.2, gain: 1.0, torque: 0.0 }\n";
            return dir;
        }

        struct Played {
            std::vector<double> done;
            std::vector<std::string> failures;
            std::vector<Batch> batches;
        };
        Played play(const std::string& name, bool keep = false) {
            Played run;
            PowerPlant plant(PowerPlant::stepped());
            plant.install<director::Director>();
            plant.install<Script>(script_dir());
            plant.install<Servos>();
            plant.install<Parent>(name, run.done, run.failures, keep);
            plant.install<Recorder>(run.batches);
            plant.start();
            // joints all at 0 when the script starts
            auto sensors            = std::make_unique<message::input::Sensors>();
            sensors->servo_position = std::vector<double>(20, 0.0);
            plant.emit(std::move(sensors));
            plant.advance_to(Clock::time_point(1s));
            return run;
        }

        /// The command for a servo in the last batch sent at or before t.
        std::optional<message::platform::ServoTarget> last(const Played& run, int id, double t) {
            std::optional<message::platform::ServoTarget> found;
            for (const Batch& b : run.batches) {
                if (b.time > t + 1e-9) {
                    break;
                }
                for (const auto& s : b.targets.targets) {
                    if (s.id == id) {
                        found = s;
                    }
                }
            }
            return found;
        }

        TEST(Script, EachFrameArrivesOnTimeAndDoneFollowsTheLastFrame) {
            const Played run = play("Nod");
            ASSERT_EQ(run.done.size(), 1U);
            EXPECT_TRUE(run.failures.empty());
            EXPECT_GE(run.done[0], 0.5 - 1e-9);
            EXPECT_LE(run.done[0], 0.52);
            // the first frame's targets are reached at its end (0.2 s)
            const auto head = last(run, 19, 0.2);
            const auto knee = last(run, 12, 0.2);
            ASSERT_TRUE(head && knee);
            EXPECT_NEAR(head->position, 0.5, 1e-9);
            EXPECT_NEAR(last(run, 19, 0.19)->gain, 0.8, 1e-12);
            EXPECT_NEAR(knee->position, 1.0, 1e-9);
            // half way through the first frame the ramp is half way
            EXPECT_NEAR(last(run, 12, 0.1)->position, 0.5, 1e-9);
            // the second frame: head limp at -0.2, the knee holds
            const auto head2 = last(run, 19, 0.49);
            ASSERT_TRUE(head2);
            EXPECT_NEAR(head2->position, -0.2, 0.03);
            EXPECT_FALSE(head2->torque_enabled);
            EXPECT_NEAR(last(run, 12, 0.49)->position, 1.0, 1e-9);
            // the head travels in its own group's batches
            for (const Batch& b : run.batches) {
                const bool has_head = std::any_of(
                    b.targets.targets.begin(), b.targets.targets.end(), [](const auto& s) { return s.id >= 18; });
                const bool has_body = std::any_of(
                    b.targets.targets.begin(), b.targets.targets.end(), [](const auto& s) { return s.id < 18; });
                EXPECT_FALSE(has_head && has_body) << "at " << b.time;
            }
            // nothing after Done
            EXPECT_LE(run.batches.back().time, run.done[0]);
        }

        TEST(Script, AScriptWhoseTaskIsKeptPlaysOnceAndStaysDone) {
            const Played run = play("Nod", true);
            ASSERT_EQ(run.done.size(), 1U);
            EXPECT_LE(run.done[0], 0.52);
            ASSERT_FALSE(run.batches.empty());
            EXPECT_LE(run.batches.back().time, run.done[0]) << "the script started again after its Done";
        }

        TEST(Script, AMissingScriptFailsAtOnceWithoutServoCommands) {
            const Played run = play("NoSuchScript");
            ASSERT_EQ(run.done.size(), 1U);
            EXPECT_LT(run.done[0], 0.02);
            ASSERT_EQ(run.failures.size(), 1U);
            EXPECT_EQ(run.failures[0].rfind("script 'NoSuchScript': ", 0), 0U) << run.failures[0];
            EXPECT_TRUE(run.batches.empty());
        }

        TEST(Script, AMissingScriptWhoseTaskIsKeptStaysFailed) {
            // the parent keeps the task: the script is not looked for again, and it never turns into a Done
            const Played run = play("NoSuchScript", true);
            ASSERT_EQ(run.done.size(), 1U);
            ASSERT_EQ(run.failures.size(), 1U);
            EXPECT_TRUE(run.batches.empty());
        }

    }  // namespace
}  // namespace kestrel::module::actuation
