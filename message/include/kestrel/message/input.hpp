// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Input messages: the filtered state of the robot's own body (SensorFilter). Consumers link kestrel::framework
/// (Clock).

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/framework/Clock.hpp"
#include "kestrel/message/behaviour.hpp"

namespace kestrel::message::input {

    /// Which feet carry the robot: LEFT means only the left foot is down.
    enum class PlantedPhase : std::uint8_t { DOUBLE = 0, LEFT = 1, RIGHT = 2 };

    /// One foot's contact state.
    struct Foot {
        bool down             = true;                           ///< carrying weight (touch sensors, with hysteresis)
        Eigen::Isometry3d Hwf = Eigen::Isometry3d::Identity();  ///< sole frame in the world (odometry) frame {w}
    };

    /// The robot's body state each sensor tick (SensorFilter).
    struct Sensors {
        Clock::time_point timestamp{};                            ///< time of the raw readings (plant clock)
        Eigen::Vector3d accelerometer = Eigen::Vector3d::Zero();  ///< (m/s^2) specific force in torso {t}
        Eigen::Vector3d gyroscope     = Eigen::Vector3d::Zero();  ///< (rad/s) about {t} axes
        std::vector<double> servo_position;                       ///< (20) rad, servo order (encoder readings)
        std::vector<double> servo_velocity;                       ///< (20) rad/s, servo order
        /// sole frames (left, right) in the torso frame, from forward kinematics of the servo positions
        std::array<Eigen::Isometry3d, 2> Hts{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
        std::array<Foot, 2> feet{};                             ///< (left, right)
        PlantedPhase planted_phase = PlantedPhase::DOUBLE;      ///< from feet[].down
        Eigen::Isometry3d Htw = Eigen::Isometry3d::Identity();  ///< world {w} to torso: the odometry (inverse of Hwt)
        Eigen::Isometry3d Hrw =
            Eigen::Isometry3d::Identity();                ///< world to robot {r} (torso x-y and yaw on the ground)
        Eigen::Vector3d vTw   = Eigen::Vector3d::Zero();  ///< (m/s) torso velocity in {w}, low-passed
        Eigen::Isometry3d Hwp = Eigen::Isometry3d::Identity();  ///< anchor (planted sole, flattened) in {w}
        /// measured from these readings (filter::StabilityEstimator): FALLEN, FALLING, DYNAMIC, STATIC or STANDING
        behaviour::Stability stability = behaviour::Stability::UNKNOWN;
    };

    /// The health of every servo, judged from the servos' own readings (input/ServoHealth); emitted when any
    /// servo's state or reason changes.
    struct ServoHealth {
        enum class State : std::uint8_t {
            OK      = 0,
            WARNING = 1,  ///< still working, but close to a fault (hot)
            FAULT   = 2,  ///< not doing what it is told, or not answering
        };
        enum class Reason : std::uint8_t {
            NONE           = 0,
            NO_ANSWER      = 1,  ///< `missed` consecutive reads without a status packet
            HARDWARE_ERROR = 2,  ///< the servo reports Hardware Error Status bits (platform::dynamixel)
            HOT            = 3,  ///< temperature over the warning threshold
            NOT_FOLLOWING  = 4,  ///< commanded with torque but far from its goal for a while (limp, blocked)
        };
        struct Servo {
            State state                 = State::OK;
            Reason reason               = Reason::NONE;
            std::uint8_t hardware_error = 0;    ///< platform::dynamixel bits of the last answer
            double temperature_celsius  = 0.0;  ///< degrees C, last answer
            int missed                  = 0;    ///< consecutive reads without an answer
            double tracking_error       = 0.0;  ///< rad, |goal - encoder| of the latest reading
        };
        Clock::time_point timestamp{};  ///< of the readings it was judged from (plant clock)
        std::vector<Servo> servos;      ///< (20) servo order
    };

    [[nodiscard]] constexpr const char* to_string(ServoHealth::State s) {
        switch (s) {
            case ServoHealth::State::OK:
                return "OK";
            case ServoHealth::State::WARNING:
                return "WARNING";
            case ServoHealth::State::FAULT:
                return "FAULT";
        }
        return "?";
    }

    [[nodiscard]] constexpr const char* to_string(ServoHealth::Reason r) {
        switch (r) {
            case ServoHealth::Reason::NONE:
                return "none";
            case ServoHealth::Reason::NO_ANSWER:
                return "no answer";
            case ServoHealth::Reason::HARDWARE_ERROR:
                return "hardware error";
            case ServoHealth::Reason::HOT:
                return "hot";
            case ServoHealth::Reason::NOT_FOLLOWING:
                return "not following its goal";
        }
        return "?";
    }

    /// The last second or so of odometry, so a consumer can ask where the torso was when an image was taken.
    struct SensorsHistory {
        struct Sample {
            Clock::time_point time{};
            Eigen::Isometry3d Htw = Eigen::Isometry3d::Identity();  ///< world to torso at `time`
        };
        std::vector<Sample> samples;  ///< (n) oldest first, times increasing

        /// Htw at `t`, interpolated between the neighbouring samples (linear translation, slerp rotation);
        /// nullopt outside the stored span.
        [[nodiscard]] std::optional<Eigen::Isometry3d> Htw_at(Clock::time_point t) const {
            if (samples.empty() || t < samples.front().time || t > samples.back().time) {
                return std::nullopt;
            }
            std::size_t i = 1;
            while (i < samples.size() && samples[i].time < t) {
                ++i;
            }
            if (i >= samples.size() || samples[i].time == t) {
                return samples[std::min(i, samples.size() - 1)].Htw;
            }
            const Sample& a = samples[i - 1];
            const Sample& b = samples[i];
            const double s = std::chrono::duration<double>(t - a.time) / std::chrono::duration<double>(b.time - a.time);
            Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
            H.translation()     = (1.0 - s) * a.Htw.translation() + s * b.Htw.translation();
            H.linear() =
                Eigen::Quaterniond(a.Htw.linear()).slerp(s, Eigen::Quaterniond(b.Htw.linear())).toRotationMatrix();
            return H;
        }
    };

}  // namespace kestrel::message::input
