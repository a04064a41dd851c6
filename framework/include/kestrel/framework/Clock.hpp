// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>

namespace kestrel {

    /// A PowerPlant's clock: real (wall time scaled by a real-time factor) or simulated (moves only when set).
    ///
    /// Each plant owns one; every timer (Every, delay emits, the Director's Wait) and every timestamp uses it, so a
    /// simulator can drive time. `Clock::time_point` is the type messages use for timestamps. A real clock reads
    /// `epoch + (steady_now - base) * rtf`, starting at the Unix time of its construction; a real-time factor of 0
    /// pauses it. A simulated clock starts at the time it is given (default 0) and changes only through set().
    /// All members are thread-safe.
    class Clock {
    public:
        using duration   = std::chrono::nanoseconds;
        using rep        = duration::rep;
        using period     = duration::period;
        using time_point = std::chrono::time_point<Clock, duration>;

        /// REAL follows the machine's steady clock (scaled); SIMULATED moves only through set().
        enum class Source { REAL, SIMULATED };

        /// A real clock starting at the current Unix time, or a simulated one starting at `start`.
        explicit Clock(Source source = Source::REAL, time_point start = time_point{});

        /// The current time of this clock.
        [[nodiscard]] time_point now() const;
        /// Jumps to `t` (timers are not moved; see PowerPlant::time_travel for that).
        void set(time_point t);
        /// Sets the real-time factor (1 = real time, 0 = paused, 2 = twice as fast); a no-op on simulated clocks.
        void set_rtf(double rtf);
        [[nodiscard]] double rtf() const;
        /// Shorthands for set_rtf(0) and set_rtf(the factor before the pause, default 1).
        void pause();
        void resume();
        [[nodiscard]] Source source() const { return source_; }

        /// Real (steady) time until this clock reaches `t`; nullopt when it never gets there by itself
        /// (simulated or paused). Zero when `t` has passed.
        [[nodiscard]] std::optional<std::chrono::nanoseconds> real_until(time_point t) const;

        /// Called (outside the lock) after every change of time or rate; the plant uses it to wake its timers.
        void set_listener(std::function<void()> listener);

        /// Seconds since this clock's zero as a double (for logs and plots).
        [[nodiscard]] static double seconds(time_point t) {
            return std::chrono::duration<double>(t.time_since_epoch()).count();
        }

    private:
        [[nodiscard]] time_point now_locked() const;
        /// this clock's time now, for a clock that read `epoch` at steady time `base` and runs at `rtf`
        [[nodiscard]] time_point at(time_point epoch, std::chrono::steady_clock::time_point base, double rtf) const;
        void notify();

        const Source source_;
        mutable std::mutex mutex_;
        time_point epoch_;                            ///< this clock's time at base_
        std::chrono::steady_clock::time_point base_;  ///< steady time when epoch_ was taken
        double rtf_        = 1.0;
        double paused_rtf_ = 1.0;
        // a copy of (epoch_, base_, rtf_) that now() reads without the lock (a sequence lock: writers, who hold
        // the mutex, make seq_ odd while they change the copy; a reader retries when it saw an odd or changed seq_)
        void publish();
        std::atomic<std::uint64_t> seq_{0};
        std::atomic<rep> published_epoch_{0};
        std::atomic<std::chrono::steady_clock::rep> published_base_{0};
        std::atomic<double> published_rtf_{1.0};
        std::function<void()> listener_;
    };

}  // namespace kestrel
