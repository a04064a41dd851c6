// SPDX-License-Identifier: MIT
#include "Look.hpp"

#include "kestrel/message/motion.hpp"

namespace kestrel::module::skill {

    using HeadTask = message::motion::HeadIK;
    using LookTask = message::motion::Look;

    Look::Look(Environment environment) : BehaviourReactor(std::move(environment)) {
        on<Provide<LookTask>, Needs<HeadTask>>().then("look", [this](const LookTask& task, RunReason reason) {
            // the head IK's Done changes nothing: the head holds where it looks
            if (continue_on_subtask_done(reason)) {
                return;
            }
            auto head = std::make_unique<HeadTask>();
            if (task.is_point) {
                head->rPTt = task.target;
            } else {
                head->uPCt = task.target;
            }
            emit<Task>(std::move(head));
        });
    }

}  // namespace kestrel::module::skill
