// SPDX-License-Identifier: MIT
#include "ServoBus.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "kestrel/config/Config.hpp"

namespace kestrel::module::platform {

    using message::platform::InjectServoFault;
    using Kind          = InjectServoFault::Kind;
    namespace dynamixel = message::platform::dynamixel;

    void read(config::Reader& r, ServoBusConfig& c) {
        r.field("ambient_temperature", c.ambient_temperature, config::Range{-20.0, 100.0}, "degrees C")
            .field("derating_temperature", c.derating_temperature, config::Range{-20.0, 150.0}, "degrees C")
            .field("temperature_limit", c.temperature_limit, config::Range{0.0, 150.0}, "degrees C")
            .field("minimum_torque", c.minimum_torque, config::Range{0.0, 1.0});
        if (!(c.ambient_temperature < c.derating_temperature && c.derating_temperature < c.temperature_limit)) {
            r.fail("derating_temperature",
                   "expected ambient_temperature < derating_temperature < temperature_limit, got " +
                       std::to_string(c.ambient_temperature) + ", " + std::to_string(c.derating_temperature) + ", " +
                       std::to_string(c.temperature_limit) + " degrees C");
        }
    }

    namespace {
        /// a derating torque is re-sent to the world when it has changed this much (fraction of the torque)
        constexpr double TORQUE_STEP = 0.02;
    }  // namespace

    ServoBus::ServoBus(int servos, const ServoBusConfig& config)
        : config_(config), servos_(static_cast<std::size_t>(std::max(servos, 0))) {
        for (auto& s : servos_) {
            s.temperature = config_.ambient_temperature;
        }
    }

    void ServoBus::inject(const InjectServoFault& fault) {
        if (fault.servo < 0 || fault.servo >= static_cast<int>(servos_.size())) {
            throw std::invalid_argument("InjectServoFault.servo: expected 0.." + std::to_string(servos_.size() - 1) +
                                        ", got " + std::to_string(fault.servo));
        }
        if (fault.kind == Kind::OVERHEATING && !(std::isfinite(fault.heating_rate) && fault.heating_rate > 0.0)) {
            throw std::invalid_argument("InjectServoFault.heating_rate: expected > 0 degrees C per s, got " +
                                        std::to_string(fault.heating_rate));
        }
        if (fault.kind > Kind::HARDWARE_ERROR) {
            throw std::invalid_argument(
                "InjectServoFault.kind: expected NONE, NO_ANSWER, TORQUE_OFF, OVERHEATING or "
                "HARDWARE_ERROR, got " +
                std::to_string(static_cast<int>(fault.kind)));
        }
        pending_.push_back(fault);
        std::stable_sort(pending_.begin(), pending_.end(), [](const auto& a, const auto& b) { return a.at < b.at; });
    }

    void ServoBus::begin(Servo& s, const InjectServoFault& fault) {
        // a new fault replaces the old one; NONE is a reboot: everything clears
        s.kind           = fault.kind;
        s.since          = fault.at;
        s.heating_rate   = fault.heating_rate;
        s.hardware_error = fault.kind == Kind::HARDWARE_ERROR ? fault.hardware_error : std::uint8_t{0};
        s.shut_down      = (s.hardware_error & dynamixel::DEFAULT_SHUTDOWN) != 0;
        s.temperature    = config_.ambient_temperature;
        if (fault.kind == Kind::NONE) {
            s.since.reset();
        }
    }

    double ServoBus::torque(int servo) const {
        const Servo& s = servos_.at(static_cast<std::size_t>(servo));
        if (s.kind == Kind::TORQUE_OFF || s.shut_down) {
            return 0.0;
        }
        if (s.temperature <= config_.derating_temperature) {
            return 1.0;
        }
        // linear from full torque at the derating temperature to the minimum at the limit
        const double f =
            (s.temperature - config_.derating_temperature) / (config_.temperature_limit - config_.derating_temperature);
        return 1.0 - std::clamp(f, 0.0, 1.0) * (1.0 - config_.minimum_torque);
    }

    sim::ServoTarget ServoBus::effective(std::size_t i) const {
        const double t       = torque(static_cast<int>(i));
        sim::ServoTarget out = servos_[i].goal;
        out.gain *= t;
        out.torque_enabled = servos_[i].goal.torque_enabled && t > 0.0;
        return out;
    }

    std::optional<sim::ServoTarget> ServoBus::command(int servo, const sim::ServoTarget& target) {
        Servo& s = servos_.at(static_cast<std::size_t>(servo));
        // a silent servo's bus line is cut: the write never arrives
        if (s.kind == Kind::NO_ANSWER) {
            return std::nullopt;
        }
        s.goal                     = target;
        s.has_goal                 = true;
        const sim::ServoTarget out = effective(static_cast<std::size_t>(servo));
        s.applied_torque           = torque(servo);
        return out;
    }

    std::vector<std::pair<int, sim::ServoTarget>> ServoBus::update(Clock::time_point now) {
        now_ = now;
        // faults that are due begin
        std::vector<std::size_t> changed;
        while (!pending_.empty() && pending_.front().at <= now) {
            const InjectServoFault f = pending_.front();
            pending_.erase(pending_.begin());
            begin(servos_[static_cast<std::size_t>(f.servo)], f);
            changed.push_back(static_cast<std::size_t>(f.servo));
        }
        std::vector<std::pair<int, sim::ServoTarget>> out;
        for (std::size_t i = 0; i < servos_.size(); ++i) {
            Servo& s = servos_[i];
            // heating: a straight rise from ambient; at the limit the error bit and the shutdown
            if (s.kind == Kind::OVERHEATING && s.since) {
                s.temperature = config_.ambient_temperature +
                                s.heating_rate * std::chrono::duration<double>(now - *s.since).count();
                if (s.temperature >= config_.temperature_limit) {
                    s.hardware_error |= dynamixel::OVERHEATING_ERROR;
                    s.shut_down = true;
                }
            }
            // the world hears of a torque change only through a servo that gets writes
            if (s.kind == Kind::NO_ANSWER) {
                continue;
            }
            const double t     = torque(static_cast<int>(i));
            const bool edge    = (t == 0.0) != (s.applied_torque == 0.0) || (t == 1.0 && s.applied_torque != 1.0);
            const bool was_set = std::find(changed.begin(), changed.end(), i) != changed.end();
            if (was_set || edge || std::abs(t - s.applied_torque) >= TORQUE_STEP) {
                s.applied_torque = t;
                out.emplace_back(static_cast<int>(i), effective(i));
            }
        }
        return out;
    }

    std::vector<message::platform::ServoStatus> ServoBus::read(std::vector<double>& positions,
                                                               std::vector<double>& velocities) {
        std::vector<message::platform::ServoStatus> status(servos_.size());
        for (std::size_t i = 0; i < servos_.size() && i < positions.size() && i < velocities.size(); ++i) {
            Servo& s = servos_[i];
            if (s.kind == Kind::NO_ANSWER) {
                // a timeout: the master keeps what the servo said last
                ++s.missed;
                positions[i]  = s.position;
                velocities[i] = s.velocity;
            } else {
                s.missed   = 0;
                s.position = positions[i];
                s.velocity = velocities[i];
                s.answered = true;
                // a servo nobody has commanded yet holds where it was placed: that is its goal
                if (!s.has_goal) {
                    s.goal.position = positions[i];
                }
            }
            status[i].hardware_error      = s.hardware_error;
            status[i].temperature_celsius = std::round(s.temperature);
            status[i].missed              = s.missed;
        }
        return status;
    }

}  // namespace kestrel::module::platform
