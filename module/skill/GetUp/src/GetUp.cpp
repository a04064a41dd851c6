// SPDX-License-Identifier: MIT
#include "GetUp.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"

namespace kestrel::module::skill {

    using message::behaviour::Stability;
    using message::motion::PlayScript;
    using GetUpTask = message::motion::GetUp;

    /// rolls towards the back before a get-up attempt is given up
    constexpr int MAX_ROLLS = 3;
    /// get-up scripts played before GetUp stops trying and only waits for someone to stand it up
    constexpr int MAX_ATTEMPTS = 3;
    /// s after a get-up script has played within which the sensors must measure STANDING, else it failed
    constexpr double SETTLE_TIME = 2.0;
    /// weight of each new accelerometer reading in the low-pass (100 Hz readings: about 50 ms time constant)
    constexpr double GRAVITY_ALPHA = 0.2;
    /// m/s^2, below this the specific force says nothing about which way is down
    constexpr double MIN_SPECIFIC_FORCE = 0.5 * 9.81;
    /// s the way the robot lies must stay the same before the first script: FALLEN is measured while the robot is
    /// still tipping, when the low-passed gravity has not turned yet
    constexpr double LANDED_HOLD = 0.3;
    /// s after the task arrives at which the first script plays for how it lies then, landed or not
    constexpr double LANDING_TIMEOUT = 1.5;

    filter::Lying lying_from(const Eigen::Vector3d& specific_force_t, const Eigen::Matrix3d& Rwt) {
        if (specific_force_t.norm() < MIN_SPECIFIC_FORCE) {
            return filter::classify_lying(Rwt);
        }
        // at rest the specific force points up, so it is the world's up direction in the torso frame
        return filter::classify_lying_up(specific_force_t);
    }

    struct GetUp::State {
        /// where the skill is in one task: waiting for the fall to come to rest, a script playing, waiting for the
        /// sensors to agree, or out of tries
        enum class Phase : std::uint8_t { LANDING, PLAYING, SETTLING, GAVE_UP };
        Eigen::Matrix3d Rwt     = Eigen::Matrix3d::Identity();  ///< torso in world, latest estimate
        Eigen::Vector3d force_t = Eigen::Vector3d::Zero();      ///< (m/s^2) low-passed specific force in {t}
        bool has_force          = false;
        Stability stance;  ///< the sensor filter's measured stance, latest reading
        Phase phase  = Phase::PLAYING;
        bool rolling = false;                          ///< the current script is a roll towards the back
        int rolls    = 0;                              ///< rolls played in this attempt
        int attempts = 0;                              ///< get-up scripts played for this task
        Clock::time_point settle_start{};              ///< when the last get-up script ended
        Clock::time_point task_start{};                ///< when the current task arrived
        filter::Lying lying = filter::Lying::UPRIGHT;  ///< how it lies by the latest low-passed reading
        Clock::time_point lying_since{};               ///< since when it has lain that way
    };

    GetUp::GetUp(Environment environment)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        on<Trigger<message::input::Sensors>>().then("attitude", [this, state](const message::input::Sensors& s) {
            // the low-pass keeps a roll's last jolt out of the direction of gravity
            state->Rwt                = s.Htw.inverse().linear();
            state->force_t            = state->has_force
                                            ? Eigen::Vector3d(state->force_t + GRAVITY_ALPHA * (s.accelerometer - state->force_t))
                                            : s.accelerometer;
            state->has_force          = true;
            state->stance             = s.stability;
            const filter::Lying lying = lying_from(state->force_t, state->Rwt);
            if (lying != state->lying) {
                state->lying       = lying;
                state->lying_since = powerplant.clock().now();
            }
        });

        // the script for the way the torso lies now (after a roll: where the roll ended); false when out of rolls
        auto play_for_lying = [this, state]() {
            State& s = *state;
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
            // a side rolls onto the back first, but a robot that keeps lying on its side stops rolling
            s.rolling = name == "RollSideToBack";
            if (s.rolling && ++s.rolls > MAX_ROLLS) {
                log<WARN>("still", filter::to_string(lying), "after", MAX_ROLLS, "rolls");
                return false;
            }
            if (!s.rolling) {
                ++s.attempts;
            }
            s.phase = State::Phase::PLAYING;
            log<INFO>("lying", filter::to_string(lying), "->", name);
            emit<Task>(std::make_unique<PlayScript>(PlayScript{name, 1.0}));
            return true;
        };
        // the next script for how the robot lies, or, out of rolls or attempts, hold and wait to be stood up
        auto try_again = [this, state, play_for_lying](bool attempts_left) {
            if (attempts_left && play_for_lying()) {
                return;
            }
            state->phase = State::Phase::GAVE_UP;
            log<WARN>("not standing after", state->attempts, "get-up attempts: waiting to be stood up");
            emit<Task>(std::make_unique<director::Continue>());
        };

        // Done only when the sensors measure STANDING; a script that ended proves nothing
        on<Provide<GetUpTask>, Needs<PlayScript>, Every<20, Per<std::chrono::seconds>>>().then(
            "get up", [this, state, try_again](const GetUpTask&, RunReason reason) {
                State& s           = *state;
                const auto now     = powerplant.clock().now();
                const auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
                if (reason == RunReason::NEW_TASK) {
                    s.rolls      = 0;
                    s.attempts   = 0;
                    s.phase      = State::Phase::LANDING;
                    s.task_start = now;
                }
                if (s.phase == State::Phase::LANDING) {
                    // the first script once the robot has come to rest: how it lies has not changed for a while since
                    // the task came (at FALLEN the low-passed gravity may still say how it stood)
                    const auto unchanged_since = std::max(s.lying_since, s.task_start);
                    if (seconds(now - unchanged_since) >= LANDED_HOLD ||
                        seconds(now - s.task_start) >= LANDING_TIMEOUT) {
                        try_again(true);
                    } else {
                        emit<Task>(std::make_unique<director::Continue>());
                    }
                    return;
                }
                if (reason == RunReason::SUBTASK_DONE && s.phase == State::Phase::PLAYING) {
                    if (s.rolling) {
                        // the roll has played: classify again from where it ended
                        try_again(true);
                        return;
                    }
                    // the get-up script has played; hold its last frame until the sensors agree
                    s.phase        = State::Phase::SETTLING;
                    s.settle_start = powerplant.clock().now();
                    emit<Task>(std::make_unique<director::Continue>());
                    return;
                }
                if (s.phase != State::Phase::PLAYING && s.stance == Stability::STANDING) {
                    log<INFO>("standing, measured, after", s.attempts, "get-up attempt(s)");
                    emit<Task>(std::make_unique<director::Done>());
                    return;
                }
                const double settled = seconds(now - s.settle_start);
                if (s.phase == State::Phase::SETTLING && settled > SETTLE_TIME) {
                    // the script ended but the robot is not up: try again from how it lies now
                    log<WARN>("get-up attempt", s.attempts, "failed: the sensors say", to_string(s.stance));
                    s.rolls = 0;
                    try_again(s.attempts < MAX_ATTEMPTS);
                    return;
                }
                emit<Task>(std::make_unique<director::Continue>());
            });
    }

}  // namespace kestrel::module::skill
