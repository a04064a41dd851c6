// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::module::skill {

    /// GetUp: a Director skill that classifies how the robot lies from the torso axes in the world frame
    /// (filter::classify_lying of Rwt from Sensors::Htw) and plays the matching script. Only StandUpBack stands up,
    /// so the robot first rolls onto its back: RollToBack from the front, RollSideToBack from a side, then it
    /// classifies again (at most 3 rolls, then the task is Done without STANDING). Back -> StandUpBack, upright ->
    /// Stand, upside down -> Relax (someone holds it). Emits Stability FALLEN when it starts and STANDING when the
    /// get-up script has played, then Done.
    ///
    /// Consumes: message::motion::GetUp (Provide), Needs message::motion::PlayScript;
    ///           message::input::Sensors (Htw)
    /// Emits:    message::motion::PlayScript (task), message::behaviour::Stability, Done
    /// Config:   none (script names are the robot/nugus/scripts files)
    class GetUp : public director::BehaviourReactor {
    public:
        explicit GetUp(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::skill
