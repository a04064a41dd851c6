// SPDX-License-Identifier: MIT
#include <array>
#include <memory>
#include <utility>

#include <gtest/gtest.h>

#include "kestrel/framework/Reactor.hpp"

using namespace kestrel;

namespace {
    struct Payload {
        int value = 0;
    };
}  // namespace

TEST(TaskBody, ACallbackPointerAndTwoDataAreStoredInline) {
    // what a Trigger<A>, With<B> reaction binds: a callback pointer and two shared data
    auto a      = std::make_shared<const Payload>(Payload{1});
    auto b      = std::make_shared<const Payload>(Payload{2});
    int sum     = 0;
    int* target = &sum;
    TaskBody body([target, a, b](Task&) { *target += a->value + b->value; });
    ASSERT_TRUE(body);
    EXPECT_TRUE(body.is_inline());
    Task task;
    body(task);
    EXPECT_EQ(sum, 3);
}

TEST(TaskBody, LargeCallablesGoToTheHeapAndStillRun) {
    std::array<double, 32> big{};
    big[31]     = 4.5;
    double seen = 0;
    TaskBody body([big, &seen](Task&) { seen = big[31]; });
    EXPECT_FALSE(body.is_inline());
    Task task;
    body(task);
    EXPECT_EQ(seen, 4.5);
}

TEST(TaskBody, MovingKeepsTheCallableAndReleasesItsDataExactlyOnce) {
    for (const bool large : {false, true}) {
        auto datum                         = std::make_shared<const Payload>(Payload{7});
        std::weak_ptr<const Payload> watch = datum;
        int seen                           = 0;
        TaskBody moved;
        {
            std::array<char, 100> padding{};
            TaskBody body = large ? TaskBody([datum, padding, &seen](Task&) { seen = datum->value + padding[0]; })
                                  : TaskBody([datum, &seen](Task&) { seen = datum->value; });
            datum.reset();
            EXPECT_FALSE(watch.expired());
            moved = std::move(body);
            EXPECT_FALSE(body);  // NOLINT(bugprone-use-after-move): a moved-from body is empty by contract
        }
        EXPECT_FALSE(watch.expired()) << "the moved-to body keeps the datum";
        Task task;
        moved(task);
        EXPECT_EQ(seen, 7);
        TaskBody again(std::move(moved));
        EXPECT_FALSE(watch.expired());
        again.reset();
        EXPECT_TRUE(watch.expired()) << (large ? "heap" : "inline") << " body released its datum";
    }
}

namespace {
    struct Go {};
    class Held : public Reactor {
    public:
        explicit Held(Environment env) : Reactor(std::move(env)) {
            on<Trigger<Go>, Buffer<2>>().then([this] { ++runs; });
        }
        int runs = 0;
    };
}  // namespace

TEST(Task, AMovedTaskHoldsItsBufferSlotOnceAndGivesItBackOnce) {
    // queued tasks move inside the scheduler; the Buffer count must follow the task, not the copies
    PowerPlant plant(PowerPlant::stepped());
    auto& held = plant.install<Held>();
    plant.start();
    for (int i = 0; i < 5; ++i) {
        plant.emit(std::make_unique<Go>());
    }
    auto reaction = plant.reactions_on(type_key<Go>()).at(0);
    EXPECT_EQ(reaction->active_tasks(), 2);
    plant.run_until_idle();
    EXPECT_EQ(held.runs, 2);
    EXPECT_EQ(reaction->active_tasks(), 0);
    EXPECT_EQ(reaction->statistics().blocked.load(), 3U);
}
