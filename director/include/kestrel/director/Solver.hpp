// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kestrel/director/DirectorState.hpp"

namespace kestrel::director {

    /// Identifies a task type or a state type inside one Solver (the adapter maps C++ types onto these).
    using TypeId = std::uint32_t;
    /// Identifies one provider (one Provide/Start/Stop reaction); 0 is never a valid provider.
    using ProviderId = std::uint32_t;
    /// Identifies one task instance; every emission creates a new instance.
    using TaskId = std::uint64_t;
    /// Identifies one scheduled Wait; the Timer reports it back through Solver::wait_elapsed.
    using WaitId = std::uint64_t;

    inline constexpr ProviderId NO_PROVIDER = 0;

    /// Why a provider is being run.
    enum class RunReason { OTHER_TRIGGER, NEW_TASK, STARTED, STOPPED, SUBTASK_DONE, PUSHED, WAIT };
    /// Which word declared a provider.
    enum class ProviderKind { PROVIDE, START, STOP };
    /// A provider's relationship to a task type it may emit (see Uses<T>).
    enum class RunState { NO_TASK, QUEUED, RUNNING };
    /// Severity of a message the solver reports to its host.
    enum class LogLevel { DEBUG, INFO, WARN, ERROR };

    /// Name of a RunReason, e.g. "NEW_TASK".
    std::string_view to_string(RunReason reason);
    /// Name of a RunState, e.g. "QUEUED".
    std::string_view to_string(RunState state);

    /// Uses<T> information: what happened to the task of type T that this provider's group emitted.
    struct UsesInfo {
        RunState run_state = RunState::NO_TASK;  ///< NO_TASK: not emitted; QUEUED: emitted but not running; RUNNING
        bool done          = false;  ///< the group providing T reported Done (or Failed) for its current task
        bool failed        = false;  ///< ... and it was Failed: the task could not be done
        std::string failure;         ///< why, as the provider said (empty unless failed)
    };

    /// A When<State, cmp, value> condition: the provider may only run while validator(current state) is true.
    struct WhenSpec {
        TypeId state = 0;                    ///< state type
        std::function<bool(int)> validator;  ///< cmp(current, value)
        std::string text;                    ///< readable form for the state dump, e.g. "== ALLOW(1)"
    };

    /// A Causing<State, value> promise: running this provider eventually makes State == value.
    struct CausingSpec {
        TypeId state = 0;
        int value    = 0;
    };

    /// Everything the solver needs to know about one provider reaction.
    struct ProviderSpec {
        TypeId type       = 0;  ///< task type it provides
        ProviderKind kind = ProviderKind::PROVIDE;
        std::string name;                  ///< for messages and the state dump
        std::vector<WhenSpec> whens;       ///< all must hold (PROVIDE only)
        std::vector<CausingSpec> causing;  ///< PROVIDE only
        std::vector<TypeId> needs;         ///< groups it must be able to hold as well (PROVIDE only)
    };

    /// One task as emitted: a root task (from a non-provider) or a subtask in a provider's pack.
    struct TaskSpec {
        TypeId type = 0;
        std::shared_ptr<const void> data;  ///< task payload; null removes the task of this type
        int priority  = 0;                 ///< higher wins against siblings / at the closest common ancestor
        bool optional = false;             ///< optional tasks never block their pack and lose to non-optional ones
        std::string name;                  ///< free text for the state dump
    };

    /// Everything one provider run emitted: its task pack plus the special tasks Done, Continue and Wait.
    struct Pack {
        std::vector<TaskSpec> tasks;
        bool done = false;                             ///< Done: this provider finished its task
        std::optional<std::string> failure;            ///< Failed (with done): it finished without doing it, and why
        bool keep = false;                             ///< Continue: keep the previous pack unchanged
        std::optional<std::chrono::nanoseconds> wait;  ///< Wait: re-run at this time of the host clock
    };

    /// A request to run a provider with a task.
    struct RunRequest {
        ProviderId provider = NO_PROVIDER;
        RunReason reason    = RunReason::NEW_TASK;
        TaskId task         = 0;
        std::shared_ptr<const void> data;  ///< the task payload the provider runs with
    };

    /// What the solver drives. It is called from inside solver operations and must not call back into the solver
    /// except for the const queries (is_active, uses).
    class Host {
    public:
        virtual ~Host() = default;
        /// Run a Start or Stop provider now (before any run submitted later).
        virtual void run_inline(const RunRequest& request) = 0;
        /// Queue a Provide run; its pack comes back later through Solver::finish_run.
        virtual void submit(const RunRequest& request) = 0;
        /// A message for a person (bad use, warnings).
        virtual void log(LogLevel level, const std::string& message) = 0;
    };

    /// Schedules Wait re-runs on the host's clock.
    class Timer {
    public:
        virtual ~Timer() = default;
        /// Call Solver::wait_elapsed(id) at `at` (at once if it is already past).
        virtual void schedule(WaitId id, std::chrono::nanoseconds at) = 0;
        /// Forget a scheduled wait; a late wait_elapsed for it is ignored anyway.
        virtual void cancel(WaitId id) = 0;
    };

    /// Tuning of the solver's diagnostics.
    struct SolverConfig {
        /// A push whose Causing state was not reached after this many runs of the pushed provider is reported.
        int push_warning_runs = 50;
        /// Nested re-evaluations deeper than this are reported as an error and cut off instead of recursing forever.
        int max_depth = 512;
        /// A pack that keeps changing while it is solved is solved again at most this many times, then reported.
        int max_resolves = 8;
    };

    /// The Director's behaviour solver: providers, provider groups, tasks, priorities, Needs, When/Causing pushing,
    /// Start/Stop, Done/Continue/Wait. Plain, single-threaded and deterministic: every decision is made inside the
    /// call that caused it, in a defined order, and reported to the Host. Not thread-safe; the runtime adapter
    /// serialises calls.
    class Solver {
    public:
        Solver(Host& host, Timer& timer, SolverConfig config = {});
        ~Solver();
        Solver(const Solver&)            = delete;
        Solver& operator=(const Solver&) = delete;

        /// Register a task or state type by name; the same name gives the same id.
        TypeId register_type(const std::string& name);
        /// Name of a registered type.
        const std::string& type_name(TypeId type) const;

        /// Add a provider. Throws std::invalid_argument for bad use (Start/Stop with When/Causing/Needs, unknown type).
        ProviderId add_provider(ProviderSpec spec);
        /// Remove a provider (reaction unbound); its group picks another provider or stops.
        void remove_provider(ProviderId id);
        /// Enable or disable a provider (reaction handle); disabled providers are skipped.
        void set_enabled(ProviderId id, bool enabled);

        /// A task emitted from outside any provider: the root task of its type (replaces, null removes).
        void emit_root(TaskSpec task);
        /// The pack a provider emitted during one run (any run reason). Packs of inactive providers are ignored.
        void finish_run(ProviderId provider, Pack pack);
        /// A state message (When/Causing) was emitted with this integer value.
        void set_state(TypeId state, int value);
        /// A Wait scheduled through the Timer has elapsed.
        void wait_elapsed(WaitId id);

        /// Whether this provider is the active provider of a group that has a task (its other triggers may run).
        bool is_active(ProviderId provider) const;
        /// The run request for a non-Director trigger of this provider (OTHER_TRIGGER with its group's current task),
        /// or nothing when the provider is inactive and the trigger must be suppressed.
        std::optional<RunRequest> other_trigger(ProviderId provider) const;
        /// Uses<T> information for a provider.
        UsesInfo uses(ProviderId provider, TypeId type) const;
        /// Counts every change of the solver's state (for "emit on change").
        std::uint64_t version() const;
        /// Full state for introspection.
        DirectorState snapshot() const;
        /// Structural invariants; an empty list means they all hold (used by tests).
        std::vector<std::string> check_invariants() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl;
    };

}  // namespace kestrel::director
