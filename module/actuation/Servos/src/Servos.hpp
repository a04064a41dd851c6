// SPDX-License-Identifier: MIT
#pragma once

#include <utility>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::actuation {

    /// Servos: the servo groups as Director providers. Whoever holds BodyServos drives the legs and arms (ServoID
    /// 0..17), whoever holds HeadServos the head (18, 19). A group's task becomes one `Servo<id>` subtask per command
    /// (position, gain, torque, goal time), so the single servos (actuation/Servo) are the only providers that reach
    /// the platform; the group is Done once every member is Done (its goal time has passed while it held the servo).
    ///
    /// Consumes: message::motion::BodyServos (Provide), message::motion::HeadServos (Provide), the members' Done
    /// Emits:    message::motion::Servo<id> (tasks, one per command), Done when every member is Done
    /// Config:   none
    ///
    /// A task re-emitted with the same commands (within 1e-9 rad) keeps the running subtasks and their ramps
    /// (Continue), so a parent that re-runs on the group's Done does not restart anything. A command for a servo
    /// outside the group is dropped with a warning. Installs actuation::Servo when the plant does not have it.
    class Servos : public director::BehaviourReactor {
    public:
        explicit Servos(Environment environment);

    private:
        template <typename Group, int... IDS>
        void provide_group(const char* label, std::integer_sequence<int, IDS...> members);
    };

}  // namespace kestrel::module::actuation
