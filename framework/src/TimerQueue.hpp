// SPDX-License-Identifier: MIT
// TimerQueue: the plant's pending timers (Every cadences and delay emits), in time order, ties in arming order.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "kestrel/framework/Clock.hpp"
#include "kestrel/framework/Reaction.hpp"

namespace kestrel::detail {

    /// One pending timer: an Every timer of a reaction, or a delay emit of `emission`.
    struct Timer {
        std::weak_ptr<Reaction> reaction;  ///< Every timers
        Clock::duration period{};
        bool delay = false;  ///< a delay emit of `emission` (else an Every timer)
        Emission emission;
    };

    /// Pending timers ordered by due time, then by the order they were armed (so a stepped run is reproducible).
    /// Not thread-safe: the plant guards it with its scheduler lock.
    class TimerQueue {
    public:
        /// A timer taken from the queue with the time it was due.
        using Due = std::pair<Clock::time_point, Timer>;

        [[nodiscard]] bool empty() const { return timers_.empty(); }
        /// When the first timer is due, if any.
        [[nodiscard]] std::optional<Clock::time_point> next_due() const;

        /// Arm `timer` for `due` (after every timer already armed for the same time).
        void add(Clock::time_point due, Timer timer);
        /// Take the first timer if it is due at or before `limit`. An Every timer is re-armed one period after the
        /// time it was due (no drift); one whose reaction is gone or unbound is dropped and comes back empty (no
        /// reaction, not a delay) so the caller fires nothing.
        std::optional<Due> take_due(Clock::time_point limit);
        /// Move every timer by `offset`, keeping their order (a RELATIVE time travel).
        void shift(Clock::duration offset);
        /// Drop every timer.
        void clear() { timers_.clear(); }

    private:
        using Key = std::pair<Clock::time_point, std::uint64_t>;  ///< (due, arming sequence)
        std::map<Key, Timer> timers_;
        std::uint64_t sequence_ = 0;
    };

}  // namespace kestrel::detail
