// SPDX-License-Identifier: MIT
// The play's Director tasks on the module test harness, with stand-in skill providers that write down what they
// are asked: far from the ball it walks towards the kicking spot and looks at the ball; lined up, it stands and asks
// for the kick (which outranks the walk) with the ball where it is in the torso frame; after the kick's Done the play
// is Done and every skill task goes away. Also the approach geometry and the choice of foot.
#include "WalkToBallAndKick.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/director/Director.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/framework/Harness.hpp"
#include "kestrel/framework/LogLevel.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/localisation.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/strategy.hpp"

namespace kestrel::module::strategy {
    namespace {

        using namespace std::chrono_literals;
        using message::motion::Kick;
        using message::motion::Look;
        using message::motion::Walk;

        std::string format(const char* f, double a, double b, double c) {
            char text[96];
            std::snprintf(text, sizeof(text), f, a, b, c);
            return text;
        }

        /// Stand-ins for the skills: each writes down every task it is given (once per distinct task) and its stop;
        /// the kick is Done (or, with `kick_fails`, Failed) 0.5 s after it started.
        class Skills : public director::BehaviourReactor {
        public:
            Skills(Environment env, std::vector<std::string>& seen, bool kick_fails = false)
                : BehaviourReactor(std::move(env)) {
                // one line per change of what a skill is asked (a re-emitted equal task is not news)
                auto last = std::make_shared<std::map<std::string, std::string>>();
                auto note = [&seen, last](std::string line) {
                    std::string& previous = (*last)[line.substr(0, 4)];
                    if (previous != line) {
                        previous = line;
                        seen.push_back(std::move(line));
                    }
                };
                on<Provide<Walk>>().then([note](const Walk& w) {
                    note(format(
                        "walk %.2f %.2f %.2f", w.velocity_target.x(), w.velocity_target.y(), w.velocity_target.z()));
                });
                on<Stop<Walk>>().then([note] { note("walk stopped"); });
                on<Provide<Look>>().then([note](const Look& l) {
                    note(format(l.is_point ? "look at %.2f %.2f %.2f" : "look along %.2f %.2f %.2f",
                                l.target.x(),
                                l.target.y(),
                                l.target.z()));
                });
                on<Stop<Look>>().then([note] { note("look stopped"); });
                on<Provide<Kick>, Every<100, Per<std::chrono::seconds>>>().then(
                    [this, note, kick_fails](const Kick& k, RunReason reason) {
                        if (reason == RunReason::NEW_TASK) {
                            note(format("kick %.2f %.2f %.2f", k.rBTt.x(), k.rBTt.y(), k.rBTt.z()));
                            if (!started_) {
                                started_ = true;
                                start_   = powerplant.clock().now();
                            }
                        }
                        if (powerplant.clock().now() - start_ >= 500ms) {
                            if (kick_fails) {
                                emit<Task>(std::make_unique<director::Failed>(director::Failed{"no kick script"}));
                            } else {
                                emit<Task>(std::make_unique<director::Done>());
                            }
                        }
                    });
                on<Stop<Kick>>().then([note] { note("kick stopped"); });
            }

        private:
            bool started_ = false;
            Clock::time_point start_{};
        };

        /// Asks for the play at start, kicking towards (4.5, 0).
        class Striker : public director::BehaviourReactor {
        public:
            explicit Striker(Environment env) : BehaviourReactor(std::move(env)) {
                on<Startup>().then([this] {
                    emit<Task>(std::make_unique<message::strategy::WalkToBallAndKick>(
                        message::strategy::WalkToBallAndKick{Eigen::Vector2d(4.5, 0.0)}));
                });
            }
        };

        /// Where the robot is: torso at (x, y) facing +x in the field; the odometry frame is the field frame.
        void robot_at(testing::Harness& h, double x, double y) {
            auto sensors = std::make_unique<message::input::Sensors>();
            sensors->Htw = Eigen::Translation3d(x, y, 0.45).inverse() * Eigen::Isometry3d::Identity();
            h.plant().emit(std::move(sensors));
        }

        /// The play's events: the skills' tasks, and what the play and the Director logged (WARN and up).
        struct Played {
            std::vector<std::string> seen;
            std::vector<std::string> warnings;
        };

        /// The ball 2 m ahead on the line to the target (4.5, 0); the robot at the origin, 0.2 s later at the kicking
        /// spot (1.785, 0.135), then 1.2 s more.
        Played play_from_two_metres(bool kick_fails) {
            Played out;
            testing::Harness h;
            h.record<LogMessage>([&out](const LogMessage& m) {
                if (m.level >= WARN) {
                    out.warnings.push_back(m.text);
                }
                return m.text;
            });
            const std::filesystem::path dir =
                std::filesystem::path(KESTREL_SOURCE_DIR) / "module/strategy/WalkToBallAndKick/config";
            auto& configuration = h.plant().extension<ConfigurationService>();
            configuration.set_layers(ConfigurationLayers{dir, "", "", "", 200ms});
            configuration.set_search_path({dir});
            h.install<director::Director>();
            h.install<WalkToBallAndKick>();
            h.install<Skills>(out.seen, kick_fails);
            h.install<Striker>();
            h.start();
            auto ball  = std::make_unique<message::localisation::Ball>();
            ball->rBWw = Eigen::Vector3d(2.0, 0.0, 0.07);
            h.plant().emit(std::move(ball));
            h.plant().emit(std::make_unique<message::localisation::Field>());
            robot_at(h, 0.0, 0.0);
            h.plant().advance_by(200ms);
            robot_at(h, 1.785, 0.135);
            h.plant().advance_by(1200ms);
            return out;
        }

        // a kick that cannot be played fails the play with its reason: every skill task goes, as after a kick, and
        // the failure is logged by the play and by the Director, naming the reason
        TEST(WalkToBallAndKick, AFailedKickFailsThePlayWithTheReason) {
            const Played ok     = play_from_two_metres(false);
            const Played failed = play_from_two_metres(true);
            EXPECT_EQ(failed.seen, ok.seen) << testing::diff(ok.seen, failed.seen);
            ASSERT_FALSE(failed.seen.empty());
            EXPECT_EQ(failed.seen.back(), "look stopped");
            const auto says = [&](const std::string& part) {
                return std::any_of(failed.warnings.begin(), failed.warnings.end(), [&](const std::string& w) {
                    return w.find(part) != std::string::npos;
                });
            };
            EXPECT_TRUE(says("could not kick: no kick script"));
            EXPECT_TRUE(says("failed its task: no kick script"));
            for (const std::string& w : ok.warnings) {
                EXPECT_EQ(w.find("fail"), std::string::npos) << w;
            }
        }

        TEST(WalkToBallAndKick, WalksThenKicksWhenLinedUpThenIsDone) {
            // the ball 2 m ahead of the robot on the line to the target: the right foot kicks; 0.2 s in the robot is
            // 1.79 m ahead and 0.14 m left (the right sole behind the ball), lined up: the kick with the ball 0.215 m
            // ahead, 0.135 m right of the torso, above a standing walk
            const std::vector<std::string> seen = play_from_two_metres(false).seen;

            const std::vector<std::string> expected{
                "walk 0.00 0.00 0.00",  // nothing known when the task arrives: stand
                "look along 1.00 0.00 -0.50",
                "walk 0.30 0.00 0.09",      // far: face the spot (4.5 deg left) and walk
                "look at 2.00 0.00 -0.38",  // the ball, in the torso frame
                "walk 0.00 0.00 0.00",      // lined up (spot 0.7 cm away): the approach stands
                "kick 0.22 -0.14 -0.38",    // and the kick, with the ball in the torso frame
                "look at 0.22 -0.14 -0.38",
                "kick stopped",  // Done: the play is finished, every skill task goes
                "walk stopped",
                "look stopped"};
            EXPECT_EQ(seen, expected) << testing::diff(expected, seen);
        }

        TEST(WalkToBallAndKick, ApproachTurnsFarAwayAndSideStepsNearTheSpot) {
            const WalkToBallAndKickConfig c;
            Eigen::Isometry3d Hft = Eigen::Isometry3d::Identity();
            // the spot 3 m behind the robot: turn on the spot, no forward speed
            const ApproachCommand behind = approach(c, Hft, {-3.0, 0.0}, {-4.5, 0.0}, false);
            EXPECT_DOUBLE_EQ(behind.velocity.x(), 0.0);
            EXPECT_NEAR(std::abs(behind.velocity.z()), c.max_turn, 1e-12);
            EXPECT_FALSE(behind.aligned);
            // near and facing the target: a side step towards the spot, no turn
            Hft.translation()          = Eigen::Vector3d(1.78, 0.10, 0.45);
            const ApproachCommand near = approach(c, Hft, {2.0, 0.0}, {4.5, 0.0}, false);
            EXPECT_NEAR(near.rSTt.x(), 0.0, 1e-12);
            EXPECT_NEAR(near.rSTt.y(), 0.04, 1e-12);
            EXPECT_NEAR(near.velocity.y(), c.near_gain * 0.04, 1e-12);
            EXPECT_NEAR(near.velocity.z(), 0.0, 1e-12);
            EXPECT_FALSE(near.aligned);
            // on the spot for the left foot: aligned
            Hft.translation() = Eigen::Vector3d(1.78, -0.14, 0.45);
            EXPECT_TRUE(approach(c, Hft, {2.0, 0.0}, {4.5, 0.0}, true).aligned);
        }

        TEST(WalkToBallAndKick, TheFootOnTheBallsSideOfTheTargetLineKicks) {
            // target at -x; the ball left of the robot's line to it (seen from the robot): left foot
            EXPECT_TRUE(kick_with_left({0.0, 0.0}, {-1.0, 0.5}, {-4.5, 0.0}));
            EXPECT_FALSE(kick_with_left({0.0, 0.0}, {-1.0, -0.5}, {-4.5, 0.0}));
        }

    }  // namespace
}  // namespace kestrel::module::strategy
