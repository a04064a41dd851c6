// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include <Eigen/Core>

#include "kestrel/director/Behaviour.hpp"
#include "kestrel/filter/FallDetector.hpp"

namespace kestrel::module::skill {

    /// How the robot lies, from the specific force the accelerometer measures in the torso frame {t} (m/s^2; at
    /// rest +g along the world's up axis, so its direction is the world z axis in {t}). When it is under half of g
    /// (thrown, in free fall) the attitude estimate Rwt (torso in world) decides instead.
    [[nodiscard]] filter::Lying lying_from(const Eigen::Vector3d& specific_force_t, const Eigen::Matrix3d& Rwt);

    /// GetUp: a Director skill that waits for a fall to come to rest (how the robot lies unchanged for 0.3 s since
    /// the task came, at most 1.5 s), then classifies how the robot lies and plays the matching script: front ->
    /// StandUpFront, back -> StandUpBack, a side -> RollSideToBack and then classify again (at most 3 rolls), upright
    /// -> Stand, upside down -> Relax (someone holds it). The direction of gravity comes from the low-passed
    /// accelerometer (lying_from), not from the attitude estimate in Sensors::Htw, which is unreliable lying on the
    /// front or back (torso pitch near +-90 deg). A script that has played proves nothing: the task is Done only
    /// when the sensor filter measures STANDING (Sensors::stability). If it does not within 2 s of the script's end,
    /// the attempt failed and GetUp tries again from how the robot lies then; after 3 attempts it holds the last
    /// pose and waits, never Done while the robot is down.
    ///
    /// Consumes: message::motion::GetUp (Provide, re-run at 20 Hz), Needs message::motion::PlayScript;
    ///           message::input::Sensors (accelerometer, Htw, the measured stability)
    /// Emits:    message::motion::PlayScript (task), Continue while settling, Done once STANDING is measured
    /// Config:   none (script names are the robot/nugus/scripts files)
    class GetUp : public director::BehaviourReactor {
    public:
        explicit GetUp(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::skill
