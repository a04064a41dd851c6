// SPDX-License-Identifier: MIT
#include "Script.hpp"

#include <array>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/script/Script_config.hpp"

namespace kestrel::module::actuation {

    using message::motion::BodyServos;
    using message::motion::HeadServos;
    using message::motion::PlayScript;

    struct Script::State {
        std::filesystem::path directory;
        std::vector<double> joints = std::vector<double>(nugus::SERVO_COUNT, 0.0);  ///< rad, latest encoders
        std::optional<script::Timeline> timeline;
        std::vector<script::Setpoint> setpoints = std::vector<script::Setpoint>(nugus::SERVO_COUNT);
        Clock::time_point start{};
        bool played = false;                 ///< the current task's script has played to its end
        std::optional<std::string> failure;  ///< why the current task's script could not be played
    };

    Script::Script(Environment environment) : Script(std::move(environment), nugus::robot_files().scripts) {}

    Script::Script(Environment environment, std::filesystem::path directory)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        state_->directory = std::move(directory);
        auto state        = state_;
        on<Trigger<message::input::Sensors>>().then("joints", [state](const message::input::Sensors& s) {
            if (s.servo_position.size() == state->joints.size()) {
                state->joints = s.servo_position;
            }
        });

        on<Provide<PlayScript>, Needs<BodyServos>, Needs<HeadServos>, Every<100, Per<std::chrono::seconds>>>().then(
            "play", [this, state](const PlayScript& task, RunReason reason) {
                State& s = *state;
                // the servos reached this tick's setpoints: hold them until the next 100 Hz tick samples anew
                if (s.timeline && continue_on_subtask_done(reason)) {
                    return;
                }
                // a script that has played stays Done for its task (a parent may keep the task to hold the pose); a
                // new task plays anew
                if (!s.timeline && s.played && reason != RunReason::NEW_TASK) {
                    emit<Task>(std::make_unique<director::Done>());
                    return;
                }
                // one that could not be played stays Failed (it is not loaded again every tick)
                if (!s.timeline && s.failure && reason != RunReason::NEW_TASK) {
                    emit<Task>(std::make_unique<director::Failed>(director::Failed{*s.failure}));
                    return;
                }
                if (reason == RunReason::NEW_TASK || !s.timeline) {
                    // a new script starts from where the joints are now
                    s.failure.reset();
                    try {
                        const std::array<std::filesystem::path, 1> dirs{s.directory};
                        const script::Script loaded =
                            script::load_script(script::find_script(task.name, dirs), nugus::SERVO_NAMES);
                        s.timeline.emplace(loaded, s.joints, task.duration_modifier);
                    } catch (const std::exception& e) {
                        // a missing or broken script must not hang its parent, nor pass for played: report, Fail
                        s.failure = "script '" + task.name + "': " + e.what();
                        log<ERROR>(*s.failure);
                        s.timeline.reset();
                        s.played = false;
                        emit<Task>(std::make_unique<director::Failed>(director::Failed{*s.failure}));
                        return;
                    }
                    s.start  = powerplant.clock().now();
                    s.played = false;
                    log<INFO>("playing", task.name, "for", s.timeline->duration(), "s");
                }
                const double t = std::chrono::duration<double>(powerplant.clock().now() - s.start).count();
                if (s.timeline->finished(t)) {
                    s.timeline.reset();
                    s.played = true;
                    emit<Task>(std::make_unique<director::Done>());
                    return;
                }

                // this instant's setpoints, split into the body and head groups
                s.timeline->sample(t, s.setpoints);
                auto body = std::make_unique<BodyServos>();
                auto head = std::make_unique<HeadServos>();
                for (std::size_t i = 0; i < s.setpoints.size(); ++i) {
                    const script::Setpoint& p = s.setpoints[i];
                    if (!p.active) {
                        continue;
                    }
                    const message::motion::ServoCommand c{static_cast<int>(i), p.position, p.gain, p.torque};
                    const auto id = static_cast<nugus::ServoID>(i);
                    (id == nugus::ServoID::HEAD_YAW || id == nugus::ServoID::HEAD_PITCH ? head->commands
                                                                                        : body->commands)
                        .push_back(c);
                }
                emit<Task>(std::move(body));
                emit<Task>(std::move(head));
            });
    }

}  // namespace kestrel::module::actuation
