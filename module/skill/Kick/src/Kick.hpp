// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::skill {

    /// Kick: plays KickLeft or KickRight (robot/nugus/scripts) with the foot on the ball's side, as a Director
    /// skill that only runs while the robot is STANDING, so a walk holding the legs is pushed to stop first.
    ///
    /// Consumes: message::motion::Kick (Provide, When Stability >= STANDING), Needs BodyServos;
    ///           message::input::Sensors (the joint angles a kick starts from)
    /// Emits:    message::motion::BodyServos (task) at 100 Hz, Done when the script has played
    /// Config:   none (scripts from robot/nugus/scripts)
    class Kick : public director::BehaviourReactor {
    public:
        explicit Kick(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::skill
