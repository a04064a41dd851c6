// SPDX-License-Identifier: MIT
#include "SafetyMonitor.hpp"

#include <chrono>
#include <mutex>
#include <string>

#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/strategy.hpp"
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::module::strategy {

    using message::behaviour::Stability;
    using message::input::Sensors;
    using message::motion::PlayScript;
    using message::motion::WalkState;
    using message::strategy::SafeStop;
    using Health   = message::input::ServoHealth;
    using WalkTask = message::motion::Walk;

    void read(config::Reader& r, SafetyMonitorConfig& c) {
        r.field("stop_for", c.stop_for)
            .field("stop_on_warning", c.stop_on_warning)
            .field("priority", c.priority, config::Range{1, 1000000})
            .field("stop_timeout", c.stop_timeout, config::Range{0.0, 60.0}, "s");
        for (const auto& name : c.stop_for) {
            if (!nugus::servo_id_from_name(name)) {
                r.fail("stop_for", "expected ServoID names (R_HIP_YAW ... HEAD_PITCH), got '" + name + "'");
            }
        }
    }

    namespace {
        /// the servo's name, or its index for a robot that is not the NUgus
        std::string servo_name(std::size_t i, std::size_t count) {
            return count == nugus::SERVO_COUNT ? std::string(nugus::SERVO_NAMES[i]) : "servo " + std::to_string(i);
        }

        std::string health_text(const Health::Servo& s) {
            return std::string(message::input::to_string(s.state)) + " (" + message::input::to_string(s.reason) + ")";
        }

        /// the stop_for names as a mask over the NUgus' servos
        std::vector<bool> stop_mask(const SafetyMonitorConfig& c) {
            std::vector<bool> mask(nugus::SERVO_COUNT, false);
            for (const auto& name : c.stop_for) {
                if (const auto id = nugus::servo_id_from_name(name)) {
                    mask[nugus::index(*id)] = true;
                }
            }
            return mask;
        }
    }  // namespace

    std::vector<int> stopping_servos(const SafetyMonitorConfig& config,
                                     const std::vector<bool>& stop_for,
                                     const Health& health) {
        std::vector<int> out;
        for (std::size_t i = 0; i < health.servos.size() && i < stop_for.size(); ++i) {
            const Health::State state = health.servos[i].state;
            if (stop_for[i] &&
                (state == Health::State::FAULT || (config.stop_on_warning && state == Health::State::WARNING))) {
                out.push_back(static_cast<int>(i));
            }
        }
        return out;
    }

    struct SafetyMonitor::State {
        /// where the SafeStop is: the walk stopping, a posture script playing, holding it
        enum class Phase : std::uint8_t { STOPPING, POSTURE, HOLD };
        std::mutex mutex;  // the health reaction, the provider and the configuration may run on different threads
        SafetyMonitorConfig config;
        std::vector<bool> stop_for = stop_mask(SafetyMonitorConfig{});
        std::vector<Health::Servo> last;  ///< the previous health, to log changes
        bool stopping = false;            ///< the SafeStop root task exists
        Phase phase   = Phase::STOPPING;
        std::string script;         ///< the posture being played or held
        Clock::time_point since{};  ///< when the SafeStop task began
    };

    SafetyMonitor::SafetyMonitor(Environment environment)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        auto state = state_;
        on<Configuration<SafetyMonitorConfig>>("SafetyMonitor.yaml")
            .then("configure", [state](const SafetyMonitorConfig& c) {
                const std::lock_guard lock(state->mutex);
                state->config   = c;
                state->stop_for = stop_mask(c);
            });

        // the decision: a failing leg servo keeps a SafeStop above the play; other servos are only reported
        on<Trigger<Health>>().then("health", [this, state](const Health& health) {
            // decided under the lock; the root task goes to the Director after it
            std::unique_ptr<SafeStop> stop;
            bool resume  = false;
            int priority = 0;
            {
                const std::lock_guard lock(state->mutex);
                State& s = *state;
                s.last.resize(health.servos.size());
                for (std::size_t i = 0; i < health.servos.size(); ++i) {
                    const Health::Servo& now = health.servos[i];
                    if (now.state != s.last[i].state && now.state != Health::State::OK &&
                        (i >= s.stop_for.size() || !s.stop_for[i])) {
                        log<WARN>("servo",
                                  servo_name(i, health.servos.size()),
                                  health_text(now),
                                  "is not one the robot stands on: it keeps playing");
                    }
                }
                s.last                      = health.servos;
                const std::vector<int> legs = stopping_servos(s.config, s.stop_for, health);
                if (!legs.empty() && !s.stopping) {
                    s.stopping          = true;
                    const auto first    = static_cast<std::size_t>(legs.front());
                    const std::string r = health_text(health.servos[first]);
                    log<WARN>(
                        "servo", servo_name(first, health.servos.size()), r, ": stopping the play, standing still");
                    stop     = std::make_unique<SafeStop>(SafeStop{legs.front(), r});
                    priority = s.config.priority;
                } else if (legs.empty() && s.stopping) {
                    s.stopping = false;
                    resume     = true;
                    log<INFO>("the leg servos are healthy again: the play resumes");
                }
            }
            if (stop) {
                emit<Task>(std::move(stop), priority);
            } else if (resume) {
                emit<Task>(std::unique_ptr<SafeStop>());
            }
        });

        // the safe stop: the walk at zero velocity until it has stopped, then Stand (or Relax when down), held
        on<Provide<SafeStop>,
           Uses<PlayScript>,
           Optional<With<Sensors>>,
           Optional<With<WalkState>>,
           Every<20, Per<std::chrono::seconds>>>()
            .then("safe stop",
                  [this, state](const SafeStop&,
                                RunReason reason,
                                const Uses<PlayScript>& script,
                                const std::shared_ptr<const Sensors>& sensors,
                                const std::shared_ptr<const WalkState>& walk) {
                      // (the tasks emitted here join the provider's pack; the Director sees them after the return)
                      const std::lock_guard lock(state->mutex);
                      State& s        = *state;
                      const auto now  = powerplant.clock().now();
                      const bool down = sensors && (sensors->stability == Stability::FALLEN ||
                                                    sensors->stability == Stability::FALLING);
                      auto play       = [this, &s](const std::string& name) {
                          s.phase  = State::Phase::POSTURE;
                          s.script = name;
                          log<INFO>(name == "Relax" ? "down: lying still (Relax)" : "stopped: standing still (Stand)");
                          emit<Task>(std::make_unique<PlayScript>(PlayScript{name, 1.0}));
                      };
                      if (reason == RunReason::NEW_TASK) {
                          s.phase = State::Phase::STOPPING;
                          s.since = now;
                          s.script.clear();
                      }
                      switch (s.phase) {
                          case State::Phase::STOPPING: {
                              const bool walking = walk && walk->state != WalkState::State::STOPPED &&
                                                   walk->state != WalkState::State::UNKNOWN;
                              const double waited = std::chrono::duration<double>(now - s.since).count();
                              if (down) {
                                  play("Relax");
                              } else if (!walking || waited > s.config.stop_timeout) {
                                  play("Stand");
                              } else {
                                  // the walk finishes its step and stops (it keeps the legs: no jump)
                                  emit<Task>(std::make_unique<WalkTask>());
                              }
                              return;
                          }
                          case State::Phase::POSTURE:
                          case State::Phase::HOLD:
                              if (s.script == "Stand" && down) {
                                  play("Relax");
                                  return;
                              }
                              if (reason == RunReason::SUBTASK_DONE && script.done) {
                                  s.phase = State::Phase::HOLD;
                              }
                              emit<Task>(std::make_unique<director::Continue>());
                              return;
                      }
                  });
    }

}  // namespace kestrel::module::strategy
