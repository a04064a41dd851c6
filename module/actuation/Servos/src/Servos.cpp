// SPDX-License-Identifier: MIT
#include "Servos.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "Servo.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::module::actuation {

    using message::motion::ServoCommand;

    namespace {
        constexpr double SAME_POSITION = 1e-9;  ///< rad: re-emitted commands closer than this are the same goal
        constexpr int SERVO_COUNT      = static_cast<int>(nugus::SERVO_COUNT);
        constexpr int FIRST_HEAD       = static_cast<int>(nugus::index(nugus::ServoID::HEAD_YAW));
        static_assert(FIRST_HEAD + 2 == SERVO_COUNT &&
                          FIRST_HEAD + 1 == static_cast<int>(nugus::index(nugus::ServoID::HEAD_PITCH)),
                      "the head's two servos come last");

        bool same_commands(const std::vector<ServoCommand>& a, const std::vector<ServoCommand>& b) {
            if (a.size() != b.size()) {
                return false;
            }
            for (std::size_t i = 0; i < a.size(); ++i) {
                if (a[i].id != b[i].id || std::abs(a[i].position - b[i].position) > SAME_POSITION ||
                    a[i].gain != b[i].gain || a[i].torque != b[i].torque || a[i].goal_time != b[i].goal_time) {
                    return false;
                }
            }
            return true;
        }

        /// One group's current pack.
        struct GroupState {
            std::mutex mutex;  // a group's runs (task, member Done, tick) may be queued together on a threaded plant
            bool has_pack = false;
            std::vector<ServoCommand> commands;             ///< the members, as emitted
            Clock::time_point since{};                      ///< when the pack was emitted
            bool reported = false;                          ///< Done emitted for this pack
            std::array<bool, nugus::SERVO_COUNT> warned{};  ///< a foreign servo id was reported
        };
    }  // namespace

    template <typename Group, int... IDS>
    void Servos::provide_group(const char* label, std::integer_sequence<int, IDS...> /*members*/) {
        auto state = std::make_shared<GroupState>();
        on<Provide<Group>, Uses<message::motion::Servo<IDS>>..., Every<100, Per<std::chrono::seconds>>>().then(
            label,
            [this, state, label](
                const Group& task, RunReason reason, const Uses<message::motion::Servo<IDS>>&... uses) {
                constexpr std::array<int, sizeof...(IDS)> ids{IDS...};
                const std::array<bool, sizeof...(IDS)> member_done{
                    (uses.run_state == RunState::RUNNING && uses.done)...};
                GroupState& g = *state;
                const std::lock_guard lock(g.mutex);
                const auto now = powerplant.clock().now();

                if (reason == RunReason::NEW_TASK || reason == RunReason::PUSHED) {
                    // the group's members only; anything else belongs to another group
                    std::vector<ServoCommand> commands;
                    commands.reserve(task.commands.size());
                    for (const ServoCommand& c : task.commands) {
                        if (((c.id == IDS) || ...)) {
                            commands.push_back(c);
                        } else if (c.id >= 0 && c.id < SERVO_COUNT && !g.warned[static_cast<std::size_t>(c.id)]) {
                            g.warned[static_cast<std::size_t>(c.id)] = true;
                            log<WARN>(label, "servos: servo", c.id, "is not in this group; its command is dropped");
                        } else if (c.id < 0 || c.id >= SERVO_COUNT) {
                            log<WARN>(label, "servos: no servo", c.id, "; command dropped");
                        }
                    }
                    // the same goals again: the members keep running (and stay done)
                    if (g.has_pack && same_commands(commands, g.commands)) {
                        emit<Task>(std::make_unique<Continue>());
                        return;
                    }
                    g.has_pack = true;
                    g.commands = std::move(commands);
                    g.since    = now;
                    g.reported = false;
                    // one single-servo task per command
                    for (const ServoCommand& c : g.commands) {
                        (
                            [&] {
                                if (c.id == IDS) {
                                    emit<Task>(std::make_unique<message::motion::Servo<IDS>>(
                                        message::motion::Servo<IDS>{c.position, c.gain, c.torque, c.goal_time}));
                                }
                            }(),
                            ...);
                    }
                    return;
                }

                // a member's Done or the tick: Done once every member holds its servo, is done and its time has come
                bool all_done        = g.has_pack && !g.reported;
                const double elapsed = std::chrono::duration<double>(now - g.since).count();
                for (const ServoCommand& c : g.commands) {
                    std::size_t k = 0;
                    while (k < ids.size() && ids[k] != c.id) {
                        ++k;
                    }
                    all_done = all_done && k < ids.size() && member_done[k] && elapsed >= c.goal_time;
                }
                if (all_done) {
                    g.reported = true;
                    emit<Task>(std::make_unique<Done>());
                } else {
                    emit<Task>(std::make_unique<Continue>());
                }
            });
    }

    Servos::Servos(Environment environment) : BehaviourReactor(std::move(environment)) {
        // the single servos are the only way to the platform
        Servo::ensure_installed(powerplant);
        // the body is every servo before the head's two
        provide_group<message::motion::BodyServos>("body", std::make_integer_sequence<int, FIRST_HEAD>{});
        provide_group<message::motion::HeadServos>("head", std::integer_sequence<int, FIRST_HEAD, FIRST_HEAD + 1>{});
    }

}  // namespace kestrel::module::actuation
