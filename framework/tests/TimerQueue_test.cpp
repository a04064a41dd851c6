// SPDX-License-Identifier: MIT
// TimerQueue: time order with ties in arming order, the limit, Every re-arming without drift, unbound timers,
// and shifting.
#include "TimerQueue.hpp"

#include <chrono>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/framework/PowerPlant.hpp"

using kestrel::Clock;
using kestrel::Emission;
using kestrel::PowerPlant;
using kestrel::Reaction;
using kestrel::detail::Timer;
using kestrel::detail::TimerQueue;

namespace {
    using namespace std::chrono_literals;

    Clock::time_point at(Clock::duration d) {
        return Clock::time_point{} + d;
    }
    /// a delay-emit timer labelled `label`
    Timer delay(int label) {
        return Timer{{}, {}, true, Emission::of<int>(std::make_shared<const int>(label))};
    }
    /// the labels of every timer due up to `limit`, in the order taken
    std::vector<int> take_labels(TimerQueue& timers, Clock::time_point limit) {
        std::vector<int> labels;
        while (auto due = timers.take_due(limit)) {
            labels.push_back(*std::static_pointer_cast<const int>(due->second.emission.data));
        }
        return labels;
    }
}  // namespace

TEST(TimerQueue, TimersComeOutInTimeOrderTiesInArmingOrder) {
    TimerQueue timers;
    timers.add(at(3s), delay(30));
    timers.add(at(1s), delay(10));
    timers.add(at(2s), delay(20));
    timers.add(at(1s), delay(11));
    EXPECT_EQ(timers.next_due(), at(1s));
    EXPECT_EQ(take_labels(timers, at(10s)), (std::vector<int>{10, 11, 20, 30}));
    EXPECT_TRUE(timers.empty());
    EXPECT_EQ(timers.next_due(), std::nullopt);
}

TEST(TimerQueue, OnlyTimersDueAtOrBeforeTheLimitAreTaken) {
    TimerQueue timers;
    timers.add(at(2s), delay(20));
    timers.add(at(1s), delay(10));
    EXPECT_EQ(take_labels(timers, at(999ms)), std::vector<int>{});
    EXPECT_EQ(take_labels(timers, at(1s)), std::vector<int>{10});
    EXPECT_EQ(timers.next_due(), at(2s));
}

TEST(TimerQueue, AnEveryTimerIsReArmedFromItsScheduledTime) {
    PowerPlant plant(PowerPlant::stepped());
    auto reaction = std::make_shared<Reaction>(plant, nullptr, 1, "every", "R");
    TimerQueue timers;
    timers.add(at(1s), Timer{reaction, 1s, false, {}});
    // taken late (at 5 s), it still comes due at 1 s, 2 s, 3 s ...: no drift
    for (const auto expected : {1s, 2s, 3s}) {
        auto due = timers.take_due(at(5s));
        ASSERT_TRUE(due);
        EXPECT_EQ(due->first, at(expected));
        EXPECT_EQ(due->second.reaction.lock(), reaction);
        EXPECT_EQ(timers.next_due(), at(expected + 1s));
    }
}

TEST(TimerQueue, AnEveryTimerOfAnUnboundReactionComesBackEmptyAndStops) {
    PowerPlant plant(PowerPlant::stepped());
    auto reaction = std::make_shared<Reaction>(plant, nullptr, 1, "every", "R");
    TimerQueue timers;
    timers.add(at(1s), Timer{reaction, 1s, false, {}});
    reaction->unbind();
    auto due = timers.take_due(at(5s));
    ASSERT_TRUE(due);
    EXPECT_EQ(due->second.reaction.lock(), nullptr);
    EXPECT_FALSE(due->second.delay);
    EXPECT_TRUE(timers.empty());
}

TEST(TimerQueue, ShiftMovesEveryTimerAndKeepsTies) {
    TimerQueue timers;
    timers.add(at(2s), delay(20));
    timers.add(at(2s), delay(21));
    timers.add(at(1s), delay(10));
    timers.shift(10s);
    EXPECT_EQ(timers.next_due(), at(11s));
    EXPECT_EQ(take_labels(timers, at(11s)), std::vector<int>{10});
    EXPECT_EQ(take_labels(timers, at(12s)), (std::vector<int>{20, 21}));
}
