// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <mutex>

#include "kestrel/framework/Reactor.hpp"

namespace kestrel {

    /// Prints every LogMessage at or above its display level, one line each:
    /// `[    12.345 INFO ] kestrel::module::Walk: step 3 done`. Install it first so it sees every reactor's logs.
    class ConsoleLogHandler : public Reactor {
    public:
        /// Prints to std::cerr.
        explicit ConsoleLogHandler(Environment environment);
        /// Prints to `out` (tests pass a std::ostringstream); `out` must outlive the handler.
        ConsoleLogHandler(Environment environment, std::ostream& out);

    private:
        std::ostream& out_;
        std::mutex mutex_;
    };

}  // namespace kestrel
