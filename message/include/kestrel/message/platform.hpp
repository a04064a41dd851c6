// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// Platform messages: what actuation sends to the robot's servos and what the platform (the Simulator module, or
/// the hardware IO module) reports from its sensors and cameras. Plain values; consumers link kestrel::framework
/// (Clock) and kestrel::visualmesh_lens (Lens).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/framework/Clock.hpp"
#include "kestrel/visualmesh/Lens.hpp"

namespace kestrel::message::platform {

    /// One servo's command, in the robot's servo order (kestrel::nugus::ServoID for the NUgus).
    struct ServoTarget {
        int id              = 0;     ///< servo index (ServoID)
        double position     = 0.0;   ///< rad, joint angle target (URDF joint angle)
        double gain         = 1.0;   ///< fraction [0, 1] of the servo's nominal position gain
        bool torque_enabled = true;  ///< false: no torque at all (limp)
    };

    /// A batch of servo commands for one control tick; servos not listed keep their previous target.
    struct ServoTargets {
        Clock::time_point time{};          ///< when the command was made (plant clock)
        std::vector<ServoTarget> targets;  ///< (n) any subset of the servos
    };

    /// Bits of a Dynamixel's "Hardware Error Status" (Protocol 2.0 control table, address 70, 1 byte; ROBOTIS
    /// e-manual, X and MX (2.0) series control tables; the same table in ROBOTIS' dynamixel_hardware_interface,
    /// `HardwareErrorStatusTable`). Any bit set also sets the alert bit (bit 7) of the ERR byte of every status
    /// packet the servo sends; bits 6 and 7 are unused (always 0), bit 1 is the motor hall sensor on the models that
    /// have one.
    namespace dynamixel {
        inline constexpr std::uint8_t INPUT_VOLTAGE_ERROR    = 1U << 0U;  ///< input voltage out of the configured range
        inline constexpr std::uint8_t MOTOR_HALL_ERROR       = 1U << 1U;  ///< motor hall sensor out of range
        inline constexpr std::uint8_t OVERHEATING_ERROR      = 1U << 2U;  ///< internal temperature over its limit
        inline constexpr std::uint8_t MOTOR_ENCODER_ERROR    = 1U << 3U;  ///< motor encoder malfunction
        inline constexpr std::uint8_t ELECTRICAL_SHOCK_ERROR = 1U << 4U;  ///< electric shock or too little power
        inline constexpr std::uint8_t OVERLOAD_ERROR         = 1U << 5U;  ///< persistent load over the maximum output
        /// the factory Shutdown mask (address 63, default 52): these errors also switch the servo's torque off
        inline constexpr std::uint8_t DEFAULT_SHUTDOWN = OVERHEATING_ERROR | ELECTRICAL_SHOCK_ERROR | OVERLOAD_ERROR;
    }  // namespace dynamixel

    /// What one servo's last status packet said, beside its position and velocity: the health a servo bus reports.
    struct ServoStatus {
        /// dynamixel::* bits of the Hardware Error Status (address 70) in the last status packet; 0 = no error
        std::uint8_t hardware_error = 0;
        double temperature_celsius  = 0.0;  ///< degrees C, Present Temperature (address 146), 1 degree resolution
        /// consecutive reads that got no status packet (a timeout on the bus); 0 means this reading is fresh. While
        /// it is above 0 the servo's joint position, velocity and the fields above repeat the last answered values.
        int missed = 0;
    };

    /// Raw readings of the robot's sensors at one instant, before any filtering (input to SensorFilter).
    struct RawSensors {
        Clock::time_point timestamp{};                            ///< when the readings were taken (plant clock)
        Eigen::Vector3d accelerometer = Eigen::Vector3d::Zero();  ///< (m/s^2) specific force in torso {t}; +g on z
                                                                  ///< when upright
        Eigen::Vector3d gyroscope = Eigen::Vector3d::Zero();      ///< (rad/s) angular velocity about {t} axes
        std::vector<double> joint_position;  ///< (20) rad, servo order, quantised to the encoder resolution
        std::vector<double> joint_velocity;  ///< (20) rad/s, servo order
        /// (8) N, foot touch/pressure zones: left front-left, front-right, back-left, back-right, then right the same
        std::array<double, 8> foot_touch{};
        /// (20) servo order: each servo's error flags, temperature and missed reads; empty when the platform reports
        /// no servo status
        std::vector<ServoStatus> servo_status;
    };

    /// Simulator only, for tests and evaluation: a fault of one simulated servo, from `at` on.
    struct InjectServoFault {
        enum class Kind : std::uint8_t {
            NONE      = 0,       ///< clear the servo's fault: it answers, has torque and is at ambient temperature
            NO_ANSWER = 1,       ///< no status packet any more (the reading repeats, `missed` counts); it gets no
                                 ///< writes either (a cut bus line), so it holds its last goal
            TORQUE_OFF  = 2,     ///< Torque Enable 0: limp whatever it is told, still answering, no error bit
            OVERHEATING = 3,     ///< heats up at `heating_rate`; its torque limit falls from the platform's derating
                                 ///< temperature; at the temperature limit OVERHEATING_ERROR is set and, as the
                                 ///< default Shutdown mask says, the torque goes off
            HARDWARE_ERROR = 4,  ///< reports `hardware_error` at once; torque off if a bit is in DEFAULT_SHUTDOWN
        };
        int servo = 0;                      ///< servo index (ServoID)
        Kind kind = Kind::NONE;             ///< what goes wrong
        Clock::time_point at{};             ///< when it starts (plant clock); a time already past: at the next reading
        double heating_rate         = 5.0;  ///< degrees C per s, OVERHEATING only, > 0
        std::uint8_t hardware_error = 0;    ///< dynamixel::* bits, HARDWARE_ERROR only
    };

    [[nodiscard]] constexpr const char* to_string(InjectServoFault::Kind k) {
        switch (k) {
            case InjectServoFault::Kind::NONE:
                return "NONE";
            case InjectServoFault::Kind::NO_ANSWER:
                return "NO_ANSWER";
            case InjectServoFault::Kind::TORQUE_OFF:
                return "TORQUE_OFF";
            case InjectServoFault::Kind::OVERHEATING:
                return "OVERHEATING";
            case InjectServoFault::Kind::HARDWARE_ERROR:
                return "HARDWARE_ERROR";
        }
        return "?";
    }

    /// One camera image, as a real camera module delivers it: pixels, the lens, and where the camera was at exposure
    /// as the robot itself knows it (its encoders and its odometry), never the simulator's truth. Pixel (i, j) is
    /// column i, row j from the top-left, stored row-major (j * width + i); the lens follows visualmesh's pixel
    /// convention (pixel centres at (i + 0.5, j + 0.5)).
    struct Image {
        Clock::time_point timestamp{};  ///< exposure time (plant clock)
        std::string camera;             ///< camera name, e.g. "head"
        int width  = 0;                 ///< px
        int height = 0;                 ///< px
        std::vector<std::uint8_t> rgb;  ///< (height x width x 3) 8-bit RGB
        visualmesh::Lens lens{};        ///< the lens this image was made with (vision projects with it)
        /// camera frame {c} (x optical axis, y left, z up) in the torso frame {t} at exposure: forward kinematics
        /// of the head's encoder readings
        Eigen::Isometry3d Htc = Eigen::Isometry3d::Identity();
        /// world (odometry frame {w}) to camera at exposure, Htc^-1 Htw with the odometry interpolated to the
        /// exposure time; empty until the odometry covers that time
        std::optional<Eigen::Isometry3d> Hcw;
    };

    /// Simulator only: the truth behind one Image (same camera and timestamp), for training data, the labels
    /// stand-in classifier and evaluation. Like GroundTruth, no robot module may read it.
    struct CameraGroundTruth {
        Clock::time_point timestamp{};     ///< exposure time of the Image it belongs to
        std::string camera;                ///< camera name, e.g. "head"
        int width  = 0;                    ///< px
        int height = 0;                    ///< px
        std::vector<std::uint8_t> labels;  ///< (height x width) sim::Label classes; empty unless asked for
        std::vector<float> depth;  ///< (height x width) m along each ray, +infinity: nothing; empty unless asked
        Eigen::Isometry3d Hfc = Eigen::Isometry3d::Identity();  ///< true camera frame {c} in the field frame {f}
    };

    /// Simulator only: ground truth at the time of a RawSensors reading, for tests and for judging estimators. No
    /// robot module may read it (message/tests/TruthStaysOut_test.cpp checks the sources): only evaluation code and
    /// stand-ins whose names say so.
    struct GroundTruth {
        Clock::time_point timestamp{};                          ///< plant clock
        Eigen::Isometry3d Hft = Eigen::Isometry3d::Identity();  ///< torso {t} in the field frame {f}
        Eigen::Vector3d vTf   = Eigen::Vector3d::Zero();        ///< (m/s) torso velocity in {f}
        Eigen::Vector3d rBFf  = Eigen::Vector3d::Zero();        ///< (m) ball centre in {f}
        Eigen::Vector3d vBf   = Eigen::Vector3d::Zero();        ///< (m/s) ball velocity in {f}
    };

}  // namespace kestrel::message::platform
