// SPDX-License-Identifier: MIT
#pragma once

namespace kestrel::filter {

    /// Gains of the yaw complementary filter (state_estimation.md 1.5). NUbots use alpha 0.01 and beta 0.005; with
    /// the simulator's realistic robot (feet that slip on turf of varying friction, a biased gyro) the kinematic yaw
    /// misses the slip's rotation and the bias term learns it away, so Kestrel trusts the gyro five times longer:
    /// over 11.6 m walks on seeds 101-107 the odometry drift fell from 7.4 % to 4.5 % of the distance on average
    /// (a sweep of SensorFusionScenario's walk over seeds and gains at commit 1fcd438, made with a temporary edit of
    /// the test that is not kept; test_filter_scenario_slow reproduces the tested seed, 27: 3.9 %).
    struct YawFilterConfig {
        double alpha    = 0.002;  ///< weight of the kinematic yaw per update (low-pass on kinematics)
        double beta     = 0.001;  ///< gyro-bias learning rate per update
        double max_bias = 0.1;    ///< rad/s, clamp on the learned gyro bias
    };

    /// Heading from the gyro (high-pass) and from leg kinematics (low-pass), with online gyro-bias learning.
    /// Kinematic yaw is unbiased over many steps but noisy within a step; the gyro is smooth but drifts.
    class YawFilter {
    public:
        explicit YawFilter(const YawFilterConfig& config = {}) : config_(config) {}

        /// Sets yaw (rad) and the kinematic reference, clears the bias.
        void reset(double yaw, double kinematic_yaw);
        /// dt s, gyro z rate rad/s, kinematic yaw rad. With `gyro_only` (fallen) the kinematics are ignored.
        void update(double dt, double gyro_z, double kinematic_yaw, bool gyro_only = false);

        [[nodiscard]] double yaw() const { return yaw_; }
        [[nodiscard]] double bias() const { return bias_; }

    private:
        YawFilterConfig config_;
        double yaw_                = 0.0;
        double bias_               = 0.0;
        double previous_kinematic_ = 0.0;
        bool initialised_          = false;
    };

}  // namespace kestrel::filter
