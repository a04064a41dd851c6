// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "ServoBus.hpp"
#include "kestrel/framework/Reactor.hpp"
#include "kestrel/sim/Renderer.hpp"
#include "kestrel/sim/World.hpp"

namespace kestrel::config {
    class Reader;
}

namespace kestrel::module::platform {

    /// Simulator: one robot's platform in a simulated world (lib/sim). It turns servo targets into the world's
    /// actuator commands and the world's sensors and head camera into messages. Time is the plant's simulated
    /// clock, which a Lockstep keeps equal to physics time, so a run is reproducible. The robot's messages carry only
    /// what a real robot could know: the camera pose comes from the encoders and the odometry, never from the truth,
    /// which goes out in messages of its own (GroundTruth, CameraGroundTruth) that only evaluation code and stand-ins
    /// read.
    ///
    /// Servo faults (message::platform::InjectServoFault, for tests and evaluation) act between the commands, the
    /// world and the readings through a ServoBus: a silent servo, torque off, overheating with derating, hardware
    /// error bits as a Dynamixel reports them.
    ///
    /// Consumes: message::platform::ServoTargets (Trigger) -> ServoBus -> sim::World::set_servo;
    ///           message::platform::InjectServoFault (Trigger);
    ///           message::input::SensorsHistory (Optional, the odometry for Image::Hcw)
    /// Emits:    message::platform::RawSensors every sensor_period (with each servo's ServoStatus),
    ///           message::platform::GroundTruth with it (ground_truth: true),
    ///           message::platform::Image of the head camera every camera_period (when a Renderer is given), and
    ///           message::platform::CameraGroundTruth with it (labels, depth, true pose; ground_truth: true)
    /// Config:   config/Simulator.yaml (SimulatorConfig); periods are read once at install, the other keys reload
    class Simulator : public Reactor {
    public:
        /// Bridges robot `robot` of `world` to this plant; `renderer` (may be null: no images) renders its camera.
        /// The world and renderer must outlive the plant.
        Simulator(Environment environment, sim::World& world, int robot, sim::Renderer* renderer);

    private:
        struct State;
        std::shared_ptr<State> state_;
    };

    /// Simulator.yaml
    struct SimulatorConfig {
        double sensor_period = 0.01;        ///< s, > 0
        double camera_period = 1.0 / 30.0;  ///< s, 0 = no camera
        bool labels          = false;       ///< render labels into CameraGroundTruth
        bool depth           = false;       ///< render depth into CameraGroundTruth
        bool ground_truth    = true;        ///< emit GroundTruth with RawSensors, CameraGroundTruth with Image
        ServoBusConfig servo_bus{};         ///< the simulated servos' temperature model
    };
    void read(config::Reader& reader, SimulatorConfig& config);

}  // namespace kestrel::module::platform
