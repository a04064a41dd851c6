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
    };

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
