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

    /// rolls towards the back before a get-up is given up (the sensor filter asks again while FALLEN)
    constexpr int MAX_ROLLS = 3;

    struct GetUp::State {
        Eigen::Matrix3d Rwt = Eigen::Matrix3d::Identity();  ///< torso in world, latest
        bool rolling        = false;                        ///< the current script is a roll towards the back
        int rolls           = 0;                            ///< rolls played for this task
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
                s.rolls = 0;
            }

            // the script for the way the torso lies now (after a roll: where the roll ended)
            const filter::Lying lying = filter::classify_lying(s.Rwt);
            std::string name;
            switch (lying) {
                case filter::Lying::FRONT:
                    name = "RollToBack";
                    break;
                case filter::Lying::BACK:
                    name = "StandUpBack";
                    break;
                case filter::Lying::LEFT_SIDE:
                case filter::Lying::RIGHT_SIDE:
                    name = "RollSideToBack";
                    break;
                case filter::Lying::UPRIGHT:
                    name = "Stand";
                    break;
                case filter::Lying::UPSIDE_DOWN:
                    name = "Relax";
                    break;
            }
            // only the back script stands up: roll until on the back, but give up after a few tries
            s.rolling = name == "RollToBack" || name == "RollSideToBack";
            if (s.rolling && ++s.rolls > MAX_ROLLS) {
                log<WARN>("still", filter::to_string(lying), "after", MAX_ROLLS, "rolls: giving up this get-up");
                emit<Task>(std::make_unique<director::Done>());
                return;
            }
            log<INFO>("lying", filter::to_string(lying), "->", name);
            emit<Task>(std::make_unique<PlayScript>(PlayScript{name, 1.0}));
        });
    }

}  // namespace kestrel::module::skill
