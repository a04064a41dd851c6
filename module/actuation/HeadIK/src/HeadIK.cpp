// SPDX-License-Identifier: MIT
#include "HeadIK.hpp"

#include "kestrel/kinematics/HeadIk.hpp"
#include "kestrel/kinematics/RobotModel.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::module::actuation {

    using message::motion::HeadServos;
    using HeadTask = message::motion::HeadIK;

    struct HeadIK::State {
        State()
            : model(kinematics::parse_urdf_file(nugus::robot_files().urdf)),
              head(model, "left_camera", "torso"),
              q(model.neutral_configuration()) {}
        kinematics::RobotModel model;
        kinematics::HeadIk head;
        Eigen::VectorXd q;
    };

    HeadIK::HeadIK(Environment environment)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        on<Provide<HeadTask>, Needs<HeadServos>>().then("head", [this, state](const HeadTask& task, RunReason reason) {
            // the servos reached this command: keep holding it (the same task solves to the same angles)
            if (continue_on_subtask_done(reason)) {
                return;
            }
            State& s = *state;
            // the camera axis through the point or along the direction; beyond the limits the solver clamps both
            if (!task.rPTt && task.uPCt.norm() < 1e-9) {
                log<WARN>("head IK: zero look direction; head not moved");
                return;
            }
            const kinematics::HeadIkResult r =
                task.rPTt ? s.head.look_at(*task.rPTt, s.q) : s.head.look_along(task.uPCt.normalized(), s.q);
            if (!r.within_limits) {
                log<DEBUG>("head IK: direction beyond the head's limits; clamped");
            }
            auto servos = std::make_unique<HeadServos>();
            servos->commands.push_back({static_cast<int>(nugus::ServoID::HEAD_YAW), r.yaw, task.gain, 1.0});
            servos->commands.push_back({static_cast<int>(nugus::ServoID::HEAD_PITCH), r.pitch, task.gain, 1.0});
            emit<Task>(std::move(servos));
        });
    }

}  // namespace kestrel::module::actuation
