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
    /// `Causing<Stability, STANDING>`, finishes the step, stops and then emits STANDING, so a task that needs the
    /// robot standing (a kick, a get-up) pushes the walk into it instead of taking the legs mid-step.
    ///
    /// Consumes: message::motion::Walk (Provide, twice), Needs BodyServos
    /// Emits:    message::motion::BodyServos (task), message::behaviour::Stability (DYNAMIC while walking, STANDING
    ///           once stopped), message::motion::WalkState on change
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
