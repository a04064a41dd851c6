// SPDX-License-Identifier: MIT
// ParkedTasks: the group-blocked tasks of one priority band, one FIFO per reaction.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "TaskQueue.hpp"

namespace kestrel::detail {

    /// Tasks that the scheduler stepped over at the front of a band because their Sync/Group was full, one FIFO
    /// per reaction (the tasks of a reaction share its groups). All of them are older than whatever is still in
    /// the band's queue, so the oldest one whose groups are free is the band's next task, and no task is taken
    /// from inside a queue: a backlog of blocked tasks costs nothing per take.
    class ParkedTasks {
    public:
        /// Tasks parked in all the reactions' FIFOs.
        [[nodiscard]] std::size_t size() const { return size_; }

        /// Park a task behind the parked tasks of its reaction.
        void push(Task&& task);

        /// The FIFO whose front task is the oldest (lowest id) of those for which `runnable(task)` holds, or null.
        /// Only each FIFO's front is looked at: a reaction's tasks wait on the same groups.
        template <typename Runnable>
        TaskQueue* oldest(Runnable&& runnable) {
            TaskQueue* found = nullptr;
            for (auto& [reaction, waiting] : by_reaction_) {
                if (!waiting.empty() && runnable(waiting.at(0)) &&
                    (found == nullptr || waiting.at(0).id < found->at(0).id)) {
                    found = &waiting;
                }
            }
            return found;
        }

        /// Unpark the front task of `waiting` (a FIFO oldest() returned).
        Task take_front(TaskQueue& waiting) {
            --size_;
            return waiting.take_front();
        }

        /// Move every parked task to the back of `out` (reaction by reaction, each in its order); returns how many.
        std::size_t take_all(std::vector<Task>& out);

        /// Destroy every parked task and forget the reactions.
        void clear();

    private:
        std::vector<std::pair<const Reaction*, TaskQueue>> by_reaction_;  ///< one entry per grouped reaction
        std::size_t size_ = 0;
    };

}  // namespace kestrel::detail
