// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string_view>

#include "kestrel/filter/FallDetector.hpp"

namespace kestrel::filter {

    /// How stable the body is, measured: ordered so that `>= DYNAMIC` means on its feet (the same order as
    /// message::behaviour::Stability, which the sensor filter fills from it).
    enum class Stance : std::uint8_t { FALLEN = 1, FALLING = 2, DYNAMIC = 3, STATIC = 4, STANDING = 5 };

    struct StabilityConfig {
        double upright_angle =
            0.45;  ///< rad, the torso tilts less than this from vertical (a NUgus stands pitched 0.2-0.35)
        double still_rate = 0.2;  ///< rad/s, the gyro's magnitude stays under this for the body to be still
        double hold_time  = 0.3;  ///< s, STATIC held this long (upright, both feet down, still) is STANDING
    };

    /// The measured stance from the fall detector, the attitude, the feet and the gyro: FALLEN and FALLING as the
    /// fall detector says; else STATIC while the torso is upright, both feet carry the robot and the body is still,
    /// STANDING once that has lasted hold_time, DYNAMIC otherwise (walking, kicking, swaying, one foot up). A
    /// script or an open-loop engine that ended says nothing: this does.
    class StabilityEstimator {
    public:
        explicit StabilityEstimator(const StabilityConfig& config = {}) : config_(config) {}

        /// dt s since the last update; tilt rad of the torso from vertical; rate rad/s the gyro's magnitude.
        Stance update(double dt, Balance balance, double tilt, double rate, bool left_down, bool right_down);
        void reset() {
            stance_    = Stance::DYNAMIC;
            still_for_ = 0.0;
        }
        [[nodiscard]] Stance stance() const { return stance_; }

    private:
        StabilityConfig config_;
        Stance stance_    = Stance::DYNAMIC;
        double still_for_ = 0.0;  ///< s the static conditions have held
    };

    [[nodiscard]] std::string_view to_string(Stance stance);

}  // namespace kestrel::filter
