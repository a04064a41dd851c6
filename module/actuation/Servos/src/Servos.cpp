// SPDX-License-Identifier: MIT
#include "Servos.hpp"

#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::module::actuation {

    using message::motion::BodyServos;

    Servos::Servos(Environment environment) : BehaviourReactor(std::move(environment)) {
        // every new task is one batch of servo targets for the platform
        auto send = [this](const std::vector<message::motion::ServoCommand>& commands) {
            auto targets  = std::make_unique<message::platform::ServoTargets>();
            targets->time = powerplant.clock().now();
            for (const auto& c : commands) {
                targets->targets.push_back({c.id, c.position, c.gain, c.torque > 0.0});
            }
            emit(std::move(targets));
        };
        on<Provide<BodyServos>>().then("body", [send](const BodyServos& task) { send(task.commands); });
        on<Provide<message::motion::HeadServos>>().then(
            "head", [send](const message::motion::HeadServos& task) { send(task.commands); });
    }

}  // namespace kestrel::module::actuation
