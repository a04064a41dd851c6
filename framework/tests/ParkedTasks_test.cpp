// SPDX-License-Identifier: MIT
// ParkedTasks: one FIFO per reaction, the oldest runnable front goes first, blocked reactions are passed over.
#include "ParkedTasks.hpp"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/framework/PowerPlant.hpp"

using kestrel::PowerPlant;
using kestrel::Reaction;
using kestrel::Task;
using kestrel::detail::ParkedTasks;
using kestrel::detail::TaskQueue;

namespace {
    struct Fixture : ::testing::Test {
        PowerPlant plant{PowerPlant::stepped()};
        std::shared_ptr<Reaction> a = std::make_shared<Reaction>(plant, nullptr, 1, "a", "A");
        std::shared_ptr<Reaction> b = std::make_shared<Reaction>(plant, nullptr, 2, "b", "B");

        Task task(const std::shared_ptr<Reaction>& r, std::uint64_t id) const {
            Task t;
            t.reaction = r.get();
            t.id       = id;
            return t;
        }
        /// take tasks the way the scheduler does, oldest runnable first, until none is runnable
        template <typename Runnable>
        std::vector<std::uint64_t> drain(ParkedTasks& parked, Runnable runnable) const {
            std::vector<std::uint64_t> ids;
            while (TaskQueue* oldest = parked.oldest(runnable)) {
                ids.push_back(parked.take_front(*oldest).id);
            }
            return ids;
        }
    };
    using ParkedTasksTest = Fixture;
}  // namespace

TEST_F(ParkedTasksTest, TheOldestFrontOfAnyReactionGoesFirst) {
    ParkedTasks parked;
    parked.push(task(a, 1));
    parked.push(task(b, 2));
    parked.push(task(a, 3));
    parked.push(task(b, 5));
    parked.push(task(b, 4));  // a reaction's tasks keep parking order, whatever their ids
    EXPECT_EQ(parked.size(), 5U);
    EXPECT_EQ(drain(parked, [](const Task&) { return true; }), (std::vector<std::uint64_t>{1, 2, 3, 5, 4}));
    EXPECT_EQ(parked.size(), 0U);
}

TEST_F(ParkedTasksTest, ABlockedReactionIsPassedOverAndKeepsItsOrder) {
    ParkedTasks parked;
    parked.push(task(a, 1));
    parked.push(task(b, 2));
    parked.push(task(a, 3));
    parked.push(task(b, 4));
    const Reaction* blocked = a.get();
    EXPECT_EQ(drain(parked, [&](const Task& t) { return t.reaction != blocked; }), (std::vector<std::uint64_t>{2, 4}));
    EXPECT_EQ(parked.size(), 2U);
    blocked = nullptr;  // a's groups free up
    EXPECT_EQ(drain(parked, [&](const Task& t) { return t.reaction != blocked; }), (std::vector<std::uint64_t>{1, 3}));
}

TEST_F(ParkedTasksTest, NothingRunnableGivesNull) {
    ParkedTasks parked;
    EXPECT_EQ(parked.oldest([](const Task&) { return true; }), nullptr);
    parked.push(task(a, 1));
    EXPECT_EQ(parked.oldest([](const Task&) { return false; }), nullptr);
    EXPECT_EQ(parked.size(), 1U);
}

TEST_F(ParkedTasksTest, TakeAllMovesEveryTaskOutReactionByReaction) {
    ParkedTasks parked;
    parked.push(task(a, 1));
    parked.push(task(b, 2));
    parked.push(task(a, 3));
    std::vector<Task> out;
    out.push_back(task(b, 99));  // appended behind what is there
    EXPECT_EQ(parked.take_all(out), 3U);
    EXPECT_EQ(parked.size(), 0U);
    std::vector<std::uint64_t> ids;
    for (const auto& t : out) {
        ids.push_back(t.id);
    }
    EXPECT_EQ(ids, (std::vector<std::uint64_t>{99, 1, 3, 2}));
    EXPECT_EQ(parked.oldest([](const Task&) { return true; }), nullptr);
    // parking works again afterwards, and clear() empties it
    parked.push(task(b, 7));
    EXPECT_EQ(parked.size(), 1U);
    parked.clear();
    EXPECT_EQ(parked.size(), 0U);
    EXPECT_EQ(parked.oldest([](const Task&) { return true; }), nullptr);
}
