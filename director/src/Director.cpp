// SPDX-License-Identifier: MIT
#include "kestrel/director/Director.hpp"

#include <deque>
#include <exception>
#include <mutex>
#include <set>
#include <unordered_map>

namespace kestrel::director {

    namespace {
        // the provider run collecting emits on this thread (innermost first)
        struct RunFrame {
            DirectorService* service = nullptr;
            ProviderId provider      = NO_PROVIDER;
            Pack pack;
            int exceptions     = 0;
            RunFrame* previous = nullptr;
        };
        thread_local RunFrame* current_frame = nullptr;
    }  // namespace

    struct DirectorService::RunScope::State {
        RunFrame frame;
    };

    struct DirectorService::Impl : Host, Timer {
        PowerPlant& plant;
        DirectorService& self;
        std::recursive_mutex mutex;
        Solver solver;
        Director* director = nullptr;

        std::unordered_map<TypeKey, TypeId> type_ids;
        std::set<std::string> type_names;
        std::unordered_map<ProviderId, std::weak_ptr<Reaction>> reactions;
        std::unordered_map<ProviderId, std::string> provider_owner;
        std::set<TypeKey> watched_states;

        struct Action {
            RunRequest request;
            bool run_inline = false;
        };
        std::deque<Action> pending;
        bool dispatching           = false;
        std::uint64_t last_version = 0;

        Impl(PowerPlant& p, DirectorService& s) : plant(p), self(s), solver(*this, *this) {}

        // ---- Host ---------------------------------------------------------------------------------------------------

        void run_inline(const RunRequest& request) override { pending.push_back({request, true}); }
        void submit(const RunRequest& request) override { pending.push_back({request, false}); }
        void log(LogLevel level, const std::string& message) override {
            kestrel::LogLevel l = kestrel::DEBUG;
            switch (level) {
                case LogLevel::DEBUG:
                    l = kestrel::DEBUG;
                    break;
                case LogLevel::INFO:
                    l = kestrel::INFO;
                    break;
                case LogLevel::WARN:
                    l = kestrel::WARN;
                    break;
                case LogLevel::ERROR:
                    l = kestrel::ERROR;
                    break;
            }
            plant.emit_log(l, kestrel::INFO, "kestrel::director::Director", message);
        }

        // ---- Timer --------------------------------------------------------------------------------------------------

        void schedule(WaitId id, std::chrono::nanoseconds at) override {
            plant.emit<Scope::DELAY>(std::make_unique<WaitElapsed>(WaitElapsed{&self, id}),
                                     Clock::time_point(std::chrono::duration_cast<Clock::duration>(at)));
        }
        void cancel(WaitId /*id*/) override {
            // delayed emits cannot be recalled; the solver ignores a wait it no longer knows
        }

        // ---- helpers ------------------------------------------------------------------------------------------------

        TypeId type_id(TypeKey key, const std::string& name) {
            auto it = type_ids.find(key);
            if (it != type_ids.end()) {
                return it->second;
            }
            // two distinct types can demangle alike (anonymous namespaces): keep solver names unique
            std::string unique = name;
            for (int n = 2; type_names.count(unique) != 0; ++n) {
                unique = name + "#" + std::to_string(n);
            }
            type_names.insert(unique);
            TypeId id = solver.register_type(unique);
            type_ids.emplace(key, id);
            return id;
        }

        // run what the solver asked for, in order; nested solver calls only queue more
        void dispatch() {
            if (dispatching) {
                return;
            }
            dispatching = true;
            while (!pending.empty()) {
                Action a = std::move(pending.front());
                pending.pop_front();
                auto it                     = reactions.find(a.request.provider);
                std::shared_ptr<Reaction> r = it != reactions.end() ? it->second.lock() : nullptr;
                if (!r) {
                    continue;
                }
                auto run       = std::make_shared<DirectorRun>(DirectorRun{a.request});
                const bool ran = plant.schedule(*r, Emission::of<DirectorRun>(run), a.run_inline);
                if (!ran && !r->enabled() && r->bound()) {
                    // the reaction handle was disabled behind the Director's back: skip it from now on
                    solver.set_enabled(a.request.provider, false);
                } else if (!ran && r->bound()) {
                    log(LogLevel::WARN,
                        "director: a " + std::string(to_string(a.request.reason)) + " run of '" + r->label() + "' in " +
                            r->reactor_name() + " was dropped: another of its words has no data yet (e.g. Trigger<T> " +
                            "of a T never emitted; wrap it in Optional<>)");
                }
            }
            dispatching = false;
            publish();
        }

        // DirectorState on every change, built only when someone listens
        void publish() {
            const auto v = solver.version();
            if (v == last_version) {
                return;
            }
            last_version = v;
            if (!plant.reactions_on(type_key<DirectorState>()).empty()) {
                plant.emit(std::make_unique<DirectorState>(solver.snapshot()));
            }
        }
    };

    DirectorService::DirectorService(PowerPlant& plant) : impl_(std::make_unique<Impl>(plant, *this)) {}
    DirectorService::~DirectorService() = default;

    bool DirectorService::attach(Director* director) {
        const std::lock_guard lock(impl_->mutex);
        if (impl_->director != nullptr) {
            return false;
        }
        impl_->director = director;
        return true;
    }

    void DirectorService::detach(const Director* director) {
        const std::lock_guard lock(impl_->mutex);
        if (impl_->director == director) {
            impl_->director = nullptr;
        }
    }

    Director* DirectorService::director() const {
        const std::lock_guard lock(impl_->mutex);
        return impl_->director;
    }

    bool DirectorService::register_provider(Reaction& reaction, ProviderBinding& binding) {
        auto& s = *impl_;
        const std::lock_guard lock(s.mutex);
        auto fail = [&](const std::string& why) {
            s.plant.emit_log(ERROR,
                             ERROR,
                             reaction.reactor_name(),
                             "director: reaction '" + reaction.label() + "': " + why + "; it will never run");
            return false;
        };
        if (!binding.has_kind) {
            return fail("When/Causing/Needs without Provide<T>, Start<T> or Stop<T>");
        }
        if (s.director == nullptr) {
            return fail("no kestrel::director::Director installed (install it before behaviour modules)");
        }
        ProviderSpec spec;
        spec.type = s.type_id(binding.type, binding.type_name);
        spec.kind = binding.kind;
        spec.name = reaction.reactor_name() + " " + reaction.label();
        for (auto& w : binding.whens) {
            spec.whens.push_back({s.type_id(w.state, w.state_name), w.validator, w.text});
        }
        for (auto& c : binding.causing) {
            spec.causing.push_back({s.type_id(c.state, c.state_name), c.value});
        }
        for (auto& n : binding.needs) {
            spec.needs.push_back(s.type_id(n.type, n.type_name));
        }
        // reserve the id first so runs requested while adding find their reaction
        try {
            ProviderId id   = s.solver.add_provider(std::move(spec));
            binding.id      = id;
            s.reactions[id] = reaction.shared_from_this();
        } catch (const std::exception& e) {
            return fail(e.what());
        }
        s.dispatch();
        return true;
    }

    void DirectorService::remove_provider(ProviderId id) {
        if (id == NO_PROVIDER) {
            return;
        }
        auto& s = *impl_;
        const std::lock_guard lock(s.mutex);
        s.solver.remove_provider(id);
        s.reactions.erase(id);
        s.dispatch();
    }

    void DirectorService::enabled_changed(const Reaction& reaction) {
        auto* b = reaction.state<ProviderBinding>();
        if (b == nullptr || b->id == NO_PROVIDER) {
            return;
        }
        auto& s = *impl_;
        const std::lock_guard lock(s.mutex);
        // read the flag under the lock: of racing changes, the last hook to get here sees the final value
        s.solver.set_enabled(b->id, reaction.enabled());
        s.dispatch();
    }

    bool DirectorService::allow(ProviderId id, ProviderKind kind, const TaskContext& ctx) {
        if (id == NO_PROVIDER) {
            return false;
        }
        // a run the Director asked for
        if (auto run = ctx.emitted<DirectorRun>()) {
            return run->request.provider == id;
        }
        // other triggers only reach an active Provide provider
        if (kind != ProviderKind::PROVIDE) {
            return false;
        }
        const std::lock_guard lock(impl_->mutex);
        return impl_->solver.is_active(id);
    }

    std::pair<std::shared_ptr<const void>, RunReason> DirectorService::run_info(ProviderId id, const TaskContext& ctx) {
        if (auto run = ctx.emitted<DirectorRun>()) {
            return {run->request.data, run->request.reason};
        }
        const std::lock_guard lock(impl_->mutex);
        if (auto r = impl_->solver.other_trigger(id)) {
            return {r->data, RunReason::OTHER_TRIGGER};
        }
        return {nullptr, RunReason::OTHER_TRIGGER};
    }

    UsesInfo DirectorService::uses(ProviderId id, TypeKey type, const std::string& type_name) {
        const std::lock_guard lock(impl_->mutex);
        return impl_->solver.uses(id, impl_->type_id(type, type_name));
    }

    DirectorService::RunScope::RunScope(DirectorService* service, ProviderId id) : state_(std::make_unique<State>()) {
        state_->frame.service    = service;
        state_->frame.provider   = id;
        state_->frame.exceptions = std::uncaught_exceptions();
        state_->frame.previous   = current_frame;
        current_frame            = &state_->frame;
    }

    DirectorService::RunScope::RunScope(RunScope&& other) noexcept : state_(std::move(other.state_)) {}

    DirectorService::RunScope::~RunScope() {
        if (!state_) {
            return;
        }
        RunFrame& f   = state_->frame;
        current_frame = f.previous;
        if (f.service == nullptr || f.provider == NO_PROVIDER) {
            return;
        }
        // a callback that threw keeps its previous pack
        if (std::uncaught_exceptions() > f.exceptions) {
            f.pack      = Pack{};
            f.pack.keep = true;
        }
        auto& s = *f.service->impl_;
        const std::lock_guard lock(s.mutex);
        s.solver.finish_run(f.provider, std::move(f.pack));
        s.dispatch();
    }

    void DirectorService::emit_task(TypeKey type,
                                    const char* mangled_name,
                                    std::shared_ptr<const void> data,
                                    int priority,
                                    bool optional,
                                    std::string name) {
        auto& s = *impl_;
        const std::lock_guard lock(s.mutex);
        TaskSpec spec{s.type_id(type, demangle(mangled_name)), std::move(data), priority, optional, std::move(name)};
        if (current_frame != nullptr && current_frame->service == this) {
            current_frame->pack.tasks.push_back(std::move(spec));
            return;
        }
        // outside any provider: the root task of its type
        s.solver.emit_root(std::move(spec));
        s.dispatch();
    }

    void DirectorService::emit_done() {
        if (current_frame != nullptr && current_frame->service == this) {
            current_frame->pack.done = true;
            return;
        }
        impl_->log(LogLevel::ERROR, "director: Done emitted outside a provider; ignored");
    }

    void DirectorService::emit_failed(std::string reason) {
        if (current_frame != nullptr && current_frame->service == this) {
            current_frame->pack.done    = true;
            current_frame->pack.failure = reason.empty() ? std::string("no reason given") : std::move(reason);
            return;
        }
        impl_->log(LogLevel::ERROR, "director: Failed emitted outside a provider; ignored");
    }

    void DirectorService::emit_continue() {
        if (current_frame != nullptr && current_frame->service == this) {
            current_frame->pack.keep = true;
            return;
        }
        impl_->log(LogLevel::ERROR, "director: Continue emitted outside a provider; ignored");
    }

    void DirectorService::emit_wait(Clock::time_point at) {
        if (current_frame != nullptr && current_frame->service == this) {
            current_frame->pack.wait = std::chrono::duration_cast<std::chrono::nanoseconds>(at.time_since_epoch());
            return;
        }
        impl_->log(LogLevel::ERROR, "director: Wait emitted outside a provider; ignored");
    }

    void DirectorService::set_state(TypeKey state, const std::string& state_name, int value) {
        auto& s = *impl_;
        const std::lock_guard lock(s.mutex);
        s.solver.set_state(s.type_id(state, state_name), value);
        s.dispatch();
    }

    bool DirectorService::watch_state(TypeKey state) {
        const std::lock_guard lock(impl_->mutex);
        return !impl_->watched_states.insert(state).second;
    }

    void DirectorService::wait_elapsed(WaitId id) {
        auto& s = *impl_;
        const std::lock_guard lock(s.mutex);
        s.solver.wait_elapsed(id);
        s.dispatch();
    }

    DirectorState DirectorService::snapshot() {
        const std::lock_guard lock(impl_->mutex);
        return impl_->solver.snapshot();
    }

    std::vector<std::string> DirectorService::check_invariants() {
        const std::lock_guard lock(impl_->mutex);
        return impl_->solver.check_invariants();
    }

    Director::Director(Environment environment) : Reactor(std::move(environment)) {
        auto& service = powerplant.extension<DirectorService>();
        if (!service.attach(this)) {
            log<ERROR>(
                "a second kestrel::director::Director was installed in this plant; only the first one runs "
                "behaviours, this one does nothing");
            return;
        }
        service_ = &service;
        on<Trigger<WaitElapsed>>().then("director wait", [this](const WaitElapsed& w) {
            if (w.service == service_) {
                service_->wait_elapsed(w.id);
            }
        });
    }

    Director::~Director() {
        if (service_ != nullptr) {
            service_->detach(this);
        }
    }

    void set_enabled(const ReactionHandle& handle, bool enabled) {
        // the provider's enable-change hook tells the Director (it is registered before the handle exists)
        handle.enable(enabled);
    }

}  // namespace kestrel::director
