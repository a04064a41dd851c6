// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string_view>

#include <Eigen/Geometry>

namespace kestrel::filter {

    /// Coarse balance state from the IMU alone.
    enum class Balance : std::uint8_t { UPRIGHT = 0, FALLING = 1, FALLEN = 2 };

    struct FallDetectorConfig {
        double fallen_angle  = 1.0;   ///< rad, torso z this far from world z is FALLEN
        double falling_angle = 0.6;   ///< rad, beyond this and tipping further is FALLING
        double falling_rate  = 0.8;   ///< rad/s, tilt rate (away from upright) that makes a large tilt FALLING
        double upright_angle = 0.45;  ///< rad, FALLEN/FALLING end only once the tilt is back below this
        double recover_time  = 0.5;   ///< s, the tilt must stay below upright_angle this long to be UPRIGHT again
    };

    /// Fall detection (motion.md 6.6): FALLEN beyond fallen_angle; FALLING beyond falling_angle while the tilt
    /// still grows faster than falling_rate; back to UPRIGHT only after recover_time below upright_angle.
    class FallDetector {
    public:
        explicit FallDetector(const FallDetectorConfig& config = {}) : config_(config) {}

        /// dt s, Rwt torso attitude. Returns the new state.
        Balance update(double dt, const Eigen::Matrix3d& Rwt);
        void reset() {
            state_         = Balance::UPRIGHT;
            previous_tilt_ = -1.0;
            upright_for_   = 0.0;
        }
        [[nodiscard]] Balance state() const { return state_; }
        /// Angle between torso z and world z, rad.
        [[nodiscard]] static double tilt(const Eigen::Matrix3d& Rwt);

    private:
        FallDetectorConfig config_;
        Balance state_        = Balance::UPRIGHT;
        double previous_tilt_ = -1.0;
        double upright_for_   = 0.0;
    };

    /// How a fallen robot lies, from the world-z components of the torso axes (motion.md 5.3).
    enum class Lying : std::uint8_t { UPRIGHT, FRONT, BACK, LEFT_SIDE, RIGHT_SIDE, UPSIDE_DOWN };

    /// Classifies by the torso axis that points most nearly along world z: x down -> FRONT, x up -> BACK,
    /// y up -> RIGHT_SIDE (lying on the right side), y down -> LEFT_SIDE, z up -> UPRIGHT, z down -> UPSIDE_DOWN.
    [[nodiscard]] Lying classify_lying(const Eigen::Matrix3d& Rwt);
    /// The same from the world's up direction in the torso frame, `up_t` (any length): the torso axis with the
    /// largest component of it, and that component's sign (classify_lying(Rwt) is classify_lying_up(Rwt.row(2))).
    [[nodiscard]] Lying classify_lying_up(const Eigen::Vector3d& up_t);
    [[nodiscard]] std::string_view to_string(Lying lying);
    [[nodiscard]] std::string_view to_string(Balance balance);

}  // namespace kestrel::filter
