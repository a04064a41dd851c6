// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <tuple>
#include <typeinfo>
#include <utility>

#include "kestrel/director/Director.hpp"

/// The Director's words for reactors: Provide, Start, Stop, Needs, Uses, When, Causing, the Task emit scope and the
/// special tasks Done, Failed, Continue and Wait. Semantics: docs/director.md.
///
/// ```cpp
/// class Kick : public kestrel::director::BehaviourReactor {
///     explicit Kick(kestrel::Environment env) : BehaviourReactor(std::move(env)) {
///         on<Provide<KickTask>, Needs<LegIK>, When<Stability, std::equal_to, Stability::STANDING>>().then(
///             [this](const KickTask& kick, RunReason reason, const Uses<LegIK>& legs) {
///                 emit<Task>(std::make_unique<LegIK>(...), 10);
///             });
///     }
/// };
/// ```
namespace kestrel::director {

    namespace detail {

        inline DirectorService& service(PowerPlant& plant) {
            return plant.extension<DirectorService>();
        }

        /// The provider description a reaction's words build up at bind (one per reaction).
        inline DirectorService::ProviderBinding& binding(BindContext& ctx) {
            if (auto* b = ctx.reaction.state<DirectorService::ProviderBinding>()) {
                return *b;
            }
            auto& b = ctx.make_state<DirectorService::ProviderBinding>();
            // register once every word of the reaction is bound
            ctx.after_bind([](Reaction& r) {
                auto* state = r.state<DirectorService::ProviderBinding>();
                service(r.powerplant()).register_provider(r, *state);
            });
            // a plain handle.enable()/disable() reaches the solver at once
            ctx.on_enable_change([](Reaction& r, bool /*enabled*/) { service(r.powerplant()).enabled_changed(r); });
            return b;
        }

        inline ProviderId provider_id(const Reaction& r) {
            auto* b = r.state<DirectorService::ProviderBinding>();
            return b != nullptr ? b->id : NO_PROVIDER;
        }

        template <typename T>
        std::string name_of() {
            return demangle(typeid(T).name());
        }

        template <typename T, ProviderKind K>
        struct ProviderWord {
            static void bind(BindContext& ctx) {
                auto& b = binding(ctx);
                if (b.has_kind) {
                    ctx.plant.emit_log(ERROR,
                                       ERROR,
                                       ctx.reaction.reactor_name(),
                                       "director: reaction '" + ctx.reaction.label() +
                                           "' has more than one Provide/Start/Stop word; only the first counts");
                    return;
                }
                b.type      = type_key<T>();
                b.type_name = name_of<T>();
                b.kind      = K;
                b.has_kind  = true;
            }
            static bool precondition(const TaskContext& ctx) {
                return service(ctx.plant).allow(provider_id(ctx.reaction), K, ctx);
            }
            static std::tuple<std::shared_ptr<const T>, RunReason> get(const TaskContext& ctx) {
                auto [data, reason] = service(ctx.plant).run_info(provider_id(ctx.reaction), ctx);
                return {std::static_pointer_cast<const T>(data), reason};
            }
            static DirectorService::RunScope scope(kestrel::Task& task) {
                return {&service(task.reaction->powerplant()), provider_id(*task.reaction)};
            }
            static void unbind(Reaction& r) { service(r.powerplant()).remove_provider(provider_id(r)); }
        };

    }  // namespace detail

    /// This reaction provides tasks of type T: it runs when the Director gives it a T (callback data: `const T&`,
    /// `RunReason`), and on its other triggers only while it is the active provider of its group.
    template <typename T>
    struct Provide : detail::ProviderWord<T, ProviderKind::PROVIDE> {};

    /// Runs once when T's group gains control, before the first Provide run (RunReason::STARTED). No When, Causing or
    /// Needs; may not emit tasks.
    template <typename T>
    struct Start : detail::ProviderWord<T, ProviderKind::START> {};

    /// Runs once when T's group loses its last task, with that task's data (RunReason::STOPPED). Same restrictions.
    template <typename T>
    struct Stop : detail::ProviderWord<T, ProviderKind::STOP> {};

    /// Uses<T>: this provider's relationship to group T (callback data `const Uses<T>&`).
    template <typename T>
    struct Uses {
        RunState run_state = RunState::NO_TASK;  ///< NO_TASK, QUEUED (emitted, not running) or RUNNING
        bool done          = false;              ///< T's group reported Done or Failed
        bool failed        = false;              ///< T's group reported Failed: it could not do the task
        std::string failure;                     ///< why (the Failed's reason; empty unless failed)

        static Uses get(const TaskContext& ctx) {
            UsesInfo info =
                detail::service(ctx.plant).uses(detail::provider_id(ctx.reaction), type_key<T>(), detail::name_of<T>());
            return Uses{info.run_state, info.done, info.failed, std::move(info.failure)};
        }
    };

    /// The provider may only run if it can also hold group T (recursively, with the original task's priority); implies
    /// Uses<T> (callback data `const Uses<T>&`).
    template <typename T>
    struct Needs {
        static void bind(BindContext& ctx) {
            detail::binding(ctx).needs.push_back({type_key<T>(), detail::name_of<T>()});
        }
        static Uses<T> get(const TaskContext& ctx) { return Uses<T>::get(ctx); }
    };

    /// The provider may only run while `Compare<int>()(State, value)` holds (State is a message convertible to int;
    /// never emitted counts as false).
    template <typename State, template <typename> class Compare, auto value>
    struct When {
        static void bind(BindContext& ctx) {
            detail::binding(ctx).whens.push_back(
                {type_key<State>(),
                 detail::name_of<State>(),
                 [](int current) { return Compare<int>()(current, static_cast<int>(value)); },
                 detail::name_of<Compare<int>>() + " " + std::to_string(static_cast<int>(value))});
            if (auto* director = detail::service(ctx.plant).director()) {
                director->template watch_state<State>();
            }
        }
    };

    /// A promise: running this provider eventually makes State == value, so a task that needs it can push this
    /// provider's group here (a soft transition).
    template <typename State, auto value>
    struct Causing {
        static void bind(BindContext& ctx) {
            detail::binding(ctx).causing.push_back(
                {type_key<State>(), detail::name_of<State>(), static_cast<int>(value)});
            if (auto* director = detail::service(ctx.plant).director()) {
                director->template watch_state<State>();
            }
        }
    };

    /// Special task: "I finished my task" (re-runs the parent with SUBTASK_DONE; removes a root task).
    struct Done {};
    /// Special task: "I cannot do my task" — a Done that says why (the parent re-runs with SUBTASK_DONE and reads
    /// Uses<T>::failed and ::failure; a root task is removed; the Director logs a warning naming the provider).
    struct Failed {
        std::string reason;
    };
    /// Special task: keep the previous pack unchanged (and its Wait).
    struct Continue {};
    /// Special task: re-run this provider with RunReason::WAIT at `time` (plant clock).
    struct Wait {
        Clock::time_point time;
    };

    /// The task emit scope: `emit<Task>(std::make_unique<Walk>(...), priority = 0, optional = false, name = "")`.
    /// Inside a provider's callback the task joins its pack; elsewhere it is the root task of its type (a null pointer
    /// removes it).
    struct Task {
        template <typename T>
        static void emit(PowerPlant& plant,
                         std::unique_ptr<T> data,
                         int priority     = 0,
                         bool optional    = false,
                         std::string name = {}) {  // NOLINT(performance-unnecessary-value-param): a sink, moved below
            auto& service = detail::service(plant);
            if constexpr (std::is_same_v<T, Done>) {
                service.emit_done();
            } else if constexpr (std::is_same_v<T, Failed>) {
                service.emit_failed(data ? std::move(data->reason) : std::string());
            } else if constexpr (std::is_same_v<T, Continue>) {
                service.emit_continue();
            } else if constexpr (std::is_same_v<T, Wait>) {
                if (data) {
                    service.emit_wait(data->time);
                }
            } else {
                service.emit_task(type_key<T>(),
                                  typeid(T).name(),
                                  std::shared_ptr<const T>(std::move(data)),
                                  priority,
                                  optional,
                                  std::move(name));
            }
        }
    };

    /// Base class for behaviour modules: a Reactor that names the Director's words without qualification.
    class BehaviourReactor : public Reactor {
    public:
        explicit BehaviourReactor(Environment environment) : Reactor(std::move(environment)) {}

    protected:
        template <typename T>
        using Provide = director::Provide<T>;
        template <typename T>
        using Start = director::Start<T>;
        template <typename T>
        using Stop = director::Stop<T>;
        template <typename T>
        using Needs = director::Needs<T>;
        template <typename T>
        using Uses = director::Uses<T>;
        template <typename State, template <typename> class Compare, auto value>
        using When = director::When<State, Compare, value>;
        template <typename State, auto value>
        using Causing   = director::Causing<State, value>;
        using Task      = director::Task;
        using Done      = director::Done;
        using Failed    = director::Failed;
        using Continue  = director::Continue;
        using Wait      = director::Wait;
        using RunReason = director::RunReason;
        using RunState  = director::RunState;

        /// For a provider that a subtask's Done does not change (it holds its command): on SUBTASK_DONE emit
        /// Continue, which keeps the pack (a run that emits nothing would remove it), and return true.
        bool continue_on_subtask_done(RunReason reason) {
            if (reason != RunReason::SUBTASK_DONE) {
                return false;
            }
            emit<Task>(std::make_unique<Continue>());
            return true;
        }
    };

}  // namespace kestrel::director
