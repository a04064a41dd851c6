// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "kestrel/framework/PowerPlant.hpp"
#include "kestrel/framework/Reaction.hpp"
#include "kestrel/framework/Words.hpp"

namespace kestrel {

    /// What install() hands a reactor's constructor: its plant, name and initial log level.
    struct Environment {
        PowerPlant* plant = nullptr;
        std::string reactor_name;
        LogLevel log_level = INFO;
    };

    /// A module: declares reactions in its constructor with `on<Words...>(args...).then("label", callback)`,
    /// publishes with `emit(std::make_unique<T>(...))`, logs with `log<INFO>(...)`.
    ///
    /// ```cpp
    /// class Tracker : public kestrel::Reactor {
    /// public:
    ///     explicit Tracker(kestrel::Environment env) : Reactor(std::move(env)) {
    ///         on<Trigger<Image>, With<Sensors>, Single>().then("track", [this](const Image& i, const Sensors& s) {
    ///             emit(std::make_unique<Balls>(find(i, s)));
    ///         });
    ///     }
    /// };
    /// ```
    /// Destroying a reactor unbinds all its reactions.
    class Reactor {
    public:
        explicit Reactor(Environment environment);
        Reactor(const Reactor&)            = delete;
        Reactor& operator=(const Reactor&) = delete;
        virtual ~Reactor();

        PowerPlant& powerplant;
        const std::string reactor_name;
        /// Display threshold: log<L>() below it neither formats nor emits anything.
        std::atomic<LogLevel> log_level;

        /// Every reaction this reactor bound (handles; unbound ones included).
        [[nodiscard]] std::vector<ReactionHandle> reactions() const;

    protected:
        /// Collects the words and runtime arguments of one reaction; then() binds it.
        template <typename... Words>
        class Binder {
        public:
            template <typename... Args>
            Binder(Reactor& reactor, Args&&... args)
                : reactor_(reactor), bind_(make_bind<Args...>(std::forward<Args>(args)...)) {}

            /// Bind with a label (shown in logs and statistics) and a callback. The callback takes the words' data
            /// left to right (`const T&` or `std::shared_ptr<const T>`), and may take fewer arguments than offered.
            template <typename F>
            ReactionHandle then(std::string label, F&& callback);
            template <typename F>
            ReactionHandle then(F&& callback) {
                return then(std::string{}, std::forward<F>(callback));
            }

        private:
            template <typename... Args>
            static std::function<void(BindContext&)> make_bind(Args&&... args);

            Reactor& reactor_;
            std::function<void(BindContext&)> bind_;
        };

        /// Start declaring a reaction: `on<Trigger<A>, With<B>, Single>()`; runtime arguments go to the one word
        /// whose bind() takes them (e.g. `on<Every<>>(50ms)`, `on<Configuration<Cfg>>("Walk.yaml")`).
        template <typename... Words, typename... Args>
        Binder<Words...> on(Args&&... args) {
            return Binder<Words...>(*this, std::forward<Args>(args)...);
        }

        /// Publish a value (default LOCAL). `emit<Scope::DELAY>(data, 100ms)`. A type as first template argument
        /// selects a custom scope: `emit<MyScope>(data, args...)` calls `MyScope::emit(plant, std::move(data),
        /// args...)`.
        template <Scope S = Scope::LOCAL, typename T, typename... Extra>
        void emit(std::unique_ptr<T> data, Extra&&... extra) {
            powerplant.emit<S>(std::move(data), std::forward<Extra>(extra)...);
        }
        template <typename CustomScope, typename T, typename... Extra>
        requires requires(PowerPlant& p, std::unique_ptr<T> d, Extra&&... e) {
            CustomScope::emit(p, std::move(d), std::forward<Extra>(e)...);
        }
        void emit(std::unique_ptr<T> data, Extra&&... extra) {
            CustomScope::emit(powerplant, std::move(data), std::forward<Extra>(extra)...);
        }

        /// Log at level L (default DEBUG): space-joins the arguments and emits a LogMessage inline. Below the
        /// reactor's log_level nothing is formatted; arguments that are callables taking nothing are invoked only
        /// when the line is logged (use them for expensive values).
        template <LogLevel L = DEBUG, typename... Args>
        void log(Args&&... args) const {
            const LogLevel threshold = log_level.load(std::memory_order_relaxed);
            if (L < threshold) {
                return;
            }
            std::ostringstream out;
            bool first = true;
            (
                [&](auto&& arg) {
                    if (!first) {
                        out << ' ';
                    }
                    first = false;
                    if constexpr (std::is_invocable_v<decltype(arg)>) {
                        out << arg();
                    } else {
                        out << arg;
                    }
                }(std::forward<Args>(args)),
                ...);
            powerplant.emit_log(L, threshold, reactor_name, out.str());
        }

    private:
        template <typename... Words>
        friend class Binder;
        void adopt(std::shared_ptr<Reaction> reaction);

        mutable std::mutex reactions_mutex_;
        std::vector<std::shared_ptr<Reaction>> reactions_;
    };

    // ---- implementation of the word fusion (how a reaction's descriptor is assembled from its words) -------------

    namespace detail {

        template <typename W>
        concept HasBind = requires(BindContext& c) {
            W::bind(c);
        };
        template <typename W, typename... A>
        concept HasBindArgs = sizeof...(A) > 0 && requires(BindContext& c, A&&... a) {
            W::bind(c, std::forward<A>(a)...);
        };
        template <typename W>
        concept HasPrecondition = requires(const TaskContext& c) {
            { W::precondition(c) } -> std::convertible_to<bool>;
        };
        template <typename W>
        concept HasGet = requires(const TaskContext& c) {
            W::get(c);
        };
        template <typename W>
        concept HasScope = requires(Task& t) {
            W::scope(t);
        };
        template <typename W>
        concept HasPreRun = requires(Task& t) {
            W::pre_run(t);
        };
        template <typename W>
        concept HasPostRun = requires(Task& t) {
            W::post_run(t);
        };
        template <typename W>
        concept HasUnbind = requires(Reaction& r) {
            W::unbind(r);
        };

        template <typename T>
        struct IsTuple : std::false_type {};
        template <typename... T>
        struct IsTuple<std::tuple<T...>> : std::true_type {};

        /// A word's data as a tuple (words without get() give an empty tuple; tuples are flattened).
        template <typename W>
        auto get_of(const TaskContext& ctx) {
            if constexpr (HasGet<W>) {
                auto value = W::get(ctx);
                if constexpr (IsTuple<decltype(value)>::value) {
                    return value;
                } else {
                    return std::make_tuple(std::move(value));
                }
            } else {
                return std::tuple<>{};
            }
        }

        /// Required data is missing when a shared_ptr is null or an optional is empty.
        template <typename T>
        bool missing(const T& /*value*/) {
            return false;
        }
        template <typename T>
        bool missing(const std::shared_ptr<T>& value) {
            return value == nullptr;
        }
        template <typename T>
        bool missing(const std::optional<T>& value) {
            return !value.has_value();
        }

        /// A shared datum as a callback argument: converts to `const T&` or `std::shared_ptr<const T>`.
        template <typename T>
        struct DataArg {
            const std::shared_ptr<const T>& ptr;
            operator const T&() const { return *ptr; }                        // NOLINT(google-explicit-constructor)
            operator const std::shared_ptr<const T>&() const { return ptr; }  // NOLINT(google-explicit-constructor)
        };

        template <typename T>
        const T& as_arg(const T& value) {
            return value;
        }
        template <typename T>
        DataArg<T> as_arg(const std::shared_ptr<const T>& value) {
            return DataArg<T>{value};
        }
        template <typename T>
        const T& as_arg(const std::optional<T>& value) {
            return *value;
        }

        template <typename F, typename Tuple, std::size_t... I>
        constexpr bool invocable_prefix(std::index_sequence<I...> /*unused*/) {
            return std::is_invocable_v<F&, decltype(as_arg(std::get<I>(std::declval<const Tuple&>())))...>;
        }

        /// The longest prefix of the data the callback accepts.
        template <typename F, typename Tuple, std::size_t N = std::tuple_size_v<Tuple>>
        constexpr std::size_t accepted_arity() {
            if constexpr (invocable_prefix<F, Tuple>(std::make_index_sequence<N>{})) {
                return N;
            } else if constexpr (N == 0) {
                return std::size_t(-1);
            } else {
                return accepted_arity<F, Tuple, N - 1>();
            }
        }

        template <typename F, typename Tuple, std::size_t... I>
        void invoke_prefix(F& f, const Tuple& data, std::index_sequence<I...> /*unused*/) {
            f(as_arg(std::get<I>(data))...);
        }

        /// Index of the first word whose bind() takes the runtime arguments (or sizeof...(Words) if none).
        template <typename ArgsTuple, typename... Words>
        struct ArgsTarget;
        template <typename... A, typename... Words>
        struct ArgsTarget<std::tuple<A...>, Words...> {
            static constexpr std::size_t value = [] {
                std::size_t index = 0;
                std::size_t found = sizeof...(Words);
                ((found == sizeof...(Words) && HasBindArgs<Words, A...> ? found = index : 0, ++index), ...);
                return found;
            }();
        };

        template <typename W>
        auto scope_of(Task& task) {
            if constexpr (HasScope<W>) {
                return W::scope(task);
            } else {
                return 0;
            }
        }

        /// "Trigger<Image>, With<Sensors>, Single" for the statistics and error messages.
        template <typename... Words>
        std::string dsl_name() {
            std::string out;
            ((out += (out.empty() ? "" : ", ") + demangle(typeid(Words).name())), ...);
            return out;
        }

    }  // namespace detail

    template <typename... Words>
    template <typename... Args>
    std::function<void(BindContext&)> Reactor::Binder<Words...>::make_bind(Args&&... args) {
        constexpr std::size_t target = detail::ArgsTarget<std::tuple<Args...>, Words...>::value;
        static_assert(sizeof...(Args) == 0 || target < sizeof...(Words),
                      "on<...>(args): no word's bind() takes these runtime arguments");
        return [... args = std::forward<Args>(args)](BindContext& ctx) mutable {
            [&]<std::size_t... I>(std::index_sequence<I...>) {
                (
                    [&] {
                        using W = std::tuple_element_t<I, std::tuple<Words...>>;
                        if constexpr (sizeof...(Args) > 0 && I == target) {
                            W::bind(ctx, std::move(args)...);
                        } else if constexpr (detail::HasBind<W>) {
                            W::bind(ctx);
                        }
                    }(),
                    ...);
            }
            (std::index_sequence_for<Words...>{});
        };
    }

    template <typename... Words>
    template <typename F>
    ReactionHandle Reactor::Binder<Words...>::then(std::string label, F&& callback) {
        using Callback = std::decay_t<F>;
        using Data     = decltype(std::tuple_cat(detail::get_of<Words>(std::declval<const TaskContext&>())...));
        constexpr std::size_t arity = detail::accepted_arity<Callback, Data>();
        static_assert(arity != std::size_t(-1),
                      "the callback does not accept the words' data: take `const T&` or "
                      "`std::shared_ptr<const T>` for each datum, left to right (a prefix is fine)");

        if (label.empty()) {
            label = detail::dsl_name<Words...>();
        }
        std::shared_ptr<Reaction> reaction =
            reactor_.powerplant.make_reaction(&reactor_, std::move(label), reactor_.reactor_name);
        Reaction& r = *reaction;

        // precondition: every word's, in order (short-circuit)
        if constexpr ((detail::HasPrecondition<Words> || ...)) {
            r.precondition_ = [](const TaskContext& ctx) {
                bool ok = true;
                ((ok = ok &&
                       [&] {
                           if constexpr (detail::HasPrecondition<Words>) {
                               return static_cast<bool>(Words::precondition(ctx));
                           } else {
                               return true;
                           }
                       }()),
                 ...);
                return ok;
            };
        }

        // get on the emitting thread; the task body holds the data and runs scope, pre_run, callback, post_run
        auto shared_callback = std::make_shared<Callback>(std::forward<F>(callback));
        r.generate_          = [shared_callback](const TaskContext& ctx) -> TaskBody {
            Data data = std::tuple_cat(detail::get_of<Words>(ctx)...);
            const bool incomplete =
                std::apply([](const auto&... values) { return (detail::missing(values) || ... || false); }, data);
            if (incomplete) {
                return {};
            }
            // the reaction (which the task holds) owns this generator and so the callback: a plain pointer is
            // enough, and it spares two atomic reference-count updates per task
            return [callback = shared_callback.get(), data = std::move(data)](Task& task) {
                [[maybe_unused]] auto scopes = std::make_tuple(detail::scope_of<Words>(task)...);
                (
                    [&] {
                        if constexpr (detail::HasPreRun<Words>) {
                            Words::pre_run(task);
                        }
                    }(),
                    ...);
                struct PostRun {
                    Task& task;
                    ~PostRun() {
                        (
                            [&] {
                                if constexpr (detail::HasPostRun<Words>) {
                                    Words::post_run(task);
                                }
                            }(),
                            ...);
                    }
                } post_run{task};
                detail::invoke_prefix(*callback, data, std::make_index_sequence<arity>{});
            };
        };

        // unbind hooks, then bind (which may register the reaction with triggers, timers and services)
        (
            [&] {
                if constexpr (detail::HasUnbind<Words>) {
                    r.unbinders_.emplace_back([](Reaction& self) { Words::unbind(self); });
                }
            }(),
            ...);
        reactor_.adopt(reaction);
        BindContext ctx(reactor_.powerplant, r);
        bind_(ctx);
        ctx.commit();
        return ReactionHandle(reaction);
    }

    template <typename R, typename... Args>
    R& PowerPlant::install(Args&&... args) {
        static_assert(std::is_base_of_v<Reactor, R>, "install<R>: R must derive from kestrel::Reactor");
        Environment env{this, demangle(typeid(R).name()), default_log_level()};
        auto reactor = std::make_unique<R>(std::move(env), std::forward<Args>(args)...);
        R& ref       = *reactor;
        add_reactor(std::move(reactor));
        return ref;
    }

}  // namespace kestrel
