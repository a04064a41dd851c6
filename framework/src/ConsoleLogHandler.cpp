// SPDX-License-Identifier: MIT
#include "kestrel/framework/ConsoleLogHandler.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace kestrel {

    namespace {
        /// clock readings above this many seconds (2001) are Unix time
        constexpr double UNIX_TIME_THRESHOLD = 1e9;
    }  // namespace

    ConsoleLogHandler::ConsoleLogHandler(Environment environment)
        : ConsoleLogHandler(std::move(environment), std::cerr) {}

    ConsoleLogHandler::ConsoleLogHandler(Environment environment, std::ostream& out)
        : Reactor(std::move(environment)), out_(out) {
        on<Trigger<LogMessage>>().then("print", [this](const LogMessage& m) {
            if (m.level < m.display_level) {
                return;
            }
            // one formatted line per message; the lock keeps lines from different threads whole
            // a real clock reads Unix time: show it as UTC time of day; a simulated one as seconds since zero
            std::array<char, 32> stamp{};
            const double seconds = Clock::seconds(m.time);
            if (seconds > UNIX_TIME_THRESHOLD) {
                const auto day_ms = static_cast<long long>(std::fmod(seconds, 86400.0) * 1000.0);
                std::snprintf(stamp.data(),
                              stamp.size(),
                              "%02lld:%02lld:%02lld.%03lld",
                              day_ms / 3600000,
                              day_ms / 60000 % 60,
                              day_ms / 1000 % 60,
                              day_ms % 1000);
            } else {
                std::snprintf(stamp.data(), stamp.size(), "%10.3f", seconds);
            }
            const std::lock_guard lock(mutex_);
            out_ << '[' << stamp.data() << ' ' << to_string(m.level) << (m.level == INFO || m.level == WARN ? " " : "")
                 << "] " << m.reactor << ": " << m.text << '\n';
            out_.flush();
        });
    }

}  // namespace kestrel
