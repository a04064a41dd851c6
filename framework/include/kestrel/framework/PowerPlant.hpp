// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "kestrel/framework/Clock.hpp"
#include "kestrel/framework/LogLevel.hpp"
#include "kestrel/framework/Reaction.hpp"

namespace kestrel {

    /// How an emit delivers its value (NUClear's scopes).
    enum class Scope {
        LOCAL,       ///< queue a task per bound reaction, then store the value (default)
        INLINE,      ///< run the tasks now on the emitting thread, then store; works before start and in shutdown
        INITIALIZE,  ///< before start(): held until start (before Startup); after: LOCAL
        DELAY,       ///< emit<Scope::DELAY>(data, duration or time_point): a LOCAL emit later on the plant clock
    };

    /// A clock jump (NUClear's TimeTravel): RELATIVE moves the clock and every pending timer with it; ABSOLUTE moves
    /// only the clock (timers now due fire at once); NEAREST moves to `target` or the next timer, whichever is first.
    struct TimeTravel {
        enum class Action { RELATIVE, ABSOLUTE, NEAREST };
        Clock::time_point target;
        double rtf    = 1.0;
        Action action = Action::RELATIVE;
    };

    /// "kestrel::module::Walk" for a type (demangled).
    [[nodiscard]] std::string demangle(const char* mangled);

    /// THREADED: a worker pool and real time; STEPPED: no threads, simulated time, advance_to().
    enum class PlantMode { THREADED, STEPPED };

    /// PowerPlant settings.
    struct PlantOptions {
        PlantMode mode = PlantMode::THREADED;
        /// Worker threads of the default pool in THREADED mode (MainThread tasks use the start() thread).
        int threads = 2;
        /// THREADED may use either; STEPPED always uses SIMULATED.
        Clock::Source clock = Clock::Source::REAL;
        /// Start time of a simulated clock.
        Clock::time_point start_time{};
        /// Per-reaction callback timing (two steady-clock reads per task).
        bool statistics = true;
        /// Display level of newly installed reactors.
        LogLevel log_level = INFO;
        /// How long an idle worker spins for new work before it sleeps (THREADED). Waking a sleeping worker is a
        /// futex round trip (p50 1.6 us, p99 up to 11 us on the reference VM); a task that arrives within the spin
        /// starts in 0.5-1.1 us. The cost is at most this much CPU each time a worker runs out of work: 1,000 idle
        /// moments a second cost 2 % of a core at 20 us. 0: sleep at once.
        std::chrono::microseconds spin{20};
    };

    class Reactor;

    /// The central object: owns the reactors, a latest-value store per message type, the scheduler and the clock.
    ///
    /// An ordinary object: several plants in one process are fully independent (no global state). Two modes with
    /// the same semantics:
    /// - THREADED: start() runs Startup, then a pool of `threads` workers (five priority levels, FIFO within a
    ///   level, no pre-emption) plus the calling thread for MainThread tasks, and blocks until shutdown().
    /// - STEPPED: no worker threads and a simulated clock. start() runs Startup and every task it causes, then
    ///   returns; advance_to(t) runs every timer due up to t (in time order, then bind order) and every task those
    ///   cause, in priority-then-FIFO order, on the calling thread. Same inputs give the same event order.
    class PowerPlant {
    public:
        using Mode    = PlantMode;
        using Options = PlantOptions;

        /// Convenience: a stepped plant on a simulated clock starting at `start`.
        [[nodiscard]] static Options stepped(Clock::time_point start = Clock::time_point{}) {
            Options o;
            o.mode       = Mode::STEPPED;
            o.clock      = Clock::Source::SIMULATED;
            o.start_time = start;
            return o;
        }

        explicit PowerPlant(Options options = Options());
        PowerPlant(const PowerPlant&)            = delete;
        PowerPlant& operator=(const PowerPlant&) = delete;
        /// Stops any threads, destroys the reactors (unbinding their reactions) in reverse install order, then the
        /// plant's extensions.
        ~PowerPlant();

        /// Constructs R(Environment, args...) and returns it. Reactors are installed in order; a reactor's
        /// constructor-time emits reach only reactions bound by reactors installed before it.
        template <typename R, typename... Args>
        R& install(Args&&... args);

        /// THREADED: blocks until shutdown() completes. STEPPED: runs INITIALIZE emits, Startup and every task they
        /// cause, then returns.
        void start();
        /// Emits Shutdown and stops accepting new tasks; queued tasks drain (force: they are dropped), threads join
        /// and start() returns. Callable from any thread or reaction, several times.
        void shutdown(bool force = false);
        /// True between start() and the end of shutdown.
        [[nodiscard]] bool running() const;
        /// True once shutdown() was called.
        [[nodiscard]] bool shutting_down() const;

        /// STEPPED: run every queued task (and Idle reactions when the plant becomes idle), on this thread.
        void run_until_idle();
        /// STEPPED: run every timer due up to t and every task they cause; the clock ends at t. Throws before
        /// start(); does nothing after shutdown.
        void advance_to(Clock::time_point t);
        void advance_by(Clock::duration d) { advance_to(clock_.now() + d); }
        /// The next pending timer (Every or delay emit), if any.
        [[nodiscard]] std::optional<Clock::time_point> next_timer() const;
        /// Jump the clock (and with RELATIVE the timers); also sets the real-time factor.
        void time_travel(const TimeTravel& travel);

        [[nodiscard]] Clock& clock() { return clock_; }
        [[nodiscard]] const Clock& clock() const { return clock_; }
        [[nodiscard]] Mode mode() const { return options_.mode; }
        [[nodiscard]] const Options& options() const { return options_; }

        /// Publish a value; it becomes shared and immutable. DELAY takes a Clock::duration or Clock::time_point.
        template <Scope S = Scope::LOCAL, typename T, typename... Extra>
        void emit(std::unique_ptr<T> data, Extra&&... extra) {
            if (!data) {
                throw std::invalid_argument("emit of a null " + demangle(typeid(T).name()));
            }
            emit_shared<S>(std::shared_ptr<const T>(std::move(data)), std::forward<Extra>(extra)...);
        }
        /// Publish an already-shared value.
        template <Scope S = Scope::LOCAL, typename T, typename... Extra>
        void emit_shared(std::shared_ptr<const T> data, Extra&&... extra) {
            if constexpr (S == Scope::DELAY) {
                static_assert(sizeof...(Extra) == 1, "emit<Scope::DELAY>(data, delay or time point)");
                emit_delayed(Emission::of<T>(std::move(data)), to_time_point(std::forward<Extra>(extra)...));
            } else {
                static_assert(sizeof...(Extra) == 0, "only Scope::DELAY takes an extra argument");
                emit_erased(S, Emission::of<T>(std::move(data)));
            }
        }

        /// The latest emitted T (null if none): the data store that With<T> reads.
        template <typename T>
        [[nodiscard]] std::shared_ptr<const T> get() const {
            return std::static_pointer_cast<const T>(latest(type_key<T>()));
        }

        /// Log as the plant itself (reactor name "PowerPlant").
        template <LogLevel L = DEBUG, typename... Args>
        void log(Args&&... args) {
            if (L >= options_.log_level) {
                std::ostringstream out;
                bool first = true;
                ((out << (first ? "" : " ") << args, first = false), ...);
                emit_log(L, options_.log_level, "PowerPlant", out.str());
            }
        }
        /// Emit a LogMessage inline (what Reactor::log does after its level check).
        void emit_log(LogLevel level, LogLevel display_level, std::string reactor, std::string text);

        // ---- for extension words ------------------------------------------------------------------------------

        /// Create a task for `reaction` as if `emission` had just been emitted (TaskContext::emitted sees it),
        /// running its enable/Buffer/precondition/get checks; queue it, or run it now on this thread if `run_inline`.
        /// Returns whether a task was made. Used by the Configuration word (reload) and the Director (run provider).
        bool schedule(Reaction& reaction, const Emission& emission, bool run_inline = false);

        /// A per-plant service object of type S, made on first use as S(PowerPlant&). If S has `void stop()`, it is
        /// called when the plant is destroyed before any reactor is (stop threads there); S is destroyed last.
        template <typename S>
        S& extension();

        /// Type-erased emit and store read (what the templates above call).
        void emit_erased(Scope scope, Emission emission);
        void emit_delayed(Emission emission, Clock::time_point when);
        [[nodiscard]] std::shared_ptr<const void> latest(TypeKey type) const;

        /// Reactions bound to emits of `type` (a snapshot), e.g. for introspection.
        [[nodiscard]] std::vector<std::shared_ptr<Reaction>> reactions_on(TypeKey type) const;

    private:
        friend class BindContext;
        friend class Reaction;
        friend class Reactor;
        struct Impl;

        Clock::time_point to_time_point(Clock::time_point t) const { return t; }
        template <typename Rep, typename Per>
        Clock::time_point to_time_point(std::chrono::duration<Rep, Per> d) const {
            return clock_.now() + std::chrono::duration_cast<Clock::duration>(d);
        }

        std::shared_ptr<Reaction> make_reaction(Reactor* reactor, std::string label, std::string reactor_name);
        void add_reactor(std::unique_ptr<Reactor> reactor);
        void add_extension(TypeKey key, std::shared_ptr<void> object, std::function<void()> stop);
        [[nodiscard]] void* find_extension(TypeKey key) const;
        [[nodiscard]] std::recursive_mutex& extension_mutex() const;
        [[nodiscard]] LogLevel default_log_level() const { return options_.log_level; }

        // bind-time registration (BindContext) and unbinding (Reaction)
        void bind_trigger(const std::shared_ptr<Reaction>& reaction, TypeKey type);
        void bind_every(const std::shared_ptr<Reaction>& reaction, Clock::duration period);
        void bind_lifecycle(const std::shared_ptr<Reaction>& reaction, int which);
        void unbind(Reaction& reaction);

        Options options_;
        Clock clock_;
        std::unique_ptr<Impl> impl_;
    };

    template <typename T>
    std::shared_ptr<const T> TaskContext::get() const {
        if (emission != nullptr && emission->type == type_key<T>()) {
            return std::static_pointer_cast<const T>(emission->data);
        }
        return plant.get<T>();
    }

    template <typename S>
    S& PowerPlant::extension() {
        const std::lock_guard lock(extension_mutex());
        if (void* found = find_extension(type_key<S>())) {
            return *static_cast<S*>(found);
        }
        auto object = std::make_shared<S>(*this);
        S& ref      = *object;
        std::function<void()> stop;
        if constexpr (requires(S & s) { s.stop(); }) {
            stop = [&ref] { ref.stop(); };
        }
        add_extension(type_key<S>(), std::move(object), std::move(stop));
        return ref;
    }

}  // namespace kestrel
