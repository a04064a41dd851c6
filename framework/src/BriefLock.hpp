// SPDX-License-Identifier: MIT
// BriefLock: the lock of the scheduler and of each type's store entry (a test-and-set lock, plain-store unlock).
#pragma once

#include <atomic>
#include <thread>

namespace kestrel::detail {

    /// One pause of the CPU in a spin loop (nothing on other architectures).
    inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
    }

    /// A test-and-set lock whose unlock is a plain release store (a BasicLockable and Lockable).
    ///
    /// std::mutex unlocks with a locked instruction, and a locked instruction waits until every earlier store is
    /// done. On the emit path those stores are the task just written into a queue slot, whose cache line the
    /// worker's core holds, so every emit stalled for a cross-core round trip at unlock. A plain store does not
    /// wait. Waiters spin a little, then yield their core: the lock is held only for short queue updates, never
    /// across a callback or a sleep (threads sleep in WakeSignal; the timer thread's timed waits go through a
    /// condition_variable_any).
    class BriefLock {
    public:
        /// Take the lock, spinning on loads and then yielding while another thread holds it.
        void lock() {
            for (int tries = 0; !try_lock(); ++tries) {
                if (tries < 32) {
                    // each try is a load: only a free-looking lock is written to, so spinning does not keep taking
                    // the line from the thread that holds the lock
                    for (int k = 0; k < 8; ++k) {
                        cpu_relax();
                    }
                } else {
                    std::this_thread::yield();
                }
            }
        }
        /// Take the lock if it is free; never waits.
        bool try_lock() {
            return !locked_.load(std::memory_order_relaxed) && !locked_.exchange(true, std::memory_order_acquire);
        }
        /// Release the lock (a plain store: it does not wait for earlier stores to finish).
        void unlock() { locked_.store(false, std::memory_order_release); }

    private:
        std::atomic<bool> locked_{false};
    };

}  // namespace kestrel::detail
