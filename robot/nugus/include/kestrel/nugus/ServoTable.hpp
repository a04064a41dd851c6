// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string_view>

namespace kestrel::nugus {

    /// Servo index in NUbots order (shared/utility/input/ServoID.hpp): scripts, sensor arrays and servo targets
    /// use it. Values 0..19.
    enum class ServoID : std::uint8_t {
        R_SHOULDER_PITCH = 0,
        L_SHOULDER_PITCH = 1,
        R_SHOULDER_ROLL  = 2,
        L_SHOULDER_ROLL  = 3,
        R_ELBOW          = 4,
        L_ELBOW          = 5,
        R_HIP_YAW        = 6,
        L_HIP_YAW        = 7,
        R_HIP_ROLL       = 8,
        L_HIP_ROLL       = 9,
        R_HIP_PITCH      = 10,
        L_HIP_PITCH      = 11,
        R_KNEE           = 12,
        L_KNEE           = 13,
        R_ANKLE_PITCH    = 14,
        L_ANKLE_PITCH    = 15,
        R_ANKLE_ROLL     = 16,
        L_ANKLE_ROLL     = 17,
        HEAD_YAW         = 18,
        HEAD_PITCH       = 19,
    };

    /// Number of servos (and of actuated joints in nugus.urdf).
    inline constexpr std::size_t SERVO_COUNT = 20;

    /// Dynamixel model driving a joint.
    enum class ServoModel : std::uint8_t { MX64, MX106, XH540_W270 };

    /// Ratings of one servo model at 14.8 V.
    struct ServoModelInfo {
        ServoModel model;
        std::string_view name;  ///< as in servos.yaml ("MX-64", ...)
        double stall_torque;    ///< N m
        double max_velocity;    ///< rad/s, no load
    };

    /// The three servo models used on the NUgus.
    inline constexpr std::array<ServoModelInfo, 3> SERVO_MODELS = {{
        {ServoModel::MX64, "MX-64", 7.3, 8.17},
        {ServoModel::MX106, "MX-106", 10.0, 5.76},
        {ServoModel::XH540_W270, "XH540-W270", 12.9, 6.0},
    }};

    /// One row of the servo table (robot/nugus/servos.yaml).
    struct ServoInfo {
        ServoID id;
        std::string_view name;   ///< ServoID name, e.g. "R_HIP_PITCH" (the script key)
        std::string_view joint;  ///< URDF joint name, e.g. "right_hip_pitch"
        ServoModel model;
        double lower;     ///< rad, lowest joint angle allowed
        double upper;     ///< rad, highest joint angle allowed
        ServoID mirror;   ///< the same servo on the other side (itself for the head)
        int mirror_sign;  ///< q[mirror] = mirror_sign * q[id] for a pose reflected through the x-z plane
        int bus_id;       ///< Dynamixel bus ID (ServoID + 1, unverified)
    };

    /// Encoder counts per output revolution (12-bit absolute encoder).
    inline constexpr int ENCODER_COUNTS_PER_REVOLUTION = 4096;
    /// Encoder count at joint angle 0.
    inline constexpr int ENCODER_ZERO_COUNT = 2048;
    /// rad per encoder count.
    inline constexpr double ENCODER_RESOLUTION = 2.0 * std::numbers::pi / ENCODER_COUNTS_PER_REVOLUTION;

    /// The servo table in ServoID order; row i has id == ServoID(i).
    inline constexpr std::array<ServoInfo, SERVO_COUNT> SERVO_TABLE = {{
        {ServoID::R_SHOULDER_PITCH,
         "R_SHOULDER_PITCH",
         "right_shoulder_pitch",
         ServoModel::MX64,
         -2.0,
         3.14,
         ServoID::L_SHOULDER_PITCH,
         1,
         1},
        {ServoID::L_SHOULDER_PITCH,
         "L_SHOULDER_PITCH",
         "left_shoulder_pitch",
         ServoModel::MX64,
         -2.0,
         3.14,
         ServoID::R_SHOULDER_PITCH,
         1,
         2},
        {ServoID::R_SHOULDER_ROLL,
         "R_SHOULDER_ROLL",
         "right_shoulder_roll",
         ServoModel::MX64,
         -2.0,
         0.5,
         ServoID::L_SHOULDER_ROLL,
         -1,
         3},
        {ServoID::L_SHOULDER_ROLL,
         "L_SHOULDER_ROLL",
         "left_shoulder_roll",
         ServoModel::MX64,
         -0.5,
         2.0,
         ServoID::R_SHOULDER_ROLL,
         -1,
         4},
        {ServoID::R_ELBOW, "R_ELBOW", "right_elbow_pitch", ServoModel::MX64, -2.8, 0.0, ServoID::L_ELBOW, 1, 5},
        {ServoID::L_ELBOW, "L_ELBOW", "left_elbow_pitch", ServoModel::MX64, -2.8, 0.0, ServoID::R_ELBOW, 1, 6},
        {ServoID::R_HIP_YAW, "R_HIP_YAW", "right_hip_yaw", ServoModel::MX106, -1.0, 1.0, ServoID::L_HIP_YAW, -1, 7},
        {ServoID::L_HIP_YAW, "L_HIP_YAW", "left_hip_yaw", ServoModel::MX106, -1.0, 1.0, ServoID::R_HIP_YAW, -1, 8},
        {ServoID::R_HIP_ROLL,
         "R_HIP_ROLL",
         "right_hip_roll",
         ServoModel::XH540_W270,
         -1.0,
         0.5,
         ServoID::L_HIP_ROLL,
         -1,
         9},
        {ServoID::L_HIP_ROLL,
         "L_HIP_ROLL",
         "left_hip_roll",
         ServoModel::XH540_W270,
         -0.5,
         1.0,
         ServoID::R_HIP_ROLL,
         -1,
         10},
        {ServoID::R_HIP_PITCH,
         "R_HIP_PITCH",
         "right_hip_pitch",
         ServoModel::XH540_W270,
         -2.4,
         1.4,
         ServoID::L_HIP_PITCH,
         1,
         11},
        {ServoID::L_HIP_PITCH,
         "L_HIP_PITCH",
         "left_hip_pitch",
         ServoModel::XH540_W270,
         -2.4,
         1.4,
         ServoID::R_HIP_PITCH,
         1,
         12},
        {ServoID::R_KNEE, "R_KNEE", "right_knee_pitch", ServoModel::XH540_W270, 0.0, 2.7, ServoID::L_KNEE, 1, 13},
        {ServoID::L_KNEE, "L_KNEE", "left_knee_pitch", ServoModel::XH540_W270, 0.0, 2.7, ServoID::R_KNEE, 1, 14},
        {ServoID::R_ANKLE_PITCH,
         "R_ANKLE_PITCH",
         "right_ankle_pitch",
         ServoModel::XH540_W270,
         -1.6,
         1.0,
         ServoID::L_ANKLE_PITCH,
         1,
         15},
        {ServoID::L_ANKLE_PITCH,
         "L_ANKLE_PITCH",
         "left_ankle_pitch",
         ServoModel::XH540_W270,
         -1.6,
         1.0,
         ServoID::R_ANKLE_PITCH,
         1,
         16},
        {ServoID::R_ANKLE_ROLL,
         "R_ANKLE_ROLL",
         "right_ankle_roll",
         ServoModel::XH540_W270,
         -0.7,
         0.7,
         ServoID::L_ANKLE_ROLL,
         -1,
         17},
        {ServoID::L_ANKLE_ROLL,
         "L_ANKLE_ROLL",
         "left_ankle_roll",
         ServoModel::XH540_W270,
         -0.7,
         0.7,
         ServoID::R_ANKLE_ROLL,
         -1,
         18},
        {ServoID::HEAD_YAW, "HEAD_YAW", "neck_yaw", ServoModel::MX64, -1.5708, 1.5708, ServoID::HEAD_YAW, -1, 19},
        {ServoID::HEAD_PITCH, "HEAD_PITCH", "head_pitch", ServoModel::MX64, -0.6, 1.3, ServoID::HEAD_PITCH, 1, 20},
    }};

    /// The servo names in ServoID order ("R_SHOULDER_PITCH", ...): the script keys. The one list of them.
    inline constexpr std::array<std::string_view, SERVO_COUNT> SERVO_NAMES = [] {
        std::array<std::string_view, SERVO_COUNT> names{};
        for (std::size_t i = 0; i < SERVO_COUNT; ++i) {
            names[i] = SERVO_TABLE[i].name;
        }
        return names;
    }();

    /// The URDF joint of each servo in ServoID order ("right_shoulder_pitch", ...). The one list of them.
    inline constexpr std::array<std::string_view, SERVO_COUNT> SERVO_JOINTS = [] {
        std::array<std::string_view, SERVO_COUNT> joints{};
        for (std::size_t i = 0; i < SERVO_COUNT; ++i) {
            joints[i] = SERVO_TABLE[i].joint;
        }
        return joints;
    }();

    /// Integer index of a ServoID (0..19).
    constexpr std::size_t index(ServoID id) {
        return static_cast<std::size_t>(id);
    }

    /// The table row of a servo.
    constexpr const ServoInfo& servo_info(ServoID id) {
        return SERVO_TABLE[index(id)];
    }

    /// Ratings of a servo model.
    constexpr const ServoModelInfo& servo_model_info(ServoModel model) {
        return SERVO_MODELS[static_cast<std::size_t>(model)];
    }

    /// ServoID from its name ("R_HIP_PITCH"); nullopt for an unknown name.
    std::optional<ServoID> servo_id_from_name(std::string_view name);

    /// ServoID from the URDF joint it drives ("right_hip_pitch"); nullopt for an unknown joint.
    std::optional<ServoID> servo_id_from_joint(std::string_view joint);

    /// Servo angles (ServoID order, rad) of the pose reflected through the torso x-z plane.
    std::array<double, SERVO_COUNT> mirror_positions(const std::array<double, SERVO_COUNT>& q);

    /// Joint angle (rad) from a raw encoder count with the identity calibration (direction +1, offset 0).
    constexpr double angle_from_count(int count) {
        return (count - ENCODER_ZERO_COUNT) * ENCODER_RESOLUTION;
    }

}  // namespace kestrel::nugus
