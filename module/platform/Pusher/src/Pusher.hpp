// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include <Eigen/Core>

#include "kestrel/framework/Reactor.hpp"
#include "kestrel/sim/World.hpp"

namespace kestrel::module::platform {

    /// A push for the Pusher: a force on the robot's torso for a while, from `at` on.
    struct Push {
        Eigen::Vector3d force_f = Eigen::Vector3d::Zero();  ///< (N) in the field frame {f}
        double duration         = 0.1;                      ///< s, > 0 (whole physics steps: sim::World::push)
        Clock::time_point at{};  ///< when it starts (plant clock); a time already past: at once
    };

    /// Pusher, for tests and evaluation only (no robot role installs it; it is the hand of the experimenter, not a
    /// part of the robot): applies Push messages to one robot of a simulated world through sim::World::push, at the
    /// first sensor reading at or after their time (a 10 ms grid with the default sensor period). It reads nothing
    /// of the world: what the push did is for the robot's sensors and a test's judge to find out.
    ///
    /// Consumes: Push (Trigger); message::platform::RawSensors (Trigger, the clock on which pushes start)
    /// Emits:    nothing; a log line per push (force, duration, impulse)
    /// Config:   none; the world and robot are constructor arguments
    class Pusher : public Reactor {
    public:
        /// Pushes robot `robot` of `world` (which must outlive the plant; a stepped plant in lock-step with it).
        Pusher(Environment environment, sim::World& world, int robot);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::platform
