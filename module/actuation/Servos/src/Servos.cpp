// SPDX-License-Identifier: MIT
#include "Servos.hpp"

#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::module::actuation {

    using message::motion::BodyServos;

    Servos::Servos(Environment environment) : BehaviourReactor(std::move(environment)) {
        // every new task is one batch of servo targets for the platform
        on<Provide<BodyServos>>().then("servos", [this](const BodyServos& task) {
            auto targets  = std::make_unique<message::platform::ServoTargets>();
            targets->time = powerplant.clock().now();
            for (const auto& c : task.commands) {
                targets->targets.push_back({c.id, c.position, c.gain, c.torque > 0.0});
            }
            emit(std::move(targets));
        });
    }

}  // namespace kestrel::module::actuation
