// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::skill {

    /// Look: points the head camera at a point or along a direction (torso frame) with lib/kinematics' head IK,
    /// clamped to the head's joint limits.
    ///
    /// Consumes: message::motion::Look (Provide), Needs HeadServos
    /// Emits:    message::motion::HeadServos (task)
    /// Config:   none
    class Look : public director::BehaviourReactor {
    public:
        explicit Look(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::skill
