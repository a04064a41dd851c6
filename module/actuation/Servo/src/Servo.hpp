// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::actuation {

    /// Servo: single servos as Director providers, one provider per `message::motion::Servo<ID>` (ID 0..19). A task
    /// ramps the servo's target linearly from its latest encoder angle so that it arrives at `goal_time` (as the
    /// NUbots platforms turn a goal time into a moving speed), sends it at 100 Hz, and is Done once the goal time
    /// has passed; the target then holds.
    ///
    /// Consumes: message::motion::Servo<0..19> (Provide); message::input::Sensors (the start angles)
    /// Emits:    message::platform::ServoTargets (one servo per batch), Done when the goal time has passed
    /// Config:   none
    ///
    /// The servo groups (actuation/Servos: BodyServos, HeadServos) reach the platform directly, not through these
    /// providers, so the Director does not arbitrate between a group and a single servo of it: a behaviour uses one
    /// or the other for a servo.
    class Servo : public director::BehaviourReactor {
    public:
        explicit Servo(Environment environment);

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
