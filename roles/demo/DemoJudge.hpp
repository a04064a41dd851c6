// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// EVALUATION: the demo's judge. It reads the simulator's ground truth to measure what the robot did (path walked,
/// falls, when and where the ball went); the robot's own modules never read it.

#include <chrono>
#include <cmath>

#include <Eigen/Core>

#include "kestrel/framework/Reactor.hpp"
#include "kestrel/math/Rotation.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::demo {

    /// What the demo measured.
    struct Outcome {
        bool kicked                 = false;  ///< the play reported its kick Done
        int falls                   = 0;
        double walked               = 0.0;  ///< m, torso path length on the ground
        double ball_travel          = 0.0;  ///< m
        double kick_time            = 0.0;  ///< s from start until the ball was struck
        double ball_aim_error       = 0.0;  ///< rad between the ball travel and the direction to the goal centre
        Eigen::Vector3d ball_before = Eigen::Vector3d::Zero();
        bool struck                 = false;
        bool finished               = false;  ///< the play is done and the ball has been watched
    };

    /// DemoJudge: consumes message::platform::GroundTruth (evaluation only) and fills an Outcome: the torso's path
    /// length sampled every 0.5 s (so the sway of each step does not count), falls (torso z axis below 0.7 of
    /// vertical), the moment the ball is struck (faster than 0.3 m/s) and how far and how straight it went.
    class DemoJudge : public Reactor {
    public:
        DemoJudge(Environment env, const Eigen::Vector2d& goal, Outcome& outcome) : Reactor(std::move(env)) {
            // the judge: path length (every 0.5 s, so the sway of each step does not count), falls, the strike
            on<Trigger<message::platform::GroundTruth>>().then(
                "judge", [this, goal, &outcome](const message::platform::GroundTruth& g) {
                    const Eigen::Vector2d here = g.Hft.translation().head<2>();
                    if (++ticks_ % 50 == 0) {
                        outcome.walked += ticks_ > 50 ? (here - last_).norm() : 0.0;
                        last_ = here;
                    }
                    const bool down = g.Hft.linear()(2, 2) < 0.7;
                    if (down && !was_down_) {
                        ++outcome.falls;
                        log<WARN>("the robot fell at", seconds(), "s");
                    }
                    was_down_ = down;
                    if (!outcome.struck && g.vBf.head<2>().norm() > 0.3) {
                        outcome.struck      = true;
                        outcome.kick_time   = seconds();
                        outcome.ball_before = still_ball_;
                        log<INFO>("ball struck at", outcome.kick_time, "s");
                    }
                    if (!outcome.struck) {
                        still_ball_ = g.rBFf;
                    }
                    if (outcome.struck) {
                        const Eigen::Vector2d moved = (g.rBFf - outcome.ball_before).head<2>();
                        const Eigen::Vector2d aim   = goal - outcome.ball_before.head<2>();
                        outcome.ball_travel         = moved.norm();
                        outcome.ball_aim_error =
                            std::abs(math::wrap_angle(std::atan2(moved.y(), moved.x()) - std::atan2(aim.y(), aim.x())));
                    }
                });
        }

    private:
        double seconds() const {
            return std::chrono::duration<double>(powerplant.clock().now().time_since_epoch()).count();
        }
        long ticks_                 = 0;
        Eigen::Vector2d last_       = Eigen::Vector2d::Zero();
        bool was_down_              = false;
        Eigen::Vector3d still_ball_ = Eigen::Vector3d::Zero();
    };

}  // namespace kestrel::demo
