// SPDX-License-Identifier: MIT
// ParkedTasks: parking a task, and emptying the parking at a forced shutdown or when the plant goes.
#include "ParkedTasks.hpp"

#include <algorithm>
#include <iterator>

namespace kestrel::detail {

    void ParkedTasks::push(Task&& task) {
        // the first blocked task of a reaction opens its FIFO; the FIFO stays for the next backlog
        auto it = std::find_if(
            by_reaction_.begin(), by_reaction_.end(), [&](const auto& e) { return e.first == task.reaction; });
        if (it == by_reaction_.end()) {
            by_reaction_.emplace_back(task.reaction, TaskQueue{});
            it = std::prev(by_reaction_.end());
        }
        it->second.push_back(std::move(task));
        ++size_;
    }

    std::size_t ParkedTasks::take_all(std::vector<Task>& out) {
        const std::size_t taken = size_;
        for (auto& [reaction, waiting] : by_reaction_) {
            while (!waiting.empty()) {
                out.push_back(waiting.take_front());
            }
        }
        size_ = 0;
        return taken;
    }

    void ParkedTasks::clear() {
        by_reaction_.clear();
        size_ = 0;
    }

}  // namespace kestrel::detail
