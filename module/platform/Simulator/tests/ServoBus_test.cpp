// SPDX-License-Identifier: MIT
// The simulated servo bus: what a silent, a torque-off, an overheating and an erroring servo do to the commands and
// the readings, with the Dynamixel error bits; bad faults and bad config are refused naming the field.
#include "ServoBus.hpp"

#include <chrono>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/config/Config.hpp"

namespace kestrel::module::platform {
    namespace {

        using namespace std::chrono_literals;
        using message::platform::InjectServoFault;
        using Kind          = InjectServoFault::Kind;
        namespace dynamixel = message::platform::dynamixel;

        Clock::time_point at(Clock::duration d) {
            return Clock::time_point(d);
        }

        TEST(ServoBus, TheErrorBitsAreTheDynamixelHardwareErrorStatus) {
            // Protocol 2.0 control table address 70 (e-manual; ROBOTIS dynamixel_hardware_interface)
            EXPECT_EQ(dynamixel::INPUT_VOLTAGE_ERROR, 1);
            EXPECT_EQ(dynamixel::OVERHEATING_ERROR, 4);
            EXPECT_EQ(dynamixel::MOTOR_ENCODER_ERROR, 8);
            EXPECT_EQ(dynamixel::ELECTRICAL_SHOCK_ERROR, 16);
            EXPECT_EQ(dynamixel::OVERLOAD_ERROR, 32);
            EXPECT_EQ(dynamixel::DEFAULT_SHUTDOWN, 52);  // Shutdown (address 63) factory value
        }

        TEST(ServoBus, AHealthyServoPassesCommandsAndReadingsThrough) {
            ServoBus bus(3, ServoBusConfig{});
            const auto t = bus.command(1, {0.5, 0.8, true});
            ASSERT_TRUE(t);
            EXPECT_DOUBLE_EQ(t->position, 0.5);
            EXPECT_DOUBLE_EQ(t->gain, 0.8);
            EXPECT_TRUE(bus.update(at(10ms)).empty());
            std::vector<double> q{0.1, 0.2, 0.3};
            std::vector<double> v{1.0, 2.0, 3.0};
            const auto status = bus.read(q, v);
            ASSERT_EQ(status.size(), 3U);
            EXPECT_EQ(q, (std::vector<double>{0.1, 0.2, 0.3}));
            EXPECT_EQ(status[1].missed, 0);
            EXPECT_EQ(status[1].hardware_error, 0);
            EXPECT_DOUBLE_EQ(status[1].temperature_celsius, 40.0);
        }

        TEST(ServoBus, ASilentServoRepeatsItsLastAnswerAndGetsNoWrites) {
            ServoBus bus(2, ServoBusConfig{});
            std::vector<double> q{0.1, 0.2};
            std::vector<double> v{0.0, 0.5};
            (void)bus.read(q, v);
            bus.inject({1, Kind::NO_ANSWER, at(20ms)});
            // not yet: it answers
            EXPECT_TRUE(bus.update(at(10ms)).empty());
            q = {0.15, 0.25};
            EXPECT_EQ(bus.read(q, v)[1].missed, 0);
            EXPECT_DOUBLE_EQ(q[1], 0.25);
            // from 20 ms on: timeouts, the last answer repeats, writes are lost
            EXPECT_TRUE(bus.update(at(20ms)).empty());
            for (int i = 1; i <= 3; ++i) {
                q                 = {0.3, 0.9};
                v                 = {0.0, 7.0};
                const auto status = bus.read(q, v);
                EXPECT_EQ(status[1].missed, i);
                EXPECT_EQ(status[0].missed, 0);
                EXPECT_DOUBLE_EQ(q[1], 0.25);
                EXPECT_DOUBLE_EQ(v[1], 0.5);
                EXPECT_DOUBLE_EQ(q[0], 0.3);
            }
            EXPECT_FALSE(bus.command(1, {1.0, 1.0, true}));
            EXPECT_TRUE(bus.command(0, {1.0, 1.0, true}));
            // cleared: it answers again
            bus.inject({1, Kind::NONE, at(50ms)});
            (void)bus.update(at(50ms));
            q = {0.3, 0.9};
            EXPECT_EQ(bus.read(q, v)[1].missed, 0);
            EXPECT_DOUBLE_EQ(q[1], 0.9);
        }

        TEST(ServoBus, ATorqueOffServoIsLimpWhateverItIsToldAndStillAnswers) {
            ServoBus bus(1, ServoBusConfig{});
            ASSERT_TRUE(bus.command(0, {0.4, 1.0, true}));
            bus.inject({0, Kind::TORQUE_OFF, at(0ms)});
            const auto changed = bus.update(at(0ms));
            ASSERT_EQ(changed.size(), 1U);
            EXPECT_FALSE(changed[0].second.torque_enabled);
            const auto t = bus.command(0, {0.7, 1.0, true});
            ASSERT_TRUE(t);
            EXPECT_FALSE(t->torque_enabled);
            std::vector<double> q{0.2};
            std::vector<double> v{0.0};
            const auto status = bus.read(q, v);
            EXPECT_EQ(status[0].missed, 0);
            EXPECT_EQ(status[0].hardware_error, 0);
        }

        TEST(ServoBus, AnOverheatingServoLosesTorqueThenSetsTheBitAndShutsDown) {
            ServoBusConfig c;  // ambient 40, derating from 70, limit 80, 0.3 of the torque at the limit
            ServoBus bus(1, c);
            ASSERT_TRUE(bus.command(0, {0.4, 1.0, true}));
            bus.inject({0, Kind::OVERHEATING, at(0ms), 10.0});
            std::vector<double> q{0.4};
            std::vector<double> v{0.0};
            // 2 s: 60 degrees C, full torque
            (void)bus.update(at(2s));
            EXPECT_DOUBLE_EQ(bus.torque(0), 1.0);
            EXPECT_DOUBLE_EQ(bus.read(q, v)[0].temperature_celsius, 60.0);
            // 3.5 s: 75 degrees C, halfway down the derating: 0.65 of the torque, sent to the world as the gain
            const auto derated = bus.update(at(3500ms));
            ASSERT_EQ(derated.size(), 1U);
            EXPECT_NEAR(derated[0].second.gain, 0.65, 1e-9);
            EXPECT_TRUE(derated[0].second.torque_enabled);
            auto status = bus.read(q, v);
            EXPECT_DOUBLE_EQ(status[0].temperature_celsius, 75.0);
            EXPECT_EQ(status[0].hardware_error, 0);
            // a command now is derated too
            EXPECT_NEAR(bus.command(0, {0.5, 1.0, true})->gain, 0.65, 1e-9);
            // 4 s: 80 degrees C, the limit: the error bit and the shutdown
            const auto off = bus.update(at(4s));
            ASSERT_EQ(off.size(), 1U);
            EXPECT_FALSE(off[0].second.torque_enabled);
            status = bus.read(q, v);
            EXPECT_EQ(status[0].hardware_error, dynamixel::OVERHEATING_ERROR);
            EXPECT_FALSE(bus.command(0, {0.5, 1.0, true})->torque_enabled);
            // a reboot (NONE) clears it
            bus.inject({0, Kind::NONE, at(5s)});
            const auto back = bus.update(at(5s));
            ASSERT_EQ(back.size(), 1U);
            EXPECT_TRUE(back[0].second.torque_enabled);
            EXPECT_DOUBLE_EQ(back[0].second.gain, 1.0);
            EXPECT_EQ(bus.read(q, v)[0].hardware_error, 0);
        }

        TEST(ServoBus, HardwareErrorBitsShutDownOnlyForTheShutdownMask) {
            ServoBus bus(2, ServoBusConfig{});
            bus.inject({0, Kind::HARDWARE_ERROR, at(0ms), 5.0, dynamixel::INPUT_VOLTAGE_ERROR});
            bus.inject({1, Kind::HARDWARE_ERROR, at(0ms), 5.0, dynamixel::OVERLOAD_ERROR});
            (void)bus.update(at(0ms));
            EXPECT_DOUBLE_EQ(bus.torque(0), 1.0);  // a voltage error is reported, the servo keeps going
            EXPECT_DOUBLE_EQ(bus.torque(1), 0.0);  // an overload shuts it down
            std::vector<double> q{0.0, 0.0};
            std::vector<double> v{0.0, 0.0};
            const auto status = bus.read(q, v);
            EXPECT_EQ(status[0].hardware_error, dynamixel::INPUT_VOLTAGE_ERROR);
            EXPECT_EQ(status[1].hardware_error, dynamixel::OVERLOAD_ERROR);
        }

        TEST(ServoBus, BadFaultsAreRefusedNamingTheField) {
            ServoBus bus(20, ServoBusConfig{});
            try {
                bus.inject({20, Kind::TORQUE_OFF});
                FAIL() << "servo 20 accepted";
            } catch (const std::invalid_argument& e) {
                EXPECT_NE(std::string(e.what()).find("InjectServoFault.servo: expected 0..19, got 20"),
                          std::string::npos)
                    << e.what();
            }
            EXPECT_THROW(bus.inject({-1, Kind::TORQUE_OFF}), std::invalid_argument);
            EXPECT_THROW(bus.inject({3, Kind::OVERHEATING, at(0ms), 0.0}), std::invalid_argument);
            EXPECT_THROW(bus.inject({3, Kind::OVERHEATING, at(0ms), std::nan("")}), std::invalid_argument);
            EXPECT_THROW(bus.inject({3, static_cast<Kind>(9)}), std::invalid_argument);
        }

        TEST(ServoBus, ConfigNeedsTheTemperaturesInOrder) {
            const auto doc = config::Document::from_string(
                "ambient_temperature: 40\nderating_temperature: 90\ntemperature_limit: 80\nminimum_torque: 0.3\n",
                "Simulator.yaml");
            try {
                (void)config::read<ServoBusConfig>(doc);
                FAIL() << "accepted a derating temperature above the limit";
            } catch (const config::Error& e) {
                EXPECT_NE(std::string(e.what()).find("Simulator.yaml"), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find("derating_temperature"), std::string::npos) << e.what();
            }
        }

    }  // namespace
}  // namespace kestrel::module::platform
