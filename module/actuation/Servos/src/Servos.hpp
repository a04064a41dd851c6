// SPDX-License-Identifier: MIT
#pragma once

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::actuation {

    /// Servos: the body's servo group as a Director provider. Whoever holds BodyServos drives the legs and arms.
    ///
    /// Consumes: message::motion::BodyServos (Provide)
    /// Emits:    message::platform::ServoTargets, one batch per task
    /// Config:   none
    class Servos : public director::BehaviourReactor {
    public:
        explicit Servos(Environment environment);
    };

}  // namespace kestrel::module::actuation
