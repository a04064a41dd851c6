// SPDX-License-Identifier: MIT
#include "Kick.hpp"

#include <array>
#include <chrono>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/script/Script_config.hpp"

namespace kestrel::module::skill {

    using message::behaviour::Stability;
    using message::motion::BodyServos;
    using KickTask = message::motion::Kick;

    namespace {
        /// A kick script as loaded at install, or why it could not be.
        using LoadedScript = std::variant<script::Script, std::string>;

        LoadedScript load(const std::filesystem::path& file) {
            try {
                return script::load_script(file, nugus::SERVO_NAMES);
            } catch (const std::exception& e) {
                return std::string(e.what());
            }
        }
    }  // namespace

    struct Kick::State {
        LoadedScript left;
        LoadedScript right;
        std::vector<double> joints = std::vector<double>(nugus::SERVO_COUNT, 0.0);  ///< rad, latest encoders
        std::optional<script::Timeline> timeline;
        Clock::time_point start{};
        std::optional<Eigen::Vector3d> rBTt;  ///< the ball of the kick being (or last) played
        std::optional<std::string> failure;   ///< why the last kick could not be played (it stays Failed)
    };

    Kick::Kick(Environment environment) : Kick(std::move(environment), nugus::robot_files().scripts) {}

    Kick::Kick(Environment environment, const std::filesystem::path& scripts)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        // both scripts at install: a broken one is reported now, and each kick with it fails with the reason
        state->left  = load(scripts / "KickLeft.yaml");
        state->right = load(scripts / "KickRight.yaml");
        for (const LoadedScript* s : {&state->left, &state->right}) {
            if (const auto* error = std::get_if<std::string>(s)) {
                log<ERROR>("cannot kick with this foot:", *error);
            }
        }

        on<Trigger<message::input::Sensors>>().then("joints", [state](const message::input::Sensors& s) {
            if (s.servo_position.size() == state->joints.size()) {
                state->joints = s.servo_position;
            }
        });

        on<Provide<KickTask>,
           Needs<BodyServos>,
           When<Stability, std::greater_equal, Stability::STANDING>,
           Every<100, Per<std::chrono::seconds>>>()
            .then("kick", [this, state](const KickTask& task, RunReason reason) {
                State& s = *state;
                // the servo group's Done changes nothing; after the script only a new task kicks again
                if (continue_on_subtask_done(reason)) {
                    return;
                }
                // a new ball position is a new kick; the same kick re-emitted by its parent plays on (or stays
                // Done once played)
                const bool new_kick = reason == RunReason::NEW_TASK && s.rBTt != task.rBTt;
                if (!new_kick && !s.timeline) {
                    if (s.failure) {
                        emit<Task>(std::make_unique<director::Failed>(director::Failed{*s.failure}));
                    } else {
                        emit<Task>(std::make_unique<director::Done>());
                    }
                    return;
                }
                if (new_kick) {
                    s.rBTt = task.rBTt;
                    // the foot on the ball's side kicks; the script starts from where the joints are
                    const bool left            = task.rBTt.y() > 0.0;
                    const LoadedScript& loaded = left ? s.left : s.right;
                    s.failure.reset();
                    if (const auto* error = std::get_if<std::string>(&loaded)) {
                        s.failure = "no kick script: " + *error;
                        emit<Task>(std::make_unique<director::Failed>(director::Failed{*s.failure}));
                        return;
                    }
                    s.timeline.emplace(std::get<script::Script>(loaded), s.joints);
                    s.start = powerplant.clock().now();
                    log<INFO>("kicking with the", left ? "left" : "right", "foot");
                }
                const double t = std::chrono::duration<double>(powerplant.clock().now() - s.start).count();
                if (s.timeline->finished(t)) {
                    s.timeline.reset();
                    emit<Task>(std::make_unique<director::Done>());
                    return;
                }
                std::vector<script::Setpoint> sp(nugus::SERVO_COUNT);
                s.timeline->sample(t, sp);
                // the body only: the head stays with whoever looks
                auto body = std::make_unique<BodyServos>();
                for (std::size_t i = 0; i < nugus::index(nugus::ServoID::HEAD_YAW); ++i) {
                    if (sp[i].active) {
                        body->commands.push_back({static_cast<int>(i), sp[i].position, sp[i].gain, sp[i].torque});
                    }
                }
                emit<Task>(std::move(body));
            });
    }

}  // namespace kestrel::module::skill
