// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::actuation {

    /// LegIK: both soles at poses in the torso frame as a Director provider. Each task is solved with the leg IK of
    /// lib/kinematics (through lib/walk's LegSolver, warm-started from the previous task) and sent as the twelve leg
    /// servos of a BodyServos task.
    ///
    /// Consumes: message::motion::LegIK (Provide), Needs BodyServos
    /// Emits:    message::motion::BodyServos (task: the 12 leg servos)
    /// Config:   none (the NUgus URDF of robot/nugus)
    class LegIK : public director::BehaviourReactor {
    public:
        explicit LegIK(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::actuation
