// SPDX-License-Identifier: MIT
#include "Simulator.hpp"

#include <chrono>
#include <cmath>
#include <mutex>

#include "Lockstep.hpp"
#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::module::platform {

    using message::platform::GroundTruth;
    using message::platform::Image;
    using message::platform::RawSensors;
    using message::platform::ServoTargets;

    void read(config::Reader& r, SimulatorConfig& c) {
        r.field("sensor_period", c.sensor_period, config::Range{0.001, 1.0}, "s")
            .field("camera_period", c.camera_period, config::Range{0.0, 10.0}, "s")
            .field("labels", c.labels)
            .field("depth", c.depth)
            .field("ground_truth", c.ground_truth);
    }

    struct Simulator::State {
        State(sim::World& w, int r, sim::Renderer* renderer_) : world(w), robot(r), renderer(renderer_) {}
        sim::World& world;
        int robot;
        sim::Renderer* renderer;
        std::mutex mutex;  // the world is shared by the reactions (a threaded plant may run them concurrently)
        SimulatorConfig config;
    };

    Simulator::Simulator(Environment environment, sim::World& world, int robot, sim::Renderer* renderer)
        : Reactor(std::move(environment)), state_(std::make_shared<State>(world, robot, renderer)) {
        if (robot < 0 || robot >= world.robot_count()) {
            throw std::out_of_range("Simulator: the world has no robot " + std::to_string(robot));
        }
        auto state = state_;

        // configuration runs inline here, so the periods below are the configured ones
        on<Configuration<SimulatorConfig>>("Simulator.yaml").then("configure", [state](const SimulatorConfig& c) {
            const std::lock_guard lock(state->mutex);
            state->config = c;
        });
        const auto period = [](double seconds) {
            return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
        };

        // servo targets go straight to the actuators
        on<Trigger<ServoTargets>>().then("servo targets", [this, state](const ServoTargets& targets) {
            const std::lock_guard lock(state->mutex);
            for (const auto& t : targets.targets) {
                // a target for a servo the robot does not have is a bug upstream: say so, apply the rest
                if (t.id < 0 || t.id >= state->world.servo_count()) {
                    log<WARN>("ServoTargets: no servo ",
                              t.id,
                              " (the robot has ",
                              state->world.servo_count(),
                              "); target ignored");
                    continue;
                }
                state->world.set_servo(state->robot, t.id, sim::ServoTarget{t.position, t.gain, t.torque_enabled});
            }
        });

        // sensors (and ground truth) at the sensor rate, stamped with the plant clock = physics time
        on<Every<>>(period(state->config.sensor_period)).then("sensors", [this, state] {
            auto raw = std::make_unique<RawSensors>();
            std::unique_ptr<GroundTruth> truth;
            {
                const std::lock_guard lock(state->mutex);
                const sim::RawSensors s = state->world.read_sensors(state->robot);
                raw->timestamp          = Lockstep::to_clock(s.time);
                raw->accelerometer      = s.accelerometer;
                raw->gyroscope          = s.gyroscope;
                raw->joint_position     = s.joint_position;
                raw->joint_velocity     = s.joint_velocity;
                raw->foot_touch         = s.foot_touch;
                if (state->config.ground_truth) {
                    truth            = std::make_unique<GroundTruth>();
                    truth->timestamp = raw->timestamp;
                    truth->Hft       = state->world.Hft(state->robot);
                    truth->vTf       = state->world.vTf(state->robot);
                    truth->rBFf      = state->world.rBFf();
                    truth->vBf       = state->world.vBf();
                }
            }
            emit(std::move(raw));
            if (truth) {
                emit(std::move(truth));
            }
        });

        // the head camera at the camera rate, with the camera pose at exposure
        if (renderer != nullptr && state->config.camera_period > 0.0) {
            on<Every<>>(period(state->config.camera_period)).then("camera", [this, state] {
                auto image = std::make_unique<Image>();
                {
                    const std::lock_guard lock(state->mutex);
                    const sim::Channels channels{true, state->config.labels, state->config.depth};
                    sim::CameraFrame f = state->renderer->render_camera(state->robot, channels);
                    image->timestamp   = Lockstep::to_clock(f.time);
                    image->camera      = "head";
                    image->width       = f.width;
                    image->height      = f.height;
                    image->rgb         = std::move(f.rgb);
                    image->labels      = std::move(f.labels);
                    image->depth       = std::move(f.depth);
                    image->lens        = state->world.description().robot.lens;
                    image->Hfc         = f.Hfc;
                    image->Htc         = state->world.Hft(state->robot).inverse() * f.Hfc;
                }
                emit(std::move(image));
            });
        }
    }

}  // namespace kestrel::module::platform
