// SPDX-License-Identifier: MIT
// TaskQueue: FIFO order across growth and wrap-around, front and back operations, swap, clear.
#include "TaskQueue.hpp"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

using kestrel::Task;
using kestrel::detail::TaskQueue;

namespace {
    Task task(std::uint64_t id) {
        Task t;
        t.id = id;
        return t;
    }

    std::vector<std::uint64_t> take_all(TaskQueue& queue) {
        std::vector<std::uint64_t> ids;
        while (!queue.empty()) {
            ids.push_back(queue.take_front().id);
        }
        return ids;
    }
}  // namespace

TEST(TaskQueue, KeepsFifoOrderWhileTheRingWrapsAndGrows) {
    TaskQueue queue;
    std::uint64_t next = 1;
    for (int i = 0; i < 10; ++i) {
        queue.push_back(task(next++));
    }
    // take some so the front moves, then push past the capacity so the ring grows from a wrapped state
    EXPECT_EQ(queue.take_front().id, 1U);
    EXPECT_EQ(queue.take_front().id, 2U);
    EXPECT_EQ(queue.take_front().id, 3U);
    for (int i = 0; i < 40; ++i) {
        queue.push_back(task(next++));
    }
    EXPECT_EQ(queue.size(), 47U);
    EXPECT_EQ(queue.at(0).id, 4U);
    EXPECT_EQ(queue.at(46).id, 50U);
    std::vector<std::uint64_t> expected;
    for (std::uint64_t id = 4; id <= 50; ++id) {
        expected.push_back(id);
    }
    EXPECT_EQ(take_all(queue), expected);
}

TEST(TaskQueue, PushFrontGoesAheadAndTakeBackTakesTheNewest) {
    TaskQueue queue;
    queue.push_back(task(2));
    queue.push_back(task(3));
    queue.push_front(task(1));  // wraps the head below slot 0
    queue.push_back(task(4));
    EXPECT_EQ(queue.take_back().id, 4U);
    EXPECT_EQ(take_all(queue), (std::vector<std::uint64_t>{1, 2, 3}));
    // push_front into an empty, never-grown queue
    TaskQueue fresh;
    fresh.push_front(task(7));
    fresh.push_front(task(6));
    EXPECT_EQ(take_all(fresh), (std::vector<std::uint64_t>{6, 7}));
}

TEST(TaskQueue, SwapExchangesContents) {
    TaskQueue a;
    TaskQueue b;
    a.push_back(task(1));
    a.push_back(task(2));
    b.push_back(task(9));
    a.swap(b);
    EXPECT_EQ(take_all(a), (std::vector<std::uint64_t>{9}));
    EXPECT_EQ(take_all(b), (std::vector<std::uint64_t>{1, 2}));
}

TEST(TaskQueue, ClearDestroysTheTasksAndTheirData) {
    TaskQueue queue;
    auto datum                           = std::make_shared<const int>(5);
    const std::weak_ptr<const int> watch = datum;
    Task t                               = task(1);
    t.body                               = [datum](Task&) {};
    datum.reset();
    queue.push_back(std::move(t));
    queue.push_back(task(2));
    EXPECT_FALSE(watch.expired());
    queue.clear();
    EXPECT_TRUE(queue.empty());
    EXPECT_TRUE(watch.expired()) << "the queued task's data is released";
    queue.push_back(task(3));
    EXPECT_EQ(take_all(queue), (std::vector<std::uint64_t>{3}));
}
