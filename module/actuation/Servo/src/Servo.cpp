// SPDX-License-Identifier: MIT
#include "Servo.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <utility>
#include <vector>

#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::module::actuation {

    namespace {
        constexpr int SERVO_COUNT = 20;  ///< NUgus servos (ServoID 0..19)
    }

    struct Servo::State {
        std::vector<double> joints = std::vector<double>(SERVO_COUNT, 0.0);  ///< rad, latest encoders
        struct Move {
            Clock::time_point start{};
            double from = 0.0;    ///< rad at the task's start
            bool done   = false;  ///< Done already reported for this task
        };
        std::array<Move, SERVO_COUNT> moves{};
    };

    template <int ID>
    void Servo::provide() {
        using Goal = message::motion::Servo<ID>;
        auto state = state_;
        on<Provide<Goal>, Every<100, Per<std::chrono::seconds>>>().then(
            "servo", [this, state](const Goal& task, RunReason reason) {
                auto& move     = state->moves[ID];
                const auto now = powerplant.clock().now();
                if (reason == RunReason::NEW_TASK) {
                    move = {now, state->joints[ID], false};
                }
                // the ramp's point now: a straight line from the start angle arriving at the goal time
                const double t = std::chrono::duration<double>(now - move.start).count();
                const double s = task.goal_time > 0.0 ? std::clamp(t / task.goal_time, 0.0, 1.0) : 1.0;
                auto targets   = std::make_unique<message::platform::ServoTargets>();
                targets->time  = now;
                targets->targets.push_back(
                    {ID, move.from + s * (task.position - move.from), task.gain, task.torque > 0.0});
                emit(std::move(targets));
                // Done once per task; the target keeps being sent while the task stays
                if (t >= task.goal_time && !move.done) {
                    move.done = true;
                    emit<director::Task>(std::make_unique<director::Done>());
                }
            });
    }

    Servo::Servo(Environment environment)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        on<Trigger<message::input::Sensors>>().then("joints", [state](const message::input::Sensors& s) {
            if (s.servo_position.size() == state->joints.size()) {
                state->joints = s.servo_position;
            }
        });
        provide_all(std::make_integer_sequence<int, SERVO_COUNT>{});
    }

}  // namespace kestrel::module::actuation
