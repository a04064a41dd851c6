// SPDX-License-Identifier: MIT
#include "SensorFilter.hpp"

#include <deque>

#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/KinematicsData.hpp"
#include "kestrel/kinematics/ServoMap.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::filter {
    // the filter parameter groups, each a mapping in SensorFilter.yaml
    void read(config::Reader& r, MahonyConfig& c) {
        r.field("kp_standing", c.kp_standing, config::Range{0.0, 50.0}, "1/s")
            .field("kp_dynamic", c.kp_dynamic, config::Range{0.0, 50.0}, "1/s")
            .field("ki", c.ki, config::Range{0.0, 10.0}, "1/s^2")
            .field("initial_rpy", c.initial_rpy, config::Range{-3.2, 3.2}, "rad")
            .field("initial_bias", c.initial_bias, config::Range{-1.0, 1.0}, "rad/s");
    }
    void read(config::Reader& r, YawFilterConfig& c) {
        r.field("alpha", c.alpha, config::Range{0.0, 1.0})
            .field("beta", c.beta, config::Range{0.0, 1.0})
            .field("max_bias", c.max_bias, config::Range{0.0, 1.0}, "rad/s");
    }
    void read(config::Reader& r, FootDownConfig& c) {
        r.field("load_down", c.load_down, config::Range{0.0, 500.0}, "N")
            .field("load_up", c.load_up, config::Range{0.0, 500.0}, "N")
            .field("height_threshold", c.height_threshold, config::Range{0.0, 0.1}, "m")
            .field("height_hysteresis", c.height_hysteresis, config::Range{0.0, 0.1}, "m")
            .field("min_dwell", c.min_dwell, config::Range{0.0, 1.0}, "s");
        if (c.load_up > c.load_down) {
            r.fail("load_up", "must not exceed load_down (the hysteresis band would be inverted)");
        }
        if (c.height_hysteresis > c.height_threshold) {
            r.fail("height_hysteresis", "must not exceed height_threshold");
        }
    }
    void read(config::Reader& r, FallDetectorConfig& c) {
        r.field("fallen_angle", c.fallen_angle, config::Range{0.1, 3.2}, "rad")
            .field("falling_angle", c.falling_angle, config::Range{0.1, 3.2}, "rad")
            .field("falling_rate", c.falling_rate, config::Range{0.0, 100.0}, "rad/s")
            .field("upright_angle", c.upright_angle, config::Range{0.0, 3.2}, "rad")
            .field("recover_time", c.recover_time, config::Range{0.0, 10.0}, "s");
    }
    void read(config::Reader& r, StabilityConfig& c) {
        r.field("upright_angle", c.upright_angle, config::Range{0.01, 1.5}, "rad")
            .field("still_rate", c.still_rate, config::Range{0.001, 10.0}, "rad/s")
            .field("hold_time", c.hold_time, config::Range{0.0, 10.0}, "s");
    }
}  // namespace kestrel::filter

namespace kestrel::module::input {

    using message::behaviour::Stability;
    using message::input::Sensors;
    using message::input::SensorsHistory;
    using message::platform::RawSensors;

    void read(config::Reader& r, SensorFilterConfig& c) {
        r.object("mahony", c.fusion.mahony)
            .object("yaw", c.fusion.yaw)
            .object("foot_down", c.fusion.foot_down)
            .object("fall", c.fusion.fall)
            .object("stability", c.fusion.stability)
            .field("velocity_time_constant", c.fusion.velocity_time_constant, config::Range{0.001, 10.0}, "s")
            .field("reseed_angle", c.fusion.reseed_angle, config::Range{0.05, 3.2}, "rad")
            .field("reseed_hold", c.fusion.reseed_hold, config::Range{0.0, 10.0}, "s")
            .field("use_touch_sensors", c.use_touch_sensors)
            .field("history", c.history, config::Range{1, 10000});
    }

    namespace {
        Stability to_stability(filter::Stance stance) {
            return Stability(static_cast<Stability::Value>(static_cast<std::uint8_t>(stance)));
        }
    }  // namespace

    struct SensorFilter::State {
        State()
            : model(kinematics::parse_urdf_file(nugus::robot_files().urdf)),
              map(model, nugus::SERVO_JOINTS),
              data(model),
              q(model.neutral_configuration()),
              torso(model.link_index("torso")),
              soles{model.link_index("left_foot_base"), model.link_index("right_foot_base")} {}
        kinematics::RobotModel model;
        kinematics::ServoMap map;
        kinematics::KinematicsData data;
        Eigen::VectorXd q;
        int torso;
        std::array<int, 2> soles;
        SensorFilterConfig config;
        filter::SensorFusion fusion;
        std::deque<SensorsHistory::Sample> history;
        std::optional<Clock::time_point> last;
        filter::Stance stance = filter::Stance::DYNAMIC;  ///< the measured stance of the last reading
    };

    SensorFilter::SensorFilter(Environment environment)
        : Reactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;

        on<Configuration<SensorFilterConfig>>("SensorFilter.yaml")
            .then("configure", [state](const SensorFilterConfig& c) {
                state->config = c;
                state->fusion = filter::SensorFusion(c.fusion);
                state->last.reset();
            });

        on<Trigger<RawSensors>, Single>().then("filter", [this, state](const RawSensors& raw) {
            State& s = *state;
            if (raw.joint_position.size() != s.map.size()) {
                log<WARN>("RawSensors has", raw.joint_position.size(), "joint positions, expected", s.map.size());
                return;
            }
            // forward kinematics of the encoders: the soles in the torso frame
            s.map.to_model(Eigen::Map<const Eigen::VectorXd>(raw.joint_position.data(),
                                                             static_cast<Eigen::Index>(raw.joint_position.size())),
                           s.q);
            kinematics::forward_kinematics(s.model, s.data, s.q);

            filter::SensorFusionInput in;
            in.dt            = s.last ? std::chrono::duration<double>(raw.timestamp - *s.last).count() : 0.0;
            s.last           = raw.timestamp;
            in.accelerometer = raw.accelerometer;
            in.gyroscope     = raw.gyroscope;
            in.Htl           = kinematics::relative_pose(s.data, s.torso, s.soles[0]);
            in.Htr           = kinematics::relative_pose(s.data, s.torso, s.soles[1]);
            if (s.config.use_touch_sensors) {
                std::array<double, 2> load{0.0, 0.0};
                for (std::size_t c = 0; c < 4; ++c) {
                    load[0] += raw.foot_touch[c];
                    load[1] += raw.foot_touch[c + 4];
                }
                in.foot_load = load;
            }
            // quasi-static when the gyro is quiet: the accelerometer then measures gravity alone
            in.quasi_static = raw.gyroscope.norm() < 0.05;
            s.fusion.update(in);

            auto out                     = std::make_unique<Sensors>();
            out->timestamp               = raw.timestamp;
            out->accelerometer           = raw.accelerometer;
            out->gyroscope               = raw.gyroscope;
            out->servo_position          = raw.joint_position;
            out->servo_velocity          = raw.joint_velocity;
            out->Hts                     = {in.Htl, in.Htr};
            const Eigen::Isometry3d& Hwt = s.fusion.Hwt();
            out->feet[0]                 = {s.fusion.left_down(), Hwt * in.Htl};
            out->feet[1]                 = {s.fusion.right_down(), Hwt * in.Htr};
            out->planted_phase           = static_cast<message::input::PlantedPhase>(s.fusion.phase());
            out->Htw                     = Hwt.inverse();
            out->Hrw                     = s.fusion.Hwr().inverse();
            out->vTw                     = s.fusion.vTw();
            out->Hwp                     = s.fusion.Hwp();
            const filter::Stance stance  = s.fusion.stance();
            out->stability               = to_stability(stance);

            // the odometry history for image-time lookups
            s.history.push_back({raw.timestamp, out->Htw});
            while (s.history.size() > static_cast<std::size_t>(s.config.history)) {
                s.history.pop_front();
            }
            auto history     = std::make_unique<SensorsHistory>();
            history->samples = {s.history.begin(), s.history.end()};

            emit(std::move(out));
            emit(std::move(history));

            // the Director's Stability state: the start of a fall, and standing once it is measured (a skill
            // announces DYNAMIC when it starts moving; nobody but the measurement says STANDING)
            const bool report =
                stance != s.stance && (stance == filter::Stance::FALLING || stance == filter::Stance::FALLEN ||
                                       stance == filter::Stance::STANDING);
            s.stance = stance;
            if (report) {
                emit(std::make_unique<Stability>(to_stability(stance)));
            }
        });
    }

}  // namespace kestrel::module::input
