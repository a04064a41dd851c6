// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include <Eigen/Geometry>

namespace kestrel::filter {

    /// Which feet carry the robot. LEFT: only the left foot is down.
    enum class PlantedPhase : std::uint8_t { DOUBLE = 0, LEFT = 1, RIGHT = 2 };

    /// Thresholds of the foot-down detector.
    struct FootDownConfig {
        double load_down         = 12.0;   ///< N, a foot's normal load above this sets it down
        double load_up           = 4.0;    ///< N, below this lifts it (hysteresis band between the two)
        double height_threshold  = 0.01;   ///< m, kinematic fallback: a sole this much above the other is up
        double height_hysteresis = 0.004;  ///< m, it comes down again below threshold - hysteresis
        double min_dwell         = 0.02;   ///< s, a foot keeps a new state at least this long
    };

    /// Foot-down detection (state_estimation.md 1.2) with hysteresis and a minimum dwell time, from the summed
    /// normal load of each foot's touch sensors or, without them, from the kinematic height rule: the sole that
    /// is clearly above the other (in the other's frame) is up. The planted phase is DOUBLE when both are down,
    /// and also when neither is (lifted or lying: no single support to anchor odometry on).
    class FootDownDetector {
    public:
        explicit FootDownDetector(const FootDownConfig& config = {}) : config_(config) {}

        /// dt s; load (N, left and right) when touch sensors exist; Htl, Htr: sole poses in the torso frame.
        void update(double dt,
                    const std::optional<std::array<double, 2>>& load,
                    const Eigen::Isometry3d& Htl,
                    const Eigen::Isometry3d& Htr);
        void reset();

        [[nodiscard]] bool left_down() const { return down_[0]; }
        [[nodiscard]] bool right_down() const { return down_[1]; }
        [[nodiscard]] PlantedPhase phase() const;

    private:
        /// Applies a wanted state to one foot, honouring the dwell time.
        void settle(std::size_t foot, bool wanted, double dt);

        FootDownConfig config_;
        std::array<bool, 2> down_{true, true};
        std::array<double, 2> since_{0.0, 0.0};  ///< s in the current state
    };

}  // namespace kestrel::filter
