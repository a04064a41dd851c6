// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <tuple>
#include <vector>

#include "kestrel/framework/Reaction.hpp"

/// The DSL words of `on<...>()`. Each word is a struct of static hooks, all optional (the extension API):
///
///   static void bind(BindContext&[, runtime args...])  at then(): add triggers/timers, set priority, groups,
///                                                      buffer, main thread; make per-reaction state; register with
///                                                      services (BindContext documents each call)
///   static bool precondition(const TaskContext&)       on the emitting thread before get(); false: no task
///   static X    get(const TaskContext&)                the word's callback data (a tuple is flattened); a null
///                                                      shared_ptr or empty optional drops the task (missing data)
///   static G    scope(Task&)                           an object held for the duration of the callback (RAII)
///   static void pre_run(Task&) / post_run(Task&)       just before / after the callback, on the running thread
///                                                      (post_run also runs when the callback threw)
///   static void unbind(Reaction&)                      when the reaction is unbound
///
/// Order for one task: bind (once) -> trigger -> enabled/Buffer check -> precondition -> get -> queue (priority,
/// groups, main thread) -> scope -> pre_run -> callback -> post_run -> scope released -> groups released.
/// Task::current() is the running task inside scope/pre_run/callback/post_run. A word written outside the core
/// (Configuration, the Director's Provide/Needs/...) uses exactly these hooks; see Configuration.hpp for one.
namespace kestrel {

    /// Fires on an emit of any of Ts, supplying the latest of all (the emitted one for the type that fired);
    /// dropped while any of them has never been emitted.
    template <typename... Ts>
    struct Trigger {
        static void bind(BindContext& ctx) { (ctx.trigger_on<Ts>(), ...); }
        static auto get(const TaskContext& ctx) { return std::make_tuple(ctx.get<Ts>()...); }
    };

    /// Co-data: the latest Ts from the store when the task is created; never triggers; missing drops the task.
    template <typename... Ts>
    struct With {
        static auto get(const TaskContext& ctx) { return std::make_tuple(ctx.get<Ts>()...); }
    };

    namespace detail {
        template <typename T>
        auto make_optional_data(std::shared_ptr<const T> value) {
            return std::make_tuple(std::optional<std::shared_ptr<const T>>(std::move(value)));
        }
        template <typename... T>
        auto make_optional_data(std::tuple<T...> values) {
            return std::apply([](auto&&... v) { return std::tuple_cat(make_optional_data(std::move(v))...); },
                              std::move(values));
        }
        template <typename T>
        auto make_optional_data(std::optional<T> value) {
            return std::make_tuple(std::optional<std::optional<T>>(std::move(value)));
        }
    }  // namespace detail

    /// The wrapped words' data may be missing: the callback gets `std::shared_ptr<const T>` (null when missing).
    template <typename... Words>
    struct Optional {
        static void bind(BindContext& ctx) {
            (
                [&] {
                    if constexpr (requires { Words::bind(ctx); }) {
                        Words::bind(ctx);
                    }
                }(),
                ...);
        }
        static auto get(const TaskContext& ctx) {
            return std::tuple_cat([&] {
                if constexpr (requires { Words::get(ctx); }) {
                    return detail::make_optional_data(Words::get(ctx));
                } else {
                    return std::tuple<>{};
                }
            }()...);
        }
    };

    namespace detail {
        template <typename T>
        struct SingleDatum;
        template <typename T>
        struct SingleDatum<std::shared_ptr<const T>> {
            using type = T;
            static std::shared_ptr<const T> of(std::shared_ptr<const T> v) { return v; }
        };
        template <typename T>
        struct SingleDatum<std::tuple<std::shared_ptr<const T>>> {
            using type = T;
            static std::shared_ptr<const T> of(std::tuple<std::shared_ptr<const T>> v) { return std::get<0>(v); }
        };
    }  // namespace detail

    /// The last N values of one datum word W (e.g. `Last<5, Trigger<Ball>>`) that this reaction saw when it fired,
    /// oldest first, as `std::vector<std::shared_ptr<const T>>`. (With Single, dropped triggers are not in it.)
    template <std::size_t N, typename W>
    struct Last {
        static_assert(N > 0, "Last<N, W> needs N > 0");
        using Datum = detail::SingleDatum<decltype(W::get(std::declval<const TaskContext&>()))>;
        using T     = typename Datum::type;
        struct Window {
            std::mutex mutex;
            std::deque<std::shared_ptr<const T>> values;
        };
        static void bind(BindContext& ctx) {
            if constexpr (requires { W::bind(ctx); }) {
                W::bind(ctx);
            }
            ctx.make_state<Window>();
        }
        static std::optional<std::vector<std::shared_ptr<const T>>> get(const TaskContext& ctx) {
            auto value = Datum::of(W::get(ctx));
            if (!value) {
                return std::nullopt;
            }
            Window& window = *ctx.reaction.state<Window>();
            const std::lock_guard lock(window.mutex);
            window.values.push_back(std::move(value));
            while (window.values.size() > N) {
                window.values.pop_front();
            }
            return std::vector<std::shared_ptr<const T>>(window.values.begin(), window.values.end());
        }
    };

    /// Fires once per period of the plant clock, from the scheduled time (an overrun fires at once; no drift).
    /// `Every<50, std::chrono::milliseconds>` or `Every<30, Per<std::chrono::seconds>>`; `Every<>` takes the
    /// period at runtime: `on<Every<>>(20ms)`.
    template <typename Period>
    struct Per;
    template <long long N = 0, typename Period = std::chrono::milliseconds>
    struct Every {
        static void bind(BindContext& ctx) {
            static_assert(N > 0, "Every<N, Period>: N must be positive");
            ctx.every(std::chrono::duration_cast<Clock::duration>(Period(N)));
        }
    };
    template <long long N, typename Period>
    struct Every<N, Per<Period>> {
        static void bind(BindContext& ctx) {
            static_assert(N > 0, "Every<N, Per<Period>>: N must be positive");
            ctx.every(std::chrono::duration_cast<Clock::duration>(Period(1)) / N);
        }
    };
    template <>
    struct Every<0, std::chrono::milliseconds> {
        template <typename Rep, typename Per>
        static void bind(BindContext& ctx, std::chrono::duration<Rep, Per> period) {
            ctx.every(std::chrono::duration_cast<Clock::duration>(period));
        }
    };

    /// Runs once at start(), inline on the start() thread, before any pool task.
    struct Startup {
        static void bind(BindContext& ctx) { ctx.on_startup(); }
    };
    /// Runs once when shutdown() is called.
    struct Shutdown {
        static void bind(BindContext& ctx) { ctx.on_shutdown(); }
    };
    /// Runs each time the plant becomes idle: nothing queued or running and no delay emit pending (Every timers do
    /// not count), after some other work ran. Tests use it to shut down.
    struct Idle {
        static void bind(BindContext& ctx) { ctx.on_idle(); }
    };

    /// At most N tasks of this reaction queued or running; further triggers are dropped (counted as blocked).
    template <std::size_t N>
    struct Buffer {
        static_assert(N > 0, "Buffer<N> needs N > 0");
        static void bind(BindContext& ctx) { ctx.set_buffer(N); }
    };
    /// Buffer<1>: the usual "do not pile up" guard for sensor loops.
    struct Single : Buffer<1> {};

    /// At most G::concurrency tasks of all reactions in group G run at once; the rest wait (by priority).
    template <typename G>
    struct Group {
        static void bind(BindContext& ctx) { ctx.add_group(type_key<G>(), G::concurrency); }
    };
    /// Group with concurrency 1: the reactions of G never overlap (mutual exclusion without mutexes).
    template <typename G>
    struct Sync {
        static void bind(BindContext& ctx) { ctx.add_group(type_key<Sync<G>>(), 1); }
    };

    /// Queue priority: `Priority::HIGH`. Five levels, FIFO within a level, no pre-emption; default NORMAL.
    struct Priority {
        template <int P>
        struct Level {
            static void bind(BindContext& ctx) { ctx.set_priority(P); }
        };
        using REALTIME = Level<priority::REALTIME>;
        using HIGH     = Level<priority::HIGH>;
        using NORMAL   = Level<priority::NORMAL>;
        using LOW      = Level<priority::LOW>;
        using IDLE     = Level<priority::IDLE>;
    };

    /// Runs on the thread that called start() (GUI, some hardware APIs).
    struct MainThread {
        static void bind(BindContext& ctx) { ctx.set_main_thread(); }
    };

    /// Unbinds the reaction after its first run.
    struct Once {
        static void post_run(Task& task) { task.reaction->unbind(); }
    };

}  // namespace kestrel
