// SPDX-License-Identifier: MIT
#include "kestrel/director/Director.hpp"

#include <gtest/gtest.h>

#include "kestrel/director/Behaviour.hpp"

namespace kestrel::director {
    namespace {

        struct SimpleTask {
            std::string msg;
        };

        class Simple : public BehaviourReactor {
        public:
            Simple(Environment env, std::vector<std::string>& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>>().then(
                    [&events](const SimpleTask& t) { events.push_back("task executed: " + t.msg); });
            }
        };

        TEST(DirectorAdapter, simple_task) {
            std::vector<std::string> events;
            PowerPlant plant(PowerPlant::stepped());
            plant.install<Director>();
            plant.install<Simple>(events);
            plant.start();
            Task::emit(plant, std::make_unique<SimpleTask>(SimpleTask{"hello"}));
            plant.run_until_idle();
            EXPECT_EQ(events, (std::vector<std::string>{"task executed: hello"}));
        }

    }  // namespace
}  // namespace kestrel::director
