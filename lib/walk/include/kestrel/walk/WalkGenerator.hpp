// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string_view>

#include <Eigen/Geometry>

#include "kestrel/math/Trajectory.hpp"
#include "kestrel/walk/WalkConfig.hpp"

namespace kestrel::walk {

    /// Walk engine state (numbering as NUbots' WalkState).
    enum class WalkState : std::uint8_t { UNKNOWN = 0, STARTING = 1, WALKING = 2, STOPPING = 3, STOPPED = 4 };
    /// Which foot carries the robot: LEFT means the left foot is planted.
    enum class Phase : std::uint8_t { DOUBLE = 0, LEFT = 1, RIGHT = 2 };
    enum class Side : std::uint8_t { LEFT = 0, RIGHT = 1 };

    [[nodiscard]] std::string_view to_string(WalkState state);
    [[nodiscard]] std::string_view to_string(Phase phase);

    /// The open-loop quintic walk (motion.md 2.3-2.8). Each step plans one swing-foot and one torso trajectory
    /// in the planted foot's sole frame {p}, three waypoints each (start, apex/sway, landing), as piecewise quintic
    /// splines that match position, velocity and acceleration. The start waypoint stays fixed for the step; the
    /// rest is re-planned from the command every update, so a command change bends the rest of the step. The
    /// planted foot switches on the clock at the end of each step (no double support). Velocity commands are in
    /// the torso frame (m/s, m/s, rad/s) and should already be slew-limited (VelocityLimiter).
    ///
    /// States: STOPPED (parked: feet together, nothing moves) -> STARTING (one period: the torso sways over the
    /// planted foot, no foot lifts) -> WALKING (steps) -> STOPPING (a zero command finishes the current step,
    /// landing beside the planted foot) -> STOPPED. A zero command while STARTING returns the torso to the middle
    /// without lifting a foot. Updating never allocates.
    class WalkGenerator {
    public:
        /// Throws std::invalid_argument if the config is inconsistent (see validate()).
        explicit WalkGenerator(const WalkConfig& config = {});

        /// Replaces the parameters; a stopped engine re-parks with them, a walking one uses them from now on.
        void set_config(const WalkConfig& config);
        [[nodiscard]] const WalkConfig& config() const { return config_; }

        /// Parks the engine: feet side by side at step width, torso at its neutral pose, state STOPPED, t = T.
        void reset();

        /// Advances by dt seconds with the command `velocity` (vx m/s, vy m/s, vyaw rad/s) in the torso frame.
        /// `sensed` is the planted phase from the foot sensors; only used with only_switch_when_planted.
        /// dt <= 0 or dt > period leaves the time unchanged (the trajectories are still re-planned).
        void update(double dt, const Eigen::Vector3d& velocity, Phase sensed = Phase::DOUBLE);

        /// Foot sole pose in the torso frame, Htf (the IK target) for the left or right foot.
        [[nodiscard]] Eigen::Isometry3d foot_pose(Side side) const;
        /// Torso in the planted foot's frame, Hpt, at the current time.
        [[nodiscard]] Eigen::Isometry3d Hpt() const { return torso_.pose(t_); }
        /// Swing foot in the planted foot's frame, Hps, at the current time.
        [[nodiscard]] Eigen::Isometry3d Hps() const { return swing_.pose(t_); }
        /// Torso velocity in {p} (m/s) at the current time.
        [[nodiscard]] Eigen::Vector3d torso_velocity() const { return torso_.velocity(t_); }
        /// Swing-foot velocity in {p} (m/s) at the current time.
        [[nodiscard]] Eigen::Vector3d swing_velocity() const { return swing_.velocity(t_); }

        [[nodiscard]] WalkState state() const { return state_; }
        /// The engine's planted foot (never DOUBLE).
        [[nodiscard]] Phase phase() const { return phase_; }
        /// Time into the current step; s, in [0, period].
        [[nodiscard]] double time() const { return t_; }
        /// Number of support-foot switches since construction.
        [[nodiscard]] std::uint64_t step_count() const { return steps_; }
        /// This step's planned displacement of the swing foot's landing relative to the neutral stance
        /// (x m, y m, yaw rad): clamp(v T, -limits, +limits).
        [[nodiscard]] const Eigen::Vector3d& step() const { return step_; }
        /// True while the swing foot is in the air (a lifting step of WALKING or STOPPING).
        [[nodiscard]] bool swinging() const;

    private:
        /// Signed lateral position of the swing foot's neutral place in {p}: -width when LEFT is planted.
        [[nodiscard]] double lateral() const;
        /// Builds the lifting step's trajectories from the fixed start poses and the command.
        void plan_step(const Eigen::Vector3d& velocity);
        /// Builds a non-lifting transfer: swing foot held, torso moved to `torso_end` (in {p}).
        void plan_transfer(const Eigen::Vector3d& torso_end);
        /// Torso position at rest in {p} for the current planted foot.
        [[nodiscard]] Eigen::Vector3d neutral_torso() const;
        /// Swaps planted and swing foot at the end of a step.
        void switch_feet();

        WalkConfig config_;
        WalkState state_             = WalkState::STOPPED;
        Phase phase_                 = Phase::LEFT;
        double t_                    = 0.0;
        bool lifting_                = false;  ///< whether the current step lifts the swing foot
        std::uint64_t steps_         = 0;
        Eigen::Vector3d step_        = Eigen::Vector3d::Zero();
        Eigen::Isometry3d Hps_start_ = Eigen::Isometry3d::Identity();
        Eigen::Isometry3d Hpt_start_ = Eigen::Isometry3d::Identity();
        Eigen::Vector3d vpt_start_   = Eigen::Vector3d::Zero();  ///< torso start velocity of a transfer, m/s in {p}
        math::Trajectory swing_;
        math::Trajectory torso_;
    };

}  // namespace kestrel::walk
