// SPDX-License-Identifier: MIT
#include "kestrel/framework/Clock.hpp"

namespace kestrel {

    Clock::Clock(Source source, time_point start)
        : source_(source), epoch_(start), base_(std::chrono::steady_clock::now()) {
        // a real clock reads Unix time so timestamps mean something outside the process
        if (source_ == Source::REAL) {
            epoch_ =
                time_point(std::chrono::duration_cast<duration>(std::chrono::system_clock::now().time_since_epoch()));
        }
        publish();
    }

    Clock::time_point Clock::at(time_point epoch, std::chrono::steady_clock::time_point base, double rtf) const {
        if (source_ == Source::SIMULATED || rtf == 0.0) {
            return epoch;
        }
        const auto real = std::chrono::steady_clock::now() - base;
        if (rtf == 1.0) {
            return epoch + std::chrono::duration_cast<duration>(real);
        }
        return epoch + duration(static_cast<rep>(static_cast<double>(real.count()) * rtf));
    }

    Clock::time_point Clock::now_locked() const {
        return at(epoch_, base_, rtf_);
    }

    Clock::time_point Clock::now() const {
        // every task reads the clock when it is made: no lock on this path
        while (true) {
            const std::uint64_t before = seq_.load(std::memory_order_acquire);
            if ((before & 1U) != 0) {
                continue;
            }
            // acquire loads keep the second look at seq_ after them (no fences: ThreadSanitizer has none)
            const time_point epoch(duration(published_epoch_.load(std::memory_order_acquire)));
            const std::chrono::steady_clock::time_point base(
                std::chrono::steady_clock::duration(published_base_.load(std::memory_order_acquire)));
            const double rtf = published_rtf_.load(std::memory_order_acquire);
            if (seq_.load(std::memory_order_relaxed) == before) {
                return at(epoch, base, rtf);
            }
        }
    }

    void Clock::publish() {
        const std::uint64_t seq = seq_.load(std::memory_order_relaxed);
        // release stores: none of them becomes visible before the odd sequence number
        seq_.store(seq + 1, std::memory_order_relaxed);
        published_epoch_.store(epoch_.time_since_epoch().count(), std::memory_order_release);
        published_base_.store(base_.time_since_epoch().count(), std::memory_order_release);
        published_rtf_.store(rtf_, std::memory_order_release);
        seq_.store(seq + 2, std::memory_order_release);
    }

    void Clock::set(time_point t) {
        {
            const std::lock_guard lock(mutex_);
            epoch_ = t;
            base_  = std::chrono::steady_clock::now();
            publish();
        }
        notify();
    }

    void Clock::set_rtf(double rtf) {
        if (!(rtf >= 0.0)) {
            rtf = 0.0;
        }
        {
            const std::lock_guard lock(mutex_);
            // re-base so the change applies from now on and time stays continuous
            epoch_ = now_locked();
            base_  = std::chrono::steady_clock::now();
            if (rtf_ != 0.0) {
                paused_rtf_ = rtf_;
            }
            rtf_ = rtf;
            publish();
        }
        notify();
    }

    double Clock::rtf() const {
        const std::lock_guard lock(mutex_);
        return rtf_;
    }

    void Clock::pause() {
        set_rtf(0.0);
    }

    void Clock::resume() {
        double rtf = 1.0;
        {
            const std::lock_guard lock(mutex_);
            if (rtf_ != 0.0) {
                return;
            }
            rtf = paused_rtf_;
        }
        set_rtf(rtf);
    }

    std::optional<std::chrono::nanoseconds> Clock::real_until(time_point t) const {
        const std::lock_guard lock(mutex_);
        const auto now = now_locked();
        if (t <= now) {
            return std::chrono::nanoseconds(0);
        }
        if (source_ == Source::SIMULATED || rtf_ == 0.0) {
            return std::nullopt;
        }
        return std::chrono::nanoseconds(static_cast<rep>(static_cast<double>((t - now).count()) / rtf_));
    }

    void Clock::set_listener(std::function<void()> listener) {
        const std::lock_guard lock(mutex_);
        listener_ = std::move(listener);
    }

    void Clock::notify() {
        std::function<void()> listener;
        {
            const std::lock_guard lock(mutex_);
            listener = listener_;
        }
        if (listener) {
            listener();
        }
    }

}  // namespace kestrel
