// SPDX-License-Identifier: MIT
// Servo health from the readings alone: missed reads, Hardware Error Status bits, temperature and a servo that does
// not follow its goal, each detected and cleared; on the module harness one ServoHealth message and one log line per
// change; readings of the wrong size change nothing.
#include "ServoHealth.hpp"

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/framework/Configuration.hpp"
#include "kestrel/framework/Harness.hpp"

namespace kestrel::module::input {
    namespace {

        using namespace std::chrono_literals;
        using message::platform::RawSensors;
        using message::platform::ServoStatus;
        using message::platform::ServoTargets;
        using Health        = message::input::ServoHealth;
        namespace dynamixel = message::platform::dynamixel;

        /// A reading of `n` servos at `t`, all at 0 rad, 40 degrees C, answering.
        RawSensors reading(std::size_t n, Clock::duration t) {
            RawSensors r;
            r.timestamp = Clock::time_point(t);
            r.joint_position.assign(n, 0.0);
            r.joint_velocity.assign(n, 0.0);
            r.servo_status.assign(n, ServoStatus{0, 40.0, 0});
            return r;
        }

        TEST(ServoJudge, ASilentServoIsAFaultAfterTheConfiguredMissedReads) {
            ServoJudge judge(3, ServoHealthConfig{});
            EXPECT_FALSE(judge.update(reading(3, 0ms)));
            for (int missed = 1; missed <= 3; ++missed) {
                RawSensors r             = reading(3, missed * 10ms);
                r.servo_status[2].missed = missed;
                EXPECT_EQ(judge.update(r), missed == 3) << missed;
            }
            EXPECT_EQ(judge.servos()[2].state, Health::State::FAULT);
            EXPECT_EQ(judge.servos()[2].reason, Health::Reason::NO_ANSWER);
            EXPECT_EQ(judge.servos()[0].state, Health::State::OK);
            EXPECT_EQ(describe(judge.servos()[2]), "FAULT (no answer: 3 reads without a status packet), 40 degrees C");
            // it answers again
            EXPECT_TRUE(judge.update(reading(3, 40ms)));
            EXPECT_EQ(judge.servos()[2].state, Health::State::OK);
        }

        TEST(ServoJudge, HardwareErrorBitsAreAFaultNamedByBit) {
            ServoJudge judge(2, ServoHealthConfig{});
            RawSensors r                     = reading(2, 0ms);
            r.servo_status[1].hardware_error = dynamixel::OVERLOAD_ERROR | dynamixel::INPUT_VOLTAGE_ERROR;
            EXPECT_TRUE(judge.update(r));
            EXPECT_EQ(judge.servos()[1].reason, Health::Reason::HARDWARE_ERROR);
            EXPECT_EQ(describe(judge.servos()[1]), "FAULT (hardware error: input voltage, overload), 40 degrees C");
        }

        TEST(ServoJudge, AHotServoIsAWarningUntilItHasCooledBelowTheHysteresis) {
            ServoJudge judge(1, ServoHealthConfig{});  // warning at 70, clears below 67
            const auto at = [&](double celsius, int tick) {
                RawSensors r                          = reading(1, tick * 10ms);
                r.servo_status[0].temperature_celsius = celsius;
                (void)judge.update(r);
                return judge.servos()[0].state;
            };
            EXPECT_EQ(at(69.0, 0), Health::State::OK);
            EXPECT_EQ(at(70.0, 1), Health::State::WARNING);
            EXPECT_EQ(judge.servos()[0].reason, Health::Reason::HOT);
            EXPECT_EQ(at(68.0, 2), Health::State::WARNING);
            EXPECT_EQ(at(67.0, 3), Health::State::OK);
            // an error bit outranks the heat
            RawSensors r                          = reading(1, 40ms);
            r.servo_status[0].temperature_celsius = 80.0;
            r.servo_status[0].hardware_error      = dynamixel::OVERHEATING_ERROR;
            (void)judge.update(r);
            EXPECT_EQ(judge.servos()[0].state, Health::State::FAULT);
            EXPECT_EQ(describe(judge.servos()[0]), "FAULT (hardware error: overheating), 80 degrees C");
        }

        TEST(ServoJudge, AServoFarFromItsGoalForTheTrackingTimeIsNotFollowing) {
            ServoJudge judge(2, ServoHealthConfig{});  // 0.4 rad for 0.25 s
            judge.command({0, 0.0, 1.0, true});
            judge.command({1, 0.0, 0.0, false});  // told to be limp: never judged
            int tick      = 0;
            const auto at = [&](double q0, double q1) {
                RawSensors r        = reading(2, tick++ * 10ms);
                r.joint_position[0] = q0;
                r.joint_position[1] = q1;
                (void)judge.update(r);
            };
            at(0.0, 0.0);
            // 0.5 rad off: not yet at 0.2 s, a fault by 0.25 s
            for (int i = 0; i < 20; ++i) {
                at(0.5, 1.0);
            }
            EXPECT_EQ(judge.servos()[0].state, Health::State::OK);
            for (int i = 0; i < 6; ++i) {
                at(0.5, 1.0);
            }
            EXPECT_EQ(judge.servos()[0].reason, Health::Reason::NOT_FOLLOWING);
            EXPECT_NEAR(judge.servos()[0].tracking_error, 0.5, 1e-12);
            EXPECT_EQ(judge.servos()[1].state, Health::State::OK);
            // in between (0.3 rad) nothing changes; close again for the tracking time: it follows
            for (int i = 0; i < 40; ++i) {
                at(0.3, 1.0);
            }
            EXPECT_EQ(judge.servos()[0].reason, Health::Reason::NOT_FOLLOWING);
            for (int i = 0; i < 27; ++i) {
                at(0.1, 1.0);
            }
            EXPECT_EQ(judge.servos()[0].state, Health::State::OK);
            // a stale reading (no answer) is never taken as not following
            judge.command({0, 2.0, 1.0, true});
            for (int i = 0; i < 40; ++i) {
                RawSensors r             = reading(2, tick++ * 10ms);
                r.servo_status[0].missed = 1;
                (void)judge.update(r);
            }
            EXPECT_EQ(judge.servos()[0].state, Health::State::OK);
        }

        TEST(ServoJudge, AReadingOfTheWrongSizeChangesNothing) {
            ServoJudge judge(3, ServoHealthConfig{});
            RawSensors r = reading(2, 0ms);
            r.servo_status.assign(2, ServoStatus{dynamixel::OVERLOAD_ERROR, 40.0, 9});
            EXPECT_FALSE(judge.update(r));
            RawSensors s = reading(3, 0ms);
            s.servo_status.assign(5, ServoStatus{dynamixel::OVERLOAD_ERROR, 40.0, 9});
            EXPECT_FALSE(judge.update(s));
            for (const auto& servo : judge.servos()) {
                EXPECT_EQ(servo.state, Health::State::OK);
            }
        }

        TEST(ServoHealth, EmitsOnceAtTheStartAndOncePerChangeWithOneLogLine) {
            testing::Harness h;
            const std::filesystem::path dir =
                std::filesystem::path(KESTREL_SOURCE_DIR) / "module/input/ServoHealth/config";
            auto& configuration = h.plant().extension<ConfigurationService>();
            configuration.set_layers(ConfigurationLayers{dir, "", "", "", 200ms});
            configuration.set_search_path({dir});
            h.install<ServoHealth>();
            h.record<Health>([](const Health& m) {
                std::string line;
                for (std::size_t i = 0; i < m.servos.size(); ++i) {
                    if (m.servos[i].state != Health::State::OK) {
                        line += std::to_string(i) + " " + message::input::to_string(m.servos[i].state) + " ";
                    }
                }
                return line.empty() ? std::string("all OK") : line;
            });
            h.record<LogMessage>([](const LogMessage& m) { return m.text; });
            h.start();

            h.emit(std::make_unique<RawSensors>(reading(20, 0ms)));
            h.emit(std::make_unique<RawSensors>(reading(20, 10ms)));  // nothing new
            auto hot                                  = std::make_unique<RawSensors>(reading(20, 20ms));
            hot->servo_status[12].temperature_celsius = 72.0;
            h.emit(std::move(hot));
            auto still_hot                                  = std::make_unique<RawSensors>(reading(20, 30ms));
            still_hot->servo_status[12].temperature_celsius = 73.0;  // the same state: no message, no line
            h.emit(std::move(still_hot));
            auto broken                                  = std::make_unique<RawSensors>(reading(20, 40ms));
            broken->servo_status[12].hardware_error      = dynamixel::OVERHEATING_ERROR;
            broken->servo_status[12].temperature_celsius = 80.0;
            h.emit(std::move(broken));
            h.emit(std::make_unique<RawSensors>(reading(20, 50ms)));

            EXPECT_TRUE(h.expect({
                "kestrel::message::input::ServoHealth: all OK",
                "kestrel::LogMessage: servo R_KNEE WARNING (hot), 72 degrees C",
                "kestrel::message::input::ServoHealth: 12 WARNING ",
                "kestrel::LogMessage: servo R_KNEE FAULT (hardware error: overheating), 80 degrees C",
                "kestrel::message::input::ServoHealth: 12 FAULT ",
                "kestrel::LogMessage: servo R_KNEE OK again: OK, 40 degrees C",
                "kestrel::message::input::ServoHealth: all OK",
            }));
        }

        TEST(ServoHealth, ChecksTheGoalsItSeesInServoTargets) {
            testing::Harness h;
            const std::filesystem::path dir =
                std::filesystem::path(KESTREL_SOURCE_DIR) / "module/input/ServoHealth/config";
            auto& configuration = h.plant().extension<ConfigurationService>();
            configuration.set_layers(ConfigurationLayers{dir, "", "", "", 200ms});
            configuration.set_search_path({dir});
            h.install<ServoHealth>();
            h.record<Health>(
                [](const Health& m) { return std::string(message::input::to_string(m.servos[13].reason)); });
            h.start();
            auto targets = std::make_unique<ServoTargets>();
            targets->targets.push_back({13, 1.2, 1.0, true});
            h.emit(std::move(targets));
            // the left knee stays at 0 rad (limp): a fault after 0.25 s
            for (int i = 0; i <= 30; ++i) {
                h.emit(std::make_unique<RawSensors>(reading(20, i * 10ms)));
            }
            EXPECT_TRUE(h.expect({"kestrel::message::input::ServoHealth: none",
                                  "kestrel::message::input::ServoHealth: not following its goal"}));
        }

    }  // namespace
}  // namespace kestrel::module::input
