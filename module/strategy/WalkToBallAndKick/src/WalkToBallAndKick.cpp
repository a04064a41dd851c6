// SPDX-License-Identifier: MIT
#include "WalkToBallAndKick.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/math/Rotation.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/localisation.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/strategy.hpp"

namespace kestrel::module::strategy {

    using message::input::Sensors;
    using message::localisation::Ball;
    using message::localisation::Field;
    using KickTask = message::motion::Kick;
    using LookTask = message::motion::Look;
    using WalkTask = message::motion::Walk;
    using PlayTask = message::strategy::WalkToBallAndKick;

    void read(config::Reader& r, WalkToBallAndKickConfig& c) {
        r.field("ball_ahead", c.ball_ahead, config::Range{0.0, 1.0}, "m")
            .field("foot_side", c.foot_side, config::Range{0.0, 0.5}, "m")
            .field("far", c.far, config::Range{0.0, 10.0}, "m")
            .field("far_speed", c.far_speed, config::Range{0.0, 1.0}, "m/s")
            .field("far_gain", c.far_gain, config::Range{0.0, 10.0}, "1/s")
            .field("facing", c.facing, config::Range{0.0, 3.2}, "rad")
            .field("turn_gain", c.turn_gain, config::Range{0.0, 10.0}, "1/s")
            .field("max_turn", c.max_turn, config::Range{0.0, 2.0}, "rad/s")
            .field("near_gain", c.near_gain, config::Range{0.0, 10.0}, "1/s")
            .field("near_forward", c.near_forward, config::Range{0.0, 1.0}, "m/s")
            .field("near_backward", c.near_backward, config::Range{0.0, 1.0}, "m/s")
            .field("near_side", c.near_side, config::Range{0.0, 1.0}, "m/s")
            .field("near_turn", c.near_turn, config::Range{0.0, 2.0}, "rad/s")
            .field("position_tolerance", c.position_tolerance, config::Range{0.001, 0.5}, "m")
            .field("heading_tolerance", c.heading_tolerance, config::Range{0.001, 1.0}, "rad");
    }

    ApproachCommand approach(const WalkToBallAndKickConfig& c,
                             const Eigen::Isometry3d& Hft,
                             const Eigen::Vector2d& rBFf,
                             const Eigen::Vector2d& rGFf,
                             bool kick_left) {
        ApproachCommand out;
        // the spot: behind the ball on the target line, the kicking sole `foot_side` beside the torso
        const Eigen::Vector2d uGBf = (rGFf - rBFf).normalized();
        const double heading       = std::atan2(uGBf.y(), uGBf.x());
        const Eigen::Matrix2d Rfg  = Eigen::Rotation2Dd(heading).toRotationMatrix();
        const Eigen::Vector2d rSFf = rBFf - Rfg * Eigen::Vector2d(c.ball_ahead, kick_left ? c.foot_side : -c.foot_side);
        const double yaw           = math::yaw_of(Hft.linear());
        out.rSTt                   = Eigen::Rotation2Dd(-yaw).toRotationMatrix() * (rSFf - Hft.translation().head<2>());
        out.heading_error          = math::wrap_angle(heading - yaw);
        const double distance      = out.rSTt.norm();
        out.aligned = distance < c.position_tolerance && std::abs(out.heading_error) < c.heading_tolerance;
        if (distance > c.far) {
            // far: face the spot and walk at it
            const double bearing = std::atan2(out.rSTt.y(), out.rSTt.x());
            const double forward = std::abs(bearing) < c.facing ? std::min(c.far_speed, c.far_gain * distance) : 0.0;
            out.velocity         = {forward, 0.0, std::clamp(c.turn_gain * bearing, -c.max_turn, c.max_turn)};
            return out;
        }
        // near: step onto the spot while turning to face the target
        out.velocity = {std::clamp(c.near_gain * out.rSTt.x(), -c.near_backward, c.near_forward),
                        std::clamp(c.near_gain * out.rSTt.y(), -c.near_side, c.near_side),
                        std::clamp(c.turn_gain * out.heading_error, -c.near_turn, c.near_turn)};
        return out;
    }

    bool kick_with_left(const Eigen::Vector2d& rTFf, const Eigen::Vector2d& rBFf, const Eigen::Vector2d& rGFf) {
        const Eigen::Vector2d to_ball   = rBFf - rTFf;
        const Eigen::Vector2d to_target = rGFf - rBFf;
        return to_target.x() * to_ball.y() - to_target.y() * to_ball.x() < 0.0;
    }

    /// The play's parts, each its own provider so that the kick's push reaches the walk: a task that pushes a group
    /// held by a sibling of its own pack would make the whole pack give up what it holds, the walk included.
    struct ApproachBall {};  ///< walk to the kicking spot and stand there (provides Walk)
    struct KickBall {};      ///< once lined up, kick (provides Kick); Done when the kick is
    struct LookAtBall {};    ///< keep the head on the ball (provides Look)

    struct WalkToBallAndKick::State {
        WalkToBallAndKickConfig config;
        std::optional<PlayTask> task;   ///< the task being played
        std::optional<bool> kick_left;  ///< the kicking foot, chosen at the first approach tick of a task
        bool aligned = false;           ///< lined up once: the approach stands, the kick may go
        KickTask kick;  ///< the kick as first asked for: re-emitted unchanged so the kick is not restarted

        /// The ball and the robot from the latest estimates (nullopt while any is missing).
        struct View {
            Eigen::Isometry3d Hft;
            Eigen::Vector2d rBFf;
            Eigen::Vector3d rBTt;
        };
        static std::optional<View> view(const std::shared_ptr<const Ball>& ball,
                                        const std::shared_ptr<const Field>& field,
                                        const std::shared_ptr<const Sensors>& sensors) {
            if (!ball || !field || !sensors) {
                return std::nullopt;
            }
            return View{
                field->Hfw * sensors->Htw.inverse(), (field->Hfw * ball->rBWw).head<2>(), sensors->Htw * ball->rBWw};
        }
    };

    WalkToBallAndKick::WalkToBallAndKick(Environment environment)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        on<Configuration<WalkToBallAndKickConfig>>("WalkToBallAndKick.yaml")
            .then("configure", [state](const WalkToBallAndKickConfig& c) { state->config = c; });

        // the play: its three parts, the kick above the approach; Done when the kick is
        on<Provide<PlayTask>, Uses<KickBall>>().then(
            "play", [this, state](const PlayTask& task, RunReason reason, const Uses<KickBall>& kick) {
                State& s = *state;
                if (reason == RunReason::SUBTASK_DONE && kick.failed) {
                    log<WARN>("could not kick:", kick.failure);
                    emit<Task>(std::make_unique<Failed>(Failed{kick.failure}));
                    return;
                }
                if (reason == RunReason::SUBTASK_DONE && kick.done) {
                    log<INFO>("kicked");
                    emit<Task>(std::make_unique<Done>());
                    return;
                }
                // a new target starts over; the same task re-emitted goes on where it was
                if (reason == RunReason::NEW_TASK && s.task && s.task->rGFf == task.rGFf) {
                    emit<Task>(std::make_unique<Continue>());
                    return;
                }
                s.task = task;
                s.kick_left.reset();
                s.aligned = false;
                emit<Task>(std::make_unique<KickBall>(), 20);
                emit<Task>(std::make_unique<ApproachBall>(), 10);
                emit<Task>(std::make_unique<LookAtBall>(), 5);
            });

        // the approach: towards the spot until lined up, then stand (a walk at zero velocity)
        on<Provide<ApproachBall>,
           Optional<With<Ball>>,
           Optional<With<Field>>,
           Optional<With<Sensors>>,
           Every<20, Per<std::chrono::seconds>>>()
            .then(
                "approach",
                [this, state](const ApproachBall&,
                              RunReason,
                              const std::shared_ptr<const Ball>& ball,
                              const std::shared_ptr<const Field>& field,
                              const std::shared_ptr<const Sensors>& sensors) {
                    State& s                           = *state;
                    const std::optional<State::View> v = State::view(ball, field, sensors);
                    if (!v || !s.task || s.aligned) {
                        emit<Task>(std::make_unique<WalkTask>());
                        return;
                    }
                    if (!s.kick_left) {
                        s.kick_left = kick_with_left(v->Hft.translation().head<2>(), v->rBFf, s.task->rGFf);
                        log<INFO>("walking to the ball",
                                  (v->rBFf - v->Hft.translation().head<2>()).norm(),
                                  "m away, kicking with the",
                                  *s.kick_left ? "left" : "right",
                                  "foot");
                    }
                    const ApproachCommand a = approach(s.config, v->Hft, v->rBFf, s.task->rGFf, *s.kick_left);
                    if (a.aligned) {
                        log<INFO>("lined up: spot", a.rSTt.norm(), "m away, heading off by", a.heading_error, "rad");
                        s.aligned   = true;
                        s.kick.rBTt = v->rBTt;
                    }
                    emit<Task>(std::make_unique<WalkTask>(WalkTask{a.aligned ? Eigen::Vector3d::Zero() : a.velocity}));
                });

        // the kick, once lined up; it waits for the walk to stop and stand by itself (it pushes the walk there)
        on<Provide<KickBall>, Uses<KickTask>, Every<20, Per<std::chrono::seconds>>>().then(
            "kick", [this, state](const KickBall&, RunReason reason, const Uses<KickTask>& kick) {
                const State& s = *state;
                if (reason == RunReason::SUBTASK_DONE && kick.failed) {
                    emit<Task>(std::make_unique<Failed>(Failed{kick.failure}));
                    return;
                }
                if (reason == RunReason::SUBTASK_DONE && kick.done) {
                    emit<Task>(std::make_unique<Done>());
                    return;
                }
                if (s.aligned) {
                    emit<Task>(std::make_unique<KickTask>(s.kick));
                }
            });

        // the head on the ball, as a point in the torso frame; straight ahead and down while it is not known
        on<Provide<LookAtBall>,
           Optional<With<Ball>>,
           Optional<With<Field>>,
           Optional<With<Sensors>>,
           Every<20, Per<std::chrono::seconds>>>()
            .then("look",
                  [this](const LookAtBall&,
                         RunReason,
                         const std::shared_ptr<const Ball>& ball,
                         const std::shared_ptr<const Field>& field,
                         const std::shared_ptr<const Sensors>& sensors) {
                      const std::optional<State::View> v = State::view(ball, field, sensors);
                      emit<Task>(v ? std::make_unique<LookTask>(LookTask{v->rBTt, true})
                                   : std::make_unique<LookTask>(LookTask{Eigen::Vector3d(1.0, 0.0, -0.5), false}));
                  });
    }

}  // namespace kestrel::module::strategy
