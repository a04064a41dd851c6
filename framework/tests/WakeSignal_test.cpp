// SPDX-License-Identifier: MIT
// WakeSignal: notify wakes sleepers (one or all), the lock is free while they sleep, no wake-up is lost.
#include "WakeSignal.hpp"

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

using kestrel::detail::BriefLock;
using kestrel::detail::WakeSignal;

namespace {
    using namespace std::chrono_literals;

    /// wait until `n` threads are inside signal.wait() (registered, so a notify reaches them)
    bool until_waiting(const WakeSignal& signal, int n) {
        const auto end = std::chrono::steady_clock::now() + 5s;
        while (signal.waiters() != n) {
            if (std::chrono::steady_clock::now() > end) {
                return false;
            }
            std::this_thread::sleep_for(1ms);
        }
        return true;
    }

    /// a thread sleeping on `signal` under `lock` until `go` is set; counts its returns from wait()
    struct Sleeper {
        Sleeper(WakeSignal& signal, BriefLock& lock, const bool& go) {
            thread = std::thread([&signal, &lock, &go, this] {
                std::unique_lock guard(lock);
                while (!go) {
                    signal.wait(guard);
                    woken.fetch_add(1);
                }
            });
        }
        std::thread thread;
        std::atomic<int> woken{0};
    };
}  // namespace

TEST(WakeSignal, NotifyOneWakesASleepingThread) {
    WakeSignal signal;
    BriefLock lock;
    bool go = false;
    Sleeper sleeper(signal, lock, go);
    ASSERT_TRUE(until_waiting(signal, 1));
    {
        const std::lock_guard guard(lock);
        go = true;
    }
    signal.notify_one();
    sleeper.thread.join();
    EXPECT_GE(sleeper.woken.load(), 1);
    EXPECT_EQ(signal.waiters(), 0);
}

TEST(WakeSignal, TheLockIsFreeWhileTheThreadSleeps) {
    WakeSignal signal;
    BriefLock lock;
    bool go = false;
    Sleeper sleeper(signal, lock, go);
    ASSERT_TRUE(until_waiting(signal, 1));
    std::this_thread::sleep_for(5ms);  // past the registration, into the sleep
    ASSERT_TRUE(lock.try_lock());
    go = true;
    lock.unlock();
    signal.notify_all();
    sleeper.thread.join();
}

TEST(WakeSignal, NotifyOneWakesOneSleeperAndNotifyAllTheRest) {
    WakeSignal signal;
    BriefLock lock;
    bool go = false;
    Sleeper first(signal, lock, go);
    Sleeper second(signal, lock, go);
    Sleeper third(signal, lock, go);
    ASSERT_TRUE(until_waiting(signal, 3));
    signal.notify_one();
    // the woken one finds `go` unset and sleeps again: exactly one return from wait()
    std::this_thread::sleep_for(50ms);
    EXPECT_EQ(first.woken + second.woken + third.woken, 1);
    ASSERT_TRUE(until_waiting(signal, 3));
    {
        const std::lock_guard guard(lock);
        go = true;
    }
    signal.notify_all();
    first.thread.join();
    second.thread.join();
    third.thread.join();
    EXPECT_EQ(first.woken + second.woken + third.woken, 4);
}

TEST(WakeSignal, PingPongLosesNoWakeUp) {
    // two threads hand a turn back and forth, each sleeping until it is theirs: a lost notify would hang one of
    // them (between its last look at `turn` and its sleep is the window the counter closes)
    WakeSignal signal;
    BriefLock lock;
    int turn             = 0;
    constexpr int ROUNDS = 5'000;
    const auto play      = [&](int me) {
        std::unique_lock guard(lock);
        for (int round = 0; round < ROUNDS; ++round) {
            while (turn != me) {
                signal.wait(guard);
            }
            turn = 1 - me;
            guard.unlock();
            signal.notify_all();
            guard.lock();
        }
    };
    auto done           = std::async(std::launch::async, [&] {
        std::thread other(play, 1);
        play(0);
        other.join();
    });
    const bool finished = done.wait_for(20s) == std::future_status::ready;
    EXPECT_TRUE(finished) << "a wake-up was lost";
    while (!finished && done.wait_for(1ms) != std::future_status::ready) {
        signal.notify_all();  // unstick the test so it can report
    }
}
