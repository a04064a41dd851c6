// SPDX-License-Identifier: MIT
#include "kestrel/framework/ConsoleLogHandler.hpp"

#include <array>
#include <cstdio>
#include <iostream>

namespace kestrel {

    ConsoleLogHandler::ConsoleLogHandler(Environment environment)
        : ConsoleLogHandler(std::move(environment), std::cerr) {}

    ConsoleLogHandler::ConsoleLogHandler(Environment environment, std::ostream& out)
        : Reactor(std::move(environment)), out_(out) {
        on<Trigger<LogMessage>>().then("print", [this](const LogMessage& m) {
            if (m.level < m.display_level) {
                return;
            }
            // one formatted line per message; the lock keeps lines from different threads whole
            std::array<char, 32> stamp{};
            std::snprintf(stamp.data(), stamp.size(), "%10.3f", Clock::seconds(m.time));
            const std::lock_guard lock(mutex_);
            out_ << '[' << stamp.data() << ' ' << to_string(m.level) << (m.level == INFO || m.level == WARN ? " " : "")
                 << "] " << m.reactor << ": " << m.text << '\n';
            out_.flush();
        });
    }

}  // namespace kestrel
