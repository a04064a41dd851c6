// SPDX-License-Identifier: MIT
#include "kestrel/framework/Reactor.hpp"

namespace kestrel {

    std::string_view to_string(LogLevel level) {
        switch (level) {
            case TRACE:
                return "TRACE";
            case DEBUG:
                return "DEBUG";
            case INFO:
                return "INFO";
            case WARN:
                return "WARN";
            case ERROR:
                return "ERROR";
            case FATAL:
                return "FATAL";
        }
        return "UNKNOWN";
    }

    Reactor::Reactor(Environment environment)
        : powerplant(*environment.plant),
          reactor_name(std::move(environment.reactor_name)),
          log_level(environment.log_level) {}

    Reactor::~Reactor() {
        // a destroyed reactor's reactions must never run again
        std::vector<std::shared_ptr<Reaction>> reactions;
        {
            const std::lock_guard lock(reactions_mutex_);
            reactions.swap(reactions_);
        }
        for (auto& r : reactions) {
            r->unbind();
        }
    }

    void Reactor::adopt(std::shared_ptr<Reaction> reaction) {
        const std::lock_guard lock(reactions_mutex_);
        reactions_.push_back(std::move(reaction));
    }

    std::vector<ReactionHandle> Reactor::reactions() const {
        const std::lock_guard lock(reactions_mutex_);
        std::vector<ReactionHandle> out;
        out.reserve(reactions_.size());
        for (const auto& r : reactions_) {
            out.emplace_back(r);
        }
        return out;
    }

}  // namespace kestrel
