// SPDX-License-Identifier: MIT
// PowerPlant::Impl: the plant's state (store, scheduler, timers, reactors, services) and the scheduler's steps.
//
// The scheduler's functions are in Scheduler.cpp; the plant's API that drives them is in PowerPlant.cpp.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "BriefLock.hpp"
#include "DataStore.hpp"
#include "Lifecycle.hpp"
#include "ParkedTasks.hpp"
#include "TaskQueue.hpp"
#include "TimerQueue.hpp"
#include "WakeSignal.hpp"
#include "kestrel/framework/PowerPlant.hpp"
#include "kestrel/framework/Reactor.hpp"

namespace kestrel {

    namespace detail {
        /// Queue bands: one per priority level (>=1000, >=750, >=500, >=250, below), highest first.
        inline constexpr std::size_t BANDS = 5;
        using SchedulerGuard               = std::unique_lock<BriefLock>;
    }  // namespace detail

    struct PowerPlant::Impl {
        explicit Impl(PowerPlant& plant) : plant(plant) {}

        enum class State { INIT, RUNNING, STOPPING, STOPPED };
        struct Extension {
            TypeKey key;
            std::shared_ptr<void> object;
            std::function<void()> stop;
        };
        using Queues = std::array<detail::TaskQueue, detail::BANDS>;

        PowerPlant& plant;

        // data store and type bindings
        detail::DataStore store;

        // lifecycle reactions
        mutable std::mutex lists_mutex;
        std::array<detail::ReactionListPtr, detail::LIFECYCLES> lifecycle;

        std::vector<std::unique_ptr<Reactor>> reactors;
        mutable std::recursive_mutex extensions_mutex;
        std::vector<Extension> extensions;

        std::atomic<std::uint64_t> next_task{1};
        std::atomic<std::uint64_t> next_reaction{1};

        // scheduler: everything below is guarded by `mutex`. What every enqueue and every batch touch shares the
        // mutex's cache line, so a producer and a worker on two cores pass one line per hand-off, not five
        alignas(64) detail::BriefLock mutex;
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
        alignas(64) Queues pool;
        /// queued pool tasks per band that a whole-band take must not carry off: grouped ones and Idle ones
        std::array<std::size_t, detail::BANDS> special_queued{};
        Queues main;
        std::array<detail::ParkedTasks, detail::BANDS> pool_parked;  ///< per band of `pool` (not in special_queued)
        std::array<detail::ParkedTasks, detail::BANDS> main_parked;  ///< per band of `main`
        detail::WakeSignal work_cv;
        detail::WakeSignal main_cv;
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
        detail::TimerQueue timers;
        std::vector<std::pair<std::weak_ptr<Reaction>, Clock::duration>> unarmed_every;

        detail::ReactionListPtr lifecycle_list(int which) const {
            const std::lock_guard lock(lists_mutex);
            return lifecycle.at(static_cast<std::size_t>(which));
        }

        // ---- task creation (Scheduler.cpp) ------------------------------------------------------------------

        /// the checks NUClear does on the emitting thread: enabled, Buffer, precondition, get
        bool prepare(Task& task, const std::shared_ptr<Reaction>& r, const Emission* emission);
        std::optional<Task> make_task(const std::shared_ptr<Reaction>& r, const Emission* emission) {
            std::optional<Task> task(std::in_place);
            if (!prepare(*task, r, emission)) {
                return std::nullopt;
            }
            return task;
        }
        /// queue a task; refused (false) once shutdown began, except Shutdown's own tasks
        bool enqueue(Task&& task);

        // ---- running (Scheduler.cpp) ------------------------------------------------------------------------

        void run_task(Task& task);
        /// an inline task of a reaction in a Sync/Group runs now only if it can hold its groups; otherwise it is
        /// queued and runs when they free up, so an inline emit never breaks a group's concurrency limit
        void run_inline(Task&& task);
        void log_exception(const Reaction& r, const char* what);

        bool groups_free(const Task& task) const {
            for (const auto& [key, concurrency] : task.reaction->groups_) {
                auto it = groups_held.find(key);
                if (it != groups_held.end() && it->second >= concurrency) {
                    return false;
                }
            }
            return true;
        }
        /// highest band first, FIFO within a band; a task whose groups are full is parked (ParkedTasks) and waits
        /// there
        std::optional<Task> pop(Queues& queues, bool use_groups);
        /// the bookkeeping of pop() for a task it took out of `band` (lock held)
        std::optional<Task> took(Task task, std::size_t band, bool from_pool, bool band_empty);
        /// after a task ran (lock held): release its groups; true when the plant just became idle
        bool finish(const Reaction& reaction);

        /// idle = nothing queued or running and no delay emit pending, after some work (lock held)
        bool idle_due() {
            if (state == State::RUNNING && work_since_idle && queued == 0 && running == 0 && pending_delays == 0) {
                work_since_idle = false;
                return true;
            }
            return false;
        }
        void fire_idle();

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
        void take_more(std::size_t band, detail::TaskQueue& rest);
        /// run `first` and then `rest` outside the lock (held on entry and on return). A higher-priority task that
        /// arrives in the meantime gets the rest handed back to the front of its band, so priorities hold as if the
        /// tasks had been taken one at a time; a forced shutdown drops what has not run.
        void run_batch(detail::SchedulerGuard& lock, std::size_t band, Task first, detail::TaskQueue& rest);
        void worker_loop();
        /// lock held on entry and exit; false when spinning is off (nothing was released), else true once work
        /// appeared or the budget ran out: the caller must look at the queue again either way
        bool spin_for_work(detail::SchedulerGuard& lock);
        /// runs a popped task outside the lock, books it finished, and fires Idle reactions if that made the plant
        /// idle; `lock` is held on entry and on return
        void run_popped(detail::SchedulerGuard& lock, Task task);
        void main_loop();
        /// stepped mode: run everything queued, then Idle reactions when idle, on this thread
        void drain();

        // ---- timers (Scheduler.cpp) -------------------------------------------------------------------------

        /// arm a timer (lock held) and tell the timer thread
        void add_timer(Clock::time_point due, detail::Timer timer);
        /// run one due timer (lock not held)
        void fire(detail::Timer& timer);
        void timer_loop();
        /// arm the Every timers bound before start, one period from now (lock held)
        void arm_every();
    };

}  // namespace kestrel
