// SPDX-License-Identifier: MIT
// WakeSignal's system calls: FUTEX_WAIT and FUTEX_WAKE on the counter.
#include "WakeSignal.hpp"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace kestrel::detail {

    namespace {
        void futex(std::atomic<std::uint32_t>& word, int op, std::uint32_t value) {
            // the futex word is the atomic's own storage (a lock-free std::atomic<std::uint32_t> is the word)
            syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), op, value, nullptr, nullptr, 0);
        }
    }  // namespace

    void WakeSignal::futex_wait(std::uint32_t seen) {
        futex(count_, FUTEX_WAIT_PRIVATE, seen);
    }

    void WakeSignal::futex_wake(int threads) {
        futex(count_, FUTEX_WAKE_PRIVATE, static_cast<std::uint32_t>(threads));
    }

}  // namespace kestrel::detail
