// SPDX-License-Identifier: MIT
#include "LegIK.hpp"

#include <array>
#include <string_view>
#include <vector>

#include "kestrel/kinematics/RobotModel.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/walk/LegSolver.hpp"

namespace kestrel::module::actuation {

    using message::motion::BodyServos;
    using LegTask = message::motion::LegIK;

    namespace {
        bool is_leg(nugus::ServoID id) {
            return nugus::index(id) >= nugus::index(nugus::ServoID::R_HIP_YAW) &&
                   nugus::index(id) <= nugus::index(nugus::ServoID::L_ANKLE_ROLL);
        }
    }  // namespace

    struct LegIK::State {
        State() : model(kinematics::parse_urdf_file(nugus::robot_files().urdf)), legs(model, nugus::SERVO_JOINTS) {}
        kinematics::RobotModel model;
        walk::LegSolver legs;
        std::vector<double> q = std::vector<double>(nugus::SERVO_COUNT, 0.0);  ///< rad, servo order
    };

    LegIK::LegIK(Environment environment)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        on<Provide<LegTask>, Needs<BodyServos>>().then("legs", [this, state](const LegTask& task, RunReason reason) {
            // the servos reached this command: keep holding it (the same task solves to the same angles)
            if (continue_on_subtask_done(reason)) {
                return;
            }
            State& s = *state;
            // both legs' joints for the sole targets; an unreachable target gives the closest reachable pose
            const walk::LegSolution solution = s.legs.solve(task.Htl, task.Htr, s.q);
            if (!solution.converged) {
                log<WARN>("leg IK did not reach the sole targets; error", solution.error, "m");
            }
            auto body = std::make_unique<BodyServos>();
            for (std::size_t i = 0; i < s.q.size(); ++i) {
                if (is_leg(static_cast<nugus::ServoID>(i))) {
                    body->commands.push_back({static_cast<int>(i), s.q[i], task.gain, 1.0});
                }
            }
            emit<Task>(std::move(body));
        });
    }

}  // namespace kestrel::module::actuation
