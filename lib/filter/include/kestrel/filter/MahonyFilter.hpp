// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Geometry>

namespace kestrel::filter {

    /// Gains and start state of the Mahony attitude filter (state_estimation.md 1.3; NUbots SensorFilter.yaml).
    struct MahonyConfig {
        double kp_standing = 0.8;                      ///< 1/s, accelerometer correction gain while quasi-static
        double kp_dynamic  = 0.2;                      ///< 1/s, while walking, falling or anything else
        double ki          = 0.1;                      ///< 1/s^2, gyro-bias integral gain (0: no bias estimate)
        Eigen::Vector3d initial_rpy{0.0, 0.178, 0.0};  ///< rad, start attitude (the NUgus leans ~10 deg forward)
        Eigen::Vector3d initial_bias{0.0, 0.0, 0.0};   ///< rad/s, start gyro bias
    };

    /// Mahony complementary filter: integrates the gyroscope and pulls the predicted gravity direction towards the
    /// measured one. The accelerometer reads specific force in the torso frame (+1 g on z when upright). Yaw is
    /// gyro-only (unobservable from gravity); use YawFilter for a fused heading.
    class MahonyFilter {
    public:
        explicit MahonyFilter(const MahonyConfig& config = {});

        /// Back to the configured start attitude and bias.
        void reset();
        /// Sets the attitude Rwt (torso to world rotation) and zeroes the bias.
        void reset(const Eigen::Quaterniond& Rwt);

        /// One step of dt seconds with accelerometer (m/s^2) and gyroscope (rad/s) in the torso frame and the
        /// correction gain kp (1/s; pass kp_standing or kp_dynamic). dt <= 0 is ignored; a zero accelerometer
        /// (free fall) skips the correction.
        void update(double dt, const Eigen::Vector3d& accelerometer, const Eigen::Vector3d& gyroscope, double kp);

        /// Torso orientation in the world, Rwt.
        [[nodiscard]] const Eigen::Quaterniond& Rwt() const { return Rwt_; }
        /// Estimated gyro bias correction (rad/s), added to the gyro reading.
        [[nodiscard]] const Eigen::Vector3d& bias() const { return bias_; }
        [[nodiscard]] const MahonyConfig& config() const { return config_; }

    private:
        MahonyConfig config_;
        Eigen::Quaterniond Rwt_ = Eigen::Quaterniond::Identity();
        Eigen::Vector3d bias_   = Eigen::Vector3d::Zero();
    };

}  // namespace kestrel::filter
