// SPDX-License-Identifier: MIT
#pragma once

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::skill {

    /// Look: points the head camera at a point or along a direction (torso frame) through actuation/HeadIK,
    /// which clamps both joints to the head's limits.
    ///
    /// Consumes: message::motion::Look (Provide), Needs HeadIK
    /// Emits:    message::motion::HeadIK (task)
    /// Config:   none
    class Look : public director::BehaviourReactor {
    public:
        explicit Look(Environment environment);
    };

}  // namespace kestrel::module::skill
