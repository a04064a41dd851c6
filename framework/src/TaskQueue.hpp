// SPDX-License-Identifier: MIT
// TaskQueue: a FIFO of tasks kept by value in one growing ring (no allocation per task once warm).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "kestrel/framework/Reaction.hpp"

namespace kestrel::detail {

    /// A double-ended FIFO of tasks in a ring whose capacity is a power of two and only grows. The scheduler
    /// keeps one per priority band (and per reaction for parked tasks); tasks are taken from the front or the
    /// back only.
    class TaskQueue {
    public:
        [[nodiscard]] bool empty() const { return size_ == 0; }
        [[nodiscard]] std::size_t size() const { return size_; }
        /// The i-th task from the front (i < size()).
        Task& at(std::size_t i) { return slots_[(head_ + i) & (slots_.size() - 1)]; }

        /// Append at the back (the ring doubles when full).
        void push_back(Task&& task) {
            if (size_ == slots_.size()) {
                grow();
            }
            at(size_) = std::move(task);
            ++size_;
        }
        /// Put in front of every queued task (how a batch hands back what it did not run).
        void push_front(Task&& task) {
            if (size_ == slots_.size()) {
                grow();
            }
            head_ = (head_ + slots_.size() - 1) & (slots_.size() - 1);
            at(0) = std::move(task);
            ++size_;
        }
        /// Remove and return the front task (not empty()).
        Task take_front() {
            Task out = std::move(at(0));
            head_    = (head_ + 1) & (slots_.size() - 1);
            --size_;
            return out;
        }
        /// Remove and return the back task (not empty()).
        Task take_back() {
            --size_;
            return std::move(at(size_));
        }
        /// Destroy every queued task (and the data it holds); the ring keeps its capacity.
        void clear();
        /// Exchange contents and rings in constant time.
        void swap(TaskQueue& other) noexcept {
            slots_.swap(other.slots_);
            std::swap(head_, other.head_);
            std::swap(size_, other.size_);
        }

    private:
        /// double the ring (at least 16 slots), keeping the order, front at slot 0
        void grow();

        std::vector<Task> slots_;  ///< capacity is a power of two
        std::size_t head_ = 0;
        std::size_t size_ = 0;
    };

}  // namespace kestrel::detail
