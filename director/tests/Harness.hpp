// SPDX-License-Identifier: MIT
// Test harness for the solver: a one-thread "plant" with a FIFO run queue, a fake clock and an event log.
#pragma once

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/director/Solver.hpp"
#include "kestrel/framework/Harness.hpp"

namespace kestrel::director::test {

    /// Payload of every task in these tests: a line of text.
    struct Msg {
        std::string text;
    };

    class Harness;

    /// What a provider callback sees and can do during one run.
    struct Ctx {
        Harness& h;
        ProviderId provider;
        RunReason reason;
        std::string msg;  ///< text of the task data ("" when none)
        std::map<TypeId, UsesInfo> uses_at_creation;
        Pack pack;

        void log(const std::string& event);
        void emit(const std::string& type, const std::string& text = "", int priority = 0, bool optional = false);
        void done() { pack.done = true; }
        void fail(const std::string& reason) {
            pack.done    = true;
            pack.failure = reason;
        }
        void keep() { pack.keep = true; }
        void wait_for(std::chrono::nanoseconds dt);
        void state(const std::string& type, int value);
        UsesInfo uses(const std::string& type);
    };

    using Behaviour = std::function<void(Ctx&)>;

    class Harness : public Host, public Timer {
    public:
        Harness() : solver(*this, *this) {}

        TypeId type(const std::string& name) {
            TypeId t = solver.register_type(name);
            n_types  = std::max<TypeId>(n_types, t + 1);
            return t;
        }

        ProviderId provide(const std::string& type_name,
                           Behaviour b,
                           std::vector<WhenSpec> whens      = {},
                           std::vector<CausingSpec> causing = {},
                           std::vector<std::string> needs   = {},
                           ProviderKind kind                = ProviderKind::PROVIDE) {
            ProviderSpec spec;
            spec.type    = type(type_name);
            spec.kind    = kind;
            spec.name    = type_name + "/" + std::to_string(behaviours.size() + 1);
            spec.whens   = std::move(whens);
            spec.causing = std::move(causing);
            for (auto& n : needs) {
                spec.needs.push_back(type(n));
            }
            behaviours.push_back(std::move(b));
            ProviderId id = solver.add_provider(std::move(spec));
            by_id[id]     = behaviours.size() - 1;
            drain();
            return id;
        }
        ProviderId start(const std::string& type_name, Behaviour b) {
            return provide(type_name, std::move(b), {}, {}, {}, ProviderKind::START);
        }
        ProviderId stop(const std::string& type_name, Behaviour b) {
            return provide(type_name, std::move(b), {}, {}, {}, ProviderKind::STOP);
        }

        WhenSpec when_eq(const std::string& state, int value) {
            return WhenSpec{type(state), [value](int v) { return v == value; }, "== " + std::to_string(value)};
        }
        CausingSpec causing(const std::string& state, int value) { return CausingSpec{type(state), value}; }

        /// A test step: log it, do it, run everything it caused.
        void step(const std::string& event, const std::function<void()>& action) {
            if (!event.empty()) {
                events.push_back(event);
            }
            action();
            drain();
        }

        void emit_root(const std::string& type_name,
                       const std::string& text = "",
                       int priority            = 0,
                       bool optional           = false) {
            solver.emit_root({type(type_name), std::make_shared<Msg>(Msg{text}), priority, optional, text});
            drain();
        }
        void remove_root(const std::string& type_name) {
            solver.emit_root({type(type_name), nullptr, 0, false, ""});
            drain();
        }
        void set_state(const std::string& type_name, int value) {
            solver.set_state(type(type_name), value);
            drain();
        }
        /// A non-Director trigger of a provider: runs only while it is active.
        void trigger(ProviderId p) {
            if (auto r = solver.other_trigger(p)) {
                queue.push_back({*r, capture_uses(r->provider)});
            }
            drain();
        }
        /// Advance the fake clock, firing due waits in time order.
        void advance(std::chrono::nanoseconds dt) {
            now += dt;
            for (;;) {
                auto it = std::min_element(
                    timers.begin(), timers.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
                if (it == timers.end() || it->second > now) {
                    break;
                }
                WaitId id = it->first;
                timers.erase(it);
                solver.wait_elapsed(id);
                drain();
            }
        }

        /// Run queued provider runs until idle (bounded so a livelock fails instead of hanging).
        void drain() {
            int guard = 0;
            flush_inline();
            while (!queue.empty()) {
                if (++guard >= max_runs) {
                    // a behaviour graph that never settles: fail, or (property tests) count it and cut it off
                    ++livelocks;
                    ASSERT_TRUE(tolerate_livelock) << "run queue never became idle";
                    queue.clear();
                    break;
                }
                Pending r = queue.front();
                queue.pop_front();
                execute(r.request, std::move(r.uses), false);
                check();
            }
            check();
        }

        void check() {
            if (!check_invariants) {
                return;
            }
            auto bad = solver.check_invariants();
            for (auto& b : bad) {
                ADD_FAILURE() << "invariant: " << b;
            }
        }

        // Host
        void run_inline(const RunRequest& r) override { execute(r, capture_uses(r.provider), true); }
        void submit(const RunRequest& r) override {
            // Uses<T> is read when the run is created, as the runtime's get hook does
            queue.push_back({r, capture_uses(r.provider)});
            submitted.push_back(r);
        }
        void log(LogLevel level, const std::string& message) override { logs.push_back({level, message}); }
        // Timer
        void schedule(WaitId id, std::chrono::nanoseconds at) override { timers[id] = at; }
        void cancel(WaitId id) override { timers.erase(id); }

        bool logged(LogLevel level, const std::string& part) const {
            for (auto& [l, m] : logs) {
                if (l == level && m.find(part) != std::string::npos) {
                    return true;
                }
            }
            return false;
        }

        Solver solver;
        std::vector<std::string> events;
        std::vector<std::pair<LogLevel, std::string>> logs;
        struct Pending {
            RunRequest request;
            std::map<TypeId, UsesInfo> uses;
        };
        std::deque<Pending> queue;
        std::vector<RunRequest> submitted;
        std::map<WaitId, std::chrono::nanoseconds> timers;
        std::chrono::nanoseconds now{0};
        bool check_invariants  = true;
        bool capture_uses_info = true;
        int max_runs           = 100000;
        bool tolerate_livelock = false;
        int livelocks          = 0;
        TypeId n_types         = 0;
        std::vector<std::pair<ProviderId, Pack>> inline_packs;

    private:
        std::map<TypeId, UsesInfo> capture_uses(ProviderId p) const {
            std::map<TypeId, UsesInfo> out;
            if (!capture_uses_info) {
                return out;
            }
            for (TypeId t = 0; t < n_types; ++t) {
                out[t] = solver.uses(p, t);
            }
            return out;
        }
        void execute(const RunRequest& r, std::map<TypeId, UsesInfo> uses, bool is_inline) {
            auto it = by_id.find(r.provider);
            if (it == by_id.end()) {
                return;
            }
            const auto* m = static_cast<const Msg*>(r.data.get());
            Ctx ctx{*this, r.provider, r.reason, m != nullptr ? m->text : "", std::move(uses), {}};
            behaviours[it->second](ctx);
            if (is_inline) {
                // inline Start/Stop runs may not call back into the solver now; their packs are delivered after
                inline_packs.emplace_back(r.provider, std::move(ctx.pack));
                return;
            }
            solver.finish_run(r.provider, std::move(ctx.pack));
            flush_inline();
        }
        void flush_inline() {
            while (!inline_packs.empty()) {
                auto [p, pack] = std::move(inline_packs.front());
                inline_packs.erase(inline_packs.begin());
                solver.finish_run(p, std::move(pack));
            }
        }

        std::vector<Behaviour> behaviours;
        std::map<ProviderId, std::size_t> by_id;
        friend struct Ctx;
    };

    inline void Ctx::log(const std::string& event) {
        h.events.push_back(event);
    }
    inline void Ctx::emit(const std::string& type, const std::string& text, int priority, bool optional) {
        pack.tasks.push_back({h.type(type), std::make_shared<Msg>(Msg{text}), priority, optional, text});
    }
    inline void Ctx::wait_for(std::chrono::nanoseconds dt) {
        pack.wait = h.now + dt;
    }
    inline void Ctx::state(const std::string& type, int value) {
        h.solver.set_state(h.type(type), value);
    }
    inline UsesInfo Ctx::uses(const std::string& type) {
        auto it = uses_at_creation.find(h.type(type));
        return it != uses_at_creation.end() ? it->second : h.solver.uses(provider, h.type(type));
    }

    /// Asserts the exact event order, printing a readable diff on failure.
    inline void expect_events(const Harness& h, const std::vector<std::string>& expected) {
        EXPECT_TRUE(kestrel::testing::events_equal(expected, h.events));
    }

}  // namespace kestrel::director::test
