// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "kestrel/director/Behaviour.hpp"
#include "kestrel/message/input.hpp"

namespace kestrel::config {
    class Reader;
}

namespace kestrel::module::strategy {

    /// SafetyMonitor.yaml
    struct SafetyMonitorConfig {
        /// the servos (ServoID names) whose fault stops the play: the ones the robot stands on
        std::vector<std::string> stop_for{"R_HIP_YAW",
                                          "L_HIP_YAW",
                                          "R_HIP_ROLL",
                                          "L_HIP_ROLL",
                                          "R_HIP_PITCH",
                                          "L_HIP_PITCH",
                                          "R_KNEE",
                                          "L_KNEE",
                                          "R_ANKLE_PITCH",
                                          "L_ANKLE_PITCH",
                                          "R_ANKLE_ROLL",
                                          "L_ANKLE_ROLL"};
        bool stop_on_warning = true;  ///< a WARNING (hot) of such a servo stops too, before it shuts down
        int priority         = 1000;  ///< of the SafeStop root task: above every play
        double stop_timeout  = 3.0;   ///< s, the longest wait for the walk to stop before standing anyway
    };
    void read(config::Reader& reader, SafetyMonitorConfig& config);

    /// The servos of `health` whose state stops the play under `config` (indices into health.servos).
    [[nodiscard]] std::vector<int> stopping_servos(const SafetyMonitorConfig& config,
                                                   const std::vector<bool>& stop_for,
                                                   const message::input::ServoHealth& health);

    /// SafetyMonitor: the robot's reaction to a failing servo, through the Director. While a servo it stands on
    /// (`stop_for`, the legs) is in FAULT (or WARNING, with `stop_on_warning`), it keeps a SafeStop root task above
    /// every play; its provider takes the walk at zero velocity (so the walk finishes its step and stops, softly),
    /// then plays Stand and holds it, or plays Relax and lies still when the robot is down, and never lets the play
    /// (walk, kick) or a get-up have the legs. When the servos are healthy again the task goes and the play
    /// resumes. A fault of any other servo (an arm, the head) is logged and the robot keeps playing.
    ///
    /// Consumes: message::input::ServoHealth (Trigger); message::strategy::SafeStop (Provide, 20 Hz);
    ///           message::input::Sensors (the measured stability); message::motion::WalkState;
    ///           Uses message::motion::PlayScript (its Done)
    /// Emits:    message::strategy::SafeStop (root task, `priority`) while a leg servo fails, null when healthy;
    ///           message::motion::Walk (zero velocity) then message::motion::PlayScript (Stand or Relax) as tasks;
    ///           a log line per decision
    /// Config:   config/SafetyMonitor.yaml (SafetyMonitorConfig)
    class SafetyMonitor : public director::BehaviourReactor {
    public:
        explicit SafetyMonitor(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::strategy
