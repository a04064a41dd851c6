// SPDX-License-Identifier: MIT
#include "kestrel/walk/WalkGenerator.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "kestrel/math/Rotation.hpp"

namespace kestrel::walk {

    namespace {
        /// Time slack when comparing the accumulated step time with the period (fixed-rate ticks sum inexactly).
        constexpr double TIME_EPSILON = 1e-9;
        /// Commands smaller than this on every axis count as "stop".
        constexpr double ZERO_COMMAND = 1e-9;

        bool is_zero(const Eigen::Vector3d& v) {
            return (v.array().abs() < ZERO_COMMAND).all();
        }

        math::PoseWaypoint waypoint_from(double time, const Eigen::Isometry3d& H) {
            math::PoseWaypoint w;
            w.time     = time;
            w.position = H.translation();
            w.rpy      = math::rotation_to_rpy(H.linear());
            return w;
        }
    }  // namespace

    std::string_view to_string(WalkState state) {
        switch (state) {
            case WalkState::UNKNOWN:
                return "UNKNOWN";
            case WalkState::STARTING:
                return "STARTING";
            case WalkState::WALKING:
                return "WALKING";
            case WalkState::STOPPING:
                return "STOPPING";
            case WalkState::STOPPED:
                return "STOPPED";
        }
        return "?";
    }

    std::string_view to_string(Phase phase) {
        switch (phase) {
            case Phase::DOUBLE:
                return "DOUBLE";
            case Phase::LEFT:
                return "LEFT";
            case Phase::RIGHT:
                return "RIGHT";
        }
        return "?";
    }

    WalkGenerator::WalkGenerator(const WalkConfig& config) : config_(config) {
        validate(config_);
        reset();
    }

    void WalkGenerator::set_config(const WalkConfig& config) {
        validate(config);
        config_ = config;
        if (state_ == WalkState::STOPPED) {
            reset();
        }
    }

    double WalkGenerator::lateral() const {
        return phase_ == Phase::LEFT ? -config_.step.width : config_.step.width;
    }

    Eigen::Vector3d WalkGenerator::neutral_torso() const {
        return config_.torso.position_offset + Eigen::Vector3d(0.0, 0.5 * lateral(), config_.torso.height);
    }

    bool WalkGenerator::swinging() const {
        return lifting_ && (state_ == WalkState::WALKING || state_ == WalkState::STOPPING);
    }

    void WalkGenerator::reset() {
        // park with the swing foot beside the planted one and t = T so that no step is in progress
        state_   = WalkState::STOPPED;
        t_       = config_.period;
        lifting_ = false;
        step_.setZero();
        vpt_start_.setZero();
        Hps_start_               = Eigen::Isometry3d::Identity();
        Hps_start_.translation() = Eigen::Vector3d(0.0, lateral(), 0.0);
        Hpt_start_               = math::pose_from_rpy(neutral_torso(), {0.0, config_.torso.pitch, 0.0});
        plan_transfer(neutral_torso());
    }

    void WalkGenerator::plan_transfer(const Eigen::Vector3d& torso_end) {
        const double T = config_.period;
        // the swing foot stays where it is: two identical waypoints
        const std::array<math::PoseWaypoint, 2> swing{waypoint_from(0.0, Hps_start_), waypoint_from(T, Hps_start_)};
        swing_.set(swing);
        // the torso moves at rest-to-rest from its start pose to the target, upright apart from the lean
        math::PoseWaypoint end;
        end.time                 = T;
        end.position             = torso_end;
        end.rpy                  = {0.0, config_.torso.pitch, 0.0};
        math::PoseWaypoint start = waypoint_from(0.0, Hpt_start_);
        start.velocity           = vpt_start_;
        const std::array<math::PoseWaypoint, 2> torso{start, end};
        torso_.set(torso);
    }

    void WalkGenerator::plan_step(const Eigen::Vector3d& velocity) {
        const WalkConfig& c = config_;
        const double T      = c.period;
        const double w      = lateral();
        const double side   = w < 0.0 ? -1.0 : 1.0;

        // the per-step displacement is the commanded velocity over one period, capped by the step limits
        step_ = (velocity * T).cwiseMax(-c.step.limits).cwiseMin(c.step.limits);
        // the apex and sway velocities use the clamped step so that speed and placement agree (motion.md 2.10)
        const Eigen::Vector3d v = step_ / T;

        // swing foot: start pose -> beside the planted foot at the apex -> landing flat on the ground
        std::array<math::PoseWaypoint, 3> swing{};
        swing[0]              = waypoint_from(0.0, Hps_start_);
        swing[1].time         = c.step.apex_ratio * T;
        swing[1].position     = {0.0, w, c.step.height};
        swing[1].velocity     = {v.x(), v.y(), 0.0};
        swing[1].rpy          = {0.0, 0.0, v.z() * c.step.apex_ratio * T};
        swing[1].rpy_velocity = {0.0, 0.0, v.z()};
        swing[2].time         = T;
        swing[2].position     = {step_.x(), w + step_.y(), 0.0};
        swing[2].rpy          = {0.0, 0.0, step_.z()};
        swing_.set(swing);

        // torso: start pose -> swayed over the planted foot -> between the feet of the next stance; its lean and
        // forward offset follow the step speed
        const Eigen::Vector3d& sway = c.torso.sway_offset;
        const Eigen::Vector3d offset =
            c.torso.position_offset + Eigen::Vector3d(c.torso.offset_per_speed * v.x(), 0.0, 0.0);
        const double pitch        = c.torso.pitch + c.torso.pitch_per_speed * v.x();
        const Eigen::Vector3d& fr = c.torso.final_position_ratio;
        std::array<math::PoseWaypoint, 3> torso{};
        torso[0]              = waypoint_from(0.0, Hpt_start_);
        torso[1].time         = c.torso.sway_ratio * T;
        torso[1].position     = Eigen::Vector3d(sway.x(), side * sway.y(), c.torso.height + sway.z()) + offset;
        torso[1].velocity     = {v.x(), v.y(), 0.0};
        torso[1].rpy          = {0.0, pitch, v.z() * c.torso.sway_ratio * T};
        torso[1].rpy_velocity = {0.0, 0.0, v.z()};
        torso[2].time         = T;
        torso[2].position = Eigen::Vector3d(fr.x() * step_.x(), 0.5 * w + fr.y() * step_.y(), c.torso.height) + offset;
        torso[2].rpy      = {0.0, pitch, fr.z() * step_.z()};
        torso_.set(torso);
    }

    void WalkGenerator::switch_feet() {
        // the landed swing foot becomes the planted one; re-express the start poses in its frame
        const Eigen::Isometry3d Hps_end = swing_.pose(config_.period);
        const Eigen::Isometry3d Hpt_end = torso_.pose(config_.period);
        Hps_start_                      = Hps_end.inverse();
        Hpt_start_                      = Hps_start_ * Hpt_end;
        phase_                          = phase_ == Phase::LEFT ? Phase::RIGHT : Phase::LEFT;
        t_                              = 0.0;
        ++steps_;
    }

    void WalkGenerator::update(double dt, const Eigen::Vector3d& velocity, Phase sensed) {
        const double T  = config_.period;
        const bool stop = is_zero(velocity);
        const bool done = t_ >= T - TIME_EPSILON;

        // transitions first (motion.md 2.6): a zero command finishes the step, a finished stop parks, a command
        // from rest starts; a step held at its end (only_switch_when_planted) first switches, then stops
        if (stop && state_ == WalkState::WALKING && !done) {
            state_ = WalkState::STOPPING;
        } else if (stop && state_ == WalkState::STARTING) {
            // nothing has lifted yet: bring the torso back from wherever it is, keeping its velocity
            Hpt_start_ = torso_.pose(t_);
            vpt_start_ = torso_.velocity(t_);
            state_     = WalkState::STOPPING;
            t_         = 0.0;
        } else if (state_ == WalkState::STOPPING && done) {
            state_ = WalkState::STOPPED;
        } else if (!stop && state_ == WalkState::STOPPED) {
            // plant the foot on the side we move away from, so the first swing goes the commanded way
            if (velocity.y() > ZERO_COMMAND ||
                (std::abs(velocity.y()) <= ZERO_COMMAND && velocity.z() > ZERO_COMMAND)) {
                phase_ = Phase::RIGHT;
            } else if (velocity.y() < -ZERO_COMMAND || velocity.z() < -ZERO_COMMAND) {
                phase_ = Phase::LEFT;
            }
            reset();
            state_ = WalkState::STARTING;
            t_     = 0.0;
        }

        // time moves only for plausible dt, and never past the end of the step
        const bool advance = dt > 0.0 && dt <= T;
        switch (state_) {
            case WalkState::STARTING: {
                if (advance) {
                    t_ = std::min(t_ + dt, T);
                }
                const Eigen::Vector3d& sway = config_.torso.start_sway_offset;
                const double side           = lateral() < 0.0 ? -1.0 : 1.0;
                plan_transfer(Eigen::Vector3d(sway.x(), side * sway.y(), config_.torso.height + sway.z()) +
                              config_.torso.position_offset);
                if (t_ >= T - TIME_EPSILON) {
                    // the torso is over the planted foot: the next update begins the first lifting step
                    Hps_start_ = swing_.pose(T);
                    Hpt_start_ = torso_.pose(T);
                    vpt_start_.setZero();
                    state_   = WalkState::WALKING;
                    t_       = 0.0;
                    lifting_ = true;
                    plan_step(velocity);
                }
                break;
            }
            case WalkState::WALKING: {
                if (advance) {
                    t_ = std::min(t_ + dt, T);
                }
                const bool landed = !config_.only_switch_when_planted || sensed != phase_;
                if (t_ >= T - TIME_EPSILON && landed) {
                    switch_feet();
                }
                plan_step(velocity);
                break;
            }
            case WalkState::STOPPING: {
                if (advance) {
                    t_ = std::min(t_ + dt, T);
                }
                // a lifting step lands beside the planted foot; a start that is cut short re-centres the torso
                if (lifting_) {
                    plan_step(Eigen::Vector3d::Zero());
                } else {
                    plan_transfer(neutral_torso());
                }
                break;
            }
            case WalkState::STOPPED:
            case WalkState::UNKNOWN: {
                reset();
                break;
            }
        }
    }

    Eigen::Isometry3d WalkGenerator::foot_pose(Side side) const {
        // the planted foot is the origin of {p}, the swing foot is Hps; both are seen from the torso
        const Eigen::Isometry3d Htp = Hpt().inverse();
        const bool planted          = (side == Side::LEFT) == (phase_ == Phase::LEFT);
        return planted ? Htp : Htp * Hps();
    }

}  // namespace kestrel::walk
