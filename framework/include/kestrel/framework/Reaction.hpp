// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "kestrel/framework/Clock.hpp"

namespace kestrel {

    class PowerPlant;
    class Reactor;
    class Reaction;
    class Task;

    /// Identity of a type without RTTI: the address of a per-type constant (equal in every translation unit).
    using TypeKey = const void*;
    namespace detail {
        template <typename T>
        inline constexpr char type_tag = 0;
    }
    template <typename T>
    constexpr TypeKey type_key() {
        return &detail::type_tag<std::remove_cv_t<T>>;
    }

    /// Priority levels (NUClear's values); a reaction's priority orders its queue, it never pre-empts.
    namespace priority {
        inline constexpr int REALTIME = 1000;
        inline constexpr int HIGH     = 750;
        inline constexpr int NORMAL   = 500;
        inline constexpr int LOW      = 250;
        inline constexpr int IDLE     = 0;
    }  // namespace priority

    /// One emitted value, type-erased: what a task was created from. `type` is null for timer/lifecycle triggers.
    struct Emission {
        TypeKey type = nullptr;
        std::shared_ptr<const void> data;

        template <typename T>
        static Emission of(std::shared_ptr<const T> value) {
            return Emission{type_key<T>(), std::move(value)};
        }
    };

    /// Per-reaction counters, cheap (relaxed atomics). Times are steady-clock nanoseconds of the callbacks. The
    /// counters the emitting thread writes and those the running thread writes sit on separate cache lines, so a
    /// producer and a worker on two cores do not pass one line back and forth for every message.
    struct ReactionStatistics {
        std::atomic<std::uint64_t> created{0};       ///< tasks created
        std::atomic<std::uint64_t> missing_data{0};  ///< triggers dropped because a required datum was never emitted
        std::atomic<std::uint64_t> blocked{0};       ///< triggers dropped by Buffer<N>/Single
        alignas(64) std::atomic<std::uint64_t> runs{0};  ///< callbacks completed (with or without exception)
        std::atomic<std::uint64_t> exceptions{0};        ///< callbacks that threw
        std::atomic<std::uint64_t> total_ns{0};          ///< summed callback time
        std::atomic<std::uint64_t> max_ns{0};            ///< longest callback
    };

    /// What precondition() and get() hooks see when a task is being created (on the emitting thread).
    class TaskContext {
    public:
        TaskContext(PowerPlant& plant, Reaction& reaction, const Emission* emission)
            : plant(plant), reaction(reaction), emission(emission) {}

        /// The value being emitted if it is a T, else the latest T in the store (null if none).
        template <typename T>
        [[nodiscard]] std::shared_ptr<const T> get() const;
        /// The value being emitted if it is a T, else null.
        template <typename T>
        [[nodiscard]] std::shared_ptr<const T> emitted() const {
            if (emission != nullptr && emission->type == type_key<T>()) {
                return std::static_pointer_cast<const T>(emission->data);
            }
            return nullptr;
        }

        PowerPlant& plant;
        Reaction& reaction;
        const Emission* emission;  ///< null when a timer or lifecycle event made the task
    };

    /// What a task runs: a move-only `void(Task&)` callable kept inside the task, so making a task does not
    /// allocate when the callable (the reaction's bound data and callback) fits INLINE_BYTES; larger ones go to
    /// the heap. std::function's inline buffer holds only 16 bytes, less than one datum and a callback pointer.
    class TaskBody {
    public:
        static constexpr std::size_t INLINE_BYTES = 64;

        TaskBody() = default;
        template <typename F>
        requires(!std::is_same_v<std::decay_t<F>, TaskBody> && std::is_invocable_v<std::decay_t<F>&, Task&>)
            TaskBody(F&& f) {  // NOLINT(google-explicit-constructor,bugprone-forwarding-reference-overload): like
                               // std::function; the requires clause keeps TaskBody itself out
            using Fn = std::decay_t<F>;
            if constexpr (stored_inline<Fn>) {
                ::new (static_cast<void*>(buffer_)) Fn(std::forward<F>(f));
                ops_ = &INLINE_OPS<Fn>;
            } else {
                ::new (static_cast<void*>(buffer_)) Fn*(new Fn(std::forward<F>(f)));
                ops_ = &HEAP_OPS<Fn>;
            }
        }
        TaskBody(TaskBody&& other) noexcept : ops_(other.ops_) {
            if (ops_ != nullptr) {
                ops_->relocate(other.buffer_, buffer_);
                other.ops_ = nullptr;
            }
        }
        TaskBody& operator=(TaskBody&& other) noexcept {
            if (this != &other) {
                reset();
                if (other.ops_ != nullptr) {
                    other.ops_->relocate(other.buffer_, buffer_);
                    ops_       = other.ops_;
                    other.ops_ = nullptr;
                }
            }
            return *this;
        }
        TaskBody(const TaskBody&)            = delete;
        TaskBody& operator=(const TaskBody&) = delete;
        ~TaskBody() { reset(); }

        /// Destroy the callable (and the data it holds); empty afterwards.
        void reset() noexcept {
            if (ops_ != nullptr) {
                ops_->destroy(buffer_);
                ops_ = nullptr;
            }
        }
        explicit operator bool() const { return ops_ != nullptr; }
        /// True when the callable lives inside the body (no heap block).
        [[nodiscard]] bool is_inline() const { return ops_ != nullptr && ops_->is_inline; }
        void operator()(Task& task) { ops_->invoke(buffer_, task); }

    private:
        struct Ops {
            void (*invoke)(void* self, Task& task);
            void (*relocate)(void* from, void* to) noexcept;  ///< move-construct at `to`, destroy `from`
            void (*destroy)(void* self) noexcept;
            bool is_inline;
        };
        template <typename Fn>
        // NOLINTBEGIN(misc-redundant-expression): the three conditions differ per Fn
        static constexpr bool stored_inline =
            sizeof(Fn) <= INLINE_BYTES &&
            alignof(Fn) <= alignof(std::max_align_t) && std::is_nothrow_move_constructible_v<Fn>;
        // NOLINTEND(misc-redundant-expression)
        template <typename Fn>
        static constexpr Ops INLINE_OPS{
            [](void* self, Task& task) { (*static_cast<Fn*>(self))(task); },
            [](void* from, void* to) noexcept {
                ::new (to) Fn(std::move(*static_cast<Fn*>(from)));
                static_cast<Fn*>(from)->~Fn();
            },
            [](void* self) noexcept { static_cast<Fn*>(self)->~Fn(); },
            true,
        };
        template <typename Fn>
        static constexpr Ops HEAP_OPS{
            [](void* self, Task& task) { (**static_cast<Fn**>(self))(task); },
            [](void* from, void* to) noexcept { ::new (to) Fn*(*static_cast<Fn**>(from)); },
            [](void* self) noexcept { delete *static_cast<Fn**>(self); },
            false,
        };

        alignas(std::max_align_t) std::byte buffer_[INLINE_BYTES]{};
        const Ops* ops_ = nullptr;
    };

    /// One scheduled run of a reaction, its data already bound (at creation, on the emitting thread). Tasks move
    /// (the scheduler keeps queued tasks by value); a moved-from task is empty and releases nothing.
    class Task {
    public:
        Task()                       = default;
        Task(const Task&)            = delete;
        Task& operator=(const Task&) = delete;
        Task(Task&& other) noexcept { take(other); }
        Task& operator=(Task&& other) noexcept {
            if (this != &other) {
                release();
                take(other);
            }
            return *this;
        }
        ~Task() { release(); }

        /// The task running on the calling thread (any plant), or null. The Director uses it to learn which
        /// reaction emitted a task; log() uses it to name the reaction.
        [[nodiscard]] static Task* current();

        std::uint64_t id    = 0;  ///< unique in its plant, increasing in creation order
        std::uint64_t cause = 0;  ///< id of the task that was running where this one was created (0: none)
        int priority        = priority::NORMAL;
        /// The reaction, not owned: reactions live as long as their reactors, which the plant destroys only after
        /// every task (a shared pointer here cost two atomic updates of one cache line per task, on two cores).
        Reaction* reaction = nullptr;
        Clock::time_point created;  ///< plant clock at creation
        TaskBody body;              ///< scopes, pre_run, callback, post_run (built by the reaction)

    private:
        friend class PowerPlant;
        /// give back the reaction's Buffer slot if this task holds one
        void release() noexcept;
        void take(Task& other) noexcept {
            id        = other.id;
            cause     = other.cause;
            priority  = other.priority;
            reaction  = std::exchange(other.reaction, nullptr);
            created   = other.created;
            body      = std::move(other.body);
            counted_  = std::exchange(other.counted_, false);
            idle_     = other.idle_;
            shutdown_ = other.shutdown_;
        }
        bool counted_  = false;  ///< holds one of the reaction's Buffer slots
        bool idle_     = false;  ///< made by the Idle trigger (does not count as work for idle detection)
        bool shutdown_ = false;  ///< made by the Shutdown trigger (accepted while shutting down)
    };

    /// A bound `on<...>().then(...)` statement: the runtime descriptor every word's hooks read and write.
    ///
    /// Core words and extension words alike configure a reaction through BindContext at bind time; the plant reads
    /// the result (priority, groups, buffer, main thread) when it creates and schedules tasks.
    class Reaction : public std::enable_shared_from_this<Reaction> {
    public:
        Reaction(PowerPlant& plant, Reactor* reactor, std::uint64_t id, std::string label, std::string reactor_name);
        Reaction(const Reaction&)            = delete;
        Reaction& operator=(const Reaction&) = delete;
        ~Reaction();

        [[nodiscard]] std::uint64_t id() const { return id_; }
        [[nodiscard]] const std::string& label() const { return label_; }
        [[nodiscard]] const std::string& reactor_name() const { return reactor_name_; }
        [[nodiscard]] Reactor* reactor() const { return reactor_; }
        [[nodiscard]] PowerPlant& powerplant() const { return plant_; }

        /// Disabled reactions create no tasks (tasks already queued still run).
        [[nodiscard]] bool enabled() const { return enabled_.load(std::memory_order_acquire); }
        /// Set the enabled flag; when it changes on a bound reaction, run the words' enable-change hooks
        /// (BindContext::on_enable_change) on the calling thread before returning.
        void enable(bool on = true);
        void disable() { enable(false); }
        /// False once unbound. Unbinding is permanent, idempotent and safe from inside the reaction's own callback.
        [[nodiscard]] bool bound() const { return bound_.load(std::memory_order_acquire); }
        void unbind();

        [[nodiscard]] int priority() const { return priority_; }
        [[nodiscard]] bool main_thread() const { return main_thread_; }
        [[nodiscard]] std::size_t buffer() const { return buffer_; }
        /// Tasks of this reaction that exist (queued or running).
        [[nodiscard]] int active_tasks() const {
            return started_.load(std::memory_order_acquire) - finished_.load(std::memory_order_acquire);
        }
        [[nodiscard]] const ReactionStatistics& statistics() const { return stats_; }

        /// Per-reaction state a word made at bind (BindContext::make_state), or null.
        template <typename S>
        [[nodiscard]] S* state() const {
            for (const auto& [key, ptr] : states_) {
                if (key == type_key<S>()) {
                    return static_cast<S*>(ptr.get());
                }
            }
            return nullptr;
        }

        /// Groups this reaction must hold to run: (group key, concurrency).
        [[nodiscard]] const std::vector<std::pair<TypeKey, int>>& groups() const { return groups_; }

    private:
        friend class PowerPlant;
        friend class BindContext;
        friend class Task;
        friend class Reactor;

        PowerPlant& plant_;
        Reactor* reactor_;
        const std::uint64_t id_;
        const std::string label_;
        const std::string reactor_name_;
        std::atomic<bool> enabled_{true};
        std::atomic<bool> bound_{true};
        // tasks made (by emitting threads) and released (by running threads), each on its own cache line
        alignas(64) std::atomic<int> started_{0};
        alignas(64) std::atomic<int> finished_{0};
        ReactionStatistics stats_;

        // descriptor, written only while binding
        int priority_       = priority::NORMAL;
        bool main_thread_   = false;
        std::size_t buffer_ = std::numeric_limits<std::size_t>::max();
        std::vector<std::pair<TypeKey, int>> groups_;
        std::vector<TypeKey> triggers_;
        std::vector<std::pair<TypeKey, std::shared_ptr<void>>> states_;
        std::function<bool(const TaskContext&)> precondition_;
        std::function<TaskBody(const TaskContext&)> generate_;
        std::vector<std::function<void(Reaction&)>> unbinders_;
        std::vector<std::function<void(Reaction&, bool)>> enable_hooks_;
        std::mutex unbind_mutex_;
    };

    /// What a word's bind hook may do to the reaction being bound. Core words use exactly this API too.
    class BindContext {
    public:
        BindContext(PowerPlant& plant, Reaction& reaction) : plant(plant), reaction(reaction) {}

        /// Create a task on every emit of T (Trigger<T> is `trigger_on<T>()` plus `get<T>()`).
        template <typename T>
        void trigger_on() {
            trigger_on(type_key<T>());
        }
        void trigger_on(TypeKey type);
        /// Create a task every `period` of the plant's clock, from the scheduled time (first one period after start).
        void every(Clock::duration period);
        /// Create a task at start (inline, before any pool task), at shutdown, or each time the plant becomes idle.
        void on_startup();
        void on_shutdown();
        void on_idle();
        /// Raise the priority (the highest request wins).
        void set_priority(int priority);
        /// Run on the thread that called start().
        void set_main_thread();
        /// Must hold one of `concurrency` tokens of group `key` to run; excess tasks wait (they are not dropped).
        void add_group(TypeKey key, int concurrency);
        /// At most n tasks queued or running; further triggers are dropped (the smallest request wins).
        void set_buffer(std::size_t n);
        /// Make per-reaction state of type S (one per type), read later with `reaction.state<S>()`.
        template <typename S, typename... Args>
        S& make_state(Args&&... args) {
            auto ptr = std::make_shared<S>(std::forward<Args>(args)...);
            S& ref   = *ptr;
            reaction.states_.emplace_back(type_key<S>(), std::move(ptr));
            return ref;
        }
        /// Run `f` when the reaction is unbound (after it stops receiving tasks).
        void on_unbind(std::function<void(Reaction&)> f) { reaction.unbinders_.push_back(std::move(f)); }
        /// Run `f(reaction, enabled)` each time the reaction's enabled flag changes (a repeated enable() or
        /// disable() runs nothing; nothing runs once unbound). It runs on the thread that called enable()/disable(),
        /// with no runtime lock held; `f` must not enable or disable its own reaction. Changes made concurrently on
        /// several threads may reach the hooks out of order: a hook that mirrors the flag should read
        /// `reaction.enabled()` under its own lock rather than trust the argument.
        void on_enable_change(std::function<void(Reaction&, bool)> f) {
            reaction.enable_hooks_.push_back(std::move(f));
        }
        /// Run `f` once the reaction is completely bound (e.g. to run it for the first time).
        void after_bind(std::function<void(Reaction&)> f) { after_.push_back(std::move(f)); }

        PowerPlant& plant;
        Reaction& reaction;

        /// Register what the words asked for (triggers, timers, lifecycle) once all of them are bound, so no task
        /// is made from a half-built descriptor; then run the after_bind functions. Called by the binder.
        void commit();

    private:
        std::vector<std::function<void(Reaction&)>> after_;
        std::vector<TypeKey> triggers_;
        std::vector<Clock::duration> periods_;
        std::vector<int> lifecycle_;
        bool priority_set_ = false;
    };

    /// The handle `then()` returns: enable, disable, unbind. Holds no ownership (the reactor owns its reactions).
    class ReactionHandle {
    public:
        ReactionHandle() = default;
        explicit ReactionHandle(const std::shared_ptr<Reaction>& reaction) : reaction_(reaction) {}

        void enable(bool on = true) const;
        void disable() const { enable(false); }
        [[nodiscard]] bool enabled() const;
        /// Permanent; runs the words' unbind hooks. Safe from inside the reaction's callback.
        void unbind() const;
        /// True while the reaction exists and is bound.
        explicit operator bool() const;
        /// The reaction (null once it is gone).
        [[nodiscard]] std::shared_ptr<Reaction> reaction() const { return reaction_.lock(); }

    private:
        std::weak_ptr<Reaction> reaction_;
    };

}  // namespace kestrel
