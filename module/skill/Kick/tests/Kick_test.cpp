// SPDX-License-Identifier: MIT
// The Kick skill on the module test harness with a stand-in for the body's servos: with the NUgus's scripts a kick
// plays its script as BodyServos tasks and is Done once it has played; with a script that is missing or broken the
// error is logged at install and the kick Fails with it (never Done), and stays Failed until a new kick is asked.
#include "Kick.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/director/Director.hpp"
#include "kestrel/framework/Harness.hpp"
#include "kestrel/framework/LogLevel.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/nugus/RobotFiles.hpp"

namespace kestrel::module::skill {
    namespace {

        using namespace std::chrono_literals;
        using message::behaviour::Stability;
        using message::motion::BodyServos;
        using KickTask = message::motion::Kick;

        struct Parent {
            Eigen::Vector3d rBTt;
        };

        /// Asks for a kick (a Parent task) and writes down how it ended; holds the servos' task (never Done).
        class Recorder : public director::BehaviourReactor {
        public:
            Recorder(Environment env, std::vector<std::string>& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Parent>, Uses<KickTask>>().then(
                    [this, &events](const Parent& p, RunReason reason, const Uses<KickTask>& kick) {
                        if (reason == RunReason::SUBTASK_DONE) {
                            events.push_back(kick.failed ? "kick failed: " + kick.failure : "kick done");
                            emit<Task>(std::make_unique<Continue>());
                            return;
                        }
                        emit<Task>(std::make_unique<KickTask>(KickTask{p.rBTt}));
                    });
                on<Provide<BodyServos>>().then([this, &events](const BodyServos& b) {
                    if (!commanded_) {
                        commanded_ = true;
                        events.push_back("servos commanded: " + std::to_string(b.commands.size()));
                    }
                });
            }

        private:
            bool commanded_ = false;
        };

        struct KickRun {
            std::vector<std::string> events;
            std::vector<std::string> errors;
        };

        /// Installs Kick with `scripts`, stands the robot, asks for a kick of a ball on the left and runs `seconds`.
        KickRun kick_with(const std::filesystem::path& scripts, std::chrono::milliseconds length) {
            KickRun out;
            testing::Harness h;
            h.record<LogMessage>([&out](const LogMessage& m) {
                if (m.level >= ERROR) {
                    out.errors.push_back(m.text);
                }
                return m.text;
            });
            h.install<director::Director>();
            h.install<Kick>(scripts);
            h.install<Recorder>(out.events);
            h.start();
            h.emit(std::make_unique<Stability>(Stability::STANDING));
            director::Task::emit(h.plant(), std::make_unique<Parent>(Parent{Eigen::Vector3d(0.2, 0.1, -0.4)}));
            h.advance_by(length);
            return out;
        }

        TEST(Kick, PlaysTheScriptThenIsDone) {
            const KickRun run = kick_with(nugus::robot_files().scripts, 8s);
            ASSERT_EQ(run.events.size(), 2u) << ::testing::PrintToString(run.events);
            EXPECT_EQ(run.events[0].rfind("servos commanded: ", 0), 0u);
            EXPECT_EQ(run.events[1], "kick done");
            EXPECT_TRUE(run.errors.empty()) << ::testing::PrintToString(run.errors);
        }

        TEST(Kick, AMissingScriptFailsTheKickWithTheFileNamed) {
            const std::filesystem::path empty = std::filesystem::temp_directory_path() / "kestrel_kick_no_scripts";
            std::filesystem::create_directories(empty);
            const KickRun run = kick_with(empty, 2s);
            ASSERT_EQ(run.events.size(), 1u) << ::testing::PrintToString(run.events);
            EXPECT_EQ(run.events[0].rfind("kick failed: no kick script: ", 0), 0u) << run.events[0];
            EXPECT_NE(run.events[0].find("KickLeft.yaml"), std::string::npos) << run.events[0];
            // both feet's scripts are reported at install
            EXPECT_GE(run.errors.size(), 2u);
            std::filesystem::remove_all(empty);
        }

        TEST(Kick, ABrokenScriptFailsTheKickAndStaysFailed) {
            const std::filesystem::path dir = std::filesystem::temp_directory_path() / "kestrel_kick_broken_script";
            std::filesystem::create_directories(dir);
            std::ofstream(dir / "KickLeft.yaml") << "frames: [ {duration: -1} ]\n";
            std::filesystem::copy_file(nugus::robot_files().scripts / "KickRight.yaml",
                                       dir / "KickRight.yaml",
                                       std::filesystem::copy_options::overwrite_existing);
            // long enough for the skill's 100 Hz runs to re-emit: it keeps saying Failed, never Done
            const KickRun run = kick_with(dir, 3s);
            ASSERT_EQ(run.events.size(), 1u) << ::testing::PrintToString(run.events);
            EXPECT_EQ(run.events[0].rfind("kick failed: no kick script: ", 0), 0u) << run.events[0];
            ASSERT_EQ(run.errors.size(), 1u);
            EXPECT_NE(run.errors[0].find("KickLeft.yaml"), std::string::npos) << run.errors[0];
            std::filesystem::remove_all(dir);
        }

    }  // namespace
}  // namespace kestrel::module::skill
