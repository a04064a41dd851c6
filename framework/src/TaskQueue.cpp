// SPDX-License-Identifier: MIT
// TaskQueue's cold paths: growing the ring and clearing it.
#include "TaskQueue.hpp"

#include <algorithm>

namespace kestrel::detail {

    void TaskQueue::clear() {
        while (size_ > 0) {
            take_front();
        }
    }

    void TaskQueue::grow() {
        // move the tasks in queue order, so the front lands at slot 0 of the bigger ring
        std::vector<Task> bigger(std::max<std::size_t>(16, slots_.size() * 2));
        for (std::size_t i = 0; i < size_; ++i) {
            bigger[i] = std::move(at(i));
        }
        slots_.swap(bigger);
        head_ = 0;
    }

}  // namespace kestrel::detail
