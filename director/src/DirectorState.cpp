// SPDX-License-Identifier: MIT
#include "kestrel/director/DirectorState.hpp"

#include <map>
#include <sstream>

namespace kestrel::director {

    namespace {
        std::string join(const std::vector<std::string>& items, const char* sep) {
            std::string out;
            for (const auto& s : items) {
                if (!out.empty()) {
                    out += sep;
                }
                out += s;
            }
            return out;
        }
    }  // namespace

    std::string to_string(const DirectorState& state) {
        std::map<std::uint64_t, const DirectorState::Task*> tasks;
        for (const auto& t : state.tasks) {
            tasks[t.id] = &t;
        }
        auto task_text = [&](std::uint64_t id) {
            auto it = tasks.find(id);
            if (it == tasks.end()) {
                std::string unknown = "#";
                unknown += std::to_string(id);
                return unknown;
            }
            const auto& t = *it->second;
            std::ostringstream os;
            os << t.type << "#" << t.id;
            if (!t.name.empty()) {
                os << " '" << t.name << "'";
            }
            os << " (prio " << t.priority << (t.optional ? ", optional" : "") << ", from " << t.requester << ")";
            return os.str();
        };

        std::ostringstream os;
        os << "DirectorState v" << state.version << "\n";
        // states first: they explain When gating
        if (!state.states.empty()) {
            os << "states:";
            for (const auto& s : state.states) {
                os << " " << s.type << "=" << s.value;
            }
            os << "\n";
        }
        for (const auto& g : state.groups) {
            os << (g.root ? "root " : "group ") << g.type;
            if (g.active_task != 0) {
                os << ": running " << task_text(g.active_task);
            } else if (!g.root) {
                os << ": idle";
            }
            if (g.done) {
                os << (g.failure.empty() ? " [done]" : " [failed: " + g.failure + "]");
            }
            if (g.waiting) {
                os << " [waiting]";
            }
            os << "\n";
            for (const auto& p : g.providers) {
                os << "  " << (p.active ? "* " : "  ") << p.kind << " " << p.name;
                if (!p.enabled) {
                    os << " (disabled)";
                }
                if (!p.whens.empty()) {
                    os << " when {" << join(p.whens, ", ") << "}";
                }
                if (!p.causing.empty()) {
                    os << " causing {" << join(p.causing, ", ") << "}";
                }
                if (!p.needs.empty()) {
                    os << " needs {" << join(p.needs, ", ") << "}";
                }
                os << "\n";
            }
            if (g.pushing_task != 0) {
                os << "  pushed by " << task_text(g.pushing_task) << " onto provider #" << g.pushed_provider << "\n";
            }
            for (auto id : g.watchers) {
                os << "  waiting: " << task_text(id) << "\n";
            }
            for (auto id : g.subtasks) {
                auto it = tasks.find(id);
                os << "  emits " << task_text(id);
                if (it != tasks.end()) {
                    os << " [" << it->second->status << "]";
                    if (it->second->status != "running" && !it->second->watching.empty()) {
                        os << " watching {" << join(it->second->watching, ", ") << "}";
                    }
                }
                os << "\n";
            }
        }
        return os.str();
    }

}  // namespace kestrel::director
