// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include <Eigen/Geometry>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::config {
    class Reader;
}

namespace kestrel::module::strategy {

    /// WalkToBallAndKick: a strategy behaviour that walks to the ball, lines up behind it facing the kick target and
    /// kicks, through the skills' Director tasks. Far from the kicking spot it turns towards the spot and walks;
    /// near it, it side-steps and turns to face the target; once within the alignment tolerance it asks for the kick
    /// (which outranks the walk and pushes it to finish its step and stand first: the Kick waits for STANDING by
    /// itself), keeping the walk at zero velocity below it so the walk takes the legs back after the kick. The head
    /// looks at the ball all the time. The kicking foot is the one on the ball's side of the line to the target,
    /// chosen once per task. Done after the kick.
    ///
    /// Consumes: message::strategy::WalkToBallAndKick (Provide, 20 Hz); message::localisation::Ball,
    ///           message::localisation::Field, message::input::Sensors (Htw); Uses message::motion::Kick (its Done or
    ///           Failed)
    /// Emits:    message::motion::Walk (priority 10), message::motion::Kick (priority 20, once aligned),
    ///           message::motion::Look (priority 5, the ball as a point) as tasks; Done after the kick, Failed (with
    ///           the kick's reason) when the kick fails
    /// Config:   config/WalkToBallAndKick.yaml (WalkToBallAndKickConfig)
    class WalkToBallAndKick : public director::BehaviourReactor {
    public:
        explicit WalkToBallAndKick(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

    /// WalkToBallAndKick.yaml
    struct WalkToBallAndKickConfig {
        double ball_ahead         = 0.22;  ///< m, the ball's distance in front of the kicking sole (the scripts' ball)
        double foot_side          = 0.14;  ///< m, the kicking sole beside the torso (half the walk's step width)
        double far                = 0.6;   ///< m, beyond this the robot faces the spot and walks straight at it
        double far_speed          = 0.3;   ///< m/s, forward speed far from the spot
        double far_gain           = 0.5;   ///< 1/s, forward speed per m of distance far from the spot
        double facing             = 0.5;   ///< rad, walks forward only while the spot is within this bearing
        double turn_gain          = 1.2;   ///< 1/s, turn rate per rad of heading error
        double max_turn           = 0.5;   ///< rad/s
        double near_gain          = 0.8;   ///< 1/s, velocity per m of position error near the spot
        double near_forward       = 0.15;  ///< m/s, largest forward speed near the spot
        double near_backward      = 0.12;  ///< m/s, largest backward speed near the spot
        double near_side          = 0.08;  ///< m/s, largest sideways speed near the spot
        double near_turn          = 0.4;   ///< rad/s, largest turn rate near the spot
        double position_tolerance = 0.02;  ///< m, aligned when the spot is this close ...
        double heading_tolerance  = 0.06;  ///< rad, ... and the robot faces the target this well
    };
    void read(config::Reader& reader, WalkToBallAndKickConfig& config);

    /// What the approach asks for this instant.
    struct ApproachCommand {
        Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< (m/s, m/s, rad/s) walk command in the torso frame
        Eigen::Vector2d rSTt     = Eigen::Vector2d::Zero();  ///< (m) kicking spot from the torso, torso frame
        double heading_error     = 0.0;                      ///< rad, target heading minus the robot's yaw
        bool aligned             = false;                    ///< within both tolerances
    };

    /// The walk command towards the kicking spot: the spot lies `ball_ahead` behind the ball on the line from the
    /// target through the ball, shifted `foot_side` towards the kicking foot so the ball ends up in front of it.
    /// `Hft` is the torso in the field frame, `rBFf` the ball and `rGFf` the target in the field frame.
    [[nodiscard]] ApproachCommand approach(const WalkToBallAndKickConfig& config,
                                           const Eigen::Isometry3d& Hft,
                                           const Eigen::Vector2d& rBFf,
                                           const Eigen::Vector2d& rGFf,
                                           bool kick_left);

    /// The foot on the ball's side of the line from the target through the ball kicks: true for the left foot.
    [[nodiscard]] bool kick_with_left(const Eigen::Vector2d& rTFf,
                                      const Eigen::Vector2d& rBFf,
                                      const Eigen::Vector2d& rGFf);

}  // namespace kestrel::module::strategy
