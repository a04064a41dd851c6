// SPDX-License-Identifier: MIT
#pragma once
// One push trial: the whole robot stands or walks, is pushed at the torso once, and the robot's sensors and the
// simulator's truth say what followed (Pusher_test and PushScenario_slow_test).

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <Eigen/Core>

#include "FaultScenario.hpp"
#include "Pusher.hpp"

namespace kestrel::scenario {

    constexpr double PUSH_AT        = 2.0;   ///< s, standing still or walking steadily by then
    constexpr double PUSH_DURATION  = 0.1;   ///< s, the force acts this long (impulse = force x duration)
    constexpr double MIN_AFTER_PUSH = 8.0;   ///< s simulated after the push at least (a push can tip it slowly)
    constexpr double MAX_AFTER_PUSH = 30.0;  ///< s at most: three get-up attempts and the walk after them
    constexpr double CARRY_ON       = 4.0;   ///< s simulated after the robot stands again (it walks or stands)

    struct PushOutcome {
        double impulse         = 0.0;    ///< N s
        bool measured_unstable = false;  ///< the robot's Stability said FALLING or FALLEN at some reading (a
                                         ///< FALLING it recovered from is a wobble, not a fall)
        bool detected_fall   = false;    ///< the sensor filter announced FALLEN
        bool truth_fell      = false;    ///< the judge: the torso tilted over 60 degrees
        bool stood_again     = false;    ///< GetUp reported standing, measured
        double stood_after   = -1.0;     ///< s from the push until it stood again (measured; -1: never)
        int get_up_attempts  = 0;        ///< get-up scripts GetUp played until it stood
        double walked_after  = 0.0;      ///< m (truth) from 1 s after standing again to the end
        bool standing_at_end = false;    ///< the measured stability at the end is STANDING (standing trials)
        bool leg_fault       = false;    ///< the safety monitor stopped the play for a leg servo (never, here)
        std::string events;
        /// stayed up by both the robot's measurement (no FALLEN) and the truth
        [[nodiscard]] bool stayed_up() const { return !detected_fall && !truth_fell; }
    };

    /// Pushes the robot (seed `seed`: its variation and sensor noise) with `impulse` N s along the field direction
    /// `u` (unit) while it walks with `velocity` (zero: stands).
    inline PushOutcome push_trial(std::uint64_t seed,
                                  const Eigen::Vector3d& velocity,
                                  const Eigen::Vector3d& u,
                                  double impulse) {
        Scenario s(seed, velocity);
        s.run_for(PUSH_AT);
        auto push          = std::make_unique<module::platform::Push>();
        push->force_f      = u * (impulse / PUSH_DURATION);
        push->duration     = PUSH_DURATION;
        push->at           = s.now();
        const auto push_at = push->at;
        s.emit(std::move(push));
        // long enough to fall; after a fall until it has stood again for a while (or the longest wait)
        s.run_for(MIN_AFTER_PUSH);
        while (s.player->falls > 0 && s.world.time() < PUSH_AT + MAX_AFTER_PUSH &&
               !(s.player->stood_after_fall &&
                 s.now() > *s.player->stood_after_fall +
                               std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(CARRY_ON)))) {
            s.run_for(0.5);
        }
        PushOutcome out;
        out.impulse           = impulse;
        out.measured_unstable = s.player->ever_unstable;
        out.detected_fall     = s.player->falls > 0;
        out.truth_fell        = s.judge->fell;
        out.stood_again       = s.player->said("GetUp: standing, measured");
        if (s.player->stood_after_fall) {
            out.walked_after = s.judge->moved_since(*s.player->stood_after_fall + std::chrono::seconds(1));
            out.stood_after  = std::chrono::duration<double>(*s.player->stood_after_fall - push_at).count();
        }
        // "GetUp: standing, measured, after N get-up attempt(s)"
        const std::string said = s.player->text();
        const std::string mark = "standing, measured, after ";
        if (const auto at = said.find(mark); at != std::string::npos) {
            out.get_up_attempts = std::atoi(said.c_str() + at + mark.size());
        }
        out.standing_at_end = s.player->measured == Stability::STANDING;
        out.leg_fault       = s.player->said("stopping the play");
        out.events          = s.player->text();
        return out;
    }

}  // namespace kestrel::scenario
