// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/framework/Reactor.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::config {
    class Reader;
}

namespace kestrel::module::input {

    /// ServoHealth.yaml
    struct ServoHealthConfig {
        int missed_reads              = 3;     ///< consecutive reads without a status packet that make NO_ANSWER
        double warning_temperature    = 70.0;  ///< degrees C, HOT (WARNING) from here
        double temperature_hysteresis = 3.0;   ///< degrees C, HOT clears this far below the warning temperature
        double tracking_error         = 0.4;   ///< rad, |goal - encoder| over this ...
        double tracking_time          = 0.25;  ///< s, ... for this long is NOT_FOLLOWING (under half of it as long
                                               ///< clears it)
        double minimum_gain = 0.5;  ///< fraction, only servos commanded with torque and at least this gain are
                                    ///< checked for following (a soft or limp command is not a fault)
    };
    void read(config::Reader& reader, ServoHealthConfig& config);

    /// The judgement of every servo's health from the readings alone (plain, no runtime): the Hardware Error Status
    /// bits and temperature each servo reports, reads that got no status packet, and whether a servo commanded with
    /// torque follows its goal.
    class ServoJudge {
    public:
        ServoJudge(std::size_t servos, const ServoHealthConfig& config);
        void set_config(const ServoHealthConfig& config) { config_ = config; }

        /// The servo was told this (a ServoTargets entry): the goal it is checked against.
        void command(const message::platform::ServoTarget& target);
        /// Judges one reading; true when any servo's state or reason changed. A reading with the wrong number of
        /// servos changes nothing and returns false.
        bool update(const message::platform::RawSensors& raw);
        [[nodiscard]] const std::vector<message::input::ServoHealth::Servo>& servos() const { return servos_; }

    private:
        struct Track {
            bool has_goal   = false;
            double goal     = 0.0;
            bool checked    = false;  ///< commanded with torque and enough gain
            double off_for  = 0.0;    ///< s the error has been over the threshold
            double back_for = 0.0;    ///< s the error has been under half of it
            bool following  = true;
        };
        ServoHealthConfig config_;
        std::vector<message::input::ServoHealth::Servo> servos_;
        std::vector<Track> tracks_;
        std::optional<Clock::time_point> last_;
    };

    /// One line for a servo's health, e.g. "FAULT (hardware error: overheating), 81 degrees C".
    [[nodiscard]] std::string describe(const message::input::ServoHealth::Servo& servo);

    /// ServoHealth: detects servo faults from the robot's own readings (never the simulator's truth): a servo that
    /// stops answering (missed reads), one that reports Hardware Error Status bits, a hot one (WARNING), and one
    /// commanded with torque that does not follow its goal (limp or blocked). Emits the health of every servo when
    /// any changes, and logs one line per servo change.
    ///
    /// Consumes: message::platform::RawSensors (Trigger, Single); message::platform::ServoTargets (Trigger, the goals)
    /// Emits:    message::input::ServoHealth on the first reading and whenever a servo's state or reason changes
    /// Config:   config/ServoHealth.yaml (ServoHealthConfig)
    class ServoHealth : public Reactor {
    public:
        explicit ServoHealth(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

}  // namespace kestrel::module::input
