// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "kestrel/filter/SensorFusion.hpp"
#include "kestrel/framework/Reactor.hpp"

namespace kestrel::config {
    class Reader;
}

namespace kestrel::module::input {

    /// SensorFilter: the robot's own body state from its raw sensors (lib/filter SensorFusion): forward kinematics
    /// of the servo encoders, foot-down from the touch sensors with hysteresis (kinematic height rule when the
    /// platform has none), Mahony roll and pitch, yaw fusion, anchor-point odometry, fall detection and the measured
    /// stance (upright, both feet down and still for a hold time is STANDING). It reads nothing but the sensors.
    ///
    /// Consumes: message::platform::RawSensors (Trigger)
    /// Emits:    message::input::Sensors every raw reading (with the measured stance), message::input::SensorsHistory
    ///           with it, message::behaviour::Stability when the measured stance becomes FALLING, FALLEN or
    ///           STANDING (the only source of STANDING; skills announce DYNAMIC themselves)
    /// Config:   config/SensorFilter.yaml (SensorFilterConfig)
    class SensorFilter : public Reactor {
    public:
        explicit SensorFilter(Environment environment);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

    /// SensorFilter.yaml
    struct SensorFilterConfig {
        filter::SensorFusionConfig fusion{};
        bool use_touch_sensors = true;  ///< false: kinematic foot-down rule even when touch readings exist
        int history            = 100;   ///< number of Htw samples kept in SensorsHistory (1 s at 100 Hz)
    };
    void read(config::Reader& reader, SensorFilterConfig& config);

}  // namespace kestrel::module::input
