// SPDX-License-Identifier: MIT
#include "kestrel/framework/Harness.hpp"

#include <ostream>

#include <gtest/gtest.h>

using namespace std::chrono_literals;
using namespace kestrel;
using kestrel::testing::Harness;

namespace {
    struct Ping {
        int n = 0;
    };
    struct Pong {
        int n = 0;
    };
    std::ostream& operator<<(std::ostream& out, const Pong& p) {
        return out << "pong " << p.n;
    }
    struct Tick {};

    /// the module under test: answers each Ping with a Pong 100 ms later, and ticks at 2 Hz
    class Echo : public Reactor {
    public:
        explicit Echo(Environment env) : Reactor(std::move(env)) {
            on<Trigger<Ping>>().then(
                [this](const Ping& p) { emit<Scope::DELAY>(std::make_unique<Pong>(Pong{p.n}), 100ms); });
            on<Every<500, std::chrono::milliseconds>>().then([this] { emit(std::make_unique<Tick>()); });
        }
    };
}  // namespace

TEST(Harness, RecordsChosenEmitsInOrderWithTimes) {
    Harness h;
    h.install<Echo>();
    h.record<Pong>();
    h.record<Ping>([](const Ping& p) { return std::to_string(p.n); });
    h.start();
    h.emit(std::make_unique<Ping>(Ping{1}));
    h.emit(std::make_unique<Ping>(Ping{2}));
    EXPECT_TRUE(h.expect_within({"(anonymous namespace)::Ping: 1",
                                 "(anonymous namespace)::Ping: 2",
                                 "(anonymous namespace)::Pong: pong 1",
                                 "(anonymous namespace)::Pong: pong 2"},
                                1s));
    ASSERT_EQ(h.events().size(), 4U);
    EXPECT_EQ(h.events()[2].time, Clock::time_point(100ms));
    // it stopped as soon as the events were there, not at the timeout
    EXPECT_EQ(h.plant().clock().now(), Clock::time_point(100ms));
}

TEST(Harness, MismatchFailsWithADiff) {
    Harness h;
    h.install<Echo>();
    h.record<Pong>();
    h.start();
    h.emit(std::make_unique<Ping>(Ping{1}));
    h.emit(std::make_unique<Ping>(Ping{3}));
    const auto result =
        h.expect_within({"(anonymous namespace)::Pong: pong 1", "(anonymous namespace)::Pong: pong 2"}, 1s);
    ASSERT_FALSE(result);
    const std::string message = result.message();
    EXPECT_NE(message.find("  (anonymous namespace)::Pong: pong 1\n"), std::string::npos) << message;
    EXPECT_NE(message.find("- (anonymous namespace)::Pong: pong 2\n"), std::string::npos) << message;
    EXPECT_NE(message.find("+ (anonymous namespace)::Pong: pong 3\n"), std::string::npos) << message;
}

TEST(Harness, TimeoutFailsAndSaysSo) {
    Harness h;
    h.install<Echo>();
    h.record<Tick>();
    h.start();
    // three ticks need 1.5 s; allow only 1.2 s
    const auto result = h.expect_within(
        {"(anonymous namespace)::Tick", "(anonymous namespace)::Tick", "(anonymous namespace)::Tick"}, 1200ms);
    ASSERT_FALSE(result);
    const std::string message = result.message();
    EXPECT_NE(message.find("timed out after 1.2 s of plant time with 2 of 3"), std::string::npos) << message;
    EXPECT_NE(message.find("- (anonymous namespace)::Tick\n"), std::string::npos) << message;
    EXPECT_EQ(h.plant().clock().now(), Clock::time_point(1200ms));
}

TEST(Harness, DiffMarksInsertionsAndDeletions) {
    EXPECT_EQ(kestrel::testing::diff({"a", "b", "c"}, {"a", "x", "c", "d"}), "  a\n+ x\n- b\n  c\n+ d\n");
    EXPECT_EQ(kestrel::testing::diff({}, {}), "");
}

TEST(Harness, EventsEqualNamesTheFirstDifferenceAndCountsMissingAndExtraEvents) {
    using kestrel::testing::events_equal;
    EXPECT_TRUE(events_equal({"a", "b"}, {"a", "b"}));
    EXPECT_TRUE(events_equal({}, {}));

    // a changed line and one more at the end: the message leads with where they part, then the diff
    const auto changed = events_equal({"a", "b", "c"}, {"a", "x", "c", "d"});
    ASSERT_FALSE(changed);
    EXPECT_EQ(std::string(changed.message()),
              "event lists differ from line 2: expected \"b\", got \"x\"; 1 missing, 2 extra "
              "(- expected only, + actual only):\n  a\n+ x\n- b\n  c\n+ d\n");

    // one side ends first
    const auto missing = events_equal({"a", "b"}, {"a"});
    ASSERT_FALSE(missing);
    EXPECT_EQ(std::string(missing.message()),
              "event lists differ from line 2: expected \"b\", got nothing (the list ends); 1 missing, 0 extra "
              "(- expected only, + actual only):\n  a\n- b\n");
    const auto extra = events_equal({}, {"a"});
    ASSERT_FALSE(extra);
    EXPECT_EQ(std::string(extra.message()),
              "event lists differ from line 1: expected nothing (the list ends), got \"a\"; 0 missing, 1 extra "
              "(- expected only, + actual only):\n+ a\n");
}
