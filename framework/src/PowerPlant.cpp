// SPDX-License-Identifier: MIT
#include "kestrel/framework/PowerPlant.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <limits>
#include <map>
#include <optional>
#include <shared_mutex>
#include <thread>
#include <unordered_map>

#include <cxxabi.h>
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "kestrel/framework/Reactor.hpp"

namespace kestrel {

    std::string demangle(const char* mangled) {
        int status = 0;
        char* name = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
        std::string out(status == 0 && name != nullptr ? name : mangled);
        std::free(name);  // NOLINT(cppcoreguidelines-no-malloc): the ABI allocates with malloc
        return out;
    }

    namespace {
        using ReactionList    = std::vector<std::shared_ptr<Reaction>>;
        using ReactionListPtr = std::shared_ptr<const ReactionList>;

        constexpr int LIFECYCLE_STARTUP  = 0;
        constexpr int LIFECYCLE_SHUTDOWN = 1;
        constexpr int LIFECYCLE_IDLE     = 2;
        constexpr std::size_t BANDS      = 5;

        /// queue band of a priority: >=1000, >=750, >=500, >=250, below
        std::size_t band_of(int priority) {
            if (priority >= priority::REALTIME) {
                return 0;
            }
            if (priority >= priority::HIGH) {
                return 1;
            }
            if (priority >= priority::NORMAL) {
                return 2;
            }
            if (priority >= priority::LOW) {
                return 3;
            }
            return 4;
        }

        /// copy-on-write helpers for reaction lists read on every emit
        ReactionListPtr with_added(const ReactionListPtr& list, const std::shared_ptr<Reaction>& r) {
            auto copy = list ? std::make_shared<ReactionList>(*list) : std::make_shared<ReactionList>();
            copy->push_back(r);
            return copy;
        }
        ReactionListPtr with_removed(const ReactionListPtr& list, const Reaction* r) {
            if (!list) {
                return list;
            }
            auto copy = std::make_shared<ReactionList>();
            for (const auto& each : *list) {
                if (each.get() != r) {
                    copy->push_back(each);
                }
            }
            return copy;
        }

        void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
            __builtin_ia32_pause();
#endif
        }

        /// The lock of the scheduler and of each type's store entry: a test-and-set lock whose unlock is a plain
        /// release store.
        ///
        /// std::mutex unlocks with a locked instruction, and a locked instruction waits until every earlier store
        /// is done. On the emit path those stores are the task just written into a queue slot, whose cache line the
        /// worker's core holds, so every emit stalled for a cross-core round trip at unlock. A plain store does not
        /// wait. Waiters spin a little, then yield their core: the lock is held only for short queue updates, never
        /// across a callback or a sleep (threads sleep in WakeSignal; the timer thread's timed waits go through a
        /// condition_variable_any).
        class BriefLock {
        public:
            void lock() {
                for (int tries = 0; !try_lock(); ++tries) {
                    if (tries < 32) {
                        // each try is a load: only a free-looking lock is written to, so spinning does not keep
                        // taking the line from the thread that holds the lock
                        for (int k = 0; k < 8; ++k) {
                            cpu_relax();
                        }
                    } else {
                        std::this_thread::yield();
                    }
                }
            }
            bool try_lock() {
                return !locked_.load(std::memory_order_relaxed) && !locked_.exchange(true, std::memory_order_acquire);
            }
            void unlock() { locked_.store(false, std::memory_order_release); }

        private:
            std::atomic<bool> locked_{false};
        };
        using SchedulerGuard = std::unique_lock<BriefLock>;

        /// Where workers and the main thread sleep until the scheduler has news: a Linux futex on a counter that
        /// every notify bumps. wait() registers, reads the counter with the lock held, releases the lock and sleeps
        /// only while the counter still has that value, so a notify that comes after the read, even before the
        /// sleep, is not lost. A notify makes a system call only while a thread is registered.
        ///
        /// Against the alternatives (docs/runtime.md, "Memory, locks and sleeping"): a condition_variable_any on
        /// BriefLock adds its own mutex on both sides (a sleeping worker took 4-12 us to start a task instead of
        /// 1.6-1.8 us); std::atomic::wait spins and yields the core four times before it sleeps, so `spin = 0` would
        /// not mean "sleep at once", and its notify makes the system call for a thread that is still spinning.
        /// Spinning before sleeping is the `spin` option's job alone.
        class WakeSignal {
        public:
            /// `lock` held on entry and on return; may return without a notify (callers re-check their condition)
            void wait(SchedulerGuard& lock) {
                waiters_.fetch_add(1, std::memory_order_seq_cst);
                const std::uint32_t seen = count_.load(std::memory_order_seq_cst);
                lock.unlock();
                futex(FUTEX_WAIT_PRIVATE, seen);
                waiters_.fetch_sub(1, std::memory_order_relaxed);
                lock.lock();
            }
            void notify_one() { notify(1); }
            void notify_all() { notify(std::numeric_limits<int>::max()); }

        private:
            void notify(int threads) {
                // seq_cst on both sides: either the waiter reads the new count and does not sleep, or this reads
                // its registration and wakes it
                count_.fetch_add(1, std::memory_order_seq_cst);
                if (waiters_.load(std::memory_order_seq_cst) > 0) {
                    futex(FUTEX_WAKE_PRIVATE, static_cast<std::uint32_t>(threads));
                }
            }
            void futex(int op, std::uint32_t value) {
                // the futex word is the atomic's own storage (a lock-free std::atomic<std::uint32_t> is the word)
                syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&count_), op, value, nullptr, nullptr, 0);
            }
            static_assert(std::atomic<std::uint32_t>::is_always_lock_free &&
                          sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t));
            std::atomic<std::uint32_t> count_{0};
            std::atomic<int> waiters_{0};  ///< threads inside wait()
        };

        /// FIFO of tasks kept by value in one growing ring (no allocation per task once warm)
        class TaskQueue {
        public:
            [[nodiscard]] bool empty() const { return size_ == 0; }
            [[nodiscard]] std::size_t size() const { return size_; }
            Task& at(std::size_t i) { return slots_[(head_ + i) & (slots_.size() - 1)]; }

            void push_back(Task&& task) {
                if (size_ == slots_.size()) {
                    grow();
                }
                at(size_) = std::move(task);
                ++size_;
            }
            void push_front(Task&& task) {
                if (size_ == slots_.size()) {
                    grow();
                }
                head_ = (head_ + slots_.size() - 1) & (slots_.size() - 1);
                at(0) = std::move(task);
                ++size_;
            }
            Task take_front() {
                Task out = std::move(at(0));
                head_    = (head_ + 1) & (slots_.size() - 1);
                --size_;
                return out;
            }
            Task take_back() {
                --size_;
                return std::move(at(size_));
            }
            void clear() {
                while (size_ > 0) {
                    take_front();
                }
            }
            void swap(TaskQueue& other) noexcept {
                slots_.swap(other.slots_);
                std::swap(head_, other.head_);
                std::swap(size_, other.size_);
            }

        private:
            void grow() {
                std::vector<Task> bigger(std::max<std::size_t>(16, slots_.size() * 2));
                for (std::size_t i = 0; i < size_; ++i) {
                    bigger[i] = std::move(at(i));
                }
                slots_.swap(bigger);
                head_ = 0;
            }

            std::vector<Task> slots_;  ///< capacity is a power of two
            std::size_t head_ = 0;
            std::size_t size_ = 0;
        };

        /// Group-blocked tasks that pop() stepped over at the front of a band, one FIFO per reaction (the tasks of a
        /// reaction share its groups). All of them are older than whatever is still in the band's queue, so the
        /// oldest one whose groups are free is the band's next task, and no task is taken from inside a queue: a
        /// backlog of blocked tasks costs nothing per take (it used to be stepped over, and moved, on every take)
        struct Parked {
            std::vector<std::pair<const Reaction*, TaskQueue>> by_reaction;  // one entry per grouped reaction
            std::size_t size = 0;

            void push(Task&& task) {
                auto it = std::find_if(
                    by_reaction.begin(), by_reaction.end(), [&](const auto& e) { return e.first == task.reaction; });
                if (it == by_reaction.end()) {
                    by_reaction.emplace_back(task.reaction, TaskQueue{});
                    it = std::prev(by_reaction.end());
                }
                it->second.push_back(std::move(task));
                ++size;
            }
        };

        thread_local Task* current_task    = nullptr;
        thread_local int exception_logging = 0;
    }  // namespace

    Task* Task::current() {
        return current_task;
    }

    void Task::release() noexcept {
        if (counted_ && reaction) {
            reaction->finished_.fetch_add(1, std::memory_order_acq_rel);
        }
        counted_ = false;
    }

    struct PowerPlant::Impl {
        explicit Impl(PowerPlant& plant) : plant(plant) {}

        struct TypeEntry {
            mutable BriefLock mutex;  ///< (one per emit: a std::mutex's locked unlock would wait for the emit's stores)
            std::shared_ptr<const void> latest;
            ReactionListPtr reactions;
        };
        struct Timer {
            std::weak_ptr<Reaction> reaction;  ///< Every timers
            Clock::duration period{};
            bool delay = false;  ///< a delay emit of `emission` (else an Every timer)
            Emission emission;
        };
        using TimerKey = std::pair<Clock::time_point, std::uint64_t>;
        enum class State { INIT, RUNNING, STOPPING, STOPPED };
        struct Extension {
            TypeKey key;
            std::shared_ptr<void> object;
            std::function<void()> stop;
        };

        PowerPlant& plant;

        // data store and type bindings
        mutable std::shared_mutex types_mutex;
        std::unordered_map<TypeKey, std::unique_ptr<TypeEntry>> types;

        // lifecycle reactions
        mutable std::mutex lists_mutex;
        std::array<ReactionListPtr, 3> lifecycle;

        std::vector<std::unique_ptr<Reactor>> reactors;
        mutable std::recursive_mutex extensions_mutex;
        std::vector<Extension> extensions;

        std::atomic<std::uint64_t> next_task{1};
        std::atomic<std::uint64_t> next_reaction{1};

        // scheduler: everything below is guarded by `mutex`. What every enqueue and every batch touch shares the
        // mutex's cache line, so a producer and a worker on two cores pass one line per hand-off, not five
        alignas(64) BriefLock mutex;
        std::size_t queued = 0;
        /// pool tasks queued, written only under the lock (plain stores, no locked instruction) and readable without
        /// it by spinning workers
        std::atomic<long> pool_queued{0};
        void add_pool_queued(long n) {
            pool_queued.store(pool_queued.load(std::memory_order_relaxed) + n, std::memory_order_release);
        }
        int sleepers = 0;  ///< workers in work_cv.wait()
        int waking   = 0;  ///< of those, how many a notify is already waking (each enqueue wakes at most one more)
        std::atomic<unsigned> pool_bands{0};  ///< bit b: pool band b is not empty (written under the lock)
        alignas(64) std::array<TaskQueue, BANDS> pool;
        /// queued pool tasks per band that a whole-band take must not carry off: grouped ones and Idle ones
        std::array<std::size_t, BANDS> special_queued{};
        std::array<TaskQueue, BANDS> main;
        std::array<Parked, BANDS> pool_parked;  ///< per band of `pool` (not counted in special_queued)
        std::array<Parked, BANDS> main_parked;  ///< per band of `main`
        WakeSignal work_cv;
        WakeSignal main_cv;
        std::condition_variable_any timer_cv;  ///< the timer thread's (it needs timed waits)
        std::atomic<bool> dropping{false};     ///< a forced shutdown began: batched tasks not yet run are dropped
        std::unordered_map<TypeKey, int> groups_held;
        int running          = 0;
        int pending_delays   = 0;
        bool work_since_idle = true;
        bool stop_requested  = false;
        bool force_requested = false;
        bool draining        = false;
        State state          = State::INIT;
        bool closed          = false;  ///< the plant is being destroyed: no task may be queued any more
        std::vector<Emission> initialize_queue;
        std::map<TimerKey, Timer> timers;
        std::uint64_t timer_seq = 0;
        std::vector<std::pair<std::weak_ptr<Reaction>, Clock::duration>> unarmed_every;

        // entries are never removed, so a lock-free open-addressing index in front of the map serves every emit
        // (a reader-writer lock costs two atomic updates per emit); types beyond its probe range use the map
        static constexpr std::size_t TYPE_SLOTS = 512;  ///< a power of two
        static constexpr std::size_t TYPE_PROBE = 8;
        struct TypeSlot {
            std::atomic<TypeKey> key{nullptr};
            std::atomic<TypeEntry*> entry{nullptr};  ///< written before key
        };
        std::array<TypeSlot, TYPE_SLOTS> type_slots;
        static std::size_t slot_of(TypeKey type) {
            const auto bits = reinterpret_cast<std::uintptr_t>(type);  // NOLINT: hashing an address
            return static_cast<std::size_t>((bits >> 3U) * 0x9E3779B97F4A7C15ULL >> 40U) & (TYPE_SLOTS - 1);
        }

        TypeEntry* find(TypeKey type) const {
            const std::size_t home = slot_of(type);
            for (std::size_t i = 0; i < TYPE_PROBE; ++i) {
                const TypeSlot& slot = type_slots[(home + i) & (TYPE_SLOTS - 1)];
                const TypeKey key    = slot.key.load(std::memory_order_acquire);
                if (key == type) {
                    return slot.entry.load(std::memory_order_relaxed);
                }
                if (key == nullptr) {
                    break;
                }
            }
            const std::shared_lock lock(types_mutex);
            auto it = types.find(type);
            return it == types.end() ? nullptr : it->second.get();
        }
        TypeEntry& entry(TypeKey type) {
            if (TypeEntry* e = find(type)) {
                return *e;
            }
            const std::unique_lock lock(types_mutex);
            auto& slot = types[type];
            if (!slot) {
                slot = std::make_unique<TypeEntry>();
                // index it (under the lock, so slots are claimed one at a time)
                const std::size_t home = slot_of(type);
                for (std::size_t i = 0; i < TYPE_PROBE; ++i) {
                    TypeSlot& s = type_slots[(home + i) & (TYPE_SLOTS - 1)];
                    if (s.key.load(std::memory_order_relaxed) == nullptr) {
                        s.entry.store(slot.get(), std::memory_order_relaxed);
                        s.key.store(type, std::memory_order_release);
                        break;
                    }
                }
            }
            return *slot;
        }

        ReactionListPtr lifecycle_list(int which) const {
            const std::lock_guard lock(lists_mutex);
            return lifecycle.at(static_cast<std::size_t>(which));
        }

        // ---- task creation ----------------------------------------------------------------------------------

        /// the checks NUClear does on the emitting thread: enabled, Buffer, precondition, get
        bool prepare(Task& task, const std::shared_ptr<Reaction>& r, const Emission* emission) {
            if (!r->bound() || !r->enabled()) {
                return false;
            }
            if (r->buffer_ != std::numeric_limits<std::size_t>::max()) {
                const int before = r->started_.fetch_add(1, std::memory_order_acq_rel);
                if (static_cast<std::size_t>(before - r->finished_.load(std::memory_order_acquire)) >= r->buffer_) {
                    r->started_.fetch_sub(1, std::memory_order_acq_rel);
                    r->stats_.blocked.fetch_add(1, std::memory_order_relaxed);
                    return false;
                }
            } else {
                r->started_.fetch_add(1, std::memory_order_relaxed);
            }
            task.reaction = r.get();
            task.counted_ = true;
            const TaskContext ctx(plant, *r, emission);
            if (r->precondition_ && !r->precondition_(ctx)) {
                return false;
            }
            task.body = r->generate_(ctx);
            if (!task.body) {
                r->stats_.missing_data.fetch_add(1, std::memory_order_relaxed);
                return false;
            }
            task.id       = next_task.fetch_add(1, std::memory_order_relaxed);
            task.cause    = current_task != nullptr ? current_task->id : 0;
            task.priority = r->priority_;
            task.created  = plant.clock_.now();
            r->stats_.created.fetch_add(1, std::memory_order_relaxed);
            return true;
        }

        std::optional<Task> make_task(const std::shared_ptr<Reaction>& r, const Emission* emission) {
            std::optional<Task> task(std::in_place);
            if (!prepare(*task, r, emission)) {
                return std::nullopt;
            }
            return task;
        }

        /// queue a task; refused (false) once shutdown began, except Shutdown's own tasks
        bool enqueue(Task&& task) {
            Task refused;  // destroyed (with its data) after the lock is free
            bool wake_main   = false;
            bool wake_worker = false;
            {
                const std::lock_guard lock(mutex);
                if (closed || ((state == State::STOPPING || state == State::STOPPED) && !task.shutdown_)) {
                    refused = std::move(task);
                } else {
                    const bool on_main     = task.reaction->main_thread_ && plant.options_.mode == Mode::THREADED;
                    auto& queues           = on_main ? main : pool;
                    const std::size_t band = band_of(task.priority);
                    const bool special     = !task.reaction->groups_.empty() || task.idle_;
                    queues.at(band).push_back(std::move(task));
                    ++queued;
                    if (!on_main) {
                        mark_band(band);
                        special_queued.at(band) += special ? 1 : 0;
                        add_pool_queued(1);
                    }
                    wake_main = on_main;
                    // one notify per sleeping worker: without the count, every emit made while a woken worker
                    // is on its way back to the lock would make a futex system call
                    wake_worker = !on_main && sleepers > waking;
                    waking += wake_worker ? 1 : 0;
                }
            }
            // notified only after the lock is free, so the woken thread does not block on it
            if (wake_main) {
                main_cv.notify_one();
            } else if (wake_worker) {
                work_cv.notify_one();
            }
            return refused.reaction == nullptr;
        }

        // ---- running ----------------------------------------------------------------------------------------

        void run_task(Task& task) {
            Task* const previous = current_task;
            current_task         = &task;
            Reaction& r          = *task.reaction;
            const bool stats     = plant.options_.statistics;
            const auto t0        = stats ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
            // a callback that throws is logged with its reactor's name and the plant keeps running
            try {
                if (r.bound()) {
                    task.body(task);
                }
            } catch (const std::exception& e) {
                r.stats_.exceptions.fetch_add(1, std::memory_order_relaxed);
                log_exception(r, e.what());
            } catch (...) {
                r.stats_.exceptions.fetch_add(1, std::memory_order_relaxed);
                log_exception(r, "unknown exception");
            }
            if (stats) {
                const auto ns = static_cast<std::uint64_t>(
                    std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
                        .count());
                r.stats_.total_ns.fetch_add(ns, std::memory_order_relaxed);
                std::uint64_t seen = r.stats_.max_ns.load(std::memory_order_relaxed);
                while (ns > seen && !r.stats_.max_ns.compare_exchange_weak(seen, ns, std::memory_order_relaxed)) {
                }
            }
            r.stats_.runs.fetch_add(1, std::memory_order_relaxed);
            current_task = previous;
        }

        /// an inline task of a reaction in a Sync/Group runs now only if it can hold its groups; otherwise it is
        /// queued and runs when they free up, so an inline emit never breaks a group's concurrency limit
        void run_inline(Task&& task) {
            const Reaction& r = *task.reaction;
            if (r.groups_.empty()) {
                run_task(task);
                return;
            }
            std::unique_lock lock(mutex);
            if (!groups_free(task)) {
                lock.unlock();
                task.shutdown_ = true;  // inline emits are guaranteed during shutdown: this one is only deferred
                enqueue(std::move(task));
                return;
            }
            ++running;
            for (const auto& [key, concurrency] : r.groups_) {
                ++groups_held[key];
            }
            lock.unlock();
            run_task(task);
            lock.lock();
            const bool idle = finish(r);
            lock.unlock();
            if (idle) {
                fire_idle();
            }
        }

        void log_exception(const Reaction& r, const char* what) {
            // a throwing log handler must not recurse forever
            if (exception_logging > 0) {
                return;
            }
            ++exception_logging;
            try {
                plant.emit_log(ERROR, ERROR, r.reactor_name(), "exception in reaction '" + r.label() + "': " + what);
            } catch (...) {
            }
            --exception_logging;
        }

        bool groups_free(const Task& task) const {
            for (const auto& [key, concurrency] : task.reaction->groups_) {
                auto it = groups_held.find(key);
                if (it != groups_held.end() && it->second >= concurrency) {
                    return false;
                }
            }
            return true;
        }

        /// highest band first, FIFO within a band; a task whose groups are full is parked (Parked) and waits there
        std::optional<Task> pop(std::array<TaskQueue, BANDS>& queues, bool use_groups) {
            const bool from_pool = &queues == &pool;
            auto& parked_bands   = from_pool ? pool_parked : main_parked;
            for (std::size_t band = 0; band < BANDS; ++band) {
                TaskQueue& queue = queues.at(band);
                Parked& parked   = parked_bands.at(band);
                if (parked.size > 0) {
                    TaskQueue* oldest = nullptr;
                    for (auto& [reaction, waiting] : parked.by_reaction) {
                        if (!waiting.empty() && (!use_groups || groups_free(waiting.at(0))) &&
                            (oldest == nullptr || waiting.at(0).id < oldest->at(0).id)) {
                            oldest = &waiting;
                        }
                    }
                    if (oldest != nullptr) {
                        --parked.size;
                        return took(oldest->take_front(), band, from_pool, queue.empty() && parked.size == 0);
                    }
                }
                while (!queue.empty()) {
                    if (use_groups && !queue.at(0).reaction->groups_.empty() && !groups_free(queue.at(0))) {
                        if (from_pool) {
                            --special_queued.at(band);  // out of the queue: a whole-band take may swap it again
                        }
                        parked.push(queue.take_front());
                        continue;
                    }
                    Task task = queue.take_front();
                    if (from_pool && (!task.reaction->groups_.empty() || task.idle_)) {
                        --special_queued.at(band);
                    }
                    return took(std::move(task), band, from_pool, queue.empty() && parked.size == 0);
                }
            }
            return std::nullopt;
        }

        /// the bookkeeping of pop() for a task it took out of `band` (lock held)
        std::optional<Task> took(Task task, std::size_t band, bool from_pool, bool band_empty) {
            if (from_pool && band_empty) {
                clear_band(band);
            }
            --queued;
            if (from_pool) {
                add_pool_queued(-1);
            }
            ++running;
            for (const auto& [key, concurrency] : task.reaction->groups_) {
                ++groups_held[key];
            }
            if (!task.idle_) {
                work_since_idle = true;
            }
            return std::optional<Task>(std::move(task));
        }

        /// after a task ran (lock held): release its groups; true when the plant just became idle
        bool finish(const Reaction& reaction) {
            --running;
            if (!reaction.groups_.empty()) {
                for (const auto& [key, concurrency] : reaction.groups_) {
                    --groups_held[key];
                }
                work_cv.notify_all();
                main_cv.notify_all();
            }
            if (state == State::STOPPING) {
                work_cv.notify_all();
                main_cv.notify_all();
            }
            return idle_due();
        }

        /// idle = nothing queued or running and no delay emit pending, after some work (lock held)
        bool idle_due() {
            if (state == State::RUNNING && work_since_idle && queued == 0 && running == 0 && pending_delays == 0) {
                work_since_idle = false;
                return true;
            }
            return false;
        }

        void fire_idle() {
            if (auto list = lifecycle_list(LIFECYCLE_IDLE)) {
                for (const auto& r : *list) {
                    if (auto task = make_task(r, nullptr)) {
                        task->idle_ = true;
                        enqueue(std::move(*task));
                    }
                }
            }
        }

        // the band bits change only under the lock; they are read without it by a worker running a batch
        void mark_band(std::size_t band) {
            const unsigned bit = 1U << band;
            if ((pool_bands.load(std::memory_order_relaxed) & bit) == 0) {
                pool_bands.fetch_or(bit, std::memory_order_release);
            }
        }
        void clear_band(std::size_t band) { pool_bands.fetch_and(~(1U << band), std::memory_order_release); }
        /// a task of a band above `band` is queued (it must run before the rest of a batch of `band`)
        bool higher_queued(std::size_t band) const {
            return (pool_bands.load(std::memory_order_acquire) & ((1U << band) - 1U)) != 0;
        }

        static constexpr std::size_t MAX_BATCH = 32;

        /// after pop() took an ungrouped task of `band` (lock held): the tasks straight behind it, FIFO, into the
        /// worker's own queue `rest`, as long as they need no group, at most a fair share of the band per worker.
        /// With one worker and nothing special queued the whole band is taken by swapping rings (constant time).
        /// One short lock round then serves many tasks, so a producer and a worker on two cores stop passing the
        /// lock back and forth for every message
        void take_more(std::size_t band, TaskQueue& rest) {
            TaskQueue& queue = pool.at(band);
            if (queue.empty()) {
                return;
            }
            if (plant.options_.threads == 1 && special_queued.at(band) == 0) {
                rest.swap(queue);
                work_since_idle = true;  // nothing in it was an Idle task
            } else {
                const auto workers    = static_cast<std::size_t>(std::max(1, plant.options_.threads));
                const std::size_t cap = std::min(MAX_BATCH, queue.size() / workers);
                while (rest.size() < cap && !queue.empty() && queue.at(0).reaction->groups_.empty()) {
                    Task task = queue.take_front();
                    if (task.idle_) {
                        --special_queued.at(band);
                    } else {
                        work_since_idle = true;
                    }
                    rest.push_back(std::move(task));
                }
            }
            if (queue.empty() && pool_parked.at(band).size == 0) {
                clear_band(band);
            }
            const std::size_t more = rest.size();
            queued -= more;
            running += static_cast<int>(more);
            add_pool_queued(-static_cast<long>(more));
        }

        /// run `first` and then `rest` outside the lock (held on entry and on return). A higher-priority task that
        /// arrives in the meantime gets the rest handed back to the front of its band, so priorities hold as if the
        /// tasks had been taken one at a time; a forced shutdown drops what has not run.
        void run_batch(SchedulerGuard& lock, std::size_t band, Task first, TaskQueue& rest) {
            lock.unlock();
            Reaction* const first_reaction = first.reaction;
            run_task(first);
            first           = Task{};  // the data is released outside the lock
            std::size_t ran = 0;
            while (!rest.empty() && !higher_queued(band) && !dropping.load(std::memory_order_relaxed)) {
                Task task = rest.take_front();
                run_task(task);
                ++ran;
            }
            TaskQueue dropped;
            lock.lock();
            // hand back (or drop) what did not run, keeping its order at the front of the band
            const std::size_t left = rest.size();
            if (left > 0) {
                running -= static_cast<int>(left);
                if (dropping.load(std::memory_order_relaxed)) {
                    dropped.swap(rest);
                } else {
                    TaskQueue& queue = pool.at(band);
                    for (std::size_t i = 0; i < left; ++i) {
                        special_queued.at(band) += rest.at(i).idle_ ? 1 : 0;
                    }
                    if (queue.empty()) {
                        queue.swap(rest);
                    } else {
                        while (!rest.empty()) {
                            queue.push_front(rest.take_back());
                        }
                    }
                    queued += left;
                    add_pool_queued(static_cast<long>(left));
                    mark_band(band);
                }
            }
            running -= static_cast<int>(ran);
            // the first task may hold groups; the rest hold none
            const bool idle = finish(*first_reaction);
            if (!dropped.empty() || idle) {
                lock.unlock();
                dropped.clear();
                if (idle) {
                    fire_idle();
                }
                lock.lock();
            }
        }

        void worker_loop() {
            std::unique_lock lock(mutex);
            TaskQueue rest;  // this worker's share of a band, reused
            bool spun = false;
            while (true) {
                if (auto task = pop(pool, true)) {
                    spun                   = false;
                    const std::size_t band = band_of(task->priority);
                    if (task->reaction->groups_.empty()) {
                        take_more(band, rest);
                    }
                    run_batch(lock, band, std::move(*task), rest);
                    continue;
                }
                if (state == State::STOPPING &&
                    std::all_of(pool.begin(), pool.end(), [](const auto& q) { return q.empty(); }) &&
                    std::all_of(pool_parked.begin(), pool_parked.end(), [](const auto& p) { return p.size == 0; })) {
                    main_cv.notify_all();
                    return;
                }
                // spin a little before sleeping: a task that arrives soon starts without a futex wake-up. The queue
                // and state are looked at again under the lock before sleeping (the lock was free during the spin)
                if (!spun && spin_for_work(lock)) {
                    spun = true;
                    continue;
                }
                spun = false;
                ++sleepers;
                work_cv.wait(lock);
                --sleepers;
                waking = std::max(0, waking - 1);
            }
        }

        /// lock held on entry and exit; false when spinning is off (nothing was released), else true once work
        /// appeared or the budget ran out: the caller must look at the queue again either way
        bool spin_for_work(SchedulerGuard& lock) {
            const auto budget = plant.options_.spin;
            if (budget.count() <= 0 || state != State::RUNNING) {
                return false;
            }
            const long blocked = pool_queued.load(std::memory_order_relaxed);  // group-blocked tasks are not new work
            lock.unlock();
            // spin on the CPU, not with yield(): on a loaded machine a yielding worker loses its core for a whole
            // time slice (milliseconds), where a futex wake-up would have brought it back in microseconds
            const auto end = std::chrono::steady_clock::now() + budget;
            bool found     = false;
            while (!found && std::chrono::steady_clock::now() < end) {
                for (int i = 0; i < 8 && !found; ++i) {
                    found = pool_queued.load(std::memory_order_acquire) > blocked;
                    for (int k = 0; k < 8; ++k) {
                        cpu_relax();
                    }
                }
            }
            lock.lock();
            return true;
        }

        /// runs a popped task outside the lock, books it finished, and fires Idle reactions if that made the plant
        /// idle; `lock` is held on entry and on return
        void run_popped(SchedulerGuard& lock, Task task) {
            lock.unlock();
            run_task(task);
            lock.lock();
            const bool idle = finish(*task.reaction);
            lock.unlock();
            task = Task{};
            if (idle) {
                fire_idle();
            }
            lock.lock();
        }

        void main_loop() {
            std::unique_lock lock(mutex);
            while (true) {
                if (auto task = pop(main, true)) {
                    run_popped(lock, std::move(*task));
                    continue;
                }
                if (state == State::STOPPING && queued == 0 && running == 0) {
                    return;
                }
                main_cv.wait(lock);
            }
        }

        /// stepped mode: run everything queued, then Idle reactions when idle, on this thread
        void drain() {
            std::unique_lock lock(mutex);
            if (draining) {
                throw std::logic_error("PowerPlant: run_until_idle/advance_to called from inside a reaction");
            }
            draining = true;
            while (true) {
                if (auto task = pop(pool, false)) {
                    run_popped(lock, std::move(*task));
                    continue;
                }
                const bool idle = idle_due();
                if (!idle) {
                    break;
                }
                lock.unlock();
                fire_idle();
                lock.lock();
            }
            if (state == State::STOPPING && queued == 0) {
                state = State::STOPPED;
                timers.clear();
            }
            draining = false;
        }

        // ---- timers -----------------------------------------------------------------------------------------

        void add_timer(Clock::time_point due, Timer timer) {
            timers.emplace(TimerKey{due, timer_seq++}, std::move(timer));
            timer_cv.notify_all();
        }

        /// take the first timer if it is due at or before `limit` (lock held); an Every timer is re-armed
        std::optional<std::pair<Clock::time_point, Timer>> take_due(Clock::time_point limit) {
            if (timers.empty() || timers.begin()->first.first > limit) {
                return std::nullopt;
            }
            auto node                   = timers.extract(timers.begin());
            const Clock::time_point due = node.key().first;
            Timer timer                 = std::move(node.mapped());
            if (!timer.delay) {
                auto r = timer.reaction.lock();
                if (!r || !r->bound()) {
                    return std::pair{due, Timer{}};
                }
                add_timer(due + timer.period, timer);
            }
            return std::pair{due, std::move(timer)};
        }

        /// run one due timer (lock not held)
        void fire(Timer& timer) {
            if (timer.delay) {
                plant.emit_erased(Scope::LOCAL, timer.emission);
                bool idle = false;
                {
                    const std::lock_guard lock(mutex);
                    --pending_delays;
                    idle = idle_due();
                }
                if (idle) {
                    fire_idle();
                }
            } else if (auto r = timer.reaction.lock()) {
                if (auto task = make_task(r, nullptr)) {
                    enqueue(std::move(*task));
                }
            }
        }

        void timer_loop() {
            std::unique_lock lock(mutex);
            while (state == State::RUNNING) {
                if (timers.empty()) {
                    timer_cv.wait(lock);
                    continue;
                }
                const auto wait = plant.clock_.real_until(timers.begin()->first.first);
                if (!wait) {
                    timer_cv.wait(lock);
                    continue;
                }
                if (wait->count() > 0) {
                    timer_cv.wait_for(lock, *wait);
                    continue;
                }
                auto due = take_due(timers.begin()->first.first);
                lock.unlock();
                if (due) {
                    fire(due->second);
                }
                lock.lock();
            }
        }

        void arm_every() {
            const auto now = plant.clock_.now();
            for (auto& [reaction, period] : unarmed_every) {
                add_timer(now + period, Timer{reaction, period, false, {}});
            }
            unarmed_every.clear();
        }
    };

    // ---- PowerPlant -------------------------------------------------------------------------------------------

    PowerPlant::PowerPlant(Options options)
        : options_(options),
          clock_(options.mode == Mode::STEPPED ? Clock::Source::SIMULATED : options.clock, options.start_time),
          impl_(std::make_unique<Impl>(*this)) {
        if (options_.threads < 1) {
            throw std::invalid_argument("PowerPlant: threads must be at least 1, got " +
                                        std::to_string(options_.threads));
        }
    }

    PowerPlant::~PowerPlant() {
        // services first stop their threads, then reactors go (their unbind hooks may still use services)
        std::vector<Impl::Extension> extensions;
        {
            const std::lock_guard lock(impl_->extensions_mutex);
            extensions = impl_->extensions;
        }
        for (auto& e : extensions) {
            if (e.stop) {
                e.stop();
            }
        }
        // tasks point at their reactions without owning them: drop every queued task (and refuse new ones, which
        // an unbind hook might try to make) before the reactors and their reactions go
        {
            const std::lock_guard lock(impl_->mutex);
            impl_->closed = true;
            for (auto& q : impl_->pool) {
                q.clear();
            }
            for (auto& q : impl_->main) {
                q.clear();
            }
            for (auto* bands : {&impl_->pool_parked, &impl_->main_parked}) {
                for (auto& parked : *bands) {
                    parked = Parked{};
                }
            }
            impl_->timers.clear();
        }
        while (!impl_->reactors.empty()) {
            impl_->reactors.pop_back();
        }
        extensions.clear();
        {
            const std::lock_guard lock(impl_->extensions_mutex);
            while (!impl_->extensions.empty()) {
                impl_->extensions.pop_back();
            }
        }
    }

    void PowerPlant::add_reactor(std::unique_ptr<Reactor> reactor) {
        impl_->reactors.push_back(std::move(reactor));
    }

    std::shared_ptr<Reaction> PowerPlant::make_reaction(Reactor* reactor, std::string label, std::string reactor_name) {
        return std::make_shared<Reaction>(
            *this, reactor, impl_->next_reaction.fetch_add(1), std::move(label), std::move(reactor_name));
    }

    void PowerPlant::start() {
        Impl& s = *impl_;
        {
            const std::lock_guard lock(s.mutex);
            if (s.state != Impl::State::INIT) {
                throw std::logic_error("PowerPlant::start: already started");
            }
            s.state = Impl::State::RUNNING;
        }

        // initialize-scope emits, then Startup inline on this thread before any queued task runs
        std::vector<Emission> initial;
        {
            const std::lock_guard lock(s.mutex);
            initial.swap(s.initialize_queue);
        }
        for (auto& e : initial) {
            emit_erased(Scope::LOCAL, std::move(e));
        }
        if (auto list = s.lifecycle_list(LIFECYCLE_STARTUP)) {
            for (const auto& r : *list) {
                Task task;
                if (s.prepare(task, r, nullptr)) {
                    s.run_task(task);
                }
            }
        }
        bool stop_now = false;
        bool force    = false;
        {
            const std::lock_guard lock(s.mutex);
            s.arm_every();
            stop_now = s.stop_requested;
            force    = s.force_requested;
        }
        if (stop_now) {
            shutdown(force);
        }

        if (options_.mode == Mode::STEPPED) {
            s.drain();
            return;
        }

        // threaded: workers and the timer thread; this thread serves MainThread tasks until shutdown completes
        clock_.set_listener([&s] {
            const std::lock_guard lock(s.mutex);
            s.timer_cv.notify_all();
        });
        std::vector<std::thread> workers;
        workers.reserve(static_cast<std::size_t>(options_.threads));
        for (int i = 0; i < options_.threads; ++i) {
            workers.emplace_back([&s] { s.worker_loop(); });
        }
        std::thread timer([&s] { s.timer_loop(); });
        {
            // nothing may have happened at all: let Idle reactions see the plant idle once
            bool idle = false;
            {
                const std::lock_guard lock(s.mutex);
                idle = s.idle_due();
            }
            if (idle) {
                s.fire_idle();
            }
        }
        s.main_loop();
        for (auto& w : workers) {
            w.join();
        }
        {
            const std::lock_guard lock(s.mutex);
            s.timer_cv.notify_all();
        }
        timer.join();
        clock_.set_listener(nullptr);
        const std::lock_guard lock(s.mutex);
        s.state = Impl::State::STOPPED;
        s.timers.clear();
    }

    void PowerPlant::shutdown(bool force) {
        Impl& s = *impl_;
        {
            const std::lock_guard lock(s.mutex);
            if (s.state == Impl::State::INIT) {
                s.stop_requested  = true;
                s.force_requested = s.force_requested || force;
                return;
            }
            if (s.state == Impl::State::STOPPED) {
                return;
            }
        }

        // Shutdown tasks are made before the state flips so none can be refused or missed by a worker leaving
        std::vector<Task> shutdown_tasks;
        bool first = false;
        {
            const std::lock_guard lock(s.mutex);
            first = s.state == Impl::State::RUNNING;
        }
        if (first) {
            if (auto list = s.lifecycle_list(LIFECYCLE_SHUTDOWN)) {
                for (const auto& r : *list) {
                    if (auto task = s.make_task(r, nullptr)) {
                        task->shutdown_ = true;
                        shutdown_tasks.push_back(std::move(*task));
                    }
                }
            }
        }
        std::vector<Task> dropped;
        {
            const std::lock_guard lock(s.mutex);
            if (s.state == Impl::State::RUNNING) {
                s.state = Impl::State::STOPPING;
            } else {
                shutdown_tasks.clear();
            }
            if (force) {
                s.dropping.store(true, std::memory_order_relaxed);
                const auto drop = [&](TaskQueue& q, bool from_pool) {
                    s.queued -= q.size();
                    if (from_pool) {
                        s.add_pool_queued(-static_cast<long>(q.size()));
                    }
                    while (!q.empty()) {
                        dropped.push_back(q.take_front());
                    }
                };
                for (const bool from_pool : {true, false}) {
                    for (std::size_t band = 0; band < BANDS; ++band) {
                        drop((from_pool ? s.pool : s.main).at(band), from_pool);
                        Parked& parked = (from_pool ? s.pool_parked : s.main_parked).at(band);
                        for (auto& [reaction, waiting] : parked.by_reaction) {
                            drop(waiting, from_pool);
                        }
                        parked.size = 0;
                    }
                }
                s.pool_bands.store(0, std::memory_order_release);
                s.special_queued.fill(0);
            }
            s.pending_delays = 0;
            s.timers.clear();
            s.work_cv.notify_all();
            s.main_cv.notify_all();
            s.timer_cv.notify_all();
        }
        dropped.clear();
        for (auto& task : shutdown_tasks) {
            s.enqueue(std::move(task));
        }
        if (options_.mode == Mode::STEPPED && Task::current() == nullptr) {
            bool already = false;
            {
                const std::lock_guard lock(s.mutex);
                already = s.draining;
            }
            if (!already) {
                s.drain();
            }
        }
    }

    bool PowerPlant::running() const {
        const std::lock_guard lock(impl_->mutex);
        return impl_->state == Impl::State::RUNNING || impl_->state == Impl::State::STOPPING;
    }

    bool PowerPlant::shutting_down() const {
        const std::lock_guard lock(impl_->mutex);
        return impl_->stop_requested || impl_->state == Impl::State::STOPPING || impl_->state == Impl::State::STOPPED;
    }

    void PowerPlant::run_until_idle() {
        if (options_.mode != Mode::STEPPED) {
            throw std::logic_error("PowerPlant::run_until_idle: only in STEPPED mode");
        }
        impl_->drain();
    }

    void PowerPlant::advance_to(Clock::time_point t) {
        if (options_.mode != Mode::STEPPED) {
            throw std::logic_error("PowerPlant::advance_to: only in STEPPED mode (a threaded plant follows its clock)");
        }
        Impl& s = *impl_;
        {
            const std::lock_guard lock(s.mutex);
            if (s.state == Impl::State::INIT) {
                throw std::logic_error("PowerPlant::advance_to: call start() first");
            }
            if (s.state != Impl::State::RUNNING) {
                return;  // after shutdown time no longer moves (documented)
            }
        }
        s.drain();
        // timers in time order (bind order on ties), each followed by everything it causes
        while (true) {
            std::optional<std::pair<Clock::time_point, Impl::Timer>> due;
            {
                const std::lock_guard lock(s.mutex);
                if (s.state != Impl::State::RUNNING) {
                    return;
                }
                due = s.take_due(t);
            }
            if (!due) {
                break;
            }
            if (due->first > clock_.now()) {
                clock_.set(due->first);
            }
            s.fire(due->second);
            s.drain();
        }
        if (t > clock_.now()) {
            clock_.set(t);
        }
        s.drain();
    }

    std::optional<Clock::time_point> PowerPlant::next_timer() const {
        const std::lock_guard lock(impl_->mutex);
        if (impl_->timers.empty()) {
            return std::nullopt;
        }
        return impl_->timers.begin()->first.first;
    }

    void PowerPlant::time_travel(const TimeTravel& travel) {
        Impl& s                  = *impl_;
        Clock::time_point target = travel.target;
        {
            const std::lock_guard lock(s.mutex);
            const auto now = clock_.now();
            switch (travel.action) {
                case TimeTravel::Action::RELATIVE: {
                    // every pending timer keeps its offset from now
                    const auto offset = travel.target - now;
                    std::map<Impl::TimerKey, Impl::Timer> moved;
                    for (auto& [key, timer] : s.timers) {
                        moved.emplace(Impl::TimerKey{key.first + offset, key.second}, std::move(timer));
                    }
                    s.timers.swap(moved);
                    break;
                }
                case TimeTravel::Action::ABSOLUTE:
                    break;
                case TimeTravel::Action::NEAREST:
                    if (!s.timers.empty()) {
                        target = std::min(target, s.timers.begin()->first.first);
                    }
                    break;
            }
        }
        clock_.set(target);
        clock_.set_rtf(travel.rtf);
    }

    void PowerPlant::emit_erased(Scope scope, Emission emission) {
        Impl& s = *impl_;
        if (scope == Scope::INITIALIZE) {
            const std::lock_guard lock(s.mutex);
            if (s.state == Impl::State::INIT) {
                s.initialize_queue.push_back(std::move(emission));
                return;
            }
        }
        Impl::TypeEntry& entry = s.entry(emission.type);
        ReactionListPtr list;
        std::shared_ptr<const void> previous;  // released outside the lock
        {
            // a queued emit stores its value as it takes the reaction list (one lock round); an inline one stores
            // it after its tasks ran, so they still see the previous value in the store
            const std::lock_guard lock(entry.mutex);
            list = entry.reactions;
            if (scope != Scope::INLINE) {
                previous     = std::move(entry.latest);
                entry.latest = emission.data;
            }
        }
        // tasks see the emitted value (bound from the emission, not the store)
        if (list) {
            if (scope == Scope::INLINE) {
                for (const auto& r : *list) {
                    Task task;
                    if (s.prepare(task, r, &emission)) {
                        s.run_inline(std::move(task));
                    }
                }
            } else {
                for (const auto& r : *list) {
                    if (auto task = s.make_task(r, &emission)) {
                        s.enqueue(std::move(*task));
                    }
                }
            }
        }
        if (scope == Scope::INLINE) {
            const std::lock_guard lock(entry.mutex);
            previous     = std::move(entry.latest);
            entry.latest = std::move(emission.data);
        }
    }

    void PowerPlant::emit_delayed(Emission emission, Clock::time_point when) {
        Impl& s = *impl_;
        const std::lock_guard lock(s.mutex);
        if (s.state == Impl::State::STOPPING || s.state == Impl::State::STOPPED) {
            return;
        }
        ++s.pending_delays;
        s.add_timer(when, Impl::Timer{{}, {}, true, std::move(emission)});
    }

    std::shared_ptr<const void> PowerPlant::latest(TypeKey type) const {
        const Impl::TypeEntry* entry = impl_->find(type);
        if (entry == nullptr) {
            return nullptr;
        }
        const std::lock_guard lock(entry->mutex);
        return entry->latest;
    }

    std::vector<std::shared_ptr<Reaction>> PowerPlant::reactions_on(TypeKey type) const {
        const Impl::TypeEntry* entry = impl_->find(type);
        if (entry == nullptr) {
            return {};
        }
        const std::lock_guard lock(entry->mutex);
        return entry->reactions ? *entry->reactions : std::vector<std::shared_ptr<Reaction>>{};
    }

    void PowerPlant::emit_log(LogLevel level, LogLevel display_level, std::string reactor, std::string text) {
        auto message           = std::make_unique<LogMessage>();
        message->level         = level;
        message->display_level = display_level;
        message->reactor       = std::move(reactor);
        message->text          = std::move(text);
        message->time          = clock_.now();
        if (const Task* task = Task::current()) {
            message->task_id  = task->id;
            message->reaction = task->reaction->label();
        }
        emit<Scope::INLINE>(std::move(message));
    }

    bool PowerPlant::schedule(Reaction& reaction, const Emission& emission, bool run_inline) {
        const std::shared_ptr<Reaction> r = reaction.shared_from_this();
        if (run_inline) {
            Task task;
            if (!impl_->prepare(task, r, &emission)) {
                return false;
            }
            impl_->run_inline(std::move(task));
            return true;
        }
        auto task = impl_->make_task(r, &emission);
        return task && impl_->enqueue(std::move(*task));
    }

    void PowerPlant::add_extension(TypeKey key, std::shared_ptr<void> object, std::function<void()> stop) {
        impl_->extensions.push_back(Impl::Extension{key, std::move(object), std::move(stop)});
    }

    void* PowerPlant::find_extension(TypeKey key) const {
        for (const auto& e : impl_->extensions) {
            if (e.key == key) {
                return e.object.get();
            }
        }
        return nullptr;
    }

    std::recursive_mutex& PowerPlant::extension_mutex() const {
        return impl_->extensions_mutex;
    }

    // ---- binding ----------------------------------------------------------------------------------------------

    void PowerPlant::bind_trigger(const std::shared_ptr<Reaction>& reaction, TypeKey type) {
        Impl::TypeEntry& entry = impl_->entry(type);
        const std::lock_guard lock(entry.mutex);
        entry.reactions = with_added(entry.reactions, reaction);
    }

    void PowerPlant::bind_every(const std::shared_ptr<Reaction>& reaction, Clock::duration period) {
        if (period <= Clock::duration::zero()) {
            throw std::invalid_argument("Every: the period of reaction '" + reaction->label() + "' must be positive");
        }
        Impl& s = *impl_;
        const std::lock_guard lock(s.mutex);
        if (s.state == Impl::State::INIT) {
            s.unarmed_every.emplace_back(reaction, period);
        } else if (s.state == Impl::State::RUNNING) {
            s.add_timer(clock_.now() + period, Impl::Timer{reaction, period, false, {}});
        }
    }

    void PowerPlant::bind_lifecycle(const std::shared_ptr<Reaction>& reaction, int which) {
        const std::lock_guard lock(impl_->lists_mutex);
        auto& list = impl_->lifecycle.at(static_cast<std::size_t>(which));
        list       = with_added(list, reaction);
    }

    void PowerPlant::unbind(Reaction& reaction) {
        for (TypeKey type : reaction.triggers_) {
            if (Impl::TypeEntry* entry = impl_->find(type)) {
                const std::lock_guard lock(entry->mutex);
                entry->reactions = with_removed(entry->reactions, &reaction);
            }
        }
        const std::lock_guard lock(impl_->lists_mutex);
        for (auto& list : impl_->lifecycle) {
            list = with_removed(list, &reaction);
        }
        // Every timers notice the unbind when they next fire
    }

    // ---- Reaction, BindContext, ReactionHandle ------------------------------------------------------------------

    Reaction::Reaction(
        PowerPlant& plant, Reactor* reactor, std::uint64_t id, std::string label, std::string reactor_name)
        : plant_(plant), reactor_(reactor), id_(id), label_(std::move(label)), reactor_name_(std::move(reactor_name)) {}

    Reaction::~Reaction() = default;

    void Reaction::enable(bool on) {
        // only a real change reaches the hooks; the hook list is fixed once bound, so it is read without a lock
        if (enabled_.exchange(on, std::memory_order_acq_rel) == on || !bound()) {
            return;
        }
        for (auto& f : enable_hooks_) {
            f(*this, on);
        }
    }

    void Reaction::unbind() {
        if (!bound_.exchange(false, std::memory_order_acq_rel)) {
            return;
        }
        plant_.unbind(*this);
        std::vector<std::function<void(Reaction&)>> unbinders;
        {
            const std::lock_guard lock(unbind_mutex_);
            unbinders.swap(unbinders_);
        }
        for (auto& f : unbinders) {
            f(*this);
        }
    }

    void BindContext::trigger_on(TypeKey type) {
        triggers_.push_back(type);
    }
    void BindContext::every(Clock::duration period) {
        periods_.push_back(period);
    }
    void BindContext::on_startup() {
        lifecycle_.push_back(LIFECYCLE_STARTUP);
    }
    void BindContext::on_shutdown() {
        lifecycle_.push_back(LIFECYCLE_SHUTDOWN);
    }
    void BindContext::on_idle() {
        lifecycle_.push_back(LIFECYCLE_IDLE);
    }
    void BindContext::set_priority(int p) {
        reaction.priority_ = priority_set_ ? std::max(reaction.priority_, p) : p;
        priority_set_      = true;
    }
    void BindContext::set_main_thread() {
        reaction.main_thread_ = true;
    }
    void BindContext::add_group(TypeKey key, int concurrency) {
        if (concurrency < 1) {
            throw std::invalid_argument("Group: concurrency of reaction '" + reaction.label() + "' must be at least 1");
        }
        for (const auto& g : reaction.groups_) {
            if (g.first == key) {
                return;
            }
        }
        reaction.groups_.emplace_back(key, concurrency);
    }
    void BindContext::set_buffer(std::size_t n) {
        reaction.buffer_ = std::min(reaction.buffer_, n);
    }

    void BindContext::commit() {
        const std::shared_ptr<Reaction> self = reaction.shared_from_this();
        for (TypeKey type : triggers_) {
            if (std::find(reaction.triggers_.begin(), reaction.triggers_.end(), type) == reaction.triggers_.end()) {
                reaction.triggers_.push_back(type);
                plant.bind_trigger(self, type);
            }
        }
        for (auto period : periods_) {
            plant.bind_every(self, period);
        }
        for (int which : lifecycle_) {
            plant.bind_lifecycle(self, which);
        }
        for (auto& f : after_) {
            f(reaction);
        }
    }

    void ReactionHandle::enable(bool on) const {
        if (auto r = reaction_.lock()) {
            r->enable(on);
        }
    }
    bool ReactionHandle::enabled() const {
        auto r = reaction_.lock();
        return r && r->enabled();
    }
    void ReactionHandle::unbind() const {
        if (auto r = reaction_.lock()) {
            r->unbind();
        }
    }
    ReactionHandle::operator bool() const {
        auto r = reaction_.lock();
        return r && r->bound();
    }

}  // namespace kestrel
