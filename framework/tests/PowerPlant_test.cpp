// SPDX-License-Identifier: MIT
#include <atomic>
#include <condition_variable>
#include <functional>
#include <future>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/framework/Reactor.hpp"

using namespace std::chrono_literals;
using namespace kestrel;

namespace {

    struct A {
        int value = 0;
    };
    struct B {
        int value = 0;
    };
    struct Go {};
    struct Stop {};

    Clock::time_point at(Clock::duration d) {
        return Clock::time_point(d);
    }

    /// wait (not time) for a condition in threaded tests; false after a generous timeout
    bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds timeout = 10s) {
        const auto end = std::chrono::steady_clock::now() + timeout;
        while (!condition()) {
            if (std::chrono::steady_clock::now() > end) {
                return false;
            }
            std::this_thread::sleep_for(1ms);
        }
        return true;
    }

    /// runs a threaded plant's start() on its own thread; shuts down and joins at the end
    class Running {
    public:
        explicit Running(PowerPlant& plant)
            : plant_(plant), thread_([this] {
                  start_thread_ = std::this_thread::get_id();
                  plant_.start();
              }) {}
        ~Running() { stop(); }
        void stop() {
            if (thread_.joinable()) {
                plant_.shutdown();
                thread_.join();
            }
        }
        std::thread::id start_thread() const { return start_thread_; }

    private:
        PowerPlant& plant_;
        std::atomic<std::thread::id> start_thread_{};
        std::thread thread_;
    };

    /// threaded plants in these tests spin before sleeping, so that path is exercised too (others use the default)
    PowerPlant::Options threaded(int threads) {
        PowerPlant::Options o;
        o.threads = threads;
        o.spin    = 50us;
        return o;
    }

}  // namespace

// ---- M1: install order, start blocks, shutdown, force shutdown ----------------------------------------------------

namespace {
    struct FromFirst {};
    struct FromSecond {};
    class First : public Reactor {
    public:
        explicit First(Environment env) : Reactor(std::move(env)) {
            on<Trigger<FromSecond>>().then([this] { ++got_from_second; });
            emit(std::make_unique<FromFirst>());
        }
        int got_from_second = 0;
    };
    class Second : public Reactor {
    public:
        explicit Second(Environment env) : Reactor(std::move(env)) {
            on<Trigger<FromFirst>>().then([this] { ++got_from_first; });
            emit(std::make_unique<FromSecond>());
        }
        int got_from_first = 0;
    };
}  // namespace

TEST(PowerPlant, ConstructorEmitsReachOnlyEarlierReactors) {
    PowerPlant plant(PowerPlant::stepped());
    auto& first  = plant.install<First>();
    auto& second = plant.install<Second>();
    plant.start();
    EXPECT_EQ(first.got_from_second, 1);
    EXPECT_EQ(second.got_from_first, 0);
    // the store still has both values
    EXPECT_TRUE(plant.get<FromFirst>());
    EXPECT_TRUE(plant.get<FromSecond>());
}

namespace {
    class StopsItself : public Reactor {
    public:
        explicit StopsItself(Environment env) : Reactor(std::move(env)) {
            on<Startup>().then([this] { emit(std::make_unique<Go>()); });
            on<Trigger<Go>>().then([this] {
                ran = true;
                powerplant.shutdown();
            });
            on<Shutdown>().then([this] { ++shutdowns; });
        }
        std::atomic<bool> ran{false};
        std::atomic<int> shutdowns{0};
    };
}  // namespace

TEST(PowerPlant, StartBlocksUntilShutdownFromAReaction) {
    PowerPlant plant(threaded(2));
    auto& r = plant.install<StopsItself>();
    plant.start();  // returns only because the reaction shut the plant down
    EXPECT_TRUE(r.ran);
    EXPECT_EQ(r.shutdowns, 1);
    EXPECT_FALSE(plant.running());
}

namespace {
    class Flood : public Reactor {
    public:
        explicit Flood(Environment env) : Reactor(std::move(env)) {
            on<Startup>().then([this] {
                for (int i = 0; i < 10000; ++i) {
                    emit(std::make_unique<A>(A{i}));
                }
            });
            on<Trigger<A>>().then([this] {
                ++runs;
                powerplant.shutdown(true);
            });
        }
        std::atomic<int> runs{0};
    };
}  // namespace

TEST(PowerPlant, ForceShutdownDropsQueuedTasks) {
    PowerPlant plant(threaded(1));
    auto& r = plant.install<Flood>();
    plant.start();
    EXPECT_EQ(r.runs, 1);  // one worker: the first task cleared the other 9999
}

TEST(PowerPlant, ShutdownDrainsQueuedTasks) {
    PowerPlant plant(PowerPlant::stepped());
    struct Count : Reactor {
        explicit Count(Environment env) : Reactor(std::move(env)) {
            on<Trigger<A>>().then([this] { ++runs; });
        }
        int runs = 0;
    };
    auto& r = plant.install<Count>();
    plant.start();
    for (int i = 0; i < 5; ++i) {
        plant.emit(std::make_unique<A>());
    }
    plant.shutdown();
    EXPECT_EQ(r.runs, 5);
    // after shutdown nothing new is accepted
    plant.emit(std::make_unique<A>());
    plant.run_until_idle();
    EXPECT_EQ(r.runs, 5);
}

TEST(PowerPlant, EmitOfNullIsAnError) {
    PowerPlant plant(PowerPlant::stepped());
    EXPECT_THROW(plant.emit(std::unique_ptr<A>()), std::invalid_argument);
}

// ---- M2/M3: LOCAL emit, Trigger, With, Optional, the store -------------------------------------------------------

namespace {
    class Recorder : public Reactor {
    public:
        explicit Recorder(Environment env) : Reactor(std::move(env)) {
            on<Trigger<A>>().then([this](const A& a) { triggered.push_back(a.value); });
            on<Trigger<A>, With<A>>().then(
                [this](const A& a, const A& stored) { self.emplace_back(a.value, stored.value); });
            on<Trigger<A>, With<B>>().then("needs b",
                                           [this](const A& a, const B& b) { with_b.emplace_back(a.value, b.value); });
            on<Trigger<A>, Optional<With<B>>>().then([this](const A& a, std::shared_ptr<const B> b) {
                optional_b.emplace_back(a.value, b ? b->value : -1);
            });
            on<Trigger<A, B>>().then([this](const A& a, const B& b) { any.emplace_back(a.value, b.value); });
        }
        std::vector<int> triggered;
        std::vector<std::pair<int, int>> self, with_b, optional_b, any;
    };
}  // namespace

TEST(PowerPlant, RapidEmitsEachDeliverTheirOwnValue) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Recorder>();
    plant.start();
    plant.emit(std::make_unique<A>(A{1}));
    plant.emit(std::make_unique<A>(A{2}));
    plant.run_until_idle();
    EXPECT_EQ(r.triggered, (std::vector<int>{1, 2}));
    // a reaction triggered by A with With<A> sees the value being emitted, not the store's newest
    EXPECT_EQ(r.self, (std::vector<std::pair<int, int>>{{1, 1}, {2, 2}}));
    EXPECT_EQ(plant.get<A>()->value, 2);
}

TEST(PowerPlant, MissingWithDropsTheTaskAndCountsIt) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Recorder>();
    plant.start();
    plant.emit(std::make_unique<A>(A{1}));
    plant.run_until_idle();
    EXPECT_TRUE(r.with_b.empty());
    EXPECT_EQ(r.optional_b, (std::vector<std::pair<int, int>>{{1, -1}}));  // Optional gives null
    EXPECT_TRUE(r.any.empty());                                            // B never emitted yet
    std::shared_ptr<Reaction> needs_b;
    for (const auto& reaction : plant.reactions_on(type_key<A>())) {
        if (reaction->label() == "needs b") {
            needs_b = reaction;
        }
    }
    ASSERT_TRUE(needs_b);
    EXPECT_EQ(needs_b->statistics().missing_data.load(), 1U);

    plant.emit(std::make_unique<B>(B{5}));
    plant.emit(std::make_unique<A>(A{2}));
    plant.run_until_idle();
    EXPECT_EQ(r.with_b, (std::vector<std::pair<int, int>>{{2, 5}}));
    EXPECT_EQ(r.optional_b.back(), (std::pair<int, int>{2, 5}));
    // the multi-trigger fired on B (A existed) and on A
    EXPECT_EQ(r.any, (std::vector<std::pair<int, int>>{{1, 5}, {2, 5}}));
}

TEST(PowerPlant, WithSeesTheNewestValueWhenTheTaskIsMade) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Recorder>();
    plant.start();
    plant.emit(std::make_unique<B>(B{1}));
    plant.emit(std::make_unique<B>(B{2}));
    plant.emit(std::make_unique<A>(A{9}));
    plant.run_until_idle();
    EXPECT_EQ(r.with_b, (std::vector<std::pair<int, int>>{{9, 2}}));
    EXPECT_EQ(plant.get<B>()->value, 2);
    EXPECT_FALSE(plant.get<Go>());
}

TEST(PowerPlant, EmittedDataIsSharedNotCopied) {
    PowerPlant plant(PowerPlant::stepped());
    struct Keep : Reactor {
        explicit Keep(Environment env) : Reactor(std::move(env)) {
            on<Trigger<A>>().then([this](std::shared_ptr<const A> a) { first = a; });
            on<Trigger<A>>().then([this](std::shared_ptr<const A> a) { second = a; });
        }
        std::shared_ptr<const A> first, second;
    };
    auto& r = plant.install<Keep>();
    plant.start();
    auto data      = std::make_unique<A>(A{4});
    const A* where = data.get();
    plant.emit(std::move(data));
    plant.run_until_idle();
    EXPECT_EQ(r.first.get(), where);
    EXPECT_EQ(r.second.get(), where);
    EXPECT_EQ(plant.get<A>().get(), where);
}

// ---- several plants in one process ------------------------------------------------------------------------------

TEST(PowerPlant, TwoPlantsWithTheSameTypesAreIndependent) {
    PowerPlant one(PowerPlant::stepped());
    PowerPlant two(PowerPlant::stepped(at(100s)));
    auto& r1 = one.install<Recorder>();
    auto& r2 = two.install<Recorder>();
    one.start();
    two.start();
    one.emit(std::make_unique<A>(A{1}));
    one.emit(std::make_unique<B>(B{2}));
    one.run_until_idle();
    two.run_until_idle();
    EXPECT_EQ(r1.triggered, std::vector<int>{1});
    EXPECT_TRUE(r2.triggered.empty());
    EXPECT_TRUE(r2.any.empty());
    EXPECT_FALSE(two.get<A>());
    EXPECT_FALSE(two.get<B>());
    two.emit(std::make_unique<A>(A{7}));
    two.run_until_idle();
    EXPECT_EQ(one.get<A>()->value, 1);
    EXPECT_EQ(two.get<A>()->value, 7);
    // own clocks
    one.advance_to(at(5s));
    EXPECT_EQ(one.clock().now(), at(5s));
    EXPECT_EQ(two.clock().now(), at(100s));
}

// ---- M4: priorities, FIFO, MainThread ---------------------------------------------------------------------------

namespace {
    struct Low {};
    struct High {};
    struct Normal {};
    /// a reactor whose Go task holds its worker until `release` is set, and that records what its reactions saw
    class GatedRecorder : public Reactor {
    public:
        explicit GatedRecorder(Environment env) : Reactor(std::move(env)) {
            on<Trigger<Go>>().then([this] {
                started = true;
                release.get_future().wait();
            });
        }
        void record(const std::string& what) {
            const std::lock_guard lock(mutex);
            order.push_back(what);
        }
        std::vector<std::string> snapshot() {
            const std::lock_guard lock(mutex);
            return order;
        }
        std::promise<void> release;
        std::atomic<bool> started{false};

    private:
        std::mutex mutex;
        std::vector<std::string> order;
    };

    class Priorities : public GatedRecorder {
    public:
        explicit Priorities(Environment env) : GatedRecorder(std::move(env)) {
            on<Trigger<Low>, Priority::LOW>().then([this] { record("low"); });
            on<Trigger<High>, Priority::HIGH>().then([this] { record("high"); });
            on<Trigger<Normal>>().then([this] { record("normal"); });
            on<Trigger<A>, Priority::LOW>().then([this](const A& a) { record("low" + std::to_string(a.value)); });
            on<Trigger<Stop>, MainThread>().then([this] {
                main_thread = std::this_thread::get_id();
                main_ran    = true;
            });
        }
        std::atomic<bool> main_ran{false};
        std::atomic<std::thread::id> main_thread{};
    };
}  // namespace

TEST(PowerPlant, HigherPriorityRunsFirstFifoWithinALevelNoPreemption) {
    PowerPlant plant(threaded(1));
    auto& r = plant.install<Priorities>();
    Running running(plant);
    plant.emit(std::make_unique<Go>());
    ASSERT_TRUE(eventually([&] { return r.started.load(); }));
    plant.emit(std::make_unique<Low>());
    plant.emit(std::make_unique<A>(A{1}));
    plant.emit(std::make_unique<High>());
    plant.emit(std::make_unique<Normal>());
    plant.emit(std::make_unique<A>(A{2}));
    r.release.set_value();
    ASSERT_TRUE(eventually([&] { return r.snapshot().size() == 5; }));
    EXPECT_EQ(r.snapshot(), (std::vector<std::string>{"high", "normal", "low", "low1", "low2"}));
}

TEST(PowerPlant, MainThreadReactionsRunOnTheStartThread) {
    PowerPlant plant(threaded(2));
    auto& r = plant.install<Priorities>();
    Running running(plant);
    plant.emit(std::make_unique<Stop>());
    ASSERT_TRUE(eventually([&] { return r.main_ran.load(); }));
    EXPECT_EQ(r.main_thread.load(), running.start_thread());
    r.release.set_value();
}

TEST(PowerPlant, SteppedModeOrdersByPriorityThenFifo) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Priorities>();
    plant.start();
    plant.emit(std::make_unique<Low>());
    plant.emit(std::make_unique<A>(A{1}));
    plant.emit(std::make_unique<Normal>());
    plant.emit(std::make_unique<High>());
    plant.run_until_idle();
    EXPECT_EQ(r.snapshot(), (std::vector<std::string>{"high", "normal", "low", "low1"}));
}

namespace {
    /// the first low task emits a high one while the rest of the lows are queued behind it
    class Overtaker : public GatedRecorder {
    public:
        explicit Overtaker(Environment env) : GatedRecorder(std::move(env)) {
            on<Trigger<A>, Priority::LOW>().then([this](const A& a) {
                record("low" + std::to_string(a.value));
                if (a.value == 0) {
                    emit(std::make_unique<High>());
                }
            });
            on<Trigger<High>, Priority::HIGH>().then([this] { record("high"); });
        }
    };
}  // namespace

TEST(PowerPlant, AHigherPriorityTaskOvertakesTheLowerOnesAWorkerAlreadyTookTogether) {
    // one worker takes queued tasks of a band several at a time; a higher-priority task that arrives meanwhile
    // must still run next, as if they had been taken one by one
    PowerPlant plant(threaded(1));
    auto& r = plant.install<Overtaker>();
    Running running(plant);
    plant.emit(std::make_unique<Go>());
    ASSERT_TRUE(eventually([&] { return r.started.load(); }));
    for (int i = 0; i < 10; ++i) {
        plant.emit(std::make_unique<A>(A{i}));
    }
    r.release.set_value();
    ASSERT_TRUE(eventually([&] { return r.snapshot().size() == 11; }));
    std::vector<std::string> expected{"low0", "high"};
    for (int i = 1; i < 10; ++i) {
        expected.push_back("low" + std::to_string(i));
    }
    EXPECT_EQ(r.snapshot(), expected);
}

TEST(PowerPlant, ThousandsOfQueuedTasksKeepPriorityAndFifoOrder) {
    // far more queued tasks than the queues first hold: growing them must keep every band's order
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Priorities>();
    plant.start();
    std::vector<std::string> expected_low;
    int highs = 0;
    for (int i = 0; i < 3000; ++i) {
        if (i % 7 == 3) {
            plant.emit(std::make_unique<High>());
            ++highs;
        } else {
            plant.emit(std::make_unique<A>(A{i}));
            expected_low.push_back("low" + std::to_string(i));
        }
    }
    plant.run_until_idle();
    std::vector<std::string> expected(static_cast<std::size_t>(highs), "high");
    expected.insert(expected.end(), expected_low.begin(), expected_low.end());
    EXPECT_EQ(r.snapshot(), expected);
}

// ---- M5: Single/Buffer drop, Sync/Group queue --------------------------------------------------------------------

namespace {
    struct G1 {};
    struct G2 {};
    template <typename Guard>
    class Slow : public Reactor {
    public:
        explicit Slow(Environment env) : Reactor(std::move(env)) {
            on<Trigger<A>, Guard>().then("slow", [this] {
                const int now = ++in_flight;
                int seen      = max_in_flight.load();
                while (now > seen && !max_in_flight.compare_exchange_weak(seen, now)) {
                }
                if (++runs == 1) {
                    first_running = true;
                    gate.get_future().wait();
                }
                --in_flight;
            });
        }
        std::promise<void> gate;
        std::atomic<bool> first_running{false};
        std::atomic<int> runs{0}, in_flight{0}, max_in_flight{0};
    };

    template <typename Guard>
    std::pair<int, int> ten_while_busy(int threads, std::uint64_t* blocked = nullptr, bool expect_overlap = false) {
        PowerPlant plant(threaded(threads));
        auto& r = plant.install<Slow<Guard>>();
        Running running(plant);
        plant.emit(std::make_unique<A>());
        EXPECT_TRUE(eventually([&] { return r.first_running.load(); }));
        for (int i = 0; i < 9; ++i) {
            plant.emit(std::make_unique<A>());
        }
        if (expect_overlap) {
            // the second worker may wake late on a loaded machine: give it the chance before opening the gate
            EXPECT_TRUE(eventually([&] { return r.max_in_flight.load() >= 2; }));
        }
        r.gate.set_value();
        // wait until nothing of the reaction is left, then count
        auto reaction = plant.reactions_on(type_key<A>()).at(0);
        EXPECT_TRUE(eventually([&] { return reaction->active_tasks() == 0; }));
        if (blocked != nullptr) {
            *blocked = reaction->statistics().blocked.load();
        }
        running.stop();
        return {r.runs.load(), r.max_in_flight.load()};
    }
}  // namespace

TEST(PowerPlant, SingleRunsOneAndDropsTheRest) {
    std::uint64_t blocked = 0;
    EXPECT_EQ(ten_while_busy<Single>(2, &blocked).first, 1);
    EXPECT_EQ(blocked, 9U);
}

TEST(PowerPlant, BufferThreeRunsThree) {
    // one worker: the first task runs, two more queue, seven are dropped
    std::uint64_t blocked = 0;
    EXPECT_EQ(ten_while_busy<Buffer<3>>(1, &blocked).first, 3);
    EXPECT_EQ(blocked, 7U);
}

TEST(PowerPlant, SyncRunsAllNeverOverlapping) {
    const auto [runs, max_in_flight] = ten_while_busy<Sync<G1>>(2);
    EXPECT_EQ(runs, 10);
    EXPECT_EQ(max_in_flight, 1);
}

namespace {
    struct Inline {};
    class SyncedPair : public Reactor {
    public:
        explicit SyncedPair(Environment env) : Reactor(std::move(env)) {
            on<Trigger<A>, Sync<G1>>().then([this] {
                enter();
                busy = true;
                gate.get_future().wait();
                leave();
            });
            on<Trigger<Inline>, Sync<G1>>().then([this] {
                enter();
                inline_thread = std::this_thread::get_id();
                ++inline_runs;
                leave();
            });
        }
        void enter() {
            const int now = ++in_flight;
            int seen      = max_in_flight.load();
            while (now > seen && !max_in_flight.compare_exchange_weak(seen, now)) {
            }
        }
        void leave() { --in_flight; }
        std::promise<void> gate;
        std::atomic<bool> busy{false};
        std::atomic<int> in_flight{0}, max_in_flight{0}, inline_runs{0};
        std::atomic<std::thread::id> inline_thread{};
    };
}  // namespace

TEST(PowerPlant, AnInlineEmitWaitsForItsSyncGroupInsteadOfOverlapping) {
    PowerPlant plant(threaded(2));
    auto& r = plant.install<SyncedPair>();
    Running running(plant);
    plant.emit(std::make_unique<A>());
    ASSERT_TRUE(eventually([&] { return r.busy.load(); }));
    plant.emit<Scope::INLINE>(std::make_unique<Inline>());
    EXPECT_EQ(r.inline_runs.load(), 0) << "the group is held: the inline task must wait, not run now";
    r.gate.set_value();
    ASSERT_TRUE(eventually([&] { return r.inline_runs.load() == 1; }));
    EXPECT_EQ(r.max_in_flight.load(), 1);
    EXPECT_NE(r.inline_thread.load(), std::this_thread::get_id()) << "it ran later on a worker";
    // with the group free an inline emit runs at once on the emitting thread
    plant.emit<Scope::INLINE>(std::make_unique<Inline>());
    EXPECT_EQ(r.inline_runs.load(), 2);
    EXPECT_EQ(r.inline_thread.load(), std::this_thread::get_id());
}

TEST(PowerPlant, WithoutAGuardTasksOverlap) {
    // the control for the test above: two workers do run the reaction concurrently
    const auto [runs, max_in_flight] = ten_while_busy<Priority::NORMAL>(2, nullptr, true);
    EXPECT_EQ(runs, 10);
    EXPECT_EQ(max_in_flight, 2);
}

namespace {
    class TwoGroups : public Reactor {
    public:
        explicit TwoGroups(Environment env) : Reactor(std::move(env)) {
            on<Trigger<A>, Sync<G1>>().then([this] { work(g1, {&both}); });
            on<Trigger<A>, Sync<G2>>().then([this] { work(g2, {&both}); });
            on<Trigger<A>, Sync<G1>, Sync<G2>>().then([this] { work(both, {&g1, &g2}); });
        }
        void work(std::atomic<int>& mine, std::vector<std::atomic<int>*> exclusive) {
            ++mine;
            for (auto* other : exclusive) {
                if (other->load() != 0) {
                    ++violations;
                }
            }
            std::this_thread::sleep_for(50us);
            for (auto* other : exclusive) {
                if (other->load() != 0) {
                    ++violations;
                }
            }
            --mine;
            ++done;
        }
        std::atomic<int> g1{0}, g2{0}, both{0}, violations{0}, done{0};
    };
}  // namespace

TEST(PowerPlant, AReactionInTwoGroupsHoldsBoth) {
    PowerPlant plant(threaded(3));
    auto& r = plant.install<TwoGroups>();
    Running running(plant);
    for (int i = 0; i < 200; ++i) {
        plant.emit(std::make_unique<A>());
    }
    ASSERT_TRUE(eventually([&] { return r.done.load() == 600; }));
    EXPECT_EQ(r.violations.load(), 0);
}

// ---- M6: Every, Startup, Shutdown --------------------------------------------------------------------------------

namespace {
    class Timed : public Reactor {
    public:
        explicit Timed(Environment env) : Reactor(std::move(env)) {
            on<Every<10, Per<std::chrono::seconds>>>().then([this] { ten_hz.push_back(powerplant.clock().now()); });
            on<Every<250, std::chrono::milliseconds>>().then([this] { ++quarter; });
            on<Every<>>(1s).then([this] { ++one_hz; });
            on<Startup>().then([this] { events.push_back("startup"); });
            on<Trigger<A>>().then([this] { events.push_back("a"); });
            on<Shutdown>().then([this] { events.push_back("shutdown"); });
        }
        std::vector<Clock::time_point> ten_hz;
        int quarter = 0;
        int one_hz  = 0;
        std::vector<std::string> events;
    };
}  // namespace

TEST(PowerPlant, EveryFiresOnCadenceOfTheSimulatedClock) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Timed>();
    plant.start();
    plant.advance_to(at(1s));
    ASSERT_EQ(r.ten_hz.size(), 10U);
    for (std::size_t i = 0; i < r.ten_hz.size(); ++i) {
        EXPECT_EQ(r.ten_hz[i], at(100ms * static_cast<int>(i + 1)));
    }
    EXPECT_EQ(r.quarter, 4);
    EXPECT_EQ(r.one_hz, 1);
    // one big jump bursts through every missed period (fixed cadence, no drift)
    plant.advance_to(at(2s));
    EXPECT_EQ(r.ten_hz.size(), 20U);
    EXPECT_EQ(r.ten_hz.back(), at(2s));
}

TEST(PowerPlant, StartupRunsBeforeQueuedTasksAndShutdownOnce) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Timed>();
    plant.emit(std::make_unique<A>());  // emitted before start: safe, runs after Startup
    plant.start();
    plant.shutdown();
    plant.shutdown();
    EXPECT_EQ(r.events, (std::vector<std::string>{"startup", "a", "shutdown"}));
}

TEST(PowerPlant, ShutdownBeforeStartRunsStartupAndShutdownThenReturns) {
    PowerPlant plant(threaded(2));
    auto& r = plant.install<Timed>();
    plant.shutdown();
    plant.start();  // returns at once instead of blocking forever
    EXPECT_EQ(r.events, (std::vector<std::string>{"startup", "shutdown"}));
}

TEST(PowerPlant, SteppingBeforeStartIsAnErrorAndAfterShutdownDoesNothing) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Timed>();
    EXPECT_THROW(plant.advance_to(at(1s)), std::logic_error);
    plant.start();
    plant.advance_to(at(1s));
    EXPECT_EQ(r.ten_hz.size(), 10U);
    plant.shutdown();
    plant.advance_to(at(2s));
    EXPECT_EQ(r.ten_hz.size(), 10U);
    EXPECT_THROW(PowerPlant(threaded(1)).run_until_idle(), std::logic_error);
}

TEST(PowerPlant, ThreadedEveryFollowsTheRealClock) {
    PowerPlant plant(threaded(1));
    struct Tick : Reactor {
        explicit Tick(Environment env) : Reactor(std::move(env)) {
            on<Every<5, std::chrono::milliseconds>>().then([this] { ++ticks; });
        }
        std::atomic<int> ticks{0};
    };
    auto& r = plant.install<Tick>();
    Running running(plant);
    EXPECT_TRUE(eventually([&] { return r.ticks.load() >= 5; }));
}

// ---- M7: INLINE, DELAY, INITIALIZE -------------------------------------------------------------------------------

namespace {
    class Scopes : public Reactor {
    public:
        explicit Scopes(Environment env) : Reactor(std::move(env)) {
            on<Trigger<A>>().then([this](const A& a) { values.push_back(a.value); });
            on<Trigger<B>>().then([this](const B& b) { delayed.emplace_back(powerplant.clock().now(), b.value); });
            on<Startup>().then([this] { values.push_back(-1); });
        }
        void emit_inline(int v) { emit<Scope::INLINE>(std::make_unique<A>(A{v})); }
        void emit_initialize(int v) { emit<Scope::INITIALIZE>(std::make_unique<A>(A{v})); }
        void emit_delay(int v, Clock::duration d) { emit<Scope::DELAY>(std::make_unique<B>(B{v}), d); }
        std::vector<int> values;
        std::vector<std::pair<Clock::time_point, int>> delayed;
    };
}  // namespace

TEST(PowerPlant, InlineEmitRunsBeforeEmitReturns) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Scopes>();
    r.emit_inline(3);  // before start too
    EXPECT_EQ(r.values, std::vector<int>{3});
    plant.start();
    r.emit_inline(4);
    EXPECT_EQ(r.values, (std::vector<int>{3, -1, 4}));
}

TEST(PowerPlant, InitializeEmitWaitsForStartBeforeStartup) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Scopes>();
    r.emit_initialize(5);
    EXPECT_TRUE(r.values.empty());
    EXPECT_FALSE(plant.get<A>());
    plant.start();
    // the deferred emit happened first (its task was queued), then Startup ran inline, then the queue
    EXPECT_EQ(r.values, (std::vector<int>{-1, 5}));
}

TEST(PowerPlant, DelayEmitFiresAtItsTimeNotBefore) {
    PowerPlant plant(PowerPlant::stepped(at(10s)));
    auto& r = plant.install<Scopes>();
    plant.start();
    r.emit_delay(1, 500ms);
    r.emit_delay(2, 200ms);
    EXPECT_EQ(plant.next_timer(), at(10s + 200ms));
    plant.advance_to(at(10s + 199ms));
    EXPECT_TRUE(r.delayed.empty());
    plant.advance_to(at(10s + 499ms));
    ASSERT_EQ(r.delayed.size(), 1U);
    EXPECT_EQ(r.delayed[0], std::make_pair(at(10s + 200ms), 2));
    plant.advance_to(at(11s));
    ASSERT_EQ(r.delayed.size(), 2U);
    EXPECT_EQ(r.delayed[1], std::make_pair(at(10s + 500ms), 1));
    // emit<Scope::DELAY> to a time point
    plant.emit<Scope::DELAY>(std::make_unique<B>(B{3}), at(12s));
    plant.advance_to(at(13s));
    EXPECT_EQ(r.delayed.back(), std::make_pair(at(12s), 3));
}

// ---- M8: clock control --------------------------------------------------------------------------------------------

TEST(PowerPlant, PausedClockStopsEvery) {
    PowerPlant plant(threaded(1));
    struct Tick : Reactor {
        explicit Tick(Environment env) : Reactor(std::move(env)) {
            on<Every<2, std::chrono::milliseconds>>().then([this] { ++ticks; });
        }
        std::atomic<int> ticks{0};
    };
    auto& r = plant.install<Tick>();
    plant.clock().pause();
    Running running(plant);
    std::this_thread::sleep_for(100ms);
    EXPECT_EQ(r.ticks.load(), 0);  // 50 periods of real time went by, none of clock time
    plant.clock().resume();
    EXPECT_TRUE(eventually([&] { return r.ticks.load() >= 3; }));
}

TEST(PowerPlant, TimeTravelNearestLandsOnTheNextTimer) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Timed>();
    plant.start();
    plant.time_travel({at(5s), 1.0, TimeTravel::Action::NEAREST});
    EXPECT_EQ(plant.clock().now(), at(100ms));
    EXPECT_TRUE(r.ten_hz.empty());
    plant.advance_to(plant.clock().now());
    ASSERT_EQ(r.ten_hz.size(), 1U);
    EXPECT_EQ(r.ten_hz[0], at(100ms));
    // with nothing pending earlier it goes to the target
    plant.time_travel({at(150ms), 1.0, TimeTravel::Action::NEAREST});
    EXPECT_EQ(plant.clock().now(), at(150ms));
}

TEST(PowerPlant, TimeTravelRelativeKeepsTimerOffsetsAbsoluteDoesNot) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Scopes>();
    plant.start();
    r.emit_delay(1, 500ms);
    plant.time_travel({at(10s), 1.0, TimeTravel::Action::RELATIVE});
    EXPECT_EQ(plant.clock().now(), at(10s));
    EXPECT_EQ(plant.next_timer(), at(10s + 500ms));
    plant.advance_to(at(10s + 499ms));
    EXPECT_TRUE(r.delayed.empty());
    plant.advance_to(at(10s + 500ms));
    EXPECT_EQ(r.delayed.size(), 1U);

    r.emit_delay(2, 1s);  // due at 11.5 s
    plant.time_travel({at(20s), 1.0, TimeTravel::Action::ABSOLUTE});
    EXPECT_EQ(plant.next_timer(), at(11s + 500ms));  // not moved: due at once
    plant.advance_to(plant.clock().now());
    ASSERT_EQ(r.delayed.size(), 2U);
    EXPECT_EQ(r.delayed[1].second, 2);
}

// ---- M11: Idle -----------------------------------------------------------------------------------------------------

namespace {
    class IdleWatcher : public Reactor {
    public:
        explicit IdleWatcher(Environment env) : Reactor(std::move(env)) {
            on<Startup>().then([this] {
                for (int i = 1; i <= 3; ++i) {
                    emit<Scope::DELAY>(std::make_unique<B>(B{i}), std::chrono::seconds(i));
                }
            });
            on<Trigger<B>>().then([this](const B& b) { got.push_back(b.value); });
            on<Idle>().then([this] {
                idle_at.push_back(powerplant.clock().now());
                idle_saw = got.size();
                powerplant.shutdown();
            });
        }
        std::vector<int> got;
        std::vector<Clock::time_point> idle_at;
        std::atomic<std::size_t> idle_saw{0};
    };
}  // namespace

TEST(PowerPlant, PendingDelayEmitsKeepThePlantBusy) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<IdleWatcher>();
    plant.start();
    EXPECT_TRUE(r.idle_at.empty());
    plant.advance_to(at(10s));
    EXPECT_EQ(r.got, (std::vector<int>{1, 2, 3}));
    ASSERT_EQ(r.idle_at.size(), 1U);
    EXPECT_EQ(r.idle_at[0], at(3s));
    EXPECT_FALSE(plant.running());
}

TEST(PowerPlant, ThreadedIdleShutsDownOnlyAfterDelayedEmits) {
    PowerPlant::Options options = threaded(2);
    options.clock               = Clock::Source::REAL;
    PowerPlant plant(options);
    plant.clock().set_rtf(100.0);  // 3 s of plant time in 30 ms
    auto& r = plant.install<IdleWatcher>();
    plant.start();
    EXPECT_EQ(r.idle_saw.load(), 3U);
}

// ---- determinism
// -----------------------------------------------------------------------------------------------------

namespace {
    class Busy : public Reactor {
    public:
        explicit Busy(Environment env, std::vector<std::string>& log) : Reactor(std::move(env)), log_(log) {
            on<Every<20, std::chrono::milliseconds>>().then([this] {
                emit(std::make_unique<A>(A{++n}));
                if (n % 3 == 0) {
                    emit<Scope::DELAY>(std::make_unique<B>(B{n}), std::chrono::milliseconds(7 * n));
                }
            });
            on<Every<30, std::chrono::milliseconds>, Priority::HIGH>().then([this] { note("tick30"); });
            on<Trigger<A>, Priority::LOW>().then([this](const A& a) { note("low a" + std::to_string(a.value)); });
            on<Trigger<A>, Optional<With<B>>>().then([this](const A& a, std::shared_ptr<const B> b) {
                note("a" + std::to_string(a.value) + " b" + (b ? std::to_string(b->value) : "-"));
            });
            on<Trigger<B>, Single>().then([this](const B& b) {
                note("b" + std::to_string(b.value));
                emit<Scope::INLINE>(std::make_unique<Go>());
            });
            on<Trigger<Go>>().then([this] { note("go"); });
        }
        void note(const std::string& what) {
            const Task* task = Task::current();
            std::ostringstream out;
            out << Clock::seconds(powerplant.clock().now()) << ' ' << (task ? task->id : 0) << ' '
                << (task ? task->cause : 0) << ' ' << what;
            log_.push_back(out.str());
        }

    private:
        std::vector<std::string>& log_;
        int n = 0;
    };

    std::size_t stepped_run_hash(std::vector<std::string>& log) {
        PowerPlant plant(PowerPlant::stepped());
        plant.install<Busy>(log);
        plant.start();
        for (int step = 1; step <= 50; ++step) {
            plant.advance_to(at(std::chrono::milliseconds(13 * step)));
        }
        std::string all;
        for (const auto& line : log) {
            all += line + '\n';
        }
        return std::hash<std::string>{}(all);
    }
}  // namespace

TEST(PowerPlant, TwoSteppedRunsProduceIdenticalEventLogs) {
    std::vector<std::string> first, second;
    const auto h1 = stepped_run_hash(first);
    const auto h2 = stepped_run_hash(second);
    EXPECT_GT(first.size(), 100U);
    EXPECT_EQ(h1, h2);
    EXPECT_EQ(first, second);
}

// ---- many producers on few cores: the scheduler's locks and wake-ups under contention ----------------------------

namespace {
    struct Numbered {
        int producer = 0;
        int sequence = 0;
    };
    struct InOrder {};
    /// counts every message, and checks on a Sync reaction (one task at a time, FIFO) that each producer's
    /// messages arrive in the order it emitted them
    class Tally : public Reactor {
    public:
        explicit Tally(Environment env, int producers) : Reactor(std::move(env)), next(producers, 0) {
            on<Trigger<Numbered>>().then([this](const Numbered&) { counted.fetch_add(1); });
            on<Trigger<Numbered>, Sync<InOrder>>().then([this](const Numbered& m) {
                // Sync: never two at once, so plain data is safe here
                if (m.sequence != next[static_cast<std::size_t>(m.producer)]) {
                    ++out_of_order;
                }
                next[static_cast<std::size_t>(m.producer)] = m.sequence + 1;
                ordered.fetch_add(1);
            });
        }
        std::atomic<long> counted{0};
        std::atomic<long> ordered{0};
        std::vector<int> next;
        int out_of_order = 0;
    };
}  // namespace

TEST(PowerPlant, ManyProducersOnFewCoresDeliverEveryMessageInOrder) {
    // three times as many emitting threads as this machine's cores, with workers that sleep at once: the locks'
    // yield path and every sleep and wake-up are taken many times. The producers keep the backlog under BACKLOG
    // messages, so the workers run dry and fall asleep now and then; behind the Sync reaction's waiting tasks
    // the others keep running (they are parked, not stepped over)
    constexpr int PRODUCERS = 6;
    constexpr int EACH      = 20000;
    constexpr long BACKLOG  = 1000;
    std::atomic<long> emitted{0};
    PowerPlant::Options options = threaded(2);
    options.spin                = 0us;
    PowerPlant plant(options);
    auto& tally = plant.install<Tally>(PRODUCERS);
    Running running(plant);
    ASSERT_TRUE(eventually([&] { return plant.running(); }));
    std::vector<std::thread> producers;
    for (int p = 0; p < PRODUCERS; ++p) {
        producers.emplace_back([&plant, &tally, &emitted, p] {
            for (int i = 0; i < EACH; ++i) {
                plant.emit(std::make_unique<Numbered>(Numbered{p, i}));
                emitted.fetch_add(1);
                while (emitted.load() - tally.ordered.load() > BACKLOG) {
                    std::this_thread::yield();
                }
            }
        });
    }
    for (auto& t : producers) {
        t.join();
    }
    constexpr long TOTAL = static_cast<long>(PRODUCERS) * EACH;
    ASSERT_TRUE(eventually([&] { return tally.counted.load() == TOTAL && tally.ordered.load() == TOTAL; }, 60s))
        << "counted " << tally.counted.load() << ", ordered " << tally.ordered.load() << " of " << TOTAL;
    running.stop();
    EXPECT_EQ(tally.counted.load(), TOTAL);
    EXPECT_EQ(tally.out_of_order, 0);
    for (int p = 0; p < PRODUCERS; ++p) {
        EXPECT_EQ(tally.next[static_cast<std::size_t>(p)], EACH) << "producer " << p;
    }
}
