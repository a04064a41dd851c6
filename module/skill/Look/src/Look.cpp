// SPDX-License-Identifier: MIT
#include "Look.hpp"

#include "kestrel/kinematics/HeadIk.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::module::skill {

    using message::motion::HeadServos;
    using LookTask = message::motion::Look;

    struct Look::State {
        State()
            : model(kinematics::parse_urdf_file(nugus::robot_files().urdf)),
              head(model, "left_camera", "torso"),
              q(model.neutral_configuration()) {}
        kinematics::RobotModel model;
        kinematics::HeadIk head;
        Eigen::VectorXd q;
    };

    Look::Look(Environment environment) : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        on<Provide<LookTask>, Needs<HeadServos>>().then("look", [this, state](const LookTask& task, RunReason reason) {
            State& s = *state;
            // the head group's Done changes nothing: the head holds where it looks
            if (reason == RunReason::SUBTASK_DONE) {
                emit<Task>(std::make_unique<Continue>());
                return;
            }
            // the camera axis through the target, both joints clamped to their limits by the solver
            const kinematics::HeadIkResult r =
                task.is_point ? s.head.look_at(task.target, s.q) : s.head.look_along(task.target.normalized(), s.q);
            if (!r.within_limits) {
                log<DEBUG>("look target beyond the head's limits; clamped");
            }
            auto servos = std::make_unique<HeadServos>();
            servos->commands.push_back({static_cast<int>(nugus::ServoID::HEAD_YAW), r.yaw, 1.0, 1.0});
            servos->commands.push_back({static_cast<int>(nugus::ServoID::HEAD_PITCH), r.pitch, 1.0, 1.0});
            emit<Task>(std::move(servos));
        });
    }

}  // namespace kestrel::module::skill
