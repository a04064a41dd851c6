// SPDX-License-Identifier: MIT
#include "Walk.hpp"

#include <array>
#include <chrono>
#include <vector>

#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/walk/LegSolver.hpp"
#include "kestrel/walk/VelocityLimiter.hpp"
#include "kestrel/walk/WalkConfig_config.hpp"
#include "kestrel/walk/WalkGenerator.hpp"

namespace kestrel::module::skill {

    using message::behaviour::Stability;
    using message::motion::BodyServos;
    using message::motion::WalkState;
    using WalkTask = message::motion::Walk;

    void read(config::Reader& r, WalkFileConfig& c) {
        r.object("walk", c.walk).section("arms", [&](config::Reader& a) {
            a.field("shoulder_pitch", c.shoulder_pitch, config::Range{-3.2, 3.2}, "rad")
                .field("shoulder_roll", c.shoulder_roll, config::Range{-3.2, 3.2}, "rad")
                .field("elbow", c.elbow, config::Range{-3.2, 3.2}, "rad");
        });
    }

    namespace {
        /// s, the control period (100 Hz)
        constexpr double DT = 0.01;  ///< s, the control period (100 Hz)
    }                                // namespace

    struct Walk::State {
        State()
            : model(kinematics::parse_urdf_file(nugus::robot_files().urdf)),
              engine(walk::WalkConfig{}),
              limiter(walk::WalkConfig{}.acceleration),
              legs(model, nugus::SERVO_JOINTS),
              q(nugus::SERVO_COUNT, 0.0) {}
        kinematics::RobotModel model;
        walk::WalkGenerator engine;
        walk::VelocityLimiter limiter;
        walk::LegSolver legs;
        std::vector<double> q;
        WalkFileConfig config;
        walk::WalkState last_state = walk::WalkState::UNKNOWN;
        int last_stability         = -1;
        Stability measured;  ///< the sensor filter's measured stance, latest reading
    };

    Walk::Walk(Environment environment) : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;

        on<Configuration<WalkFileConfig>>("Walk.yaml").then("configure", [state](const WalkFileConfig& c) {
            state->config = c;
            state->engine.set_config(c.walk);
            state->limiter.set_acceleration(c.walk.acceleration);
        });

        // one control tick: engine, IK, the body servos task, state messages on change. Only the 100 Hz timer
        // advances the engine; any other run (a new or pushed task) sends the current pose, so the walk's speed does
        // not depend on how often its parent re-emits the task
        auto tick = [this, state](const Eigen::Vector3d& target, bool advance) {
            State& s = *state;
            if (advance) {
                s.engine.update(DT, s.limiter.update(DT, target));
            }
            s.legs.solve(s.engine.foot_pose(walk::Side::LEFT), s.engine.foot_pose(walk::Side::RIGHT), s.q);
            using nugus::ServoID;
            s.q[nugus::index(ServoID::R_SHOULDER_PITCH)] = s.config.shoulder_pitch;
            s.q[nugus::index(ServoID::L_SHOULDER_PITCH)] = s.config.shoulder_pitch;
            s.q[nugus::index(ServoID::R_SHOULDER_ROLL)]  = -s.config.shoulder_roll;
            s.q[nugus::index(ServoID::L_SHOULDER_ROLL)]  = s.config.shoulder_roll;
            s.q[nugus::index(ServoID::R_ELBOW)]          = s.config.elbow;
            s.q[nugus::index(ServoID::L_ELBOW)]          = s.config.elbow;
            auto body                                    = std::make_unique<BodyServos>();
            for (std::size_t i = 0; i < nugus::index(ServoID::HEAD_YAW); ++i) {
                body->commands.push_back({static_cast<int>(i), s.q[i], 1.0, 1.0});
            }
            emit<Task>(std::move(body));
            if (s.engine.state() != s.last_state) {
                s.last_state        = s.engine.state();
                auto ws             = std::make_unique<WalkState>();
                ws->state           = static_cast<WalkState::State>(s.engine.state());
                ws->velocity_target = s.limiter.command();
                emit(std::move(ws));
            }
        };
        // DYNAMIC is the walk's own news (it starts moving now); STANDING it says only once the engine has stopped
        // and the sensors measure it
        auto report = [this, state](Stability::Value value) {
            if (value == Stability::STANDING && state->measured != Stability::STANDING) {
                return;
            }
            if (state->last_stability != value) {
                state->last_stability = value;
                emit(std::make_unique<Stability>(value));
            }
        };
        on<Trigger<message::input::Sensors>>().then(
            "stance", [state](const message::input::Sensors& s) { state->measured = s.stability; });

        // the servo group's Done (every tick: its goals are immediate) changes nothing for a walk
        // preferred: walk with the task's velocity (DYNAMIC while the engine moves)
        on<Provide<WalkTask>, Needs<BodyServos>, Every<100, Per<std::chrono::seconds>>>().then(
            "walk", [this, state, tick, report](const WalkTask& task, RunReason reason) {
                if (continue_on_subtask_done(reason)) {
                    return;
                }
                tick(task.velocity_target, reason == RunReason::OTHER_TRIGGER);
                report(state->engine.state() == walk::WalkState::STOPPED ? Stability::STANDING : Stability::DYNAMIC);
            });

        // pushed: finish the step, stop, and only then promise kept: STANDING
        on<Provide<WalkTask>,
           Needs<BodyServos>,
           Causing<Stability, Stability::STANDING>,
           Every<100, Per<std::chrono::seconds>>>()
            .then("stop", [this, state, tick, report](const WalkTask&, RunReason reason) {
                if (continue_on_subtask_done(reason)) {
                    return;
                }
                tick(Eigen::Vector3d::Zero(), reason == RunReason::OTHER_TRIGGER);
                if (state->engine.state() == walk::WalkState::STOPPED) {
                    report(Stability::STANDING);
                }
            });
    }

}  // namespace kestrel::module::skill
