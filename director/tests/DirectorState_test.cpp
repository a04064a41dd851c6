// SPDX-License-Identifier: MIT
#include "kestrel/director/DirectorState.hpp"

#include <gtest/gtest.h>

#include "Harness.hpp"

namespace kestrel::director::test {
    namespace {

        TEST(DirectorState, dump_shows_push_and_waiting_task) {
            Harness h;
            h.provide("Kick", [](Ctx&) {}, {h.when_eq("Stability", 2)});
            h.provide("Walk", [](Ctx&) {});
            h.provide("Walk", [](Ctx&) {}, {}, {h.causing("Stability", 2)});
            h.set_state("Stability", 0);
            h.emit_root("Walk", "walk", 10);
            const auto before = h.solver.version();
            h.emit_root("Kick", "kick", 100);
            EXPECT_GT(h.solver.version(), before);

            // the causing walk provider keeps the walk group while the kick waits for Stability
            DirectorState state              = h.solver.snapshot();
            const DirectorState::Group* walk = nullptr;
            const DirectorState::Group* kick = nullptr;
            for (auto& g : state.groups) {
                if (g.type == "Walk") {
                    walk = &g;
                }
                if (g.type == "Kick") {
                    kick = &g;
                }
            }
            ASSERT_NE(walk, nullptr);
            ASSERT_NE(kick, nullptr);
            EXPECT_NE(walk->pushing_task, 0u);
            EXPECT_EQ(walk->pushed_provider, walk->active_provider);
            EXPECT_EQ(kick->active_task, 0u);
            ASSERT_EQ(kick->watchers.size(), 1u);
            EXPECT_EQ(kick->watchers[0], walk->pushing_task);

            const std::string text = to_string(state);
            EXPECT_NE(text.find("group Walk: running Walk#"), std::string::npos) << text;
            EXPECT_NE(text.find("pushed by Kick#"), std::string::npos) << text;
            EXPECT_NE(text.find("group Kick: idle"), std::string::npos) << text;
            EXPECT_NE(text.find("Stability == 2 [false]"), std::string::npos) << text;
            EXPECT_NE(text.find("states: Stability=0"), std::string::npos) << text;

            // nothing changes when nothing happens
            const auto v = h.solver.version();
            h.set_state("Stability", 0);
            EXPECT_EQ(h.solver.version(), v);
        }

        TEST(DirectorState, dump_shows_a_failed_task_and_why) {
            Harness h;
            h.provide("Play", [](Ctx& c) {
                if (c.reason == RunReason::SUBTASK_DONE) {
                    c.keep();
                } else {
                    c.emit("Kick");
                }
            });
            h.provide("Kick", [](Ctx& c) { c.fail("no kick script"); });
            h.emit_root("Play");
            const std::string text = to_string(h.solver.snapshot());
            EXPECT_NE(text.find("group Kick: running Kick#"), std::string::npos) << text;
            EXPECT_NE(text.find("[failed: no kick script]"), std::string::npos) << text;
        }

    }  // namespace
}  // namespace kestrel::director::test
