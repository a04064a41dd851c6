// SPDX-License-Identifier: MIT
// WakeSignal: where workers and the main thread sleep until the scheduler has news (a futex on a counter).
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <mutex>

#include "BriefLock.hpp"

namespace kestrel::detail {

    /// A Linux futex on a counter that every notify bumps. wait() registers, reads the counter with the lock held,
    /// releases the lock and sleeps only while the counter still has that value, so a notify that comes after the
    /// read, even before the sleep, is not lost. A notify makes a system call only while a thread is registered.
    ///
    /// Against the alternatives (docs/runtime.md, "Memory, locks and sleeping"): a condition_variable_any on
    /// BriefLock adds its own mutex on both sides (a sleeping worker took 4-12 us to start a task instead of
    /// 1.6-1.8 us); std::atomic::wait spins and yields the core four times before it sleeps, so `spin = 0` would
    /// not mean "sleep at once", and its notify makes the system call for a thread that is still spinning.
    /// Spinning before sleeping is the `spin` option's job alone.
    class WakeSignal {
    public:
        /// Sleep until a notify. `lock` is held on entry and on return and free while sleeping. May return
        /// without a notify (callers re-check their condition).
        void wait(std::unique_lock<BriefLock>& lock) {
            waiters_.fetch_add(1, std::memory_order_seq_cst);
            const std::uint32_t seen = count_.load(std::memory_order_seq_cst);
            lock.unlock();
            futex_wait(seen);
            waiters_.fetch_sub(1, std::memory_order_relaxed);
            lock.lock();
        }
        /// Wake one sleeping thread (if any).
        void notify_one() { notify(1); }
        /// Wake every sleeping thread.
        void notify_all() { notify(std::numeric_limits<int>::max()); }
        /// Threads inside wait() now (registered, sleeping or about to).
        [[nodiscard]] int waiters() const { return waiters_.load(std::memory_order_seq_cst); }

    private:
        void notify(int threads) {
            // seq_cst on both sides: either the waiter reads the new count and does not sleep, or this reads its
            // registration and wakes it
            count_.fetch_add(1, std::memory_order_seq_cst);
            if (waiters_.load(std::memory_order_seq_cst) > 0) {
                futex_wake(threads);
            }
        }
        /// sleep while the counter equals `seen` (the system call; in WakeSignal.cpp)
        void futex_wait(std::uint32_t seen);
        /// wake up to `threads` sleepers
        void futex_wake(int threads);

        static_assert(std::atomic<std::uint32_t>::is_always_lock_free &&
                      sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t));
        std::atomic<std::uint32_t> count_{0};
        std::atomic<int> waiters_{0};  ///< threads inside wait()
    };

}  // namespace kestrel::detail
