// SPDX-License-Identifier: MIT
#include "Servo.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::module::actuation {

    namespace {
        constexpr int SERVO_COUNT = static_cast<int>(nugus::SERVO_COUNT);
        /// HEAD_YAW: the head's servos travel in their own batch
        constexpr int FIRST_HEAD = static_cast<int>(nugus::index(nugus::ServoID::HEAD_YAW));

        /// Internal: a batch is pending; the flush reaction runs behind this tick's servo runs.
        struct FlushServoBatch {};
        /// Internal: the 100 Hz tick of every ramping servo (one timer, so one tick's ramps share one batch).
        struct ServoTick {};

        /// Marks a plant that has the single-servo providers.
        struct Installed {
            explicit Installed(PowerPlant& /*plant*/) {}
            bool installed = false;
        };

        /// One task's goal, compared to tell a re-emitted task from a new goal.
        struct Goal {
            double position                    = 0.0;
            double gain                        = 1.0;
            double torque                      = 1.0;
            double goal_time                   = 0.0;
            bool operator==(const Goal&) const = default;
        };
    }  // namespace

    struct Servo::State {
        std::mutex mutex;  // provider runs of different servos may run at once on a threaded plant
        std::optional<std::vector<double>> joints;  ///< rad, latest encoders
        struct Move {
            bool active = false;  ///< a goal has been set
            Goal goal;
            Clock::time_point start{};
            double from       = 0.0;    ///< rad at the goal's start
            bool arrived_sent = false;  ///< the final target went out
            bool done         = false;  ///< Done reported for this goal
        };
        std::array<Move, SERVO_COUNT> moves{};
        std::array<std::vector<message::platform::ServoTarget>, 2> pending;  ///< body, head
        bool flush_queued = false;
    };

    template <int ID>
    void Servo::provide() {
        using ServoTask = message::motion::Servo<ID>;
        auto state      = state_;
        on<Provide<ServoTask>, Optional<Trigger<ServoTick>>>().then(
            "servo", [this, state](const ServoTask& task, RunReason reason) {
                State& s                                         = *state;
                bool queue_flush                                 = false;
                enum class Report { DONE, KEEP, NOT_YET } report = Report::NOT_YET;
                {
                    const std::lock_guard lock(s.mutex);
                    auto& move     = s.moves[ID];
                    const auto now = powerplant.clock().now();
                    const Goal goal{task.position, task.gain, task.torque, task.goal_time};
                    // a new goal ramps from the encoder angle (else the last target); the same goal keeps its ramp
                    const bool fresh = !move.active || (reason == RunReason::NEW_TASK && !(move.goal == goal));
                    if (fresh) {
                        const double from =
                            s.joints ? (*s.joints)[ID] : (move.active ? move.goal.position : task.position);
                        move = {true, goal, now, from, false, false};
                    }
                    // the ramp's point now: a straight line from the start angle arriving at the goal time
                    const double t = std::chrono::duration<double>(now - move.start).count();
                    const double f = goal.goal_time > 0.0 ? std::clamp(t / goal.goal_time, 0.0, 1.0) : 1.0;
                    // a new goal is sent at once, a ramp on the shared tick (so once per tick) until it arrives
                    if (!move.arrived_sent && (fresh || reason == RunReason::OTHER_TRIGGER)) {
                        move.arrived_sent = f >= 1.0;
                        auto& batch       = s.pending[ID >= FIRST_HEAD ? 1 : 0];
                        const message::platform::ServoTarget target{
                            ID, move.from + f * (goal.position - move.from), goal.gain, goal.torque > 0.0};
                        // one entry per servo and batch: a later run of the same tick replaces it
                        auto it = std::find_if(batch.begin(), batch.end(), [](const auto& b) { return b.id == ID; });
                        if (it != batch.end()) {
                            *it = target;
                        } else {
                            batch.push_back(target);
                        }
                        queue_flush    = !s.flush_queued;
                        s.flush_queued = true;
                    }
                    if (t >= goal.goal_time) {
                        report    = move.done ? Report::KEEP : Report::DONE;
                        move.done = true;
                    }
                }
                if (queue_flush) {
                    emit(std::make_unique<FlushServoBatch>());
                }
                // Done once per goal; afterwards keep it done. Before the goal time the empty pack says "not done"
                if (report == Report::DONE) {
                    emit<director::Task>(std::make_unique<director::Done>());
                } else if (report == Report::KEEP) {
                    emit<director::Task>(std::make_unique<director::Continue>());
                }
            });
    }

    void Servo::ensure_installed(PowerPlant& plant) {
        if (!plant.extension<Installed>().installed) {
            plant.install<Servo>();
        }
    }

    Servo::Servo(Environment environment)
        : BehaviourReactor(std::move(environment)), state_(std::make_shared<State>()) {
        // one set of single-servo providers per plant: two would send every target twice
        auto& installed = powerplant.extension<Installed>();
        if (installed.installed) {
            log<INFO>("the single-servo providers are already installed; this instance binds nothing");
            return;
        }
        installed.installed = true;

        auto state = state_;
        on<Trigger<message::input::Sensors>>().then("joints", [state](const message::input::Sensors& s) {
            if (s.servo_position.size() == SERVO_COUNT) {
                const std::lock_guard lock(state->mutex);
                state->joints = s.servo_position;
            }
        });

        // the tick's batch goes out after every servo run queued before it (priority then FIFO)
        on<Trigger<FlushServoBatch>, Priority::LOW>().then("flush", [this, state] {
            std::array<std::vector<message::platform::ServoTarget>, 2> batches;
            {
                const std::lock_guard lock(state->mutex);
                std::swap(batches, state->pending);
                state->flush_queued = false;
            }
            for (auto& batch : batches) {
                if (!batch.empty()) {
                    auto targets     = std::make_unique<message::platform::ServoTargets>();
                    targets->time    = powerplant.clock().now();
                    targets->targets = std::move(batch);
                    emit(std::move(targets));
                }
            }
        });

        // one timer for all servos: the active ones run on it (OTHER_TRIGGER) and their targets share a batch
        on<Every<100, Per<std::chrono::seconds>>>().then("tick", [this] { emit(std::make_unique<ServoTick>()); });

        provide_all(std::make_integer_sequence<int, SERVO_COUNT>{});
    }

}  // namespace kestrel::module::actuation
