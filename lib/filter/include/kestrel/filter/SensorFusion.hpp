// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>

#include <Eigen/Geometry>

#include "kestrel/filter/AnchorOdometry.hpp"
#include "kestrel/filter/FallDetector.hpp"
#include "kestrel/filter/FootDown.hpp"
#include "kestrel/filter/MahonyFilter.hpp"
#include "kestrel/filter/StabilityEstimator.hpp"
#include "kestrel/filter/YawFilter.hpp"

namespace kestrel::filter {

    /// Every parameter of the sensor filter pipeline.
    struct SensorFusionConfig {
        MahonyConfig mahony{};
        YawFilterConfig yaw{};
        FootDownConfig foot_down{};
        FallDetectorConfig fall{};
        StabilityConfig stability{};
        /// s, time constants of the velocity low-pass (x, y); state_estimation.md 1.4
        Eigen::Vector2d velocity_time_constant{0.05, 0.05};
        /// rad: at rest, an accelerometer this far from the estimated "up" re-seeds roll and pitch from gravity
        double reseed_angle = 0.5;
        /// s: the same disagreement re-seeds without the gyro being quiet once it has lasted this long with the
        /// accelerometer reading 1 g (a settling or rocking robot after a fall; no walk tilts the specific force
        /// that far at 1 g, and Mahony's correction vanishes for an estimate turned half round)
        double reseed_hold = 0.2;
    };

    /// One tick of proprioception.
    struct SensorFusionInput {
        double dt                     = 0.0;                      ///< s since the previous tick
        Eigen::Vector3d accelerometer = Eigen::Vector3d::Zero();  ///< m/s^2, specific force in {t}
        Eigen::Vector3d gyroscope     = Eigen::Vector3d::Zero();  ///< rad/s in {t}
        std::optional<std::array<double, 2>> foot_load;           ///< N (left, right) from touch sensors, if any
        Eigen::Isometry3d Htl = Eigen::Isometry3d::Identity();    ///< left sole in torso (forward kinematics)
        Eigen::Isometry3d Htr = Eigen::Isometry3d::Identity();    ///< right sole in torso
        bool quasi_static     = false;  ///< the robot is standing still: trust the accelerometer more
    };

    /// The sensor filter's algorithm (state_estimation.md 1): foot-down, Mahony roll/pitch, yaw fusion,
    /// anchor-point odometry, fall detection, the measured stance, velocity. The module around it only converts
    /// messages.
    class SensorFusion {
    public:
        explicit SensorFusion(const SensorFusionConfig& config = {});

        /// Restarts odometry with the torso over the world origin (anchor on the lower foot) and the filters at
        /// their configured start; call when localisation is re-seeded or the robot is picked up.
        void reset();
        void update(const SensorFusionInput& in);

        /// Torso in the world (odometry frame {w}).
        [[nodiscard]] const Eigen::Isometry3d& Hwt() const { return odometry_.Hwt(); }
        /// Robot frame in world: torso x-y and yaw only, on the ground.
        [[nodiscard]] Eigen::Isometry3d Hwr() const;
        /// Torso velocity in the world, m/s (low-passed finite difference; zero while fallen).
        [[nodiscard]] const Eigen::Vector3d& vTw() const { return velocity_; }
        [[nodiscard]] const Eigen::Isometry3d& Hwp() const { return odometry_.Hwp(); }
        [[nodiscard]] PlantedPhase phase() const { return foot_down_.phase(); }
        [[nodiscard]] bool left_down() const { return foot_down_.left_down(); }
        [[nodiscard]] bool right_down() const { return foot_down_.right_down(); }
        [[nodiscard]] Balance balance() const { return fall_.state(); }
        /// The measured stance (StabilityEstimator): falls, and whether the robot stands still on both feet.
        [[nodiscard]] Stance stance() const { return stability_.stance(); }
        /// Raw Mahony attitude (gyro yaw, not fused).
        [[nodiscard]] const Eigen::Quaterniond& attitude() const { return mahony_.Rwt(); }
        [[nodiscard]] const SensorFusionConfig& config() const { return config_; }

    private:
        SensorFusionConfig config_;
        MahonyFilter mahony_;
        YawFilter yaw_;
        FootDownDetector foot_down_;
        FallDetector fall_;
        StabilityEstimator stability_;
        AnchorOdometry odometry_;
        Eigen::Vector3d velocity_          = Eigen::Vector3d::Zero();
        Eigen::Vector3d previous_position_ = Eigen::Vector3d::Zero();
        bool started_                      = false;
        double disagreeing_                = 0.0;  ///< s the low-passed specific force has disagreed at 1 g
        Eigen::Vector3d force_lp_          = Eigen::Vector3d::Zero();  ///< m/s^2, low-passed accelerometer
    };

}  // namespace kestrel::filter
