// SPDX-License-Identifier: MIT
#include "kestrel/framework/Clock.hpp"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

using namespace std::chrono_literals;
using kestrel::Clock;

TEST(Clock, SimulatedMovesOnlyWhenSet) {
    Clock clock(Clock::Source::SIMULATED, Clock::time_point(5s));
    EXPECT_EQ(clock.now(), Clock::time_point(5s));
    std::this_thread::sleep_for(2ms);
    EXPECT_EQ(clock.now(), Clock::time_point(5s));
    clock.set(Clock::time_point(7s));
    EXPECT_EQ(clock.now(), Clock::time_point(7s));
    EXPECT_FALSE(clock.real_until(Clock::time_point(8s)).has_value());
    EXPECT_EQ(clock.real_until(Clock::time_point(6s)).value(), 0ns);
}

TEST(Clock, RealClockReadsUnixTimeAndAdvances) {
    Clock clock;
    const auto unix_now = std::chrono::system_clock::now().time_since_epoch();
    EXPECT_LT(std::chrono::abs(clock.now().time_since_epoch() - unix_now), 5s);
    const auto a = clock.now();
    std::this_thread::sleep_for(2ms);
    EXPECT_GT(clock.now(), a);
}

TEST(Clock, PauseStopsTimeAndResumeRestoresTheFactor) {
    Clock clock;
    clock.set_rtf(2.0);
    clock.pause();
    EXPECT_EQ(clock.rtf(), 0.0);
    const auto a = clock.now();
    std::this_thread::sleep_for(3ms);
    EXPECT_EQ(clock.now(), a);
    EXPECT_FALSE(clock.real_until(a + 1s).has_value());
    clock.resume();
    EXPECT_EQ(clock.rtf(), 2.0);
    // at rtf 2 one simulated second takes half a real second
    const auto real = clock.real_until(clock.now() + 1s);
    ASSERT_TRUE(real.has_value());
    EXPECT_LE(*real, 500ms);
    EXPECT_GT(*real, 400ms);
}

TEST(Clock, ListenerHearsChanges) {
    Clock clock(Clock::Source::SIMULATED);
    int calls = 0;
    clock.set_listener([&] { ++calls; });
    clock.set(Clock::time_point(1s));
    clock.set_rtf(0.5);
    EXPECT_EQ(calls, 2);
}
