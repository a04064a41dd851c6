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
    }

    Clock::time_point Clock::now_locked() const {
        if (source_ == Source::SIMULATED || rtf_ == 0.0) {
            return epoch_;
        }
        const auto real = std::chrono::steady_clock::now() - base_;
        if (rtf_ == 1.0) {
            return epoch_ + std::chrono::duration_cast<duration>(real);
        }
        return epoch_ + duration(static_cast<rep>(static_cast<double>(real.count()) * rtf_));
    }

    Clock::time_point Clock::now() const {
        const std::lock_guard lock(mutex_);
        return now_locked();
    }

    void Clock::set(time_point t) {
        {
            const std::lock_guard lock(mutex_);
            epoch_ = t;
            base_  = std::chrono::steady_clock::now();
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
