// SPDX-License-Identifier: MIT
#include "Simulator.hpp"

#include <chrono>
#include <cmath>
#include <mutex>

#include "Lockstep.hpp"
#include "ServoBus.hpp"
#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/KinematicsData.hpp"
#include "kestrel/kinematics/ServoMap.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/sim/Error.hpp"

namespace kestrel::module::platform {

    using message::input::SensorsHistory;
    using message::platform::CameraGroundTruth;
    using message::platform::GroundTruth;
    using message::platform::Image;
    using message::platform::InjectServoFault;
    using message::platform::RawSensors;
    using message::platform::ServoTargets;

    void read(config::Reader& r, SimulatorConfig& c) {
        r.field("sensor_period", c.sensor_period, config::Range{0.001, 1.0}, "s")
            .field("camera_period", c.camera_period, config::Range{0.0, 10.0}, "s")
            .field("labels", c.labels)
            .field("depth", c.depth)
            .field("ground_truth", c.ground_truth)
            .object("servo_bus", c.servo_bus);
    }

    namespace {
        std::vector<std::string_view> joint_names(const sim::RobotSpec& robot) {
            std::vector<std::string_view> names;
            for (const auto& servo : robot.servos) {
                names.emplace_back(servo.joint);
            }
            return names;
        }

        /// s: an image this much newer than the newest odometry sample still takes that sample's pose
        constexpr auto ODOMETRY_HOLD = std::chrono::milliseconds(20);
    }  // namespace

    struct Simulator::State {
        State(sim::World& w, int r, sim::Renderer* renderer_)
            : world(w),
              robot(r),
              renderer(renderer_),
              model(*w.description().robot.model),
              map(model, joint_names(w.description().robot)),
              data(model),
              q(model.neutral_configuration()),
              torso(0),
              camera(model.link_index(w.description().robot.camera_link)),
              bus(w.servo_count(), ServoBusConfig{}) {}
        sim::World& world;
        int robot;
        sim::Renderer* renderer;
        bool camera_failed = false;  ///< the renderer could not render (no OpenGL): no more images, physics goes on
        std::mutex mutex;  // the world is shared by the reactions (a threaded plant may run them concurrently)
        SimulatorConfig config;
        // the camera's pose from the robot's own encoder readings, as a camera module on the robot computes it
        const kinematics::RobotModel& model;
        kinematics::ServoMap map;
        kinematics::KinematicsData data;
        Eigen::VectorXd q;
        int torso;                     ///< the root link
        int camera;                    ///< the camera link
        std::vector<double> encoders;  ///< rad, servo order: the last reading the sensors reaction reported
        ServoBus bus;                  ///< the servos' faults between the commands, the world and the readings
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
            state->bus.set_config(c.servo_bus);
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
                // the bus decides what reaches the servo (nothing when it is silent, limp when its torque is off)
                if (auto target = state->bus.command(t.id, sim::ServoTarget{t.position, t.gain, t.torque_enabled})) {
                    state->world.set_servo(state->robot, t.id, *target);
                }
            }
        });

        // faults for the simulated servos, for tests and evaluation
        on<Trigger<InjectServoFault>>().then("inject servo fault", [this, state](const InjectServoFault& fault) {
            const std::lock_guard lock(state->mutex);
            try {
                state->bus.inject(fault);
            } catch (const std::invalid_argument& e) {
                log<ERROR>(e.what(), "; fault ignored");
                return;
            }
            log<INFO>("servo",
                      fault.servo,
                      "fault",
                      message::platform::to_string(fault.kind),
                      "from",
                      std::chrono::duration<double>(fault.at.time_since_epoch()).count(),
                      "s");
        });

        // sensors (and ground truth) at the sensor rate, stamped with the plant clock = physics time
        on<Every<>>(period(state->config.sensor_period)).then("sensors", [this, state] {
            auto raw = std::make_unique<RawSensors>();
            std::unique_ptr<GroundTruth> truth;
            {
                const std::lock_guard lock(state->mutex);
                sim::RawSensors s = state->world.read_sensors(state->robot);
                raw->timestamp    = Lockstep::to_clock(s.time);
                // the servo faults due now act, and the readings are what the bus got
                for (const auto& [id, target] : state->bus.update(raw->timestamp)) {
                    state->world.set_servo(state->robot, id, target);
                }
                raw->servo_status   = state->bus.read(s.joint_position, s.joint_velocity);
                raw->accelerometer  = s.accelerometer;
                raw->gyroscope      = s.gyroscope;
                raw->joint_position = s.joint_position;
                raw->joint_velocity = s.joint_velocity;
                raw->foot_touch     = s.foot_touch;
                state->encoders     = s.joint_position;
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

        // the head camera at the camera rate, with the camera pose at exposure as the robot knows it: forward
        // kinematics of its latest encoder readings, and its odometry at the exposure time
        if (renderer != nullptr && state->config.camera_period > 0.0) {
            on<Every<>, Optional<With<SensorsHistory>>>(period(state->config.camera_period))
                .then("camera", [this, state](const std::shared_ptr<const SensorsHistory>& odometry) {
                    auto image = std::make_unique<Image>();
                    std::unique_ptr<CameraGroundTruth> truth;
                    {
                        const std::lock_guard lock(state->mutex);
                        State& s = *state;
                        if (s.camera_failed) {
                            return;
                        }
                        const sim::Channels channels{true, s.config.labels, s.config.depth};
                        sim::CameraFrame f;
                        try {
                            f = s.renderer->render_camera(s.robot, channels);
                        } catch (const sim::Error& e) {
                            // a machine without a working OpenGL still runs physics: the camera goes dark, once
                            s.camera_failed = true;
                            log<ERROR>("the head camera cannot render, no images from now on:", e.what());
                            return;
                        }
                        image->timestamp = Lockstep::to_clock(f.time);
                        image->camera    = "head";
                        image->width     = f.width;
                        image->height    = f.height;
                        image->rgb       = std::move(f.rgb);
                        image->lens      = s.world.description().robot.lens;
                        if (s.encoders.size() == s.map.size()) {
                            s.map.to_model(Eigen::Map<const Eigen::VectorXd>(
                                               s.encoders.data(), static_cast<Eigen::Index>(s.encoders.size())),
                                           s.q);
                        }
                        kinematics::forward_kinematics(s.model, s.data, s.q);
                        image->Htc = kinematics::relative_pose(s.data, s.torso, s.camera);
                        if (odometry && !odometry->samples.empty()) {
                            std::optional<Eigen::Isometry3d> Htw = odometry->Htw_at(image->timestamp);
                            const auto& newest                   = odometry->samples.back();
                            if (!Htw && image->timestamp > newest.time &&
                                image->timestamp - newest.time <= ODOMETRY_HOLD) {
                                Htw = newest.Htw;
                            }
                            if (Htw) {
                                image->Hcw = image->Htc.inverse() * *Htw;
                            }
                        }
                        if (s.config.ground_truth) {
                            truth            = std::make_unique<CameraGroundTruth>();
                            truth->timestamp = image->timestamp;
                            truth->camera    = image->camera;
                            truth->width     = f.width;
                            truth->height    = f.height;
                            truth->labels    = std::move(f.labels);
                            truth->depth     = std::move(f.depth);
                            truth->Hfc       = f.Hfc;
                        }
                    }
                    emit(std::move(image));
                    if (truth) {
                        emit(std::move(truth));
                    }
                });
        }
    }

}  // namespace kestrel::module::platform
