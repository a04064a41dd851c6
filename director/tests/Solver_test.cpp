// SPDX-License-Identifier: MIT
// The Director's behaviour catalogue at the solver level: one test per scenario, each asserting the exact event order
// of a one-thread run (Start/Stop run inline, Provide runs are queued first in, first out).
#include "kestrel/director/Solver.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "Harness.hpp"

namespace kestrel::director::test {
    namespace {

        using namespace std::chrono_literals;

        constexpr int BLOCK = 0;
        constexpr int ALLOW = 1;

        TEST(DirectorSolver, simple_task) {
            Harness h;
            h.provide("SimpleTask", [](Ctx& c) { c.log("task executed: " + c.msg); });
            h.step("emitting task", [&] { h.emit_root("SimpleTask", "hello"); });
            expect_events(h, {"emitting task", "task executed: hello"});
        }

        TEST(DirectorSolver, simple_task_tree) {
            Harness h;
            h.provide("Root", [](Ctx& c) {
                c.log("root");
                c.emit("A");
                c.emit("B");
            });
            h.provide("A", [](Ctx& c) {
                c.log("a");
                c.emit("C");
            });
            h.provide("B", [](Ctx& c) { c.log("b"); });
            h.provide("C", [](Ctx& c) { c.log("c"); });
            h.step("emitting root", [&] { h.emit_root("Root"); });
            expect_events(h, {"emitting root", "root", "a", "b", "c"});
        }

        TEST(DirectorSolver, start_stop) {
            Harness h;
            h.provide("Parent", [](Ctx& c) {
                if (c.msg == "with child") {
                    c.log("parent emits child");
                    c.emit("Child");
                } else {
                    c.log("parent emits nothing");
                }
            });
            h.start("Child", [](Ctx& c) { c.log("child started"); });
            h.provide("Child", [](Ctx& c) { c.log("child executed"); });
            h.stop("Child", [](Ctx& c) { c.log("child stopped"); });
            h.step("emitting parent with child", [&] { h.emit_root("Parent", "with child"); });
            h.step("emitting parent without child", [&] { h.emit_root("Parent", "without child"); });
            expect_events(h,
                          {"emitting parent with child",
                           "parent emits child",
                           "child started",
                           "child executed",
                           "emitting parent without child",
                           "parent emits nothing",
                           "child stopped"});
        }

        TEST(DirectorSolver, start_stop_root) {
            Harness h;
            h.start("Task", [](Ctx& c) { c.log("started " + c.msg); });
            h.provide("Task", [](Ctx& c) {
                c.log("executed " + c.msg);
                if (c.msg == "finish") {
                    c.done();
                }
            });
            h.stop("Task", [](Ctx& c) { c.log("stopped " + c.msg); });
            h.step("emitting", [&] { h.emit_root("Task", "a"); });
            h.step("re-emitting", [&] { h.emit_root("Task", "b"); });
            h.step("removing", [&] { h.remove_root("Task"); });
            h.step("emitting to finish", [&] { h.emit_root("Task", "finish"); });
            expect_events(h,
                          {"emitting",
                           "started a",
                           "executed a",
                           "re-emitting",
                           "executed b",
                           "removing",
                           "stopped b",
                           "emitting to finish",
                           "started finish",
                           "executed finish",
                           "stopped finish"});
        }

        TEST(DirectorSolver, run_reason) {
            Harness h;
            ProviderId simple = h.provide("SimpleTask", [](Ctx& c) {
                c.log("simple task ran because: " + std::string(to_string(c.reason)));
                if (c.reason == RunReason::NEW_TASK) {
                    c.log("emitting subtask");
                    c.emit("Subtask");
                }
                if (c.reason == RunReason::OTHER_TRIGGER) {
                    c.log("emitting simple task done");
                    c.done();
                }
            });
            h.start("SimpleTask",
                    [](Ctx& c) { c.log("simple task started because: " + std::string(to_string(c.reason))); });
            h.stop("SimpleTask",
                   [](Ctx& c) { c.log("simple task stopped because: " + std::string(to_string(c.reason))); });
            ProviderId sub = h.provide("Subtask", [](Ctx& c) {
                c.log("subtask ran because: " + std::string(to_string(c.reason)));
                c.log("emitting subtask done");
                c.done();
            });
            h.start("Subtask", [](Ctx& c) { c.log("subtask started because: " + std::string(to_string(c.reason))); });
            h.stop("Subtask", [](Ctx& c) { c.log("subtask stopped because: " + std::string(to_string(c.reason))); });
            h.step("emitting simple task", [&] { h.emit_root("SimpleTask"); });
            h.step("emitting trigger test", [&] {
                h.trigger(sub);  // inactive now: suppressed
                h.trigger(simple);
            });
            expect_events(h,
                          {
                              "emitting simple task",
                              "simple task started because: STARTED",
                              "simple task ran because: NEW_TASK",
                              "emitting subtask",
                              "subtask started because: STARTED",
                              "subtask ran because: NEW_TASK",
                              "emitting subtask done",
                              "simple task ran because: SUBTASK_DONE",
                              "subtask stopped because: STOPPED",
                              "emitting trigger test",
                              "simple task ran because: OTHER_TRIGGER",
                              "emitting simple task done",
                              "simple task stopped because: STOPPED",
                          });
        }

        TEST(DirectorSolver, done_task) {
            Harness h;
            h.provide("Parent", [](Ctx& c) {
                if (c.reason == RunReason::SUBTASK_DONE) {
                    c.log("parent saw subtask done: " + std::to_string(c.uses("Child").done));
                    c.keep();
                } else {
                    c.log("parent emits child");
                    c.emit("Child");
                }
            });
            h.provide("Child", [](Ctx& c) {
                c.log("child done");
                c.done();
            });
            h.stop("Child", [](Ctx& c) { c.log("child stopped"); });
            h.step("emitting parent", [&] { h.emit_root("Parent"); });
            h.step("removing parent", [&] { h.remove_root("Parent"); });
            // the parent ignored Done with Continue, so the child kept running until the parent went away
            expect_events(h,
                          {"emitting parent",
                           "parent emits child",
                           "child done",
                           "parent saw subtask done: 1",
                           "removing parent",
                           "child stopped"});
        }

        TEST(DirectorSolver, done_ladder) {
            Harness h;
            auto level2 = [](const std::string& name, const std::string& a, const std::string& b) {
                return [=](Ctx& c) {
                    if (c.reason == RunReason::SUBTASK_DONE) {
                        bool da = c.uses(a).done;
                        bool db = c.uses(b).done;
                        c.log("testing " + name + " children: a:" + std::to_string(da) + ", b:" + std::to_string(db));
                        if (da && db) {
                            c.log(name + " done");
                            c.done();
                        } else {
                            c.keep();
                        }
                    } else {
                        c.log("emitting " + a + " and " + b);
                        c.emit(a);
                        c.emit(b);
                    }
                };
            };
            h.provide("L11", level2("L11", "L21", "L22"));
            h.provide("L21", level2("L21", "L31", "L32"), {}, {}, {"L31", "L32"});
            h.provide("L22", level2("L22", "L33", "L34"), {}, {}, {"L33", "L34"});
            for (std::string leaf : {"L31", "L32", "L33", "L34"}) {
                h.provide(leaf, [leaf](Ctx& c) {
                    c.log(leaf + " done");
                    c.done();
                });
            }
            h.step("emitting initial task", [&] { h.emit_root("L11"); });
            expect_events(h,
                          {
                              "emitting initial task",
                              "emitting L21 and L22",
                              "emitting L31 and L32",
                              "emitting L33 and L34",
                              "L31 done",
                              "L32 done",
                              "L33 done",
                              "L34 done",
                              "testing L21 children: a:1, b:0",
                              "testing L21 children: a:1, b:1",
                              "L21 done",
                              "testing L22 children: a:1, b:0",
                              "testing L22 children: a:1, b:1",
                              "L22 done",
                              "testing L11 children: a:1, b:0",
                              "testing L11 children: a:1, b:1",
                              "L11 done",
                          });
        }

        TEST(DirectorSolver, done_reset) {
            Harness h;
            h.provide("Parent", [](Ctx& c) {
                c.log("parent " + std::string(to_string(c.reason)) +
                      " child done: " + std::to_string(c.uses("Child").done));
                if (c.reason == RunReason::SUBTASK_DONE) {
                    c.keep();
                } else {
                    c.emit("Child", c.msg);
                }
            });
            h.provide("Child", [](Ctx& c) {
                c.log("child " + c.msg);
                if (c.msg == "finish") {
                    c.done();
                }
            });
            h.step("emitting finishing child", [&] { h.emit_root("Parent", "finish"); });
            h.step("emitting running child", [&] { h.emit_root("Parent", "keep going"); });
            h.step("emitting parent again", [&] { h.emit_root("Parent", "again"); });
            // once the child's group emits a pack that is not Done, its done flag is cleared
            expect_events(h,
                          {
                              "emitting finishing child",
                              "parent NEW_TASK child done: 0",
                              "child finish",
                              "parent SUBTASK_DONE child done: 1",
                              "emitting running child",
                              "parent NEW_TASK child done: 1",
                              "child keep going",
                              "emitting parent again",
                              "parent NEW_TASK child done: 0",
                              "child again",
                          });
        }

        TEST(DirectorSolver, root_done) {
            Harness h;
            h.provide("Task", [](Ctx& c) {
                c.log("task executed, done");
                c.done();
            });
            h.stop("Task", [](Ctx& c) { c.log("task stopped"); });
            h.step("emitting task", [&] { h.emit_root("Task"); });
            h.step("emitting task again", [&] { h.emit_root("Task"); });
            expect_events(h,
                          {"emitting task",
                           "task executed, done",
                           "task stopped",
                           "emitting task again",
                           "task executed, done",
                           "task stopped"});
            EXPECT_TRUE(h.solver.snapshot().tasks.empty());
        }

        TEST(DirectorSolver, failed_task) {
            Harness h;
            h.provide("Parent", [](Ctx& c) {
                const UsesInfo child = c.uses("Child");
                c.log(std::string(to_string(c.reason)) + " done " + std::to_string(child.done) + " failed " +
                      std::to_string(child.failed) + " '" + child.failure + "'");
                if (c.reason == RunReason::SUBTASK_DONE) {
                    c.keep();
                } else {
                    c.emit("Child", c.msg);
                }
            });
            h.provide("Child", [](Ctx& c) {
                if (c.msg == "cannot") {
                    c.fail("no script");
                } else if (c.msg == "can") {
                    c.done();
                }
            });
            h.step("a child that cannot", [&] { h.emit_root("Parent", "cannot"); });
            h.step("a child that runs", [&] { h.emit_root("Parent", "running"); });
            h.step("a child that can", [&] { h.emit_root("Parent", "can"); });
            // Failed is a Done that says why; the next pack that is neither clears it, a plain Done is no failure
            expect_events(h,
                          {"a child that cannot",
                           "NEW_TASK done 0 failed 0 ''",
                           "SUBTASK_DONE done 1 failed 1 'no script'",
                           "a child that runs",
                           "NEW_TASK done 1 failed 1 'no script'",
                           "a child that can",
                           "NEW_TASK done 0 failed 0 ''",
                           "SUBTASK_DONE done 1 failed 0 ''"});
            // the Director says who failed and why, and the state dump shows it
            const auto failed_log = std::find_if(h.logs.begin(), h.logs.end(), [](const auto& l) {
                return l.first == LogLevel::WARN && l.second.find("failed its task: no script") != std::string::npos;
            });
            EXPECT_NE(failed_log, h.logs.end());
        }

        TEST(DirectorSolver, failed_root_task) {
            Harness h;
            h.provide("Task", [](Ctx& c) { c.fail("out of reach"); });
            h.stop("Task", [](Ctx& c) { c.log("task stopped"); });
            h.step("emitting task", [&] { h.emit_root("Task"); });
            // a root task that fails is removed, as with Done
            expect_events(h, {"emitting task", "task stopped"});
            EXPECT_TRUE(h.solver.snapshot().tasks.empty());
        }

        TEST(DirectorSolver, priority_steal) {
            Harness h;
            h.provide("SimpleTask", [](Ctx& c) { c.log(c.msg); });
            for (int i = 1; i <= 4; ++i) {
                h.provide("Unique" + std::to_string(i), [](Ctx& c) {
                    c.log("trying: " + c.msg);
                    c.emit("SimpleTask", c.msg);
                });
            }
            h.step("Starting low priority provider", [&] { h.emit_root("Unique1", "low", 1); });
            h.step("Starting high priority provider", [&] { h.emit_root("Unique2", "high", 100); });
            h.step("Starting middling priority provider", [&] { h.emit_root("Unique3", "middling", 50); });
            h.step("Starting very high priority provider", [&] { h.emit_root("Unique4", "very high", 200); });
            expect_events(h,
                          {
                              "Starting low priority provider",
                              "trying: low",
                              "low",
                              "Starting high priority provider",
                              "trying: high",
                              "high",
                              "Starting middling priority provider",
                              "trying: middling",
                              "Starting very high priority provider",
                              "trying: very high",
                              "very high",
                          });
        }

        TEST(DirectorSolver, equal_first_best) {
            Harness h;
            h.provide("SimpleTask", [](Ctx& c) { c.log("simple task from " + c.msg); });
            h.provide("Runner1", [](Ctx& c) {
                c.log("runner a");
                c.emit("SimpleTask", "a");
            });
            h.provide("Runner2", [](Ctx& c) {
                c.log("runner b");
                c.emit("SimpleTask", "b");
            });
            h.step("starting a", [&] { h.emit_root("Runner1", "", 10); });
            h.step("starting b", [&] { h.emit_root("Runner2", "", 10); });
            h.step("upping b priority", [&] { h.emit_root("Runner2", "", 20); });
            h.step("upping a priority", [&] { h.emit_root("Runner1", "", 20); });
            expect_events(h,
                          {"starting a",
                           "runner a",
                           "simple task from a",
                           "starting b",
                           "runner b",
                           "upping b priority",
                           "runner b",
                           "simple task from b",
                           "upping a priority",
                           "runner a"});
        }

        TEST(DirectorSolver, entire_task) {
            Harness h;
            h.provide("Simple0", [](Ctx& c) { c.log(c.msg); });
            h.provide("Simple1", [](Ctx& c) { c.log(c.msg); });
            h.provide("Complex", [](Ctx& c) {
                c.log("emitting tasks from complex " + c.msg);
                c.emit("Simple0", "from complex " + c.msg);
                c.emit("Simple1", "from complex " + c.msg);
            });
            h.provide("Blocker", [](Ctx& c) {
                c.log("emitting blocker simple task");
                c.emit("Simple0", "from blocker");
            });
            h.step("emitting blocker task", [&] { h.emit_root("Blocker", "", 50); });
            h.step("emitting low priority complex task", [&] { h.emit_root("Complex", "low priority", 10); });
            h.step("emitting high priority complex task", [&] { h.emit_root("Complex", "high priority", 100); });
            expect_events(h,
                          {
                              "emitting blocker task",
                              "emitting blocker simple task",
                              "from blocker",
                              "emitting low priority complex task",
                              "emitting tasks from complex low priority",
                              "emitting high priority complex task",
                              "emitting tasks from complex high priority",
                              "from complex high priority",
                              "from complex high priority",
                          });
        }

        TEST(DirectorSolver, optionals_are_optional) {
            Harness h;
            h.provide("Simple0", [](Ctx& c) { c.log("task 0 from " + c.msg); });
            h.provide("Simple1", [](Ctx& c) { c.log("task 1 from " + c.msg); });
            h.provide("Complex", [](Ctx& c) {
                c.log("emitting tasks from complex " + c.msg);
                c.emit("Simple0", "complex " + c.msg, 1, true);
                c.emit("Simple1", "complex " + c.msg, 1, false);
            });
            h.provide("Blocker", [](Ctx& c) {
                c.log("emitting " + c.msg + " blocker simple task");
                c.emit("Simple0", "blocker " + c.msg);
            });
            h.step("emitting initial complex task", [&] { h.emit_root("Complex", "initial task", 10); });
            h.step("emitting required blocker task", [&] { h.emit_root("Blocker", "required", 50); });
            h.step("emitting updated complex task", [&] { h.emit_root("Complex", "updated task", 10); });
            h.step("emitting high priority complex task", [&] { h.emit_root("Complex", "high priority", 100); });
            h.step("emitting optional blocker task", [&] { h.emit_root("Blocker", "optional", 50, true); });
            expect_events(h,
                          {
                              "emitting initial complex task",
                              "emitting tasks from complex initial task",
                              "task 1 from complex initial task",
                              "task 0 from complex initial task",
                              "emitting required blocker task",
                              "emitting required blocker simple task",
                              "task 0 from blocker required",
                              "emitting updated complex task",
                              "emitting tasks from complex updated task",
                              "task 1 from complex updated task",
                              "emitting high priority complex task",
                              "emitting tasks from complex high priority",
                              "task 1 from complex high priority",
                              "emitting optional blocker task",
                              "task 0 from complex high priority",
                              "emitting optional blocker simple task",
                          });
        }

        TEST(DirectorSolver, needs_blocking) {
            Harness h;
            h.provide("Complex",
                      [](Ctx& c) {
                          c.log("emitting tasks from complex: " + c.msg);
                          c.emit("Simple", c.msg);
                      },
                      {},
                      {},
                      {"Simple"});
            h.provide("Simple", [](Ctx& c) { c.log(c.msg); });
            h.step("requesting simple task", [&] { h.emit_root("Simple", "simple task", 50); });
            h.step("requesting low priority complex task",
                   [&] { h.emit_root("Complex", "low priority complex task", 1); });
            h.step("requesting high priority complex task",
                   [&] { h.emit_root("Complex", "high priority complex task", 100); });
            expect_events(h,
                          {
                              "requesting simple task",
                              "simple task",
                              "requesting low priority complex task",
                              "requesting high priority complex task",
                              "emitting tasks from complex: high priority complex task",
                              "high priority complex task",
                          });
        }

        TEST(DirectorSolver, needs_priority_loss) {
            Harness h;
            h.provide("Complex1",
                      [](Ctx& c) {
                          c.log("emitting complex task 1");
                          c.emit("Simple1", "complex 1");
                          c.emit("Simple2", "complex 1");
                      },
                      {},
                      {},
                      {"Simple1", "Simple2"});
            h.provide("Complex2",
                      [](Ctx& c) {
                          c.log("emitting complex task 2");
                          c.emit("Simple1", "complex 2");
                      },
                      {},
                      {},
                      {"Simple1"});
            h.provide("Simple1", [](Ctx& c) { c.log("p1: " + c.msg); });
            h.provide("Simple2", [](Ctx& c) { c.log("p2: " + c.msg); });
            h.start("Simple1", [](Ctx& c) { c.log("start 1: " + c.msg); });
            h.start("Simple2", [](Ctx& c) { c.log("start 2: " + c.msg); });
            h.stop("Simple1", [](Ctx& c) { c.log("stop 1: " + c.msg); });
            h.stop("Simple2", [](Ctx& c) { c.log("stop 2: " + c.msg); });
            h.start("Complex1", [](Ctx& c) { c.log("start complex 1"); });
            h.start("Complex2", [](Ctx& c) { c.log("start complex 2"); });
            h.stop("Complex1", [](Ctx& c) { c.log("stop complex 1"); });
            h.stop("Complex2", [](Ctx& c) { c.log("stop complex 2"); });
            h.step("requesting complex task 1", [&] { h.emit_root("Complex1", "", 50); });
            h.step("requesting complex task 2", [&] { h.emit_root("Complex2", "", 100); });
            // complex 1 loses one of its needs, so it stops as a whole, releasing Simple2 too; the Stops run inline
            // before the queued run of Simple1 for complex 2
            expect_events(h,
                          {
                              "requesting complex task 1",
                              "start complex 1",
                              "emitting complex task 1",
                              "start 1: complex 1",
                              "start 2: complex 1",
                              "p1: complex 1",
                              "p2: complex 1",
                              "requesting complex task 2",
                              "start complex 2",
                              "emitting complex task 2",
                              "stop complex 1",
                              "stop 2: complex 1",
                              "p1: complex 2",
                          });
        }

        TEST(DirectorSolver, needs_joining_priority) {
            Harness h;
            h.provide("Simple", [](Ctx& c) { c.log("simple task - " + c.msg); });
            h.provide("Complex1",
                      [](Ctx& c) {
                          c.log("emitting tasks from complex task 1");
                          c.emit("Simple", "complex task 1");
                      },
                      {},
                      {},
                      {"Simple"});
            h.provide("Complex2",
                      [](Ctx& c) {
                          c.log("emitting tasks from complex task 2");
                          c.emit("Simple", "complex task 2");
                      },
                      {},
                      {},
                      {"Simple"});
            h.provide("VeryComplex",
                      [](Ctx& c) {
                          c.log("emitting tasks from very complex task");
                          c.emit("Complex2");
                      },
                      {},
                      {},
                      {"Complex2"});
            h.step("emitting complex task 1", [&] { h.emit_root("Complex1", "", 50); });
            h.step("emitting very complex task", [&] { h.emit_root("VeryComplex", "", 40); });
            h.step("lowering priority of complex task 1", [&] { h.emit_root("Complex1", "", 30); });
            expect_events(h,
                          {
                              "emitting complex task 1",
                              "emitting tasks from complex task 1",
                              "simple task - complex task 1",
                              "emitting very complex task",
                              "lowering priority of complex task 1",
                              "emitting tasks from very complex task",
                              "emitting tasks from complex task 2",
                              "simple task - complex task 2",
                          });
        }

        TEST(DirectorSolver, needs_joining_removal) {
            Harness h;
            h.provide("Simple", [](Ctx& c) { c.log("simple task - " + c.msg); });
            h.provide("Complex1",
                      [](Ctx& c) {
                          c.log("emitting tasks from complex task 1");
                          c.emit("Simple", "complex task 1");
                      },
                      {},
                      {},
                      {"Simple"});
            h.provide("Complex2",
                      [](Ctx& c) {
                          c.log("emitting tasks from complex task 2");
                          c.emit("Simple", "complex task 2");
                      },
                      {},
                      {},
                      {"Simple"});
            h.step("emitting complex task 1", [&] { h.emit_root("Complex1", "", 50); });
            h.step("emitting complex task 2", [&] { h.emit_root("Complex2", "", 40); });
            h.step("removing complex task 1", [&] { h.remove_root("Complex1"); });
            expect_events(h,
                          {
                              "emitting complex task 1",
                              "emitting tasks from complex task 1",
                              "simple task - complex task 1",
                              "emitting complex task 2",
                              "removing complex task 1",
                              "emitting tasks from complex task 2",
                              "simple task - complex task 2",
                          });
        }

        TEST(DirectorSolver, needs_watcher_removal) {
            Harness h;
            h.provide("Simple", [](Ctx& c) { c.log("simple task - " + c.msg); });
            h.provide("Complex",
                      [](Ctx& c) {
                          c.log("complex task - " + c.msg);
                          c.emit("Simple", c.msg);
                      },
                      {},
                      {},
                      {"Simple"});
            h.step("emitting simple task", [&] { h.emit_root("Simple", "root", 50); });
            h.step("emitting blocked complex task", [&] { h.emit_root("Complex", "blocked", 10); });
            h.step("removing blocked complex task", [&] { h.remove_root("Complex"); });
            h.step("removing simple task", [&] { h.remove_root("Simple"); });
            // the removed watcher must not come back when its blocker goes away
            expect_events(h,
                          {"emitting simple task",
                           "simple task - root",
                           "emitting blocked complex task",
                           "removing blocked complex task",
                           "removing simple task"});
        }

        TEST(DirectorSolver, challenge_child) {
            Harness h;
            h.provide("SimpleTask",
                      [](Ctx& c) {
                          c.log("simple task executed");
                          c.emit("SubTask", c.msg);
                      },
                      {},
                      {},
                      {"SubTask"});
            h.provide("SubTask", [](Ctx& c) { c.log("subtask executed"); });
            h.step("emitting task 1", [&] { h.emit_root("SimpleTask", "1"); });
            h.step("emitting task 2", [&] { h.emit_root("SimpleTask", "2"); });
            expect_events(h,
                          {"emitting task 1",
                           "simple task executed",
                           "subtask executed",
                           "emitting task 2",
                           "simple task executed",
                           "subtask executed"});
        }

        TEST(DirectorSolver, change_subtask) {
            Harness h;
            h.provide("Parent", [](Ctx& c) {
                c.log("parent task with subtask " + c.msg);
                c.emit(c.msg == "1" ? "Sub1" : "Sub2", "from parent task");
            });
            h.provide("Sub1", [](Ctx& c) {
                c.log("subtask 1 " + c.msg);
                c.emit("Sub2", "from subtask 1");
            });
            h.provide("Sub2", [](Ctx& c) { c.log("subtask 2 " + c.msg); });
            h.step("emitting parent task with subtask 1", [&] { h.emit_root("Parent", "1"); });
            h.step("emitting parent task with subtask 2", [&] { h.emit_root("Parent", "2"); });
            expect_events(h,
                          {
                              "emitting parent task with subtask 1",
                              "parent task with subtask 1",
                              "subtask 1 from parent task",
                              "subtask 2 from subtask 1",
                              "emitting parent task with subtask 2",
                              "parent task with subtask 2",
                              "subtask 2 from parent task",
                          });
        }

        TEST(DirectorSolver, when_blocking) {
            Harness h;
            h.provide("SimpleTask", [](Ctx& c) { c.log("task executed"); }, {h.when_eq("Condition", ALLOW)});
            h.start("SimpleTask", [](Ctx& c) { c.log("task started"); });
            h.stop("SimpleTask", [](Ctx& c) { c.log("task stopped"); });
            h.step("emitting task #1", [&] { h.emit_root("SimpleTask"); });
            h.step("emitting blocked condition #1", [&] { h.set_state("Condition", BLOCK); });
            h.step("emitting task #2", [&] { h.emit_root("SimpleTask"); });
            h.step("emitting allowed condition", [&] { h.set_state("Condition", ALLOW); });
            h.step("emitting task #3", [&] { h.emit_root("SimpleTask"); });
            h.step("emitting blocked condition #2", [&] { h.set_state("Condition", BLOCK); });
            expect_events(h,
                          {
                              "emitting task #1",
                              "emitting blocked condition #1",
                              "emitting task #2",
                              "emitting allowed condition",
                              "task started",
                              "task executed",
                              "emitting task #3",
                              "task executed",
                              "emitting blocked condition #2",
                              "task stopped",
                          });
        }

        TEST(DirectorSolver, when_causing) {
            Harness h;
            h.provide("SimpleTask", [](Ctx& c) { c.log("task executed"); }, {h.when_eq("Condition", ALLOW)});
            h.provide("Helper", [](Ctx& c) { c.log("helper waiting " + std::string(to_string(c.reason))); });
            h.provide("Helper",
                      [](Ctx& c) {
                          c.log("helper causing allow " + std::string(to_string(c.reason)));
                          c.state("Condition", ALLOW);
                      },
                      {},
                      {h.causing("Condition", ALLOW)});
            h.step("emitting helper task", [&] { h.emit_root("Helper", "", 10); });
            h.step("emitting blocked condition", [&] { h.set_state("Condition", BLOCK); });
            h.step("emitting task at low priority", [&] { h.emit_root("SimpleTask", "", 1); });
            h.step("emitting task at high priority", [&] { h.emit_root("SimpleTask", "", 100); });
            h.step("removing task", [&] { h.remove_root("SimpleTask"); });
            expect_events(h,
                          {
                              "emitting helper task",
                              "helper waiting NEW_TASK",
                              "emitting blocked condition",
                              "emitting task at low priority",
                              "emitting task at high priority",
                              "helper causing allow PUSHED",
                              "task executed",
                              "removing task",
                              "helper waiting NEW_TASK",
                          });
        }

        TEST(DirectorSolver, when_causing_ladder) {
            Harness h;
            h.provide("SimpleTask", [](Ctx& c) { c.log("task executed"); }, {h.when_eq("Condition", 4)});
            h.provide("Helper", [](Ctx& c) { c.log("helper waiting"); });
            for (int level = 4; level >= 1; --level) {
                std::vector<WhenSpec> whens;
                if (level > 1) {
                    whens.push_back(h.when_eq("Condition", level - 1));
                }
                h.provide("Helper",
                          [level](Ctx& c) {
                              c.log("helper causing level " + std::to_string(level));
                              c.state("Condition", level);
                          },
                          whens,
                          {h.causing("Condition", level)});
            }
            h.step("emitting helper task", [&] { h.emit_root("Helper", "", 10); });
            h.step("emitting task", [&] { h.emit_root("SimpleTask", "", 50); });
            h.step("removing task", [&] { h.remove_root("SimpleTask"); });
            expect_events(h,
                          {
                              "emitting helper task",
                              "helper waiting",
                              "emitting task",
                              "helper causing level 1",
                              "helper causing level 2",
                              "helper causing level 3",
                              "helper causing level 4",
                              "task executed",
                              "removing task",
                              "helper waiting",
                          });
        }

        TEST(DirectorSolver, when_causing_multi) {
            Harness h;
            h.provide("SimpleTask",
                      [](Ctx& c) {
                          c.log("task executed");
                          c.emit("Subtask1");
                          c.emit("Subtask2");
                      },
                      {},
                      {},
                      {"Subtask1", "Subtask2"});
            h.provide("Subtask1", [](Ctx& c) { c.log("subtask 1 executed"); }, {h.when_eq("Condition1", ALLOW)});
            h.provide("Subtask2", [](Ctx& c) { c.log("subtask 2 executed"); }, {h.when_eq("Condition2", ALLOW)});
            for (std::string i : {"1", "2"}) {
                h.provide("Helper" + i, [i](Ctx& c) { c.log("helper " + i + " waiting"); });
                h.provide("Helper" + i,
                          [i](Ctx& c) {
                              c.log("helper " + i + " causing allow " + i);
                              c.state("Condition" + i, ALLOW);
                          },
                          {},
                          {h.causing("Condition" + i, ALLOW)});
            }
            h.step("emitting helper tasks", [&] {
                h.emit_root("Helper1", "", 10);
                h.emit_root("Helper2", "", 10);
            });
            h.step("emitting blocked conditions", [&] {
                h.set_state("Condition1", BLOCK);
                h.set_state("Condition2", BLOCK);
            });
            h.step("emitting task at low priority", [&] { h.emit_root("SimpleTask", "", 1); });
            h.step("emitting task at high priority", [&] { h.emit_root("SimpleTask", "", 100); });
            h.step("removing task", [&] { h.remove_root("SimpleTask"); });
            expect_events(h,
                          {
                              "emitting helper tasks",
                              "helper 1 waiting",
                              "helper 2 waiting",
                              "emitting blocked conditions",
                              "emitting task at low priority",
                              "emitting task at high priority",
                              "helper 1 causing allow 1",
                              "helper 2 causing allow 2",
                              "task executed",
                              "subtask 1 executed",
                              "subtask 2 executed",
                              "removing task",
                              "helper 1 waiting",
                              "helper 2 waiting",
                          });
        }

        TEST(DirectorSolver, push_displace) {
            Harness h;
            h.provide("TaskA", [](Ctx& c) { c.log("task a executed"); }, {h.when_eq("Condition", 1)});
            h.stop("TaskA", [](Ctx& c) { c.log("task a stopped"); });
            h.provide("TaskB", [](Ctx& c) { c.log("task b executed"); }, {h.when_eq("Condition", 2)});
            h.provide("Helper", [](Ctx& c) { c.log("helper waiting"); });
            h.provide("Helper",
                      [](Ctx& c) {
                          c.log("helper causing allow a");
                          c.state("Condition", 1);
                      },
                      {},
                      {h.causing("Condition", 1)});
            h.provide("Helper",
                      [](Ctx& c) {
                          c.log("helper causing allow b");
                          c.state("Condition", 2);
                      },
                      {},
                      {h.causing("Condition", 2)});
            h.step("emitting helper task", [&] { h.emit_root("Helper", "", 10); });
            h.step("emitting blocked condition", [&] { h.set_state("Condition", BLOCK); });
            h.step("emitting task a", [&] { h.emit_root("TaskA", "", 50); });
            h.step("emitting task b", [&] { h.emit_root("TaskB", "", 100); });
            h.step("removing task b", [&] { h.remove_root("TaskB"); });
            h.step("removing task a", [&] { h.remove_root("TaskA"); });
            h.step("removing helper", [&] { h.remove_root("Helper"); });
            // the Stop of task a runs inline, before the queued run of the released helper
            expect_events(h,
                          {
                              "emitting helper task",
                              "helper waiting",
                              "emitting blocked condition",
                              "emitting task a",
                              "helper causing allow a",
                              "task a executed",
                              "emitting task b",
                              "helper causing allow b",
                              "task a stopped",
                              "task b executed",
                              "removing task b",
                              "helper causing allow a",
                              "task a executed",
                              "removing task a",
                              "task a stopped",
                              "helper waiting",
                              "removing helper",
                          });
        }

        TEST(DirectorSolver, push_release) {
            Harness h;
            h.provide("SimpleTask", [](Ctx& c) { c.log("task executed"); }, {h.when_eq("Condition", ALLOW)});
            h.stop("SimpleTask", [](Ctx& c) { c.log("task stopped"); });
            h.provide("Helper", [](Ctx& c) { c.log("helper waiting"); });
            h.provide("Helper",
                      [](Ctx& c) {
                          c.log("helper causing allow");
                          c.state("Condition", ALLOW);
                      },
                      {},
                      {h.causing("Condition", ALLOW)});
            h.stop("Helper", [](Ctx& c) { c.log("helper stopped"); });
            h.step("emitting helper task", [&] { h.emit_root("Helper", "", 10); });
            h.step("emitting blocked condition", [&] { h.set_state("Condition", BLOCK); });
            h.step("emitting task", [&] { h.emit_root("SimpleTask", "", 100); });
            h.step("removing helper", [&] { h.remove_root("Helper"); });
            h.step("emitting blocked condition again", [&] { h.set_state("Condition", BLOCK); });
            h.step("emitting helper task again", [&] { h.emit_root("Helper", "", 10); });
            expect_events(h,
                          {
                              "emitting helper task",
                              "helper waiting",
                              "emitting blocked condition",
                              "emitting task",
                              "helper causing allow",
                              "task executed",
                              "removing helper",
                              "helper stopped",
                              "emitting blocked condition again",
                              "task stopped",
                              "emitting helper task again",
                              "helper waiting",
                          });
        }

        TEST(DirectorSolver, push_transfer) {
            Harness h;
            h.provide("SimpleTask", [](Ctx& c) { c.log("task executed"); }, {h.when_eq("Condition", ALLOW)});
            h.provide("Helper", [](Ctx& c) { c.log("helper waiting"); });
            h.provide("Helper",
                      [](Ctx& c) {
                          c.log("helper causing allow");
                          c.state("Condition", ALLOW);
                      },
                      {},
                      {h.causing("Condition", ALLOW)});
            h.step("emitting helper task", [&] { h.emit_root("Helper", "", 10); });
            h.step("emitting blocked condition", [&] { h.set_state("Condition", BLOCK); });
            h.step("emitting task at high priority", [&] { h.emit_root("SimpleTask", "", 100); });
            h.step("re-emitting task at lower priority", [&] { h.emit_root("SimpleTask", "", 90); });
            h.step("removing task", [&] { h.remove_root("SimpleTask"); });
            expect_events(h,
                          {
                              "emitting helper task",
                              "helper waiting",
                              "emitting blocked condition",
                              "emitting task at high priority",
                              "helper causing allow",
                              "task executed",
                              "re-emitting task at lower priority",
                              "task executed",
                              "removing task",
                              "helper waiting",
                          });
        }

        TEST(DirectorSolver, uses_state) {
            Harness h;
            h.provide("Primary", [](Ctx& c) {
                c.log("primary task subtask run state: " + std::string(to_string(c.uses("SubTask").run_state)));
                c.log("emitting subtask");
                c.emit("SubTask");
            });
            h.provide("Secondary", [](Ctx& c) {
                c.log("secondary task subtask run state: " + std::string(to_string(c.uses("SubTask").run_state)));
                c.log("emitting subtask");
                c.emit("SubTask");
            });
            h.provide("SubTask", [](Ctx& c) { c.log("subtask executed"); });
            h.step("emitting primary task", [&] { h.emit_root("Primary", "", 1); });
            h.step("emitting primary task again", [&] { h.emit_root("Primary", "", 1); });
            h.step("emitting secondary task", [&] { h.emit_root("Secondary"); });
            h.step("emitting secondary task again", [&] { h.emit_root("Secondary"); });
            h.step("removing primary task", [&] { h.remove_root("Primary"); });
            h.step("emitting secondary task again", [&] { h.emit_root("Secondary"); });
            expect_events(h,
                          {
                              "emitting primary task",
                              "primary task subtask run state: NO_TASK",
                              "emitting subtask",
                              "subtask executed",
                              "emitting primary task again",
                              "primary task subtask run state: RUNNING",
                              "emitting subtask",
                              "subtask executed",
                              "emitting secondary task",
                              "secondary task subtask run state: NO_TASK",
                              "emitting subtask",
                              "emitting secondary task again",
                              "secondary task subtask run state: QUEUED",
                              "emitting subtask",
                              "removing primary task",
                              "subtask executed",
                              "emitting secondary task again",
                              "secondary task subtask run state: RUNNING",
                              "emitting subtask",
                              "subtask executed",
                          });
        }

        TEST(DirectorSolver, uses_state_root) {
            Harness h;
            h.provide("Task", [](Ctx& c) { c.log("task executed " + c.msg); });
            h.provide("Blocker", [](Ctx& c) { c.emit("Task", "from blocker"); });
            // a root task's "parent" is the virtual root; its group reports through Uses like any other
            h.step("emitting blocker", [&] { h.emit_root("Blocker", "", 50); });
            h.step("emitting root task", [&] { h.emit_root("Task", "from root", 10); });
            auto state = h.solver.snapshot();
            int queued = 0;
            for (auto& t : state.tasks) {
                if (t.type == "Task" && t.requester == "root") {
                    EXPECT_EQ(t.status, "queued");
                    ++queued;
                }
            }
            EXPECT_EQ(queued, 1);
            h.step("removing blocker", [&] { h.remove_root("Blocker"); });
            expect_events(h,
                          {"emitting blocker",
                           "task executed from blocker",
                           "emitting root task",
                           "removing blocker",
                           "task executed from root"});
        }

        TEST(DirectorSolver, triggered_provider) {
            Harness h;
            ProviderId a = h.provide("TaskA", [](Ctx& c) { c.log("a " + std::string(to_string(c.reason))); });
            ProviderId b = h.provide("TaskB", [](Ctx& c) { c.log("b " + std::string(to_string(c.reason))); });
            h.step("emitting task a", [&] { h.emit_root("TaskA"); });
            h.step("triggering both", [&] {
                h.trigger(a);
                h.trigger(b);
            });
            h.step("removing task a", [&] { h.remove_root("TaskA"); });
            h.step("triggering both", [&] {
                h.trigger(a);
                h.trigger(b);
            });
            expect_events(h,
                          {"emitting task a",
                           "a NEW_TASK",
                           "triggering both",
                           "a OTHER_TRIGGER",
                           "removing task a",
                           "triggering both"});
        }

        TEST(DirectorSolver, continue_task) {
            Harness h;
            ProviderId parent = h.provide("Parent", [](Ctx& c) {
                if (c.reason == RunReason::OTHER_TRIGGER && c.msg == "continue") {
                    c.log("parent continues");
                    c.keep();
                } else if (c.reason == RunReason::OTHER_TRIGGER) {
                    c.log("parent emits nothing");
                } else {
                    c.log("parent emits child");
                    c.emit("Child");
                }
            });
            h.provide("Child", [](Ctx& c) { c.log("child executed"); });
            h.stop("Child", [](Ctx& c) { c.log("child stopped"); });
            h.step("emitting parent", [&] { h.emit_root("Parent", "continue"); });
            h.step("triggering parent", [&] { h.trigger(parent); });
            h.step("re-emitting parent", [&] { h.emit_root("Parent", "stop"); });
            h.step("triggering parent", [&] { h.trigger(parent); });
            expect_events(h,
                          {"emitting parent",
                           "parent emits child",
                           "child executed",
                           "triggering parent",
                           "parent continues",
                           "re-emitting parent",
                           "parent emits child",
                           "child executed",
                           "triggering parent",
                           "parent emits nothing",
                           "child stopped"});
        }

        TEST(DirectorSolver, disabled_provider) {
            Harness h;
            ProviderId first = h.provide("Task", [](Ctx& c) { c.log("first provider"); });
            h.provide("Task", [](Ctx& c) { c.log("second provider"); });
            h.step("emitting task", [&] { h.emit_root("Task"); });
            h.step("disabling first", [&] { h.solver.set_enabled(first, false); });
            h.step("re-emitting task", [&] { h.emit_root("Task"); });
            h.step("enabling first", [&] { h.solver.set_enabled(first, true); });
            expect_events(h,
                          {"emitting task",
                           "first provider",
                           "disabling first",
                           "second provider",
                           "re-emitting task",
                           "second provider",
                           "enabling first",
                           "first provider"});
        }

        TEST(DirectorSolver, missing_provider) {
            Harness h;
            h.provide("Parent", [](Ctx& c) {
                c.log("parent emits missing and present");
                c.emit("Missing", "", 0, true);
                c.emit("Present");
            });
            h.provide("Present", [](Ctx& c) { c.log("present executed"); });
            h.provide("Other", [](Ctx& c) { c.log("other executed"); });
            h.step("emitting missing root", [&] { h.emit_root("Missing"); });
            h.step("emitting parent", [&] { h.emit_root("Parent"); });
            h.step("emitting other", [&] { h.emit_root("Other"); });
            h.step("adding the missing provider",
                   [&] { h.provide("Missing", [](Ctx& c) { c.log("missing executed"); }); });
            expect_events(h,
                          {"emitting missing root",
                           "emitting parent",
                           "parent emits missing and present",
                           "present executed",
                           "emitting other",
                           "other executed",
                           "adding the missing provider",
                           "missing executed"});
            EXPECT_TRUE(h.logged(LogLevel::WARN, "no provider for task type Missing"));
        }

        TEST(DirectorSolver, wait_task) {
            Harness h;
            h.provide("Task", [](Ctx& c) {
                c.log("task " + std::string(to_string(c.reason)));
                if (c.reason == RunReason::NEW_TASK) {
                    c.wait_for(100ms);
                }
            });
            h.step("emitting task", [&] { h.emit_root("Task"); });
            h.step("advancing 50 ms", [&] { h.advance(50ms); });
            h.step("advancing 50 ms", [&] { h.advance(50ms); });
            expect_events(h, {"emitting task", "task NEW_TASK", "advancing 50 ms", "advancing 50 ms", "task WAIT"});
        }

        TEST(DirectorSolver, wait_task_cancel) {
            Harness h;
            h.provide("Task", [](Ctx& c) {
                c.log("task " + c.msg + " " + std::string(to_string(c.reason)));
                if (c.msg == "wait") {
                    c.wait_for(100ms);
                }
            });
            h.step("emitting waiting task", [&] { h.emit_root("Task", "wait"); });
            h.step("emitting task without wait", [&] { h.emit_root("Task", "plain"); });
            h.step("advancing 200 ms", [&] { h.advance(200ms); });
            expect_events(h,
                          {"emitting waiting task",
                           "task wait NEW_TASK",
                           "emitting task without wait",
                           "task plain NEW_TASK",
                           "advancing 200 ms"});
            EXPECT_TRUE(h.timers.empty());
        }

        TEST(DirectorSolver, wait_task_cancel_trigger) {
            Harness h;
            ProviderId p = h.provide("Task", [](Ctx& c) {
                if (c.reason == RunReason::OTHER_TRIGGER) {
                    c.log("task executed through trigger");
                } else if (c.reason == RunReason::NEW_TASK) {
                    c.log("new task executed, waiting");
                    c.wait_for(100ms);
                } else {
                    c.log("task executed, done waiting");
                }
            });
            h.step("emitting simple task", [&] { h.emit_root("Task"); });
            h.step("emitting simple message", [&] { h.trigger(p); });
            h.step("", [&] { h.advance(100ms); });
            h.step("emitting simple task", [&] { h.emit_root("Task"); });
            h.step("", [&] { h.advance(100ms); });
            expect_events(h,
                          {"emitting simple task",
                           "new task executed, waiting",
                           "emitting simple message",
                           "task executed through trigger",
                           "emitting simple task",
                           "new task executed, waiting",
                           "task executed, done waiting"});
        }

        TEST(DirectorSolver, wait_task_parallel) {
            Harness h;
            h.provide("Parent", [](Ctx& c) {
                c.emit("A");
                c.emit("B");
            });
            for (std::string n : {"A", "B"}) {
                h.provide(n, [n](Ctx& c) {
                    c.log(n + " " + std::string(to_string(c.reason)));
                    if (c.reason == RunReason::NEW_TASK) {
                        c.wait_for(n == "A" ? 100ms : 50ms);
                    }
                });
            }
            h.step("emitting parent", [&] { h.emit_root("Parent"); });
            h.step("advancing 100 ms", [&] { h.advance(100ms); });
            expect_events(h, {"emitting parent", "A NEW_TASK", "B NEW_TASK", "advancing 100 ms", "B WAIT", "A WAIT"});
        }

        TEST(DirectorSolver, watcher_removal) {
            Harness h;
            h.provide("Simple0", [](Ctx& c) { c.emit("Simple1", c.msg); });
            h.provide("Simple1", [](Ctx& c) { c.emit("Simple2", c.msg); });
            h.provide("Simple2", [](Ctx& c) { c.log(c.msg); });
            h.provide("Simple3", [](Ctx& c) { c.emit("Simple1", c.msg); }, {}, {}, {"Simple1"});
            h.step("emitting first task", [&] { h.emit_root("Simple0", "first task", 1); });
            h.step("emitting watcher", [&] { h.emit_root("Simple3", "watcher task", 0); });
            h.step("removing first task", [&] { h.remove_root("Simple0"); });
            expect_events(
                h, {"emitting first task", "first task", "emitting watcher", "removing first task", "watcher task"});
        }

        // shared set-up of the watcher_removal_* family: Primary -> SubTask (Needs SubSubTask) -> SubSubTask, and
        // watchers that want SubTask
        void watcher_family(Harness& h, bool needs) {
            std::vector<std::string> sub_needs =
                needs ? std::vector<std::string>{"SubSubTask"} : std::vector<std::string>{};
            std::vector<std::string> watcher_needs =
                needs ? std::vector<std::string>{"SubTask"} : std::vector<std::string>{};
            h.provide("Primary", [](Ctx& c) { c.emit("SubTask", "primary task"); });
            h.provide(
                "SubTask", [](Ctx& c) { c.emit("SubSubTask", c.msg); }, {}, {}, sub_needs);
            h.provide("SubSubTask", [](Ctx& c) { c.log(c.msg); });
            h.provide(
                "Secondary", [](Ctx& c) { c.emit("SubTask", "secondary task"); }, {}, {}, watcher_needs);
            h.provide(
                "Tertiary", [](Ctx& c) { c.emit("SubTask", "tertiary task"); }, {}, {}, watcher_needs);
        }

        TEST(DirectorSolver, watcher_removal_double) {
            Harness h;
            watcher_family(h, true);
            h.step("emitting primary task", [&] { h.emit_root("Primary", "", 2); });
            h.step("emitting secondary task", [&] { h.emit_root("Secondary", "", 1); });
            h.step("emitting tertiary task", [&] { h.emit_root("Tertiary", "", 0); });
            h.step("removing primary task", [&] { h.remove_root("Primary"); });
            expect_events(h,
                          {"emitting primary task",
                           "primary task",
                           "emitting secondary task",
                           "emitting tertiary task",
                           "removing primary task",
                           "secondary task"});
        }

        TEST(DirectorSolver, watcher_removal_double_priority) {
            Harness h;
            watcher_family(h, true);
            // equal priorities: the first watcher to arrive takes over
            h.step("emitting primary task", [&] { h.emit_root("Primary"); });
            h.step("emitting secondary task", [&] { h.emit_root("Secondary"); });
            h.step("emitting tertiary task", [&] { h.emit_root("Tertiary"); });
            h.step("removing primary task", [&] { h.remove_root("Primary"); });
            expect_events(h,
                          {"emitting primary task",
                           "primary task",
                           "emitting secondary task",
                           "emitting tertiary task",
                           "removing primary task",
                           "secondary task"});
        }

        TEST(DirectorSolver, double_watcher_removal) {
            Harness h;
            watcher_family(h, false);
            // without Needs the watchers' providers run and their SubTask requests queue
            h.step("emitting primary task", [&] { h.emit_root("Primary"); });
            h.step("emitting secondary task", [&] { h.emit_root("Secondary"); });
            h.step("emitting tertiary task", [&] { h.emit_root("Tertiary"); });
            h.step("removing primary task", [&] { h.remove_root("Primary"); });
            expect_events(h,
                          {"emitting primary task",
                           "primary task",
                           "emitting secondary task",
                           "emitting tertiary task",
                           "removing primary task",
                           "secondary task"});
        }

        TEST(DirectorSolver, watcher_removal_nullptr) {
            Harness h;
            watcher_family(h, true);
            h.step("emitting primary task", [&] { h.emit_root("Primary", "", 1); });
            h.step("emitting secondary task", [&] { h.emit_root("Secondary", "", 0); });
            h.step("removing primary task", [&] { h.remove_root("Primary"); });
            expect_events(h,
                          {"emitting primary task",
                           "primary task",
                           "emitting secondary task",
                           "removing primary task",
                           "secondary task"});
        }

        TEST(DirectorSolver, watcher_removal_trigger) {
            Harness h;
            ProviderId primary = h.provide("Primary", [](Ctx& c) {
                if (c.reason == RunReason::NEW_TASK) {
                    c.emit("SubTask", "primary task");
                }
            });
            h.provide("SubTask", [](Ctx& c) { c.emit("SubSubTask", c.msg); }, {}, {}, {"SubSubTask"});
            h.provide("SubSubTask", [](Ctx& c) { c.log(c.msg); });
            h.provide("Secondary", [](Ctx& c) { c.emit("SubTask", "secondary task"); }, {}, {}, {"SubTask"});
            h.step("emitting primary task", [&] { h.emit_root("Primary", "", 1); });
            h.step("emitting secondary task", [&] { h.emit_root("Secondary", "", 0); });
            // the trigger re-runs the primary provider, which emits nothing: its subtasks go and the watcher takes over
            h.step("removing primary task", [&] { h.trigger(primary); });
            expect_events(h,
                          {"emitting primary task",
                           "primary task",
                           "emitting secondary task",
                           "removing primary task",
                           "secondary task"});
        }

        TEST(DirectorSolver, subtask_removal_race) {
            Harness h;
            h.provide("Parent", [](Ctx& c) {
                c.emit("Subtask1");
                c.emit("Subtask2");
            });
            h.provide("Subtask1", [](Ctx& c) { c.log("subtask1 executed"); });
            h.stop("Subtask1", [](Ctx& c) {
                c.log("subtask1 stopped");
                c.emit("Subtask2");  // bad use: a Stop provider may not emit tasks
            });
            ProviderId sub2 = h.provide("Subtask2", [](Ctx& c) {
                if (c.reason == RunReason::OTHER_TRIGGER) {
                    c.log("subtask2 executed");
                }
            });
            h.step("emitting parent task", [&] { h.emit_root("Parent"); });
            h.step("emitting ping", [&] { h.trigger(sub2); });
            h.step("removing parent task", [&] { h.remove_root("Parent"); });
            h.step("emitting ping after removal", [&] { h.trigger(sub2); });
            expect_events(h,
                          {"emitting parent task",
                           "subtask1 executed",
                           "emitting ping",
                           "subtask2 executed",
                           "removing parent task",
                           "subtask1 stopped",
                           "emitting ping after removal"});
            EXPECT_TRUE(h.logged(LogLevel::ERROR, "Start/Stop providers may not emit tasks")) << h.logs.size();
        }

        TEST(DirectorSolver, use_after_free) {
            Harness h;
            h.provide("TaskA", [](Ctx& c) {
                c.log("TaskA executed - emitting subtasks");
                c.emit("TaskB", "", 10);
                c.emit("TaskC", "", 20);
                c.emit("TaskA", "", 1000, true);  // a subtask of its own type can never beat its parent
            });
            h.provide("TaskB", [](Ctx& c) {
                c.log("TaskB executed");
                c.pack.tasks.push_back({c.h.type("TaskB"), nullptr, 0, false, ""});
                c.pack.tasks.push_back({c.h.type("TaskC"), nullptr, 0, false, ""});
            });
            h.provide("TaskC", [](Ctx& c) { c.log("TaskC executed"); });
            h.step("Step 1: Starting cascade", [&] { h.emit_root("TaskA", "", 50); });
            h.step("Step 2: Force cleanup", [&] { h.remove_root("TaskA"); });
            expect_events(h,
                          {"Step 1: Starting cascade",
                           "TaskA executed - emitting subtasks",
                           "TaskC executed",
                           "TaskB executed",
                           "Step 2: Force cleanup"});
            EXPECT_TRUE(h.solver.snapshot().tasks.empty());
        }

        TEST(DirectorSolver, self_intersection) {
            Harness h;
            h.provide("MainTask", [](Ctx& c) {
                c.log("emitting task 1");
                c.emit("Sub1", "1", 0, true);
                c.log("emitting task 2");
                c.emit("Sub2", "2", 0, true);
            });
            for (std::string i : {"1", "2"}) {
                h.provide("Sub" + i,
                          [](Ctx& c) {
                              c.log("subtask " + c.msg + " executed");
                              c.log("emitting dependency from subtask " + c.msg);
                              c.emit("Dependency", c.msg);
                          },
                          {},
                          {},
                          {"Dependency"});
            }
            h.provide("Dependency", [](Ctx& c) { c.log("dependency from subtask " + c.msg); });
            for (int round = 0; round < 2; ++round) {
                h.step("emitting main task", [&] { h.emit_root("MainTask"); });
                h.step("removing main task", [&] { h.remove_root("MainTask"); });
            }
            const std::vector<std::string> once = {"emitting main task",
                                                   "emitting task 1",
                                                   "emitting task 2",
                                                   "subtask 1 executed",
                                                   "emitting dependency from subtask 1",
                                                   "dependency from subtask 1",
                                                   "removing main task"};
            std::vector<std::string> expected   = once;
            expected.insert(expected.end(), once.begin(), once.end());
            expect_events(h, expected);
        }

        TEST(DirectorSolver, past_self_intersection) {
            Harness h;
            h.provide("MainTask", [](Ctx& c) {
                c.log("running main task");
                c.emit("Sub" + c.msg);
            });
            for (std::string i : {"1", "2"}) {
                h.provide("Sub" + i,
                          [i](Ctx& c) {
                              c.log("running subtask " + i);
                              c.emit("CommonDependency", "subtask " + i);
                          },
                          {},
                          {},
                          {"CommonDependency"});
            }
            h.provide("CommonDependency", [](Ctx& c) { c.log("running common dependency from " + c.msg); });
            h.step("requesting main task with subtask 1", [&] { h.emit_root("MainTask", "1"); });
            h.step("requesting main task with subtask 2", [&] { h.emit_root("MainTask", "2"); });
            expect_events(h,
                          {
                              "requesting main task with subtask 1",
                              "running main task",
                              "running subtask 1",
                              "running common dependency from subtask 1",
                              "requesting main task with subtask 2",
                              "running main task",
                              "running subtask 2",
                              "running common dependency from subtask 2",
                          });
        }

        // ---- bad use: an error message, never a crash or a stall of unrelated tasks ---------------------------------

        TEST(DirectorSolver, bad_use_start_stop_with_when_is_rejected) {
            Harness h;
            ProviderSpec spec;
            spec.type  = h.type("Walk");
            spec.kind  = ProviderKind::START;
            spec.name  = "WalkStart";
            spec.whens = {h.when_eq("Stability", 1)};
            try {
                h.solver.add_provider(spec);
                FAIL() << "a Start provider with When was accepted";
            } catch (const std::invalid_argument& e) {
                EXPECT_NE(std::string(e.what()).find("Start provider 'WalkStart' for Walk may not use When"),
                          std::string::npos)
                    << e.what();
            }
        }

        TEST(DirectorSolver, bad_use_start_emitting_tasks_is_ignored) {
            Harness h;
            h.start("Walk", [](Ctx& c) {
                c.log("walk started");
                c.emit("LegIK");
            });
            h.provide("Walk", [](Ctx& c) { c.log("walk executed"); });
            h.provide("LegIK", [](Ctx& c) { c.log("leg ik executed"); });
            h.provide("Other", [](Ctx& c) { c.log("other executed"); });
            h.step("emitting walk", [&] { h.emit_root("Walk"); });
            h.step("emitting other", [&] { h.emit_root("Other"); });
            expect_events(h, {"emitting walk", "walk started", "walk executed", "emitting other", "other executed"});
            EXPECT_TRUE(h.logged(LogLevel::ERROR, "Start provider Walk/1 emitted tasks"));
        }

        TEST(DirectorSolver, bad_use_causing_never_reached) {
            Harness h;
            h.provide("Kick", [](Ctx& c) { c.log("kick"); }, {h.when_eq("Stability", 2)});
            h.provide("Walk", [](Ctx& c) { c.log("walking"); });
            ProviderId stopping = h.provide(
                "Walk", [](Ctx&) {}, {}, {h.causing("Stability", 2)});  // promises Stability 2 but never emits it
            h.provide("Look", [](Ctx& c) { c.log("look"); });
            h.set_state("Stability", 0);
            h.step("emitting walk", [&] { h.emit_root("Walk", "", 1); });
            h.step("emitting kick", [&] { h.emit_root("Kick", "", 10); });
            for (int i = 0; i < 60; ++i) {
                h.trigger(stopping);
            }
            h.step("emitting look", [&] { h.emit_root("Look"); });
            expect_events(h, {"emitting walk", "walking", "emitting kick", "emitting look", "look"});
            EXPECT_TRUE(h.logged(LogLevel::WARN, "without reaching its Causing state"));
            EXPECT_TRUE(h.solver.is_active(stopping));
        }

        TEST(DirectorSolver, remove_active_provider_falls_back) {
            Harness h;
            ProviderId first = h.provide("Task", [](Ctx& c) { c.log("first"); });
            h.provide("Task", [](Ctx& c) { c.log("second"); });
            h.stop("Task", [](Ctx& c) { c.log("stopped"); });
            h.step("emitting task", [&] { h.emit_root("Task"); });
            h.step("unbinding first", [&] { h.solver.remove_provider(first); });
            expect_events(h, {"emitting task", "first", "unbinding first", "second"});
            EXPECT_FALSE(h.solver.is_active(first));
        }

        TEST(DirectorSolver, when_causing_two_whens) {
            Harness h;
            // one provider gated on two states, each caused by a different running group: both are pushed at once
            h.provide("Kick",
                      [](Ctx& c) { c.log("kick executed"); },
                      {h.when_eq("Stability", ALLOW), h.when_eq("HeadStill", ALLOW)});
            for (std::string g : {"Walk", "Look"}) {
                const std::string state = g == "Walk" ? "Stability" : "HeadStill";
                h.provide(g, [g](Ctx& c) { c.log(g + " normal"); });
                h.provide(g,
                          [g, state](Ctx& c) {
                              c.log(g + " causing " + state);
                              c.state(state, ALLOW);
                          },
                          {},
                          {h.causing(state, ALLOW)});
            }
            h.set_state("Stability", BLOCK);
            h.set_state("HeadStill", BLOCK);
            h.step("emitting walk and look", [&] {
                h.emit_root("Walk", "", 10);
                h.emit_root("Look", "", 10);
            });
            h.step("emitting kick", [&] { h.emit_root("Kick", "", 50); });
            h.step("removing kick", [&] { h.remove_root("Kick"); });
            expect_events(h,
                          {"emitting walk and look",
                           "Walk normal",
                           "Look normal",
                           "emitting kick",
                           "Walk causing Stability",
                           "Look causing HeadStill",
                           "kick executed",
                           "removing kick",
                           "Walk normal",
                           "Look normal"});
        }

    }  // namespace
}  // namespace kestrel::director::test
