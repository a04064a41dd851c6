// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <utility>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::actuation {

    /// Servo: single servos as Director providers, one provider per `message::motion::Servo<ID>` (ID 0..19), and the
    /// only module that sends servo targets to the platform. A task ramps the servo's target linearly from its latest
    /// encoder angle so that it arrives at `goal_time` (as the NUbots platforms turn a goal time into a moving
    /// speed), sends the ramp at 100 Hz until it arrives (a goal time of 0 sends the target once), and is Done once
    /// the goal time has passed; the target then holds. A task re-emitted with the same goal keeps its ramp.
    ///
    /// The targets of one control tick are batched: every provider run adds its servo to a pending batch and a
    /// low-priority flush reaction, queued behind the runs of the same tick, emits them as one ServoTargets per
    /// servo group (the body, ServoID 0..17, and the head, 18..19), so the head and the body never share a message.
    ///
    /// Consumes: message::motion::Servo<0..19> (Provide); message::input::Sensors (the start angles)
    /// Emits:    message::platform::ServoTargets (one per tick and servo group with something to send), Done when
    ///           the goal time has passed
    /// Config:   none
    ///
    /// actuation/Servos (BodyServos, HeadServos) installs this module itself when a plant does not have it yet; a
    /// second install binds nothing.
    class Servo : public director::BehaviourReactor {
    public:
        explicit Servo(Environment environment);

        /// Installs Servo in `plant` unless it already has one (what actuation/Servos calls in its constructor).
        static void ensure_installed(PowerPlant& plant);

    private:
        struct State;
        std::shared_ptr<State> state_;
        template <int ID>
        void provide();
        template <int... IDS>
        void provide_all(std::integer_sequence<int, IDS...> /*ids*/) {
            (provide<IDS>(), ...);
        }
    };

}  // namespace kestrel::module::actuation
