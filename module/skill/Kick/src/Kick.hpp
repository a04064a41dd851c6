// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <memory>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::skill {

    /// Kick: plays KickLeft or KickRight (robot/nugus/scripts) with the foot on the ball's side, as a Director
    /// skill that only runs while the robot is STANDING, so a walk holding the legs is pushed to stop first.
    ///
    /// Consumes: message::motion::Kick (Provide, When Stability >= STANDING), Needs BodyServos;
    ///           message::input::Sensors (the joint angles a kick starts from)
    /// Emits:    message::motion::BodyServos (task) at 100 Hz, Done when the script has played, Failed (with the
    ///           script's error) when a kick script could not be loaded
    /// Config:   none (KickLeft.yaml and KickRight.yaml from robot/nugus/scripts, loaded at install)
    class Kick : public director::BehaviourReactor {
    public:
        /// Kicks with the NUgus's scripts.
        explicit Kick(Environment environment);
        /// Kicks with KickLeft.yaml and KickRight.yaml from `scripts`. A script that cannot be loaded is logged as an
        /// error at once and every kick with that foot Fails with the error.
        Kick(Environment environment, const std::filesystem::path& scripts);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::skill
