// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "kestrel/director/DirectorState.hpp"
#include "kestrel/director/Solver.hpp"
#include "kestrel/framework/Reactor.hpp"

namespace kestrel::director {

    class Director;

    /// A provider's request to run, as the emission its reaction is scheduled with (Provide/Start/Stop get() read it).
    struct DirectorRun {
        RunRequest request;
    };

    /// A Wait that elapsed (a delayed emit the Director reacts to).
    struct WaitElapsed {
        const void* service = nullptr;  ///< the plant's DirectorService (so plants never mix)
        WaitId id           = 0;
    };

    /// The per-plant adapter between the runtime and the Solver (`plant.extension<DirectorService>()`). The words
    /// call it from their hooks; it serialises every solver call with one mutex and turns the solver's run requests
    /// into scheduled provider reactions. Application code uses the words and the Director reactor, not this class.
    class DirectorService {
    public:
        explicit DirectorService(PowerPlant& plant);
        DirectorService(const DirectorService&)            = delete;
        DirectorService& operator=(const DirectorService&) = delete;
        ~DirectorService();

        /// What a word contributes to its reaction's provider (collected at bind, registered after bind).
        struct ProviderBinding {
            TypeKey type = nullptr;
            std::string type_name;
            ProviderKind kind = ProviderKind::PROVIDE;
            bool has_kind     = false;
            struct When {
                TypeKey state = nullptr;
                std::string state_name;
                std::function<bool(int)> validator;
                std::string text;
            };
            struct Causing {
                TypeKey state = nullptr;
                std::string state_name;
                int value = 0;
            };
            struct Need {
                TypeKey type = nullptr;
                std::string type_name;
            };
            std::vector<When> whens;
            std::vector<Causing> causing;
            std::vector<Need> needs;
            ProviderId id = NO_PROVIDER;  ///< set once registered
        };

        /// Called by the Director reactor; false when the plant already has one.
        bool attach(Director* director);
        void detach(const Director* director);
        /// The installed Director reactor, or null.
        [[nodiscard]] Director* director() const;

        // ---- bind time
        // -----------------------------------------------------------------------------------------------
        /// Register a reaction's provider once all its words are bound; logs and returns false on bad use.
        bool register_provider(Reaction& reaction, ProviderBinding& binding);
        void remove_provider(ProviderId id);
        /// A provider reaction's enabled flag changed (its enable-change hook): mirror its current value.
        void enabled_changed(const Reaction& reaction);

        // ---- task creation and running -----------------------------------------------------------------------------
        /// Provide/Start/Stop precondition: a Director run for this provider, or another trigger while it is active.
        [[nodiscard]] bool allow(ProviderId id, ProviderKind kind, const TaskContext& ctx);
        /// Task data and reason for a run being created (null data: drop the task).
        [[nodiscard]] std::pair<std::shared_ptr<const void>, RunReason> run_info(ProviderId id, const TaskContext& ctx);
        /// Uses<T> information for a provider, read when its task is created.
        [[nodiscard]] UsesInfo uses(ProviderId id, TypeKey type, const std::string& type_name);

        /// Collects what one provider run emits (held by the Provide/Start/Stop scope hook around the callback).
        class RunScope {
        public:
            RunScope(DirectorService* service, ProviderId id);
            RunScope(RunScope&& other) noexcept;
            RunScope& operator=(RunScope&&) = delete;
            RunScope(const RunScope&)       = delete;
            ~RunScope();

        private:
            struct State;
            std::unique_ptr<State> state_;
        };

        /// emit<Task>: into the running provider's pack, or as a root task outside providers.
        void emit_task(TypeKey type,
                       const char* mangled_name,
                       std::shared_ptr<const void> data,
                       int priority,
                       bool optional,
                       std::string name);
        void emit_done();
        void emit_failed(std::string reason);
        void emit_continue();
        void emit_wait(Clock::time_point at);

        // ---- state and timers
        // ----------------------------------------------------------------------------------------
        /// A When/Causing state message was emitted.
        void set_state(TypeKey state, const std::string& state_name, int value);
        /// Whether the Director reactor already triggers on this state type (and mark it so).
        bool watch_state(TypeKey state);
        void wait_elapsed(WaitId id);

        /// The current state (what the Director emits as DirectorState on change).
        [[nodiscard]] DirectorState snapshot();
        /// Structural invariants of the solver (tests).
        [[nodiscard]] std::vector<std::string> check_invariants();

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };

    /// The Director reactor: install it first in every plant that runs behaviours
    /// (`plant.install<kestrel::director::Director>()`). It owns the plant's behaviour solver (through
    /// DirectorService), watches the state messages When/Causing refer to, fires Waits, and emits DirectorState on
    /// every change. A second Director in the same plant logs an error and stays inert.
    class Director : public Reactor {
    public:
        explicit Director(Environment environment);
        ~Director() override;

        /// Trigger on State messages so When<State, ...> conditions follow them (called by When/Causing at bind).
        template <typename State>
        void watch_state();

        /// False for a second, inert Director.
        [[nodiscard]] bool active() const { return service_ != nullptr; }

    private:
        template <typename State>
        struct ApplyState {
            // on the emitting thread, so the condition is current before anything else runs
            static bool precondition(const TaskContext& ctx) {
                if (auto s = ctx.emitted<State>()) {
                    ctx.plant.extension<DirectorService>().set_state(
                        type_key<State>(), demangle(typeid(State).name()), static_cast<int>(*s));
                }
                return false;
            }
        };
        DirectorService* service_ = nullptr;
    };

    template <typename State>
    void Director::watch_state() {
        if (service_ == nullptr || service_->watch_state(type_key<State>())) {
            return;
        }
        on<Trigger<State>, ApplyState<State>>().then("director state " + demangle(typeid(State).name()), [] {});
        // a state emitted before anyone asked for it still counts
        if (auto latest = powerplant.get<State>()) {
            service_->set_state(type_key<State>(), demangle(typeid(State).name()), static_cast<int>(*latest));
        }
    }

    /// Enable or disable a provider reaction so the Director skips it (or prefers it again). The same as
    /// `handle.enable(enabled)`, whose enable-change hook tells the Director at once; kept for existing callers.
    void set_enabled(const ReactionHandle& handle, bool enabled);

}  // namespace kestrel::director
