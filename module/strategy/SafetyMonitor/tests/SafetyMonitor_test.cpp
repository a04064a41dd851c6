// SPDX-License-Identifier: MIT
// The reaction to servo faults on the module harness, with stand-in skills that write down what they are asked: an
// arm fault changes nothing; a leg fault takes the walk to zero velocity, then plays Stand once the walk has stopped
// and holds it, the play's own walk and a get-up kept off the legs; healthy again, the play resumes; a leg fault
// while the robot is down plays Relax. Also the choice of servos and the config's errors.
#include "SafetyMonitor.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/config/Config.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/framework/Harness.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/strategy.hpp"

namespace kestrel::module::strategy {
    namespace {

        using namespace std::chrono_literals;
        using message::behaviour::Stability;
        using message::motion::PlayScript;
        using message::motion::WalkState;
        using Health   = message::input::ServoHealth;
        using WalkTask = message::motion::Walk;
        using GetUp    = message::motion::GetUp;
        using message::motion::BodyServos;

        /// Stand-ins: the walk writes down its velocity and says STOPPED 0.2 s after it is given zero; a script is
        /// Done 0.5 s after it starts; a get-up asks for StandUpBack. The walk and the scripts drive the body's
        /// servos (Needs BodyServos), as the real ones do, so only one of them has the legs.
        class Skills : public director::BehaviourReactor {
        public:
            explicit Skills(Environment env, std::vector<std::string>& seen) : BehaviourReactor(std::move(env)) {
                auto last = std::make_shared<std::string>();
                auto note = [&seen, last](const std::string& line) {
                    if (*last != line) {
                        *last = line;
                        seen.push_back(line);
                    }
                };
                on<Provide<BodyServos>>().then([] {});
                on<Provide<WalkTask>, Needs<BodyServos>, Every<100, Per<std::chrono::seconds>>>().then(
                    [this, note](const WalkTask& w, RunReason) {
                        emit<Task>(std::make_unique<BodyServos>());
                        char text[48];
                        std::snprintf(text, sizeof(text), "walk %.2f", w.velocity_target.x());
                        note(text);
                        const bool still = w.velocity_target.isZero();
                        if (!still) {
                            zero_since_.reset();
                            report(WalkState::State::WALKING);
                        } else if (!zero_since_) {
                            zero_since_ = powerplant.clock().now();
                        } else if (powerplant.clock().now() - *zero_since_ >= 200ms) {
                            report(WalkState::State::STOPPED);
                        }
                    });
                on<Provide<PlayScript>, Needs<BodyServos>, Every<100, Per<std::chrono::seconds>>>().then(
                    [this, note](const PlayScript& p, RunReason reason) {
                        if (reason == RunReason::NEW_TASK) {
                            note("play " + p.name);
                            script_start_ = powerplant.clock().now();
                        }
                        if (powerplant.clock().now() - script_start_ >= 500ms) {
                            note("played " + p.name);
                            emit<Task>(std::make_unique<director::Done>());
                            return;
                        }
                        emit<Task>(std::make_unique<BodyServos>());
                    });
                on<Provide<GetUp>, Needs<PlayScript>>().then([this, note] {
                    note("get up");
                    emit<Task>(std::make_unique<PlayScript>(PlayScript{"StandUpBack", 1.0}));
                });
            }

        private:
            void report(WalkState::State s) {
                if (s != reported_) {
                    reported_ = s;
                    auto w    = std::make_unique<WalkState>();
                    w->state  = s;
                    emit(std::move(w));
                }
            }
            std::optional<Clock::time_point> zero_since_;
            Clock::time_point script_start_{};
            WalkState::State reported_ = WalkState::State::UNKNOWN;
        };

        /// The play's root tasks, asked for by the test.
        class Play : public director::BehaviourReactor {
        public:
            explicit Play(Environment env) : BehaviourReactor(std::move(env)) {}
            void walk(double speed) {
                emit<Task>(std::make_unique<WalkTask>(WalkTask{{speed, 0.0, 0.0}}), 10);
                powerplant.run_until_idle();
            }
            void get_up() {
                emit<Task>(std::make_unique<GetUp>(), 20);
                powerplant.run_until_idle();
            }
        };

        Health healthy() {
            Health h;
            h.servos.resize(20);
            return h;
        }

        Health failing(int servo, Health::State state, Health::Reason reason) {
            Health h               = healthy();
            h.servos[servo].state  = state;
            h.servos[servo].reason = reason;
            return h;
        }

        void stance(testing::Harness& h, Stability s) {
            auto sensors       = std::make_unique<message::input::Sensors>();
            sensors->stability = s;
            h.plant().emit(std::move(sensors));
        }

        struct Fixture {
            Fixture() {
                const std::filesystem::path dir =
                    std::filesystem::path(KESTREL_SOURCE_DIR) / "module/strategy/SafetyMonitor/config";
                auto& configuration = h.plant().extension<ConfigurationService>();
                configuration.set_layers(ConfigurationLayers{dir, "", "", "", 200ms});
                configuration.set_search_path({dir});
                h.install<director::Director>();
                h.install<SafetyMonitor>();
                h.install<Skills>(seen);
                play = &h.install<Play>();
                h.record<LogMessage>([](const LogMessage& m) { return m.text; });
                h.start();
            }
            std::vector<std::string> logs() const {
                std::vector<std::string> out;
                for (const auto& e : h.events()) {
                    out.push_back(e.text);
                }
                return out;
            }
            testing::Harness h;
            std::vector<std::string> seen;
            Play* play = nullptr;
        };

        TEST(SafetyMonitor, ALegFaultStopsTheWalkThenStandsAndHoldsAnArmFaultKeepsPlaying) {
            Fixture f;
            stance(f.h, Stability::DYNAMIC);
            // the play walks
            f.play->walk(0.2);
            f.h.advance_by(300ms);
            // an arm servo fails: nothing changes
            f.h.emit(std::make_unique<Health>(failing(0, Health::State::FAULT, Health::Reason::NO_ANSWER)));
            f.h.advance_by(300ms);
            // the left knee fails: the walk is slowed to zero, stops, then the robot stands and holds
            f.h.emit(std::make_unique<Health>(failing(13, Health::State::FAULT, Health::Reason::NOT_FOLLOWING)));
            f.h.advance_by(1500ms);
            // the play asks again (and a get-up): neither gets the legs
            f.play->walk(0.3);
            f.play->get_up();
            f.h.advance_by(500ms);
            // healthy again: the SafeStop goes, the get-up (above the walk) plays, then nothing holds it back
            f.h.emit(std::make_unique<Health>(healthy()));
            f.h.advance_by(300ms);

            const std::vector<std::string> expected{"walk 0.20",
                                                    "walk 0.00",  // the SafeStop's walk: the step ends, it stops
                                                    "play Stand",
                                                    "played Stand",  // held: no other play follows
                                                    "get up",
                                                    "play StandUpBack"};
            EXPECT_TRUE(testing::events_equal(expected, f.seen));
            const std::vector<std::string> lines = f.logs();
            const auto has                       = [&](const std::string& text) {
                return std::find(lines.begin(), lines.end(), text) != lines.end();
            };
            EXPECT_TRUE(
                has("servo R_SHOULDER_PITCH FAULT (no answer) is not one the robot stands on: it keeps playing"))
                << testing::diff({}, lines);
            EXPECT_TRUE(has("servo L_KNEE FAULT (not following its goal) : stopping the play, standing still"))
                << testing::diff({}, lines);
            EXPECT_TRUE(has("stopped: standing still (Stand)")) << testing::diff({}, lines);
            EXPECT_TRUE(has("the leg servos are healthy again: the play resumes")) << testing::diff({}, lines);
        }

        TEST(SafetyMonitor, ALegFaultWhileDownLiesStill) {
            Fixture f;
            stance(f.h, Stability::FALLEN);
            f.play->get_up();
            f.h.advance_by(100ms);
            f.h.emit(std::make_unique<Health>(failing(8, Health::State::FAULT, Health::Reason::HARDWARE_ERROR)));
            f.h.advance_by(1s);
            // the get-up had started its script; the SafeStop takes the body and lies still
            EXPECT_TRUE(testing::events_equal({"get up", "play StandUpBack", "play Relax", "played Relax"}, f.seen));
        }

        TEST(SafetyMonitor, AHotLegServoStopsOnlyWhenWarningsDo) {
            SafetyMonitorConfig c;
            std::vector<bool> legs(20, false);
            legs[12]         = true;
            const Health hot = failing(12, Health::State::WARNING, Health::Reason::HOT);
            EXPECT_EQ(stopping_servos(c, legs, hot), std::vector<int>{12});
            c.stop_on_warning = false;
            EXPECT_TRUE(stopping_servos(c, legs, hot).empty());
            EXPECT_TRUE(stopping_servos(c, legs, failing(3, Health::State::FAULT, Health::Reason::NO_ANSWER)).empty());
        }

        TEST(SafetyMonitor, AnUnknownServoNameIsAConfigErrorNamingTheKey) {
            const auto doc = config::Document::from_string(
                "stop_for: [R_KNEE, LEFT_KNEE]\nstop_on_warning: true\npriority: 1000\nstop_timeout: 3.0\n",
                "SafetyMonitor.yaml");
            try {
                (void)config::read<SafetyMonitorConfig>(doc);
                FAIL() << "LEFT_KNEE accepted";
            } catch (const config::Error& e) {
                const std::string what = e.what();
                EXPECT_NE(what.find("SafetyMonitor.yaml"), std::string::npos) << what;
                EXPECT_NE(what.find("stop_for"), std::string::npos) << what;
                EXPECT_NE(what.find("LEFT_KNEE"), std::string::npos) << what;
            }
        }

    }  // namespace
}  // namespace kestrel::module::strategy
