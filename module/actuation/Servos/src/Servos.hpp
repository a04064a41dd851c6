// SPDX-License-Identifier: MIT
#pragma once

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::actuation {

    /// Servos: the servo groups as Director providers. Whoever holds BodyServos drives the legs and arms, whoever
    /// holds HeadServos the head.
    ///
    /// Consumes: message::motion::BodyServos (Provide), message::motion::HeadServos (Provide)
    /// Emits:    message::platform::ServoTargets, one batch per task
    /// Config:   none
    class Servos : public director::BehaviourReactor {
    public:
        explicit Servos(Environment environment);
    };

}  // namespace kestrel::module::actuation
