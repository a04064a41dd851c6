// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "kestrel/director/Behaviour.hpp"
#include "kestrel/walk/WalkConfig.hpp"

namespace kestrel::config {
    class Reader;
}

namespace kestrel::module::skill {

    /// Walk: the quintic walk (lib/walk) and leg IK (walk_ik) at 100 Hz as a Director skill. Two providers of
    /// message::motion::Walk share one engine: the preferred one walks with the task's velocity; the second,
    /// `Causing<Stability, STANDING>`, finishes the step and stops, so a task that needs the robot standing (a kick, a
    /// get-up) pushes the walk into it instead of taking the legs mid-step. The promise is kept by measurement: the
    /// walk says STANDING only once its engine has stopped and the sensor filter measures STANDING (both feet down,
    /// upright and still for the hold time), which the sensor filter also announces on its own.
    ///
    /// Consumes: message::motion::Walk (Provide, twice), Needs BodyServos; message::input::Sensors (stability)
    /// Emits:    message::motion::BodyServos (task), message::behaviour::Stability (DYNAMIC when it starts moving,
    ///           STANDING once stopped and measured standing), message::motion::WalkState on change
    /// Config:   config/Walk.yaml (WalkFileConfig: walk parameters, arm pose)
    class Walk : public director::BehaviourReactor {
    public:
        explicit Walk(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

    /// Walk.yaml
    struct WalkFileConfig {
        walk::WalkConfig walk{};
        double shoulder_pitch = 1.7;   ///< rad, both arms while walking
        double shoulder_roll  = 0.2;   ///< rad, outwards (right -, left +)
        double elbow          = -0.7;  ///< rad
    };
    void read(config::Reader& reader, WalkFileConfig& config);

}  // namespace kestrel::module::skill
