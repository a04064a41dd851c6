// SPDX-License-Identifier: MIT
#include "ServoHealth.hpp"

#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>

#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::module::input {

    using message::platform::RawSensors;
    using message::platform::ServoTargets;
    using Health        = message::input::ServoHealth;
    namespace dynamixel = message::platform::dynamixel;

    void read(config::Reader& r, ServoHealthConfig& c) {
        r.field("missed_reads", c.missed_reads, config::Range{1, 1000})
            .field("warning_temperature", c.warning_temperature, config::Range{0.0, 150.0}, "degrees C")
            .field("temperature_hysteresis", c.temperature_hysteresis, config::Range{0.0, 50.0}, "degrees C")
            .field("tracking_error", c.tracking_error, config::Range{0.01, 3.2}, "rad")
            .field("tracking_time", c.tracking_time, config::Range{0.01, 10.0}, "s")
            .field("minimum_gain", c.minimum_gain, config::Range{0.0, 1.0});
    }

    ServoJudge::ServoJudge(std::size_t servos, const ServoHealthConfig& config)
        : config_(config), servos_(servos), tracks_(servos) {}

    void ServoJudge::command(const message::platform::ServoTarget& t) {
        if (t.id < 0 || static_cast<std::size_t>(t.id) >= tracks_.size()) {
            return;
        }
        Track& k   = tracks_[static_cast<std::size_t>(t.id)];
        k.has_goal = true;
        k.goal     = t.position;
        k.checked  = t.torque_enabled && t.gain >= config_.minimum_gain;
    }

    bool ServoJudge::update(const RawSensors& raw) {
        if (raw.joint_position.size() != servos_.size() ||
            (!raw.servo_status.empty() && raw.servo_status.size() != servos_.size())) {
            return false;
        }
        const double dt = last_ ? std::chrono::duration<double>(raw.timestamp - *last_).count() : 0.0;
        last_           = raw.timestamp;
        bool changed    = false;
        for (std::size_t i = 0; i < servos_.size(); ++i) {
            Health::Servo& s = servos_[i];
            Track& k         = tracks_[i];
            const bool fresh = raw.servo_status.empty() || raw.servo_status[i].missed == 0;
            if (!raw.servo_status.empty()) {
                const auto& status    = raw.servo_status[i];
                s.hardware_error      = status.hardware_error;
                s.temperature_celsius = status.temperature_celsius;
                s.missed              = status.missed;
            }
            // following: only a fresh reading of a servo told to hold with torque says anything
            if (k.has_goal && k.checked && fresh) {
                s.tracking_error = std::abs(k.goal - raw.joint_position[i]);
                if (s.tracking_error > config_.tracking_error) {
                    k.off_for += dt;
                    k.back_for = 0.0;
                } else if (s.tracking_error < 0.5 * config_.tracking_error) {
                    k.back_for += dt;
                    k.off_for = 0.0;
                }
                if (k.following && k.off_for >= config_.tracking_time) {
                    k.following = false;
                } else if (!k.following && k.back_for >= config_.tracking_time) {
                    k.following = true;
                }
            } else if (!k.checked) {
                // a servo told to be limp or soft is not judged: the timers start over when it is told to hold again,
                // and a servo found not following stays so until it is seen following (a limp command proves nothing)
                k.off_for  = 0.0;
                k.back_for = 0.0;
            }
            // the worst reason wins: no answer, an error bit, not following, then hot
            const bool hot = s.temperature_celsius >= config_.warning_temperature ||
                             (s.reason == Health::Reason::HOT &&
                              s.temperature_celsius > config_.warning_temperature - config_.temperature_hysteresis);
            Health::State state   = Health::State::OK;
            Health::Reason reason = Health::Reason::NONE;
            if (s.missed >= config_.missed_reads) {
                state  = Health::State::FAULT;
                reason = Health::Reason::NO_ANSWER;
            } else if (s.hardware_error != 0) {
                state  = Health::State::FAULT;
                reason = Health::Reason::HARDWARE_ERROR;
            } else if (!k.following) {
                state  = Health::State::FAULT;
                reason = Health::Reason::NOT_FOLLOWING;
            } else if (hot) {
                state  = Health::State::WARNING;
                reason = Health::Reason::HOT;
            }
            if (state != s.state || reason != s.reason) {
                s.state  = state;
                s.reason = reason;
                changed  = true;
            }
        }
        return changed;
    }

    std::string describe(const Health::Servo& s) {
        std::ostringstream out;
        out << message::input::to_string(s.state);
        if (s.reason != Health::Reason::NONE) {
            out << " (" << message::input::to_string(s.reason);
            if (s.reason == Health::Reason::HARDWARE_ERROR) {
                // the Hardware Error Status bits by name
                const std::pair<std::uint8_t, const char*> bits[] = {
                    {dynamixel::INPUT_VOLTAGE_ERROR, "input voltage"},
                    {dynamixel::MOTOR_HALL_ERROR, "motor hall sensor"},
                    {dynamixel::OVERHEATING_ERROR, "overheating"},
                    {dynamixel::MOTOR_ENCODER_ERROR, "motor encoder"},
                    {dynamixel::ELECTRICAL_SHOCK_ERROR, "electrical shock"},
                    {dynamixel::OVERLOAD_ERROR, "overload"}};
                const char* sep = ": ";
                for (const auto& [bit, name] : bits) {
                    if ((s.hardware_error & bit) != 0) {
                        out << sep << name;
                        sep = ", ";
                    }
                }
            }
            if (s.reason == Health::Reason::NO_ANSWER) {
                out << ": " << s.missed << " reads without a status packet";
            }
            if (s.reason == Health::Reason::NOT_FOLLOWING) {
                out << ": " << s.tracking_error << " rad from its goal";
            }
            out << ")";
        }
        out << ", " << s.temperature_celsius << " degrees C";
        return out.str();
    }

    struct ServoHealth::State {
        std::mutex mutex;  // the goals and the readings come from different reactions
        ServoHealthConfig config;
        ServoJudge judge{nugus::SERVO_COUNT, ServoHealthConfig{}};  ///< resized by a reading of another size
        bool reported = false;                                      ///< the first health message went out
    };

    ServoHealth::ServoHealth(Environment environment)
        : Reactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        on<Configuration<ServoHealthConfig>>("ServoHealth.yaml").then("configure", [state](const ServoHealthConfig& c) {
            const std::lock_guard lock(state->mutex);
            state->config = c;
            state->judge.set_config(c);
        });

        // the goals the servos are checked against
        on<Trigger<ServoTargets>>().then("goals", [state](const ServoTargets& targets) {
            const std::lock_guard lock(state->mutex);
            for (const auto& t : targets.targets) {
                state->judge.command(t);
            }
        });

        on<Trigger<RawSensors>, Single>().then("judge", [this, state](const RawSensors& raw) {
            std::unique_ptr<Health> out;
            {
                const std::lock_guard lock(state->mutex);
                State& s = *state;
                // a robot with another number of servos: the judge starts over at its size
                if (s.judge.servos().size() != raw.joint_position.size()) {
                    s.judge    = ServoJudge(raw.joint_position.size(), s.config);
                    s.reported = false;
                }
                const std::vector<Health::Servo> before = s.judge.servos();
                const bool changed                      = s.judge.update(raw);
                if (!changed && s.reported) {
                    return;
                }
                s.reported = true;
                // one log line per servo that changed
                const auto& now = s.judge.servos();
                for (std::size_t i = 0; i < now.size(); ++i) {
                    if (now[i].state == before[i].state && now[i].reason == before[i].reason) {
                        continue;
                    }
                    const std::string name = now.size() == nugus::SERVO_COUNT ? std::string(nugus::SERVO_NAMES[i])
                                                                              : "servo " + std::to_string(i);
                    if (now[i].state == Health::State::OK) {
                        log<INFO>("servo", name, "OK again:", describe(now[i]));
                    } else {
                        log<WARN>("servo", name, describe(now[i]));
                    }
                }
                out            = std::make_unique<Health>();
                out->timestamp = raw.timestamp;
                out->servos    = now;
            }
            emit(std::move(out));
        });
    }

}  // namespace kestrel::module::input
