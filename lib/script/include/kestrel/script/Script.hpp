// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace kestrel::script {

    /// One servo's goal in a keyframe.
    struct Target {
        std::size_t servo = 0;    ///< servo index (for the NUgus: ServoID order 0..19)
        double position   = 0.0;  ///< rad, joint angle to reach at the end of the frame
        double gain       = 1.0;  ///< fraction [0, 1] of the servo's nominal position gain while moving and holding
        double torque     = 1.0;  ///< fraction of full torque, 0 (limp) .. 1
    };

    /// A keyframe: the listed servos reach their targets `duration` after the previous frame ends. Servos not
    /// listed keep their last command.
    struct Frame {
        std::chrono::duration<double> duration{1.0};  ///< s, > 0
        std::vector<Target> targets;
    };

    /// A keyframe motion (Stand, KickRight, ...).
    struct Script {
        std::string name;
        std::vector<Frame> frames;

        /// Sum of the frame durations, s.
        [[nodiscard]] double duration() const;
    };

    /// What one servo should do at an instant of a script.
    struct Setpoint {
        bool active          = false;  ///< the script has commanded this servo (false: leave it to others)
        double position      = 0.0;    ///< rad
        double gain          = 0.0;
        double torque        = 0.0;  ///< 0 .. 1
        double goal_time     = 0.0;  ///< s since script start at which `goal_position` is due
        double goal_position = 0.0;  ///< rad, the current frame's target
    };

    /// A script laid out in time for a robot with `servo_count` servos, starting from measured positions.
    /// Frame k ends at modifier * (d_0 + ... + d_k) seconds after the start. Each listed servo moves on a linear
    /// ramp from its previous goal (or its start position) so that it arrives exactly at the frame's end, then
    /// holds. Sampling never allocates.
    class Timeline {
    public:
        /// start_positions: rad per servo (size = servo count). modifier > 0 scales every duration (< 1 is
        /// faster). Throws std::invalid_argument for a servo index out of range, a non-positive duration or
        /// modifier.
        Timeline(const Script& script, std::span<const double> start_positions, double modifier = 1.0);

        /// Fills `out` (size = servo count) with each servo's setpoint at t seconds after the start; t is clamped
        /// to [0, duration()].
        void sample(double t, std::span<Setpoint> out) const;
        /// Index of the frame running at t (the last frame once finished).
        [[nodiscard]] std::size_t frame_at(double t) const;
        /// End time of frame k, s since the start.
        [[nodiscard]] double frame_end(std::size_t k) const { return ends_.at(k); }
        [[nodiscard]] std::size_t frame_count() const { return ends_.size(); }
        [[nodiscard]] double duration() const { return ends_.empty() ? 0.0 : ends_.back(); }
        [[nodiscard]] bool finished(double t) const { return t >= duration(); }
        [[nodiscard]] std::size_t servo_count() const { return servo_count_; }

    private:
        /// One servo's goal during one frame (flattened frame-major: index k * servo_count + servo).
        struct Goal {
            bool active   = false;
            double from   = 0.0;  ///< rad at the frame's start
            double to     = 0.0;  ///< rad at the frame's end
            double gain   = 0.0;
            double torque = 0.0;
        };
        std::size_t servo_count_ = 0;
        std::vector<double> ends_;
        std::vector<Goal> goals_;
    };

}  // namespace kestrel::script
