// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "kestrel/framework/Clock.hpp"

namespace kestrel {

    /// Log levels, lowest first. Unscoped like NUClear's so a reactor writes `log<INFO>(...)`.
    enum LogLevel : std::uint8_t { TRACE, DEBUG, INFO, WARN, ERROR, FATAL };

    /// "TRACE", "DEBUG", ... "FATAL".
    [[nodiscard]] std::string_view to_string(LogLevel level);

    /// One log line, emitted inline as an ordinary message by Reactor::log (a handler reactor prints or stores it).
    struct LogMessage {
        LogLevel level         = INFO;  ///< the level the line was logged at
        LogLevel display_level = INFO;  ///< the reactor's threshold when it was logged
        std::string reactor;            ///< name of the reactor that logged it ("PowerPlant" for the plant itself)
        std::string reaction;           ///< label of the reaction that was running, empty outside reactions
        std::uint64_t task_id = 0;      ///< id of the task that was running, 0 outside reactions
        Clock::time_point time;         ///< the plant's clock when it was logged
        std::string text;               ///< the arguments, space-joined
    };

}  // namespace kestrel
