// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <memory>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::actuation {

    /// Script: keyframe script playback as a Director provider. A PlayScript task loads
    /// robot/nugus/scripts/<name>.yaml, lays it out in time from the joints' latest encoder angles (lib/script
    /// Timeline: each frame arrives on time) and sends the body's servos at 100 Hz until the last frame's end,
    /// then reports Done. A script that is missing or broken is logged and the task Fails with the error.
    ///
    /// Consumes: message::motion::PlayScript (Provide), Needs BodyServos and HeadServos;
    ///           message::input::Sensors (the joint angles a script starts from)
    /// Emits:    message::motion::BodyServos and message::motion::HeadServos (tasks) at 100 Hz, Done when played,
    ///           Failed (naming the script and the error) when it cannot be loaded
    /// Config:   none; the script directory is a constructor argument (default robot/nugus/scripts)
    class Script : public director::BehaviourReactor {
    public:
        explicit Script(Environment environment);
        Script(Environment environment, std::filesystem::path directory);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::actuation
