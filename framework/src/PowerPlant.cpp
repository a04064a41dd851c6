// SPDX-License-Identifier: MIT
// PowerPlant's API: construction and teardown, start and shutdown, stepping and time travel, emits and the store,
// per-plant services, and binding reactions to types, timers and the lifecycle. The state it drives is
// PowerPlant::Impl (PowerPlantImpl.hpp), whose scheduler is in Scheduler.cpp.
#include "kestrel/framework/PowerPlant.hpp"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <cxxabi.h>

#include "PowerPlantImpl.hpp"
#include "kestrel/framework/Reactor.hpp"

namespace kestrel {

    using detail::BANDS;
    using detail::DataStore;
    using detail::LIFECYCLE_SHUTDOWN;
    using detail::LIFECYCLE_STARTUP;
    using detail::TaskQueue;
    using detail::Timer;
    using detail::TimerQueue;
    using detail::with_added;
    using detail::with_removed;

    std::string demangle(const char* mangled) {
        int status = 0;
        char* name = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
        std::string out(status == 0 && name != nullptr ? name : mangled);
        std::free(name);  // NOLINT(cppcoreguidelines-no-malloc): the ABI allocates with malloc
        return out;
    }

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
                    parked.clear();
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
                // parked tasks still count as queued, like the tasks in the queues
                const auto uncount = [&](std::size_t n, bool from_pool) {
                    s.queued -= n;
                    if (from_pool) {
                        s.add_pool_queued(-static_cast<long>(n));
                    }
                };
                for (const bool from_pool : {true, false}) {
                    for (std::size_t band = 0; band < BANDS; ++band) {
                        TaskQueue& queue = (from_pool ? s.pool : s.main).at(band);
                        uncount(queue.size(), from_pool);
                        while (!queue.empty()) {
                            dropped.push_back(queue.take_front());
                        }
                        uncount((from_pool ? s.pool_parked : s.main_parked).at(band).take_all(dropped), from_pool);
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
            std::optional<TimerQueue::Due> due;
            {
                const std::lock_guard lock(s.mutex);
                if (s.state != Impl::State::RUNNING) {
                    return;
                }
                due = s.timers.take_due(t);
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
        return impl_->timers.next_due();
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
                    s.timers.shift(travel.target - now);
                    break;
                }
                case TimeTravel::Action::ABSOLUTE:
                    break;
                case TimeTravel::Action::NEAREST:
                    if (const auto next = s.timers.next_due()) {
                        target = std::min(target, *next);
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
        DataStore::Entry& entry = s.store.entry(emission.type);
        detail::ReactionListPtr list;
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
        s.add_timer(when, Timer{{}, {}, true, std::move(emission)});
    }

    std::shared_ptr<const void> PowerPlant::latest(TypeKey type) const {
        const DataStore::Entry* entry = impl_->store.find(type);
        if (entry == nullptr) {
            return nullptr;
        }
        const std::lock_guard lock(entry->mutex);
        return entry->latest;
    }

    std::vector<std::shared_ptr<Reaction>> PowerPlant::reactions_on(TypeKey type) const {
        const DataStore::Entry* entry = impl_->store.find(type);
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
        DataStore::Entry& entry = impl_->store.entry(type);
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
            s.add_timer(clock_.now() + period, Timer{reaction, period, false, {}});
        }
    }

    void PowerPlant::bind_lifecycle(const std::shared_ptr<Reaction>& reaction, int which) {
        const std::lock_guard lock(impl_->lists_mutex);
        auto& list = impl_->lifecycle.at(static_cast<std::size_t>(which));
        list       = with_added(list, reaction);
    }

    void PowerPlant::unbind(Reaction& reaction) {
        for (TypeKey type : reaction.triggers_) {
            if (DataStore::Entry* entry = impl_->store.find(type)) {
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

}  // namespace kestrel
