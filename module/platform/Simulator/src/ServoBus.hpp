// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "kestrel/framework/Clock.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/sim/World.hpp"

namespace kestrel::config {
    class Reader;
}

namespace kestrel::module::platform {

    /// Simulator.yaml `servo_bus`: the temperature model of the simulated Dynamixels.
    struct ServoBusConfig {
        double ambient_temperature  = 40.0;  ///< degrees C, what a healthy servo reads
        double derating_temperature = 70.0;  ///< degrees C, an overheating servo's torque starts falling here
        double temperature_limit    = 80.0;  ///< degrees C, Temperature Limit (address 31, factory value 80)
        double minimum_torque       = 0.3;   ///< fraction [0, 1] of the torque left just below the limit
    };
    void read(config::Reader& reader, ServoBusConfig& config);

    /// The simulated servo bus of one robot: what each servo is told, what it answers and how it fails. Faults
    /// come from message::platform::InjectServoFault; the bus turns the world's true readings into what a real bus
    /// master reads (a silent servo's last answer repeated with a missed-read count, hardware error bits, a
    /// temperature quantised to 1 degree C) and the commands it is sent into what the servo does (nothing for a
    /// silent one, limp for torque-off or a shutdown, weaker while derating). Plain, no runtime: the Simulator
    /// module calls it under its lock.
    class ServoBus {
    public:
        ServoBus(int servos, const ServoBusConfig& config);

        void set_config(const ServoBusConfig& config) { config_ = config; }
        /// Schedules a fault (it starts at `fault.at`). Throws std::invalid_argument naming the field for a servo
        /// the bus does not have or a heating rate that is not positive and finite.
        void inject(const message::platform::InjectServoFault& fault);

        /// A servo is sent `target`: what reaches the world (nullopt: the servo gets no write).
        [[nodiscard]] std::optional<sim::ServoTarget> command(int servo, const sim::ServoTarget& target);
        /// Advances the faults to `now`: scheduled faults begin, temperatures rise. Returns the servos whose
        /// effective target changed (torque off, derating) with the target the world must get now.
        [[nodiscard]] std::vector<std::pair<int, sim::ServoTarget>> update(Clock::time_point now);
        /// The readings a bus master gets from the world's readings `positions` and `velocities` (servo order):
        /// silent servos keep their last answered values. Returns each servo's status.
        [[nodiscard]] std::vector<message::platform::ServoStatus> read(std::vector<double>& positions,
                                                                       std::vector<double>& velocities);

        /// fraction [0, 1] of its torque a servo has now (0: limp)
        [[nodiscard]] double torque(int servo) const;

    private:
        struct Servo {
            message::platform::InjectServoFault::Kind kind = message::platform::InjectServoFault::Kind::NONE;
            std::optional<Clock::time_point> since;  ///< when the current fault began
            double heating_rate         = 0.0;       ///< degrees C per s
            std::uint8_t hardware_error = 0;
            double temperature          = 0.0;  ///< degrees C, true
            bool shut_down              = false;
            sim::ServoTarget goal{};  ///< the last target the servo received
            bool has_goal         = false;
            double applied_torque = 1.0;  ///< the torque fraction last given to the world
            // the last answer
            double position = 0.0;
            double velocity = 0.0;
            bool answered   = false;
            int missed      = 0;
        };
        /// what servo `i`'s last goal makes it do now (its torque applied)
        [[nodiscard]] sim::ServoTarget effective(std::size_t i) const;
        void begin(Servo& s, const message::platform::InjectServoFault& fault);

        ServoBusConfig config_;
        std::vector<Servo> servos_;
        std::vector<message::platform::InjectServoFault> pending_;
        std::optional<Clock::time_point> now_;
    };

}  // namespace kestrel::module::platform
