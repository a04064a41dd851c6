// SPDX-License-Identifier: MIT
#include "GetUp.hpp"

#include <string>

#include <Eigen/Geometry>

#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"

namespace kestrel::module::skill {

    using message::behaviour::Stability;
    using message::motion::PlayScript;
    using GetUpTask = message::motion::GetUp;

    /// rolls towards the back before a get-up is given up (the sensor filter asks again while FALLEN)
    constexpr int MAX_ROLLS = 3;
    /// weight of each new accelerometer reading in the low-pass (100 Hz readings: about 50 ms time constant)
    constexpr double GRAVITY_ALPHA = 0.2;
    /// m/s^2, below this the specific force says nothing about which way is down
    constexpr double MIN_SPECIFIC_FORCE = 0.5 * 9.81;

    filter::Lying lying_from(const Eigen::Vector3d& specific_force_t, const Eigen::Matrix3d& Rwt) {
        if (specific_force_t.norm() < MIN_SPECIFIC_FORCE) {
            return filter::classify_lying(Rwt);
        }
        // at rest the specific force points up, so it is the world's up direction in the torso frame
        return filter::classify_lying_up(specific_force_t);
    }

    struct GetUp::State {
        Eigen::Matrix3d Rwt     = Eigen::Matrix3d::Identity();  ///< torso in world, latest estimate
        Eigen::Vector3d force_t = Eigen::Vector3d::Zero();      ///< (m/s^2) low-passed specific force in {t}
        bool has_force          = false;
        bool rolling            = false;  ///< the current script is a roll towards the back
        int rolls               = 0;      ///< rolls played for this task
    };

    GetUp::GetUp(Environment environment)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        on<Trigger<message::input::Sensors>>().then("attitude", [state](const message::input::Sensors& s) {
            // the low-pass keeps a roll's last jolt out of the direction of gravity
            state->Rwt       = s.Htw.inverse().linear();
            state->force_t   = state->has_force
                                   ? Eigen::Vector3d(state->force_t + GRAVITY_ALPHA * (s.accelerometer - state->force_t))
                                   : s.accelerometer;
            state->has_force = true;
        });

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
            // (before the first reading force_t is zero, and lying_from falls back to the attitude)
            const filter::Lying lying = lying_from(s.force_t, s.Rwt);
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
                    name = "RollSideToBack";
                    break;
                case filter::Lying::UPRIGHT:
                    name = "Stand";
                    break;
                case filter::Lying::UPSIDE_DOWN:
                    name = "Relax";
                    break;
            }
            // a side rolls onto the back first, but a robot that keeps lying on its side gives up after a few tries
            s.rolling = name == "RollSideToBack";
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
