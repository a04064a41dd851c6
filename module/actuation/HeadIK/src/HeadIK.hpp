// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::actuation {

    /// HeadIK: the head camera's optical axis along a direction in the torso frame, as a Director provider. Each
    /// task is solved with lib/kinematics' head IK (exact for the camera's offset from the neck axes, clamped to the
    /// joint limits) and sent as HEAD_YAW and HEAD_PITCH in a HeadServos task.
    ///
    /// Consumes: message::motion::HeadIK (Provide), Needs HeadServos
    /// Emits:    message::motion::HeadServos (task: HEAD_YAW, HEAD_PITCH)
    /// Config:   none (the NUgus URDF of robot/nugus)
    class HeadIK : public director::BehaviourReactor {
    public:
        explicit HeadIK(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::actuation
