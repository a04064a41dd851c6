// SPDX-License-Identifier: MIT
// TimerQueue: arming, taking and moving the plant's timers.
#include "TimerQueue.hpp"

namespace kestrel::detail {

    std::optional<Clock::time_point> TimerQueue::next_due() const {
        if (timers_.empty()) {
            return std::nullopt;
        }
        return timers_.begin()->first.first;
    }

    void TimerQueue::add(Clock::time_point due, Timer timer) {
        timers_.emplace(Key{due, sequence_++}, std::move(timer));
    }

    std::optional<TimerQueue::Due> TimerQueue::take_due(Clock::time_point limit) {
        if (timers_.empty() || timers_.begin()->first.first > limit) {
            return std::nullopt;
        }
        auto node                   = timers_.extract(timers_.begin());
        const Clock::time_point due = node.key().first;
        Timer timer                 = std::move(node.mapped());
        // an Every timer keeps its cadence from the scheduled time, as long as its reaction is bound
        if (!timer.delay) {
            auto r = timer.reaction.lock();
            if (!r || !r->bound()) {
                return Due{due, Timer{}};
            }
            add(due + timer.period, timer);
        }
        return Due{due, std::move(timer)};
    }

    void TimerQueue::shift(Clock::duration offset) {
        // the arming sequence moves with each timer, so ties keep their order
        std::map<Key, Timer> moved;
        for (auto& [key, timer] : timers_) {
            moved.emplace(Key{key.first + offset, key.second}, std::move(timer));
        }
        timers_.swap(moved);
    }

}  // namespace kestrel::detail
