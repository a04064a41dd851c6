// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/framework/Reactor.hpp"

namespace kestrel::testing {

    /// One recorded emit: when (plant clock), which type and its description.
    struct Event {
        Clock::time_point time;
        std::string type;  ///< demangled type name
        std::string text;  ///< what the describe function (or operator<<) made of it
        /// "Type: text" (or "Type" when there is no text); the form expect() compares.
        [[nodiscard]] std::string line() const { return text.empty() ? type : type + ": " + text; }
    };

    /// Readable line diff of expected vs actual: "  same", "- only expected", "+ only actual" (LCS based).
    [[nodiscard]] std::string diff(const std::vector<std::string>& expected, const std::vector<std::string>& actual);

    /// Success when the event lists are equal; otherwise a failure whose message names the first differing line
    /// (1-based, with both sides), counts the missing (expected only) and extra (actual only) events and ends with
    /// diff(). The one comparison every reactor test of an event list uses: `EXPECT_TRUE(events_equal(want, got))`.
    [[nodiscard]] ::testing::AssertionResult events_equal(const std::vector<std::string>& expected,
                                                          const std::vector<std::string>& actual);

    /// Test harness for modules: a one-thread stepped plant on a simulated clock that records chosen emits.
    ///
    /// ```cpp
    /// kestrel::testing::Harness h;
    /// h.install<Tracker>();
    /// h.record<Balls>([](const Balls& b) { return std::to_string(b.count); });
    /// h.start();
    /// h.emit(std::make_unique<Image>(...));
    /// EXPECT_TRUE(h.expect_within({"Balls: 1"}, 1s));  // fails with a diff on mismatch or on timeout
    /// ```
    /// Recording runs at REALTIME priority so events appear in emit order; inline emits are recorded at once.
    class Harness {
    public:
        /// A stepped plant whose clock starts at `start`.
        explicit Harness(Clock::time_point start = Clock::time_point{});

        [[nodiscard]] PowerPlant& plant() { return plant_; }

        template <typename R, typename... Args>
        R& install(Args&&... args) {
            return plant_.install<R>(std::forward<Args>(args)...);
        }

        /// Record every emit of T as an event, described by `describe` (default: operator<< if T has one, else
        /// the type name alone).
        template <typename T>
        void record(std::function<std::string(const T&)> describe = {}) {
            if (!describe) {
                describe = [](const T& value) -> std::string {
                    if constexpr (requires(std::ostream & o, const T& v) { o << v; }) {
                        std::ostringstream out;
                        out << value;
                        return out.str();
                    } else {
                        (void)value;
                        return {};
                    }
                };
            }
            recorder_->watch<T>(std::move(describe), demangle(typeid(T).name()));
        }

        /// Start the plant (Startup and everything it causes run).
        void start() { plant_.start(); }
        /// Emit (LOCAL) and run everything it causes, without moving the clock.
        template <typename T>
        void emit(std::unique_ptr<T> data) {
            plant_.emit(std::move(data));
            plant_.run_until_idle();
        }
        void advance_by(Clock::duration d) { plant_.advance_by(d); }
        void advance_to(Clock::time_point t) { plant_.advance_to(t); }

        [[nodiscard]] const std::vector<Event>& events() const { return recorder_->events; }
        /// The events as "Type: text" lines.
        [[nodiscard]] std::vector<std::string> lines() const;
        void clear() { recorder_->events.clear(); }

        /// The recorded lines equal `expected`; otherwise fails like events_equal().
        [[nodiscard]] ::testing::AssertionResult expect(const std::vector<std::string>& expected) const;
        /// Advances the clock timer by timer until as many events as expected were recorded or `timeout` of plant
        /// time passed, then compares like expect(); on a timeout the failure says so, with the diff.
        [[nodiscard]] ::testing::AssertionResult expect_within(const std::vector<std::string>& expected,
                                                               Clock::duration timeout);

    private:
        class Recorder : public Reactor {
        public:
            explicit Recorder(Environment env) : Reactor(std::move(env)) {}
            template <typename T>
            void watch(std::function<std::string(const T&)> describe, std::string type) {
                std::string label = "record " + type;
                on<Trigger<T>, Priority::REALTIME>().then(
                    std::move(label), [this, describe = std::move(describe), type = std::move(type)](const T& value) {
                        events.push_back(Event{powerplant.clock().now(), type, describe(value)});
                    });
            }
            std::vector<Event> events;
        };

        PowerPlant plant_;
        Recorder* recorder_;
    };

}  // namespace kestrel::testing
