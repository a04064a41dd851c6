// SPDX-License-Identifier: MIT
// The scheduler (PowerPlant::Impl, declared in PowerPlantImpl.hpp): making tasks, queueing them by priority band,
// parking group-blocked ones, running them on workers, the main thread or the stepping thread, Idle, and timers.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "PowerPlantImpl.hpp"

namespace kestrel {

    using detail::BANDS;
    using detail::LIFECYCLE_IDLE;
    using detail::ParkedTasks;
    using detail::SchedulerGuard;
    using detail::TaskQueue;
    using detail::Timer;

    namespace {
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

    // ---- task creation ----------------------------------------------------------------------------------------

    bool PowerPlant::Impl::prepare(Task& task, const std::shared_ptr<Reaction>& r, const Emission* emission) {
        if (!r->bound() || !r->enabled()) {
            return false;
        }
        // a Buffer<N> slot is taken here and given back when the task is destroyed (Task::release)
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

    bool PowerPlant::Impl::enqueue(Task&& task) {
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
                // one notify per sleeping worker: without the count, every emit made while a woken worker is on
                // its way back to the lock would make a futex system call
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

    // ---- running ----------------------------------------------------------------------------------------------

    void PowerPlant::Impl::run_task(Task& task) {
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
        // the longest run is kept with a compare-exchange: several workers may finish tasks of one reaction
        if (stats) {
            const auto ns = static_cast<std::uint64_t>(
                std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
            r.stats_.total_ns.fetch_add(ns, std::memory_order_relaxed);
            std::uint64_t seen = r.stats_.max_ns.load(std::memory_order_relaxed);
            while (ns > seen && !r.stats_.max_ns.compare_exchange_weak(seen, ns, std::memory_order_relaxed)) {
            }
        }
        r.stats_.runs.fetch_add(1, std::memory_order_relaxed);
        current_task = previous;
    }

    void PowerPlant::Impl::run_inline(Task&& task) {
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
        // hold the groups like a popped task would, so queued tasks of the group wait for this one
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

    void PowerPlant::Impl::log_exception(const Reaction& r, const char* what) {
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

    std::optional<Task> PowerPlant::Impl::pop(Queues& queues, bool use_groups) {
        const bool from_pool = &queues == &pool;
        auto& parked_bands   = from_pool ? pool_parked : main_parked;
        for (std::size_t band = 0; band < BANDS; ++band) {
            TaskQueue& queue    = queues.at(band);
            ParkedTasks& parked = parked_bands.at(band);
            // parked tasks are older than the queue's: the oldest one whose groups are free goes first
            if (parked.size() > 0) {
                TaskQueue* oldest =
                    parked.oldest([&](const Task& waiting) { return !use_groups || groups_free(waiting); });
                if (oldest != nullptr) {
                    Task task = parked.take_front(*oldest);
                    return took(std::move(task), band, from_pool, queue.empty() && parked.size() == 0);
                }
            }
            // then the queue, parking the tasks at its front whose groups are full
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
                return took(std::move(task), band, from_pool, queue.empty() && parked.size() == 0);
            }
        }
        return std::nullopt;
    }

    std::optional<Task> PowerPlant::Impl::took(Task task, std::size_t band, bool from_pool, bool band_empty) {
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

    bool PowerPlant::Impl::finish(const Reaction& reaction) {
        --running;
        // a freed group may let a parked task run on any thread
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

    void PowerPlant::Impl::fire_idle() {
        if (auto list = lifecycle_list(LIFECYCLE_IDLE)) {
            for (const auto& r : *list) {
                if (auto task = make_task(r, nullptr)) {
                    task->idle_ = true;
                    enqueue(std::move(*task));
                }
            }
        }
    }

    void PowerPlant::Impl::take_more(std::size_t band, TaskQueue& rest) {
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
        if (queue.empty() && pool_parked.at(band).size() == 0) {
            clear_band(band);
        }
        // the batch counts as running from now: it left the queue
        const std::size_t more = rest.size();
        queued -= more;
        running += static_cast<int>(more);
        add_pool_queued(-static_cast<long>(more));
    }

    void PowerPlant::Impl::run_batch(SchedulerGuard& lock, std::size_t band, Task first, TaskQueue& rest) {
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

    void PowerPlant::Impl::worker_loop() {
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
                std::all_of(pool_parked.begin(), pool_parked.end(), [](const auto& p) { return p.size() == 0; })) {
                main_cv.notify_all();
                return;
            }
            // spin a little before sleeping: a task that arrives soon starts without a futex wake-up. The queue and
            // state are looked at again under the lock before sleeping (the lock was free during the spin)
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

    bool PowerPlant::Impl::spin_for_work(SchedulerGuard& lock) {
        const auto budget = plant.options_.spin;
        if (budget.count() <= 0 || state != State::RUNNING) {
            return false;
        }
        const long blocked = pool_queued.load(std::memory_order_relaxed);  // group-blocked tasks are not new work
        lock.unlock();
        // spin on the CPU, not with yield(): on a loaded machine a yielding worker loses its core for a whole time
        // slice (milliseconds), where a futex wake-up would have brought it back in microseconds
        const auto end = std::chrono::steady_clock::now() + budget;
        bool found     = false;
        while (!found && std::chrono::steady_clock::now() < end) {
            for (int i = 0; i < 8 && !found; ++i) {
                found = pool_queued.load(std::memory_order_acquire) > blocked;
                for (int k = 0; k < 8; ++k) {
                    detail::cpu_relax();
                }
            }
        }
        lock.lock();
        return true;
    }

    void PowerPlant::Impl::run_popped(SchedulerGuard& lock, Task task) {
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

    void PowerPlant::Impl::main_loop() {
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

    void PowerPlant::Impl::drain() {
        std::unique_lock lock(mutex);
        if (draining) {
            throw std::logic_error("PowerPlant: run_until_idle/advance_to called from inside a reaction");
        }
        draining = true;
        // one task at a time in priority-then-FIFO order; groups never block on one thread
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

    // ---- timers -----------------------------------------------------------------------------------------------

    void PowerPlant::Impl::add_timer(Clock::time_point due, Timer timer) {
        timers.add(due, std::move(timer));
        timer_cv.notify_all();
    }

    void PowerPlant::Impl::fire(Timer& timer) {
        // a delay emit is a LOCAL emit now; it stops keeping the plant busy once its tasks are queued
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

    void PowerPlant::Impl::timer_loop() {
        std::unique_lock lock(mutex);
        // sleep until the first timer is due on the plant clock (a paused clock: until something changes)
        while (state == State::RUNNING) {
            const auto next = timers.next_due();
            if (!next) {
                timer_cv.wait(lock);
                continue;
            }
            const auto wait = plant.clock_.real_until(*next);
            if (!wait) {
                timer_cv.wait(lock);
                continue;
            }
            if (wait->count() > 0) {
                timer_cv.wait_for(lock, *wait);
                continue;
            }
            auto due = timers.take_due(*next);
            lock.unlock();
            if (due) {
                fire(due->second);
            }
            lock.lock();
        }
    }

    void PowerPlant::Impl::arm_every() {
        const auto now = plant.clock_.now();
        for (auto& [reaction, period] : unarmed_every) {
            add_timer(now + period, Timer{reaction, period, false, {}});
        }
        unarmed_every.clear();
    }

}  // namespace kestrel
