// SPDX-License-Identifier: MIT
#include "GetUp.hpp"

#include <string>

#include "kestrel/filter/FallDetector.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"

namespace kestrel::module::skill {

    using message::behaviour::Stability;
    using message::motion::PlayScript;
    using GetUpTask = message::motion::GetUp;

    struct GetUp::State {
        Eigen::Matrix3d Rwt = Eigen::Matrix3d::Identity();  ///< torso in world, latest
        bool rolling        = false;                        ///< the current script is the roll off a side
    };

    GetUp::GetUp(Environment environment)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        on<Trigger<message::input::Sensors>>().then(
            "attitude", [state](const message::input::Sensors& s) { state->Rwt = s.Htw.inverse().linear(); });

        on<Provide<GetUpTask>, Needs<PlayScript>>().then("get up", [this, state](const GetUpTask&, RunReason reason) {
            State& s = *state;
            if (reason == RunReason::SUBTASK_DONE && !s.rolling) {
                // the get-up script has played: standing again
                emit(std::make_unique<Stability>(Stability::STANDING));
                emit<Task>(std::make_unique<director::Done>());
                return;
            }
            if (reason != RunReason::NEW_TASK && reason != RunReason::SUBTASK_DONE) {
                return;  // keep the running script
            }
            if (reason == RunReason::NEW_TASK) {
                emit(std::make_unique<Stability>(Stability::FALLEN));
            }

            // the script for the way the torso lies now (after a roll: where the roll ended)
            const filter::Lying lying = filter::classify_lying(s.Rwt);
            std::string name;
            switch (lying) {
                case filter::Lying::FRONT:
                    name = "StandUpFront";
                    break;
                case filter::Lying::BACK:
                    name = "StandUpBack";
                    break;
                case filter::Lying::LEFT_SIDE:
                case filter::Lying::RIGHT_SIDE:
                    name = s.rolling ? "StandUpFront" : "RollToFront";
                    break;
                case filter::Lying::UPRIGHT:
                    name = "Stand";
                    break;
                case filter::Lying::UPSIDE_DOWN:
                    name = "Relax";
                    break;
            }
            s.rolling = name == "RollToFront";
            log<INFO>("lying", filter::to_string(lying), "->", name);
            emit<Task>(std::make_unique<PlayScript>(PlayScript{name, 1.0}));
        });
    }

}  // namespace kestrel::module::skill
