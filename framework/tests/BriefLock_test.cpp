// SPDX-License-Identifier: MIT
// BriefLock: mutual exclusion, try_lock, and lock() waiting for the holder.
#include "BriefLock.hpp"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

using kestrel::detail::BriefLock;

TEST(BriefLock, TryLockFailsWhileHeldAndSucceedsOnceFree) {
    BriefLock lock;
    ASSERT_TRUE(lock.try_lock());
    EXPECT_FALSE(lock.try_lock());
    lock.unlock();
    EXPECT_TRUE(lock.try_lock());
    lock.unlock();
}

TEST(BriefLock, LockWaitsUntilTheHolderUnlocks) {
    BriefLock lock;
    lock.lock();
    std::atomic<bool> entered{false};
    std::thread other([&] {
        const std::lock_guard guard(lock);
        entered = true;
    });
    // long enough for the waiter to pass its spinning and start yielding
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_FALSE(entered.load());
    lock.unlock();
    other.join();
    EXPECT_TRUE(entered.load());
}

TEST(BriefLock, ThreadsIncrementingUnderTheLockLoseNoUpdate) {
    BriefLock lock;
    long counter             = 0;  // a plain variable: only the lock keeps the increments apart
    constexpr int THREADS    = 4;
    constexpr int INCREMENTS = 50'000;
    std::vector<std::thread> threads;
    for (int t = 0; t < THREADS; ++t) {
        threads.emplace_back([&] {
            for (int i = 0; i < INCREMENTS; ++i) {
                const std::lock_guard guard(lock);
                ++counter;
            }
        });
    }
    for (auto& t : threads) {
        t.join();
    }
    EXPECT_EQ(counter, long{THREADS} * INCREMENTS);
}
