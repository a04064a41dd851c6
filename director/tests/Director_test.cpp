// SPDX-License-Identifier: MIT
// The behaviour catalogue again, through real reactors on a stepped one-thread plant: the words bind through the
// runtime's extension hooks and the event order must be the one the solver-level tests assert.
#include "kestrel/director/Director.hpp"

#include <functional>

#include <gtest/gtest.h>

#include "kestrel/director/Behaviour.hpp"
#include "kestrel/framework/Harness.hpp"
#include "kestrel/framework/LogLevel.hpp"

namespace kestrel::director {
    namespace {

        using namespace std::chrono_literals;
        using Events = std::vector<std::string>;

        /// Records log messages (to assert bad-use errors).
        class LogRecorder : public Reactor {
        public:
            LogRecorder(Environment env, Events& logs) : Reactor(std::move(env)) {
                on<Trigger<LogMessage>>().then([&logs](const LogMessage& m) { logs.push_back(m.text); });
            }
        };

        /// A stepped plant with a Director, the reactor under test and an event list.
        class Plant {
        public:
            Plant() {
                plant.install<LogRecorder>(logs);
                plant.install<Director>();
            }
            template <typename R>
            R& install() {
                return plant.install<R>(events);
            }
            void start() { plant.start(); }
            void step(const std::string& event, const std::function<void()>& action) {
                events.push_back(event);
                action();
                plant.run_until_idle();
                for (const auto& bad : plant.extension<DirectorService>().check_invariants()) {
                    ADD_FAILURE() << "invariant after '" << event << "': " << bad;
                }
            }
            template <typename T>
            void root(T value, int priority = 0, bool optional = false) {
                Task::emit(plant, std::make_unique<T>(std::move(value)), priority, optional);
            }
            template <typename T>
            void remove() {
                Task::emit(plant, std::unique_ptr<T>(nullptr));
            }
            template <typename T>
            void emit(T value) {
                plant.emit(std::make_unique<T>(std::move(value)));
            }
            void expect(const Events& expected) const { EXPECT_TRUE(testing::events_equal(expected, events)); }
            bool logged(const std::string& part) const {
                return std::any_of(
                    logs.begin(), logs.end(), [&](const std::string& m) { return m.find(part) != m.npos; });
            }

            Events events;
            Events logs;
            PowerPlant plant{PowerPlant::stepped()};
        };

        struct Condition {
            enum Value { BLOCK, ALLOW, ALLOW_B } value;
            operator int() const {  // NOLINT(google-explicit-constructor): state messages convert to int
                return value;
            }
        };

        std::string reason(RunReason r) {
            return std::string(to_string(r));
        }

        // ---- simple_task
        // ------------------------------------------------------------------------------------------------

        struct SimpleTask {
            std::string msg;
        };

        class SimpleReactor : public BehaviourReactor {
        public:
            SimpleReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>>().then(
                    [&events](const SimpleTask& t) { events.push_back("task executed: " + t.msg); });
            }
        };

        TEST(DirectorAdapter, simple_task) {
            Plant p;
            p.install<SimpleReactor>();
            p.start();
            p.step("emitting task", [&] { p.root(SimpleTask{"hello"}); });
            p.expect({"emitting task", "task executed: hello"});
        }

        // ---- start_stop / run_reason
        // ------------------------------------------------------------------------------------

        struct Parent {};
        struct Sub {};
        struct Ping {};

        class RunReasonReactor : public BehaviourReactor {
        public:
            RunReasonReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Parent>, Trigger<Ping>>().then([this, &events](const Parent&, RunReason r) {
                    events.push_back("simple task ran because: " + reason(r));
                    if (r == RunReason::NEW_TASK) {
                        events.push_back("emitting subtask");
                        emit<Task>(std::make_unique<Sub>());
                    }
                    if (r == RunReason::OTHER_TRIGGER) {
                        events.push_back("emitting simple task done");
                        emit<Task>(std::make_unique<Done>());
                    }
                });
                on<Start<Parent>>().then([&events](const Parent&, RunReason r) {
                    events.push_back("simple task started because: " + reason(r));
                });
                on<Stop<Parent>>().then([&events](const Parent&, RunReason r) {
                    events.push_back("simple task stopped because: " + reason(r));
                });
                on<Provide<Sub>, Trigger<Ping>>().then([this, &events](const Sub&, RunReason r) {
                    events.push_back("subtask ran because: " + reason(r));
                    events.push_back("emitting subtask done");
                    emit<Task>(std::make_unique<Done>());
                });
                on<Start<Sub>>().then(
                    [&events](const Sub&, RunReason r) { events.push_back("subtask started because: " + reason(r)); });
                on<Stop<Sub>>().then(
                    [&events](const Sub&, RunReason r) { events.push_back("subtask stopped because: " + reason(r)); });
            }
        };

        TEST(DirectorAdapter, run_reason) {
            Plant p;
            p.install<RunReasonReactor>();
            p.start();
            // its Trigger<Ping> needs a Ping before the provider can run at all (as NUClear's Trigger does)
            p.emit(Ping{});
            p.step("emitting simple task", [&] { p.root(Parent{}); });
            // the Ping reaches both providers' triggers; only the active one (Parent) runs
            p.step("emitting trigger test", [&] { p.emit(Ping{}); });
            p.expect({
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

        // ---- priority_steal
        // ---------------------------------------------------------------------------------------------

        template <int I>
        struct Unique {
            std::string msg;
        };

        class PriorityStealReactor : public BehaviourReactor {
        public:
            PriorityStealReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>>().then([&events](const SimpleTask& t) { events.push_back(t.msg); });
                add<1>(events);
                add<2>(events);
                add<3>(events);
                add<4>(events);
            }

        private:
            template <int I>
            void add(Events& events) {
                on<Provide<Unique<I>>>().then([this, &events](const Unique<I>& t) {
                    events.push_back("trying: " + t.msg);
                    emit<Task>(std::make_unique<SimpleTask>(SimpleTask{t.msg}));
                });
            }
        };

        TEST(DirectorAdapter, priority_steal) {
            Plant p;
            p.install<PriorityStealReactor>();
            p.start();
            p.step("Starting low priority provider", [&] { p.root(Unique<1>{"low"}, 1); });
            p.step("Starting high priority provider", [&] { p.root(Unique<2>{"high"}, 100); });
            p.step("Starting middling priority provider", [&] { p.root(Unique<3>{"middling"}, 50); });
            p.step("Starting very high priority provider", [&] { p.root(Unique<4>{"very high"}, 200); });
            p.expect({"Starting low priority provider",
                      "trying: low",
                      "low",
                      "Starting high priority provider",
                      "trying: high",
                      "high",
                      "Starting middling priority provider",
                      "trying: middling",
                      "Starting very high priority provider",
                      "trying: very high",
                      "very high"});
        }

        // ---- optionals_are_optional
        // -------------------------------------------------------------------------------------

        template <int I>
        struct Simple {
            std::string msg;
        };
        struct Complex {
            std::string msg;
        };
        struct Blocker {
            std::string msg;
        };

        class OptionalsReactor : public BehaviourReactor {
        public:
            OptionalsReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Simple<0>>>().then(
                    [&events](const Simple<0>& t) { events.push_back("task 0 from " + t.msg); });
                on<Provide<Simple<1>>>().then(
                    [&events](const Simple<1>& t) { events.push_back("task 1 from " + t.msg); });
                on<Provide<Complex>>().then([this, &events](const Complex& t) {
                    events.push_back("emitting tasks from complex " + t.msg);
                    emit<Task>(std::make_unique<Simple<0>>(Simple<0>{"complex " + t.msg}), 1, true);
                    emit<Task>(std::make_unique<Simple<1>>(Simple<1>{"complex " + t.msg}), 1, false);
                });
                on<Provide<Blocker>>().then([this, &events](const Blocker& t) {
                    events.push_back("emitting " + t.msg + " blocker simple task");
                    emit<Task>(std::make_unique<Simple<0>>(Simple<0>{"blocker " + t.msg}));
                });
            }
        };

        TEST(DirectorAdapter, optionals_are_optional) {
            Plant p;
            p.install<OptionalsReactor>();
            p.start();
            p.step("emitting initial complex task", [&] { p.root(Complex{"initial task"}, 10); });
            p.step("emitting required blocker task", [&] { p.root(Blocker{"required"}, 50); });
            p.step("emitting updated complex task", [&] { p.root(Complex{"updated task"}, 10); });
            p.step("emitting high priority complex task", [&] { p.root(Complex{"high priority"}, 100); });
            p.step("emitting optional blocker task", [&] { p.root(Blocker{"optional"}, 50, true); });
            p.expect({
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

        // ---- needs_priority_loss
        // ----------------------------------------------------------------------------------------

        template <int I>
        struct ComplexN {};

        class NeedsLossReactor : public BehaviourReactor {
        public:
            NeedsLossReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<ComplexN<1>>, Needs<Simple<1>>, Needs<Simple<2>>>().then([this, &events] {
                    events.push_back("emitting complex task 1");
                    emit<Task>(std::make_unique<Simple<1>>(Simple<1>{"complex 1"}));
                    emit<Task>(std::make_unique<Simple<2>>(Simple<2>{"complex 1"}));
                });
                on<Provide<ComplexN<2>>, Needs<Simple<1>>>().then([this, &events] {
                    events.push_back("emitting complex task 2");
                    emit<Task>(std::make_unique<Simple<1>>(Simple<1>{"complex 2"}));
                });
                on<Provide<Simple<1>>>().then([&events](const Simple<1>& t) { events.push_back("p1: " + t.msg); });
                on<Provide<Simple<2>>>().then([&events](const Simple<2>& t) { events.push_back("p2: " + t.msg); });
                on<Start<Simple<1>>>().then([&events](const Simple<1>& t) { events.push_back("start 1: " + t.msg); });
                on<Start<Simple<2>>>().then([&events](const Simple<2>& t) { events.push_back("start 2: " + t.msg); });
                on<Stop<Simple<1>>>().then([&events](const Simple<1>& t) { events.push_back("stop 1: " + t.msg); });
                on<Stop<Simple<2>>>().then([&events](const Simple<2>& t) { events.push_back("stop 2: " + t.msg); });
                on<Start<ComplexN<1>>>().then([&events] { events.push_back("start complex 1"); });
                on<Start<ComplexN<2>>>().then([&events] { events.push_back("start complex 2"); });
                on<Stop<ComplexN<1>>>().then([&events] { events.push_back("stop complex 1"); });
                on<Stop<ComplexN<2>>>().then([&events] { events.push_back("stop complex 2"); });
            }
        };

        TEST(DirectorAdapter, needs_priority_loss) {
            Plant p;
            p.install<NeedsLossReactor>();
            p.start();
            p.step("requesting complex task 1", [&] { p.root(ComplexN<1>{}, 50); });
            p.step("requesting complex task 2", [&] { p.root(ComplexN<2>{}, 100); });
            p.expect({"requesting complex task 1",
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
                      "p1: complex 2"});
        }

        // ---- when_blocking
        // ----------------------------------------------------------------------------------------------

        class WhenBlockingReactor : public BehaviourReactor {
        public:
            WhenBlockingReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>, When<Condition, std::equal_to, Condition::ALLOW>>().then(
                    [&events] { events.push_back("task executed"); });
                on<Start<SimpleTask>>().then([&events] { events.push_back("task started"); });
                on<Stop<SimpleTask>>().then([&events] { events.push_back("task stopped"); });
            }
        };

        TEST(DirectorAdapter, when_blocking) {
            Plant p;
            p.install<WhenBlockingReactor>();
            p.start();
            p.step("emitting task #1", [&] { p.root(SimpleTask{}); });
            p.step("emitting blocked condition #1", [&] { p.emit(Condition{Condition::BLOCK}); });
            p.step("emitting task #2", [&] { p.root(SimpleTask{}); });
            p.step("emitting allowed condition", [&] { p.emit(Condition{Condition::ALLOW}); });
            p.step("emitting task #3", [&] { p.root(SimpleTask{}); });
            p.step("emitting blocked condition #2", [&] { p.emit(Condition{Condition::BLOCK}); });
            p.expect({"emitting task #1",
                      "emitting blocked condition #1",
                      "emitting task #2",
                      "emitting allowed condition",
                      "task started",
                      "task executed",
                      "emitting task #3",
                      "task executed",
                      "emitting blocked condition #2",
                      "task stopped"});
        }

        // ---- when_causing / push_transfer / push_release / push_displace -------------------------------------------

        struct Helper {};
        struct TaskA {};
        struct TaskB {};

        class CausingReactor : public BehaviourReactor {
        public:
            CausingReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>, When<Condition, std::equal_to, Condition::ALLOW>>().then(
                    [&events] { events.push_back("task executed"); });
                on<Stop<SimpleTask>>().then([&events] { events.push_back("task stopped"); });
                on<Provide<TaskB>, When<Condition, std::equal_to, Condition::ALLOW_B>>().then(
                    [&events] { events.push_back("task b executed"); });
                on<Provide<Helper>>().then([&events] { events.push_back("helper waiting"); });
                on<Provide<Helper>, Causing<Condition, Condition::ALLOW>>().then(
                    [this, &events](const Helper&, RunReason r) {
                        events.push_back("helper causing allow " + reason(r));
                        emit(std::make_unique<Condition>(Condition{Condition::ALLOW}));
                    });
                on<Provide<Helper>, Causing<Condition, Condition::ALLOW_B>>().then([this, &events] {
                    events.push_back("helper causing allow b");
                    emit(std::make_unique<Condition>(Condition{Condition::ALLOW_B}));
                });
                on<Stop<Helper>>().then([&events] { events.push_back("helper stopped"); });
            }
        };

        TEST(DirectorAdapter, when_causing) {
            Plant p;
            p.install<CausingReactor>();
            p.start();
            p.step("emitting helper task", [&] { p.root(Helper{}, 10); });
            p.step("emitting blocked condition", [&] { p.emit(Condition{Condition::BLOCK}); });
            p.step("emitting task at low priority", [&] { p.root(SimpleTask{}, 1); });
            p.step("emitting task at high priority", [&] { p.root(SimpleTask{}, 100); });
            p.step("removing task", [&] { p.remove<SimpleTask>(); });
            p.expect({"emitting helper task",
                      "helper waiting",
                      "emitting blocked condition",
                      "emitting task at low priority",
                      "emitting task at high priority",
                      "helper causing allow PUSHED",
                      "task executed",
                      "removing task",
                      "task stopped",
                      "helper waiting"});
        }

        TEST(DirectorAdapter, push_transfer) {
            Plant p;
            p.install<CausingReactor>();
            p.start();
            p.step("emitting helper task", [&] { p.root(Helper{}, 10); });
            p.step("emitting blocked condition", [&] { p.emit(Condition{Condition::BLOCK}); });
            p.step("emitting task at high priority", [&] { p.root(SimpleTask{}, 100); });
            p.step("re-emitting task at lower priority", [&] { p.root(SimpleTask{}, 90); });
            p.step("removing task", [&] { p.remove<SimpleTask>(); });
            p.expect({"emitting helper task",
                      "helper waiting",
                      "emitting blocked condition",
                      "emitting task at high priority",
                      "helper causing allow PUSHED",
                      "task executed",
                      "re-emitting task at lower priority",
                      "task executed",
                      "removing task",
                      "task stopped",
                      "helper waiting"});
        }

        TEST(DirectorAdapter, push_release) {
            Plant p;
            p.install<CausingReactor>();
            p.start();
            p.step("emitting helper task", [&] { p.root(Helper{}, 10); });
            p.step("emitting blocked condition", [&] { p.emit(Condition{Condition::BLOCK}); });
            p.step("emitting task", [&] { p.root(SimpleTask{}, 100); });
            p.step("removing helper", [&] { p.remove<Helper>(); });
            p.step("emitting blocked condition again", [&] { p.emit(Condition{Condition::BLOCK}); });
            p.step("emitting helper task again", [&] { p.root(Helper{}, 10); });
            p.expect({"emitting helper task",
                      "helper waiting",
                      "emitting blocked condition",
                      "emitting task",
                      "helper causing allow PUSHED",
                      "task executed",
                      "removing helper",
                      "helper stopped",
                      "emitting blocked condition again",
                      "task stopped",
                      "emitting helper task again",
                      "helper waiting"});
        }

        TEST(DirectorAdapter, push_displace) {
            Plant p;
            p.install<CausingReactor>();
            p.start();
            p.step("emitting helper task", [&] { p.root(Helper{}, 10); });
            p.step("emitting blocked condition", [&] { p.emit(Condition{Condition::BLOCK}); });
            p.step("emitting task a", [&] { p.root(SimpleTask{}, 50); });
            p.step("emitting task b", [&] { p.root(TaskB{}, 100); });
            p.step("removing task b", [&] { p.remove<TaskB>(); });
            p.step("removing task a", [&] { p.remove<SimpleTask>(); });
            p.step("removing helper", [&] { p.remove<Helper>(); });
            p.expect({"emitting helper task",
                      "helper waiting",
                      "emitting blocked condition",
                      "emitting task a",
                      "helper causing allow PUSHED",
                      "task executed",
                      "emitting task b",
                      "helper causing allow b",
                      "task stopped",
                      "task b executed",
                      "removing task b",
                      "helper causing allow PUSHED",
                      "task executed",
                      "removing task a",
                      "task stopped",
                      "helper waiting",
                      "removing helper",
                      "helper stopped"});
        }

        // ---- when_causing_ladder
        // ----------------------------------------------------------------------------------------

        struct Level {
            int value;
            operator int() const {  // NOLINT(google-explicit-constructor)
                return value;
            }
        };

        class LadderReactor : public BehaviourReactor {
        public:
            LadderReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>, When<Level, std::equal_to, 4>>().then(
                    [&events] { events.push_back("task executed"); });
                on<Provide<Helper>>().then([&events] { events.push_back("helper waiting"); });
                rung<4>(events);
                rung<3>(events);
                rung<2>(events);
                on<Provide<Helper>, Causing<Level, 1>>().then([this, &events] {
                    events.push_back("helper causing level 1");
                    emit(std::make_unique<Level>(Level{1}));
                });
            }

        private:
            template <int L>
            void rung(Events& events) {
                on<Provide<Helper>, Causing<Level, L>, When<Level, std::equal_to, L - 1>>().then([this, &events] {
                    events.push_back("helper causing level " + std::to_string(L));
                    emit(std::make_unique<Level>(Level{L}));
                });
            }
        };

        TEST(DirectorAdapter, when_causing_ladder) {
            Plant p;
            p.install<LadderReactor>();
            p.start();
            p.step("emitting helper task", [&] { p.root(Helper{}, 10); });
            p.step("emitting task", [&] { p.root(SimpleTask{}, 50); });
            p.step("removing task", [&] { p.remove<SimpleTask>(); });
            p.expect({"emitting helper task",
                      "helper waiting",
                      "emitting task",
                      "helper causing level 1",
                      "helper causing level 2",
                      "helper causing level 3",
                      "helper causing level 4",
                      "task executed",
                      "removing task",
                      "helper waiting"});
        }

        // ---- uses_state
        // -------------------------------------------------------------------------------------------------

        struct Primary {};
        struct Secondary {};

        class UsesReactor : public BehaviourReactor {
        public:
            UsesReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Primary>, Uses<Sub>>().then(
                    [this, &events](const Primary&, RunReason, const Uses<Sub>& sub) {
                        events.push_back("primary task subtask run state: " + std::string(to_string(sub.run_state)));
                        emit<Task>(std::make_unique<Sub>());
                    });
                on<Provide<Secondary>, Uses<Sub>>().then(
                    [this, &events](const Secondary&, RunReason, const Uses<Sub>& sub) {
                        events.push_back("secondary task subtask run state: " + std::string(to_string(sub.run_state)));
                        emit<Task>(std::make_unique<Sub>());
                    });
                on<Provide<Sub>>().then([&events] { events.push_back("subtask executed"); });
            }
        };

        TEST(DirectorAdapter, uses_state) {
            Plant p;
            p.install<UsesReactor>();
            p.start();
            p.step("emitting primary task", [&] { p.root(Primary{}, 1); });
            p.step("emitting primary task again", [&] { p.root(Primary{}, 1); });
            p.step("emitting secondary task", [&] { p.root(Secondary{}); });
            p.step("emitting secondary task again", [&] { p.root(Secondary{}); });
            p.step("removing primary task", [&] { p.remove<Primary>(); });
            p.step("emitting secondary task again", [&] { p.root(Secondary{}); });
            p.expect({"emitting primary task",
                      "primary task subtask run state: NO_TASK",
                      "subtask executed",
                      "emitting primary task again",
                      "primary task subtask run state: RUNNING",
                      "subtask executed",
                      "emitting secondary task",
                      "secondary task subtask run state: NO_TASK",
                      "emitting secondary task again",
                      "secondary task subtask run state: QUEUED",
                      "removing primary task",
                      "subtask executed",
                      "emitting secondary task again",
                      "secondary task subtask run state: RUNNING",
                      "subtask executed"});
        }

        // ---- continue_task / disabled_provider ----------------------------------------------------------------------

        class ContinueReactor : public BehaviourReactor {
        public:
            ContinueReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Parent>, Trigger<Ping>>().then([this, &events](const Parent&, RunReason r) {
                    if (r == RunReason::OTHER_TRIGGER) {
                        events.push_back("parent continues");
                        emit<Task>(std::make_unique<Continue>());
                    } else {
                        events.push_back("parent emits child");
                        emit<Task>(std::make_unique<Sub>());
                    }
                });
                on<Provide<Sub>>().then([&events] { events.push_back("child executed"); });
                on<Stop<Sub>>().then([&events] { events.push_back("child stopped"); });
            }
        };

        TEST(DirectorAdapter, continue_task) {
            Plant p;
            p.install<ContinueReactor>();
            p.start();
            // its Trigger<Ping> needs a Ping before the provider can run at all (as NUClear's Trigger does)
            p.emit(Ping{});
            p.step("emitting parent", [&] { p.root(Parent{}); });
            p.step("triggering parent", [&] { p.emit(Ping{}); });
            p.step("removing parent", [&] { p.remove<Parent>(); });
            p.expect({"emitting parent",
                      "parent emits child",
                      "child executed",
                      "triggering parent",
                      "parent continues",
                      "removing parent",
                      "child stopped"});
        }

        class DisabledReactor : public BehaviourReactor {
        public:
            DisabledReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                first = on<Provide<SimpleTask>>().then([&events] { events.push_back("first provider"); });
                on<Provide<SimpleTask>>().then([&events] { events.push_back("second provider"); });
            }
            ReactionHandle first;
        };

        TEST(DirectorAdapter, disabled_provider) {
            Plant p;
            auto& r = p.install<DisabledReactor>();
            p.start();
            p.step("emitting task", [&] { p.root(SimpleTask{}); });
            p.step("disabling first", [&] { set_enabled(r.first, false); });
            p.step("enabling first", [&] { set_enabled(r.first, true); });
            p.expect({"emitting task",
                      "first provider",
                      "disabling first",
                      "second provider",
                      "enabling first",
                      "first provider"});
        }

        TEST(DirectorAdapter, disabled_provider_through_the_plain_handle) {
            // the enable-change hook tells the Director at once: no set_enabled, no run of the provider needed
            Plant p;
            auto& r = p.install<DisabledReactor>();
            p.start();
            p.step("emitting task", [&] { p.root(SimpleTask{}); });
            p.step("disabling first", [&] { r.first.disable(); });
            p.step("disabling first again", [&] { r.first.disable(); });
            p.step("enabling first", [&] { r.first.enable(); });
            p.expect({"emitting task",
                      "first provider",
                      "disabling first",
                      "second provider",
                      "disabling first again",
                      "enabling first",
                      "first provider"});
        }

        // ---- wait_task_cancel_trigger -------------------------------------------------------------------------------

        class WaitReactor : public BehaviourReactor {
        public:
            WaitReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>, Trigger<Ping>>().then([this, &events](const SimpleTask&, RunReason r) {
                    if (r == RunReason::OTHER_TRIGGER) {
                        events.push_back("task executed through trigger");
                    } else if (r == RunReason::NEW_TASK) {
                        events.push_back("new task executed, waiting");
                        emit<Task>(std::make_unique<Wait>(Wait{powerplant.clock().now() + 100ms}));
                    } else {
                        events.push_back("task executed, done waiting (" + reason(r) + ")");
                    }
                });
            }
        };

        TEST(DirectorAdapter, wait_task_cancel_trigger) {
            Plant p;
            p.install<WaitReactor>();
            p.start();
            // its Trigger<Ping> needs a Ping before the provider can run at all (as NUClear's Trigger does)
            p.emit(Ping{});
            p.step("emitting simple task", [&] { p.root(SimpleTask{}); });
            p.step("emitting simple message", [&] { p.emit(Ping{}); });
            p.step("advancing 100 ms", [&] { p.plant.advance_by(100ms); });
            p.step("emitting simple task", [&] { p.root(SimpleTask{}); });
            p.step("advancing 100 ms", [&] { p.plant.advance_by(100ms); });
            p.expect({"emitting simple task",
                      "new task executed, waiting",
                      "emitting simple message",
                      "task executed through trigger",
                      "advancing 100 ms",
                      "emitting simple task",
                      "new task executed, waiting",
                      "advancing 100 ms",
                      "task executed, done waiting (WAIT)"});
        }

        // ---- bad use
        // ----------------------------------------------------------------------------------------------------

        struct Missing {};
        struct Other {};

        class BadUseReactor : public BehaviourReactor {
        public:
            BadUseReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Start<SimpleTask>>().then([this, &events] {
                    events.push_back("start emits a task");
                    emit<Task>(std::make_unique<Other>());
                });
                on<Provide<SimpleTask>>().then([this, &events] {
                    events.push_back("task executed, emitting a task nobody provides");
                    emit<Task>(std::make_unique<Missing>(), 0, true);
                });
                on<Provide<Other>>().then([&events] { events.push_back("other executed"); });
                // bad use at bind: a Stop with a When
                on<Stop<SimpleTask>, When<Condition, std::equal_to, Condition::ALLOW>>().then([] {});
            }
        };

        TEST(DirectorAdapter, bad_use_trigger_without_data_is_reported) {
            Plant p;
            p.install<WaitReactor>();
            p.start();
            p.step("emitting simple task before any Ping", [&] { p.root(SimpleTask{}); });
            p.expect({"emitting simple task before any Ping"});
            EXPECT_TRUE(p.logged("was dropped: another of its words has no data yet"));
        }

        TEST(DirectorAdapter, bad_use_is_an_error_not_a_crash) {
            Plant p;
            p.plant.install<Director>();  // a second Director: inert, with an error
            p.install<BadUseReactor>();
            p.start();
            p.step("emitting task", [&] { p.root(SimpleTask{}); });
            p.step("emitting other", [&] { p.root(Other{}); });
            p.expect({"emitting task",
                      "start emits a task",
                      "task executed, emitting a task nobody provides",
                      "emitting other",
                      "other executed"});
            EXPECT_TRUE(p.logged("a second kestrel::director::Director was installed"));
            EXPECT_TRUE(p.logged("may not use When, Causing or Needs; it will never run"));
            EXPECT_TRUE(p.logged("Start/Stop providers may not emit tasks"));
            EXPECT_TRUE(p.logged("no provider for task type"));
        }

        // ---- introspection ------------------------------------------------------------------------------------------

        class StateRecorder : public Reactor {
        public:
            StateRecorder(Environment env, std::vector<DirectorState>& states) : Reactor(std::move(env)) {
                on<Trigger<DirectorState>>().then([&states](const DirectorState& s) { states.push_back(s); });
            }
        };

        TEST(DirectorAdapter, director_state_on_change) {
            Plant p;
            std::vector<DirectorState> states;
            p.plant.install<StateRecorder>(states);
            p.install<CausingReactor>();
            p.start();
            p.step("emitting helper task", [&] { p.root(Helper{}, 10); });
            p.step("emitting blocked condition", [&] { p.emit(Condition{Condition::BLOCK}); });
            const std::size_t before = states.size();
            p.step("emitting task at high priority", [&] { p.root(SimpleTask{}, 100); });
            ASSERT_GT(states.size(), before);
            // some state after the push shows the pusher -> pushed edge
            bool pushed = false;
            for (std::size_t i = before; i < states.size(); ++i) {
                for (const auto& g : states[i].groups) {
                    pushed = pushed || (g.pushing_task != 0 && g.type.find("Helper") != std::string::npos);
                }
            }
            EXPECT_TRUE(pushed) << to_string(states.back());
            // nothing changes: nothing is emitted
            const std::size_t settled = states.size();
            p.step("emitting the same condition", [&] { p.emit(Condition{Condition::ALLOW}); });
            EXPECT_EQ(states.size(), settled);
        }

        // ---- when_causing_multi
        // -----------------------------------------------------------------------------------------

        template <int I>
        struct Cond {
            enum Value { BLOCK, ALLOW } value;
            operator int() const {  // NOLINT(google-explicit-constructor)
                return value;
            }
        };
        template <int I>
        struct HelperN {};

        class CausingMultiReactor : public BehaviourReactor {
        public:
            CausingMultiReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>, Needs<Simple<1>>, Needs<Simple<2>>>().then([this, &events] {
                    events.push_back("task executed");
                    emit<Task>(std::make_unique<Simple<1>>());
                    emit<Task>(std::make_unique<Simple<2>>());
                });
                on<Provide<Simple<1>>, When<Cond<1>, std::equal_to, Cond<1>::ALLOW>>().then(
                    [&events] { events.push_back("subtask 1 executed"); });
                on<Provide<Simple<2>>, When<Cond<2>, std::equal_to, Cond<2>::ALLOW>>().then(
                    [&events] { events.push_back("subtask 2 executed"); });
                helper<1>(events);
                helper<2>(events);
            }

        private:
            template <int I>
            void helper(Events& events) {
                const std::string i = std::to_string(I);
                on<Provide<HelperN<I>>>().then([&events, i] { events.push_back("helper " + i + " waiting"); });
                on<Provide<HelperN<I>>, Causing<Cond<I>, Cond<I>::ALLOW>>().then([this, &events, i] {
                    events.push_back("helper " + i + " causing allow " + i);
                    emit(std::make_unique<Cond<I>>(Cond<I>{Cond<I>::ALLOW}));
                });
            }
        };

        TEST(DirectorAdapter, when_causing_multi) {
            Plant p;
            p.install<CausingMultiReactor>();
            p.start();
            p.step("emitting helper tasks", [&] {
                p.root(HelperN<1>{}, 10);
                p.root(HelperN<2>{}, 10);
            });
            p.step("emitting blocked conditions", [&] {
                p.emit(Cond<1>{Cond<1>::BLOCK});
                p.emit(Cond<2>{Cond<2>::BLOCK});
            });
            p.step("emitting task at low priority", [&] { p.root(SimpleTask{}, 1); });
            p.step("emitting task at high priority", [&] { p.root(SimpleTask{}, 100); });
            p.step("removing task", [&] { p.remove<SimpleTask>(); });
            p.expect({"emitting helper tasks",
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
                      "helper 2 waiting"});
        }

        // ---- needs_joining_priority
        // -------------------------------------------------------------------------------------

        struct VeryComplex {};

        class NeedsJoiningReactor : public BehaviourReactor {
        public:
            NeedsJoiningReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>>().then(
                    [&events](const SimpleTask& t) { events.push_back("simple task - " + t.msg); });
                on<Provide<ComplexN<1>>, Needs<SimpleTask>>().then([this, &events] {
                    events.push_back("emitting tasks from complex task 1");
                    emit<Task>(std::make_unique<SimpleTask>(SimpleTask{"complex task 1"}));
                });
                on<Provide<ComplexN<2>>, Needs<SimpleTask>>().then([this, &events] {
                    events.push_back("emitting tasks from complex task 2");
                    emit<Task>(std::make_unique<SimpleTask>(SimpleTask{"complex task 2"}));
                });
                on<Provide<VeryComplex>, Needs<ComplexN<2>>>().then([this, &events] {
                    events.push_back("emitting tasks from very complex task");
                    emit<Task>(std::make_unique<ComplexN<2>>());
                });
            }
        };

        TEST(DirectorAdapter, needs_joining_priority) {
            Plant p;
            p.install<NeedsJoiningReactor>();
            p.start();
            p.step("emitting complex task 1", [&] { p.root(ComplexN<1>{}, 50); });
            p.step("emitting very complex task", [&] { p.root(VeryComplex{}, 40); });
            p.step("lowering priority of complex task 1", [&] { p.root(ComplexN<1>{}, 30); });
            p.expect({"emitting complex task 1",
                      "emitting tasks from complex task 1",
                      "simple task - complex task 1",
                      "emitting very complex task",
                      "lowering priority of complex task 1",
                      "emitting tasks from very complex task",
                      "emitting tasks from complex task 2",
                      "simple task - complex task 2"});
        }

        // ---- done_ladder
        // ------------------------------------------------------------------------------------------------

        template <int L, int I>
        struct Rung {};

        class DoneLadderReactor : public BehaviourReactor {
        public:
            DoneLadderReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                level<1, 1, Rung<2, 1>, Rung<2, 2>>(events);
                level<2, 1, Rung<3, 1>, Rung<3, 2>>(events);
                level<2, 2, Rung<3, 3>, Rung<3, 4>>(events);
                leaf<1>(events);
                leaf<2>(events);
                leaf<3>(events);
                leaf<4>(events);
            }

        private:
            template <int L, int I, typename A, typename B>
            void level(Events& events) {
                const std::string name = "Level<" + std::to_string(L) + "," + std::to_string(I) + ">";
                on<Provide<Rung<L, I>>, Uses<A>, Uses<B>>().then(
                    [this, &events, name](const Rung<L, I>&, RunReason r, const Uses<A>& a, const Uses<B>& b) {
                        if (r == RunReason::SUBTASK_DONE) {
                            events.push_back("testing " + name + " children: a:" + std::to_string(a.done) +
                                             ", b:" + std::to_string(b.done));
                            if (a.done && b.done) {
                                events.push_back(name + " done");
                                emit<Task>(std::make_unique<Done>());
                            } else {
                                emit<Task>(std::make_unique<Continue>());
                            }
                        } else {
                            events.push_back("emitting children of " + name);
                            emit<Task>(std::make_unique<A>());
                            emit<Task>(std::make_unique<B>());
                        }
                    });
            }
            template <int I>
            void leaf(Events& events) {
                on<Provide<Rung<3, I>>>().then([this, &events] {
                    events.push_back("Level<3," + std::to_string(I) + "> done");
                    emit<Task>(std::make_unique<Done>());
                });
            }
        };

        TEST(DirectorAdapter, done_ladder) {
            Plant p;
            p.install<DoneLadderReactor>();
            p.start();
            p.step("emitting initial task", [&] { p.root(Rung<1, 1>{}); });
            p.expect({"emitting initial task",
                      "emitting children of Level<1,1>",
                      "emitting children of Level<2,1>",
                      "emitting children of Level<2,2>",
                      "Level<3,1> done",
                      "Level<3,2> done",
                      "Level<3,3> done",
                      "Level<3,4> done",
                      "testing Level<2,1> children: a:1, b:0",
                      "testing Level<2,1> children: a:1, b:1",
                      "Level<2,1> done",
                      "testing Level<2,2> children: a:1, b:0",
                      "testing Level<2,2> children: a:1, b:1",
                      "Level<2,2> done",
                      "testing Level<1,1> children: a:1, b:0",
                      "testing Level<1,1> children: a:1, b:1",
                      "Level<1,1> done"});
            EXPECT_TRUE(p.plant.extension<DirectorService>().snapshot().tasks.empty()) << "the root's Done removed it";
        }

        // ---- entire_task / equal_first_best / change_subtask / challenge_child --------------------------------------

        class EntireReactor : public BehaviourReactor {
        public:
            EntireReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Simple<0>>>().then([&events](const Simple<0>& t) { events.push_back(t.msg); });
                on<Provide<Simple<1>>>().then([&events](const Simple<1>& t) { events.push_back(t.msg); });
                on<Provide<Complex>>().then([this, &events](const Complex& t) {
                    events.push_back("emitting tasks from complex " + t.msg);
                    emit<Task>(std::make_unique<Simple<0>>(Simple<0>{"from complex " + t.msg}));
                    emit<Task>(std::make_unique<Simple<1>>(Simple<1>{"from complex " + t.msg}));
                });
                on<Provide<Blocker>>().then([this, &events] {
                    events.push_back("emitting blocker simple task");
                    emit<Task>(std::make_unique<Simple<0>>(Simple<0>{"from blocker"}));
                });
            }
        };

        TEST(DirectorAdapter, entire_task) {
            Plant p;
            p.install<EntireReactor>();
            p.start();
            p.step("emitting blocker task", [&] { p.root(Blocker{}, 50); });
            p.step("emitting low priority complex task", [&] { p.root(Complex{"low priority"}, 10); });
            p.step("emitting high priority complex task", [&] { p.root(Complex{"high priority"}, 100); });
            p.expect({"emitting blocker task",
                      "emitting blocker simple task",
                      "from blocker",
                      "emitting low priority complex task",
                      "emitting tasks from complex low priority",
                      "emitting high priority complex task",
                      "emitting tasks from complex high priority",
                      "from complex high priority",
                      "from complex high priority"});
        }

        class EqualReactor : public BehaviourReactor {
        public:
            EqualReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>>().then(
                    [&events](const SimpleTask& t) { events.push_back("simple task from " + t.msg); });
                on<Provide<Unique<1>>>().then([this, &events] {
                    events.push_back("runner a");
                    emit<Task>(std::make_unique<SimpleTask>(SimpleTask{"a"}));
                });
                on<Provide<Unique<2>>>().then([this, &events] {
                    events.push_back("runner b");
                    emit<Task>(std::make_unique<SimpleTask>(SimpleTask{"b"}));
                });
            }
        };

        TEST(DirectorAdapter, equal_first_best) {
            Plant p;
            p.install<EqualReactor>();
            p.start();
            p.step("starting a", [&] { p.root(Unique<1>{}, 10); });
            p.step("starting b", [&] { p.root(Unique<2>{}, 10); });
            p.step("upping b priority", [&] { p.root(Unique<2>{}, 20); });
            p.step("upping a priority", [&] { p.root(Unique<1>{}, 20); });
            p.expect({"starting a",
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

        struct ParentN {
            int subtask = 1;
        };

        class ChangeSubtaskReactor : public BehaviourReactor {
        public:
            ChangeSubtaskReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<ParentN>>().then([this, &events](const ParentN& t) {
                    events.push_back("parent task with subtask " + std::to_string(t.subtask));
                    if (t.subtask == 1) {
                        emit<Task>(std::make_unique<Simple<1>>(Simple<1>{"from parent task"}));
                    } else {
                        emit<Task>(std::make_unique<Simple<2>>(Simple<2>{"from parent task"}));
                    }
                });
                on<Provide<Simple<1>>>().then([this, &events](const Simple<1>& t) {
                    events.push_back("subtask 1 " + t.msg);
                    emit<Task>(std::make_unique<Simple<2>>(Simple<2>{"from subtask 1"}));
                });
                on<Provide<Simple<2>>>().then(
                    [&events](const Simple<2>& t) { events.push_back("subtask 2 " + t.msg); });
            }
        };

        TEST(DirectorAdapter, change_subtask) {
            Plant p;
            p.install<ChangeSubtaskReactor>();
            p.start();
            p.step("emitting parent task with subtask 1", [&] { p.root(ParentN{1}); });
            p.step("emitting parent task with subtask 2", [&] { p.root(ParentN{2}); });
            p.expect({"emitting parent task with subtask 1",
                      "parent task with subtask 1",
                      "subtask 1 from parent task",
                      "subtask 2 from subtask 1",
                      "emitting parent task with subtask 2",
                      "parent task with subtask 2",
                      "subtask 2 from parent task"});
        }

        class ChallengeChildReactor : public BehaviourReactor {
        public:
            ChallengeChildReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>, Needs<Sub>>().then([this, &events] {
                    events.push_back("simple task executed");
                    emit<Task>(std::make_unique<Sub>());
                });
                on<Provide<Sub>>().then([&events] { events.push_back("subtask executed"); });
            }
        };

        TEST(DirectorAdapter, challenge_child) {
            Plant p;
            p.install<ChallengeChildReactor>();
            p.start();
            p.step("emitting task 1", [&] { p.root(SimpleTask{"1"}); });
            p.step("emitting task 2", [&] { p.root(SimpleTask{"2"}); });
            p.expect({"emitting task 1",
                      "simple task executed",
                      "subtask executed",
                      "emitting task 2",
                      "simple task executed",
                      "subtask executed"});
        }

        // ---- triggered_provider / start_stop_root / wait_task_parallel --------------------------------------------

        class TriggeredReactor : public BehaviourReactor {
        public:
            TriggeredReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<TaskA>, Optional<Trigger<Ping>>>().then(
                    [&events](const TaskA&, RunReason r) { events.push_back("a " + reason(r)); });
                on<Provide<TaskB>, Optional<Trigger<Ping>>>().then(
                    [&events](const TaskB&, RunReason r) { events.push_back("b " + reason(r)); });
            }
        };

        TEST(DirectorAdapter, triggered_provider) {
            Plant p;
            p.install<TriggeredReactor>();
            p.start();
            p.step("emitting task a", [&] { p.root(TaskA{}); });
            p.step("pinging", [&] { p.emit(Ping{}); });
            p.step("removing task a", [&] { p.remove<TaskA>(); });
            p.step("pinging", [&] { p.emit(Ping{}); });
            p.expect({"emitting task a", "a NEW_TASK", "pinging", "a OTHER_TRIGGER", "removing task a", "pinging"});
        }

        class StartStopRootReactor : public BehaviourReactor {
        public:
            StartStopRootReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Start<SimpleTask>>().then([&events](const SimpleTask& t) { events.push_back("started " + t.msg); });
                on<Provide<SimpleTask>>().then([this, &events](const SimpleTask& t) {
                    events.push_back("executed " + t.msg);
                    if (t.msg == "finish") {
                        emit<Task>(std::make_unique<Done>());
                    }
                });
                on<Stop<SimpleTask>>().then([&events](const SimpleTask& t) { events.push_back("stopped " + t.msg); });
            }
        };

        TEST(DirectorAdapter, start_stop_root) {
            Plant p;
            p.install<StartStopRootReactor>();
            p.start();
            p.step("emitting", [&] { p.root(SimpleTask{"a"}); });
            p.step("re-emitting", [&] { p.root(SimpleTask{"b"}); });
            p.step("removing", [&] { p.remove<SimpleTask>(); });
            p.step("emitting to finish", [&] { p.root(SimpleTask{"finish"}); });
            p.expect({"emitting",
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

        class WaitParallelReactor : public BehaviourReactor {
        public:
            WaitParallelReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Parent>>().then([this] {
                    emit<Task>(std::make_unique<TaskA>());
                    emit<Task>(std::make_unique<TaskB>());
                });
                on<Provide<TaskA>>().then([this, &events](const TaskA&, RunReason r) {
                    events.push_back("A " + reason(r));
                    if (r == RunReason::NEW_TASK) {
                        emit<Task>(std::make_unique<Wait>(Wait{powerplant.clock().now() + 100ms}));
                    }
                });
                on<Provide<TaskB>>().then([this, &events](const TaskB&, RunReason r) {
                    events.push_back("B " + reason(r));
                    if (r == RunReason::NEW_TASK) {
                        emit<Task>(std::make_unique<Wait>(Wait{powerplant.clock().now() + 50ms}));
                    }
                });
            }
        };

        TEST(DirectorAdapter, wait_task_parallel) {
            Plant p;
            p.install<WaitParallelReactor>();
            p.start();
            p.step("emitting parent", [&] { p.root(Parent{}); });
            p.step("advancing 100 ms", [&] { p.plant.advance_by(100ms); });
            p.expect({"emitting parent", "A NEW_TASK", "B NEW_TASK", "advancing 100 ms", "B WAIT", "A WAIT"});
        }

        // ---- needs_blocking / needs_joining_removal / needs_watcher_removal
        // ------------------------------------------

        class NeedsBlockingReactor : public BehaviourReactor {
        public:
            NeedsBlockingReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Complex>, Needs<SimpleTask>>().then([this, &events](const Complex& c) {
                    events.push_back("emitting tasks from complex: " + c.msg);
                    emit<Task>(std::make_unique<SimpleTask>(SimpleTask{c.msg}));
                });
                on<Provide<SimpleTask>>().then([&events](const SimpleTask& t) { events.push_back(t.msg); });
            }
        };

        TEST(DirectorAdapter, needs_blocking) {
            Plant p;
            p.install<NeedsBlockingReactor>();
            p.start();
            p.step("requesting simple task", [&] { p.root(SimpleTask{"simple task"}, 50); });
            p.step("requesting low priority complex task", [&] { p.root(Complex{"low priority complex task"}, 1); });
            p.step("requesting high priority complex task",
                   [&] { p.root(Complex{"high priority complex task"}, 100); });
            p.expect({"requesting simple task",
                      "simple task",
                      "requesting low priority complex task",
                      "requesting high priority complex task",
                      "emitting tasks from complex: high priority complex task",
                      "high priority complex task"});
        }

        TEST(DirectorAdapter, needs_joining_removal) {
            Plant p;
            p.install<NeedsJoiningReactor>();
            p.start();
            p.step("emitting complex task 1", [&] { p.root(ComplexN<1>{}, 50); });
            p.step("emitting complex task 2", [&] { p.root(ComplexN<2>{}, 40); });
            p.step("removing complex task 1", [&] { p.remove<ComplexN<1>>(); });
            p.expect({"emitting complex task 1",
                      "emitting tasks from complex task 1",
                      "simple task - complex task 1",
                      "emitting complex task 2",
                      "removing complex task 1",
                      "emitting tasks from complex task 2",
                      "simple task - complex task 2"});
        }

        TEST(DirectorAdapter, needs_watcher_removal) {
            Plant p;
            p.install<NeedsBlockingReactor>();
            p.start();
            p.step("emitting simple task", [&] { p.root(SimpleTask{"root"}, 50); });
            p.step("emitting blocked complex task", [&] { p.root(Complex{"blocked"}, 10); });
            p.step("removing blocked complex task", [&] { p.remove<Complex>(); });
            p.step("removing simple task", [&] { p.remove<SimpleTask>(); });
            p.expect({"emitting simple task",
                      "root",
                      "emitting blocked complex task",
                      "removing blocked complex task",
                      "removing simple task"});
        }

        // ---- watcher_removal family -------------------------------------------------------------------------------

        struct SubSub {
            std::string msg;
        };
        struct Tertiary {};
        struct SubMsg {
            std::string msg;
        };

        template <bool NEEDS>
        class WatcherReactor : public BehaviourReactor {
        public:
            WatcherReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                primary = on<Provide<Primary>, Optional<Trigger<Ping>>>().then([this](const Primary&, RunReason r) {
                    if (r != RunReason::OTHER_TRIGGER) {
                        emit<Task>(std::make_unique<SubMsg>(SubMsg{"primary task"}));
                    }
                });
                if constexpr (NEEDS) {
                    on<Provide<SubMsg>, Needs<SubSub>>().then(
                        [this](const SubMsg& t) { emit<Task>(std::make_unique<SubSub>(SubSub{t.msg})); });
                    on<Provide<Secondary>, Needs<SubMsg>>().then(
                        [this] { emit<Task>(std::make_unique<SubMsg>(SubMsg{"secondary task"})); });
                    on<Provide<Tertiary>, Needs<SubMsg>>().then(
                        [this] { emit<Task>(std::make_unique<SubMsg>(SubMsg{"tertiary task"})); });
                } else {
                    on<Provide<SubMsg>>().then(
                        [this](const SubMsg& t) { emit<Task>(std::make_unique<SubSub>(SubSub{t.msg})); });
                    on<Provide<Secondary>>().then(
                        [this] { emit<Task>(std::make_unique<SubMsg>(SubMsg{"secondary task"})); });
                    on<Provide<Tertiary>>().then(
                        [this] { emit<Task>(std::make_unique<SubMsg>(SubMsg{"tertiary task"})); });
                }
                on<Provide<SubSub>>().then([&events](const SubSub& t) { events.push_back(t.msg); });
            }
            ReactionHandle primary;
        };

        TEST(DirectorAdapter, watcher_removal_double) {
            Plant p;
            p.install<WatcherReactor<true>>();
            p.start();
            p.step("emitting primary task", [&] { p.root(Primary{}, 2); });
            p.step("emitting secondary task", [&] { p.root(Secondary{}, 1); });
            p.step("emitting tertiary task", [&] { p.root(Tertiary{}, 0); });
            p.step("removing primary task", [&] { p.remove<Primary>(); });
            p.expect({"emitting primary task",
                      "primary task",
                      "emitting secondary task",
                      "emitting tertiary task",
                      "removing primary task",
                      "secondary task"});
        }

        TEST(DirectorAdapter, watcher_removal_double_priority) {
            Plant p;
            p.install<WatcherReactor<true>>();
            p.start();
            p.step("emitting primary task", [&] { p.root(Primary{}); });
            p.step("emitting secondary task", [&] { p.root(Secondary{}); });
            p.step("emitting tertiary task", [&] { p.root(Tertiary{}); });
            p.step("removing primary task", [&] { p.remove<Primary>(); });
            p.expect({"emitting primary task",
                      "primary task",
                      "emitting secondary task",
                      "emitting tertiary task",
                      "removing primary task",
                      "secondary task"});
        }

        TEST(DirectorAdapter, double_watcher_removal) {
            Plant p;
            p.install<WatcherReactor<false>>();
            p.start();
            p.step("emitting primary task", [&] { p.root(Primary{}); });
            p.step("emitting secondary task", [&] { p.root(Secondary{}); });
            p.step("emitting tertiary task", [&] { p.root(Tertiary{}); });
            p.step("removing primary task", [&] { p.remove<Primary>(); });
            p.expect({"emitting primary task",
                      "primary task",
                      "emitting secondary task",
                      "emitting tertiary task",
                      "removing primary task",
                      "secondary task"});
        }

        TEST(DirectorAdapter, watcher_removal_nullptr) {
            Plant p;
            p.install<WatcherReactor<true>>();
            p.start();
            p.step("emitting primary task", [&] { p.root(Primary{}, 1); });
            p.step("emitting secondary task", [&] { p.root(Secondary{}, 0); });
            p.step("removing primary task", [&] { p.remove<Primary>(); });
            p.expect({"emitting primary task",
                      "primary task",
                      "emitting secondary task",
                      "removing primary task",
                      "secondary task"});
        }

        TEST(DirectorAdapter, watcher_removal_trigger) {
            Plant p;
            p.install<WatcherReactor<true>>();
            p.start();
            p.step("emitting primary task", [&] { p.root(Primary{}, 1); });
            p.step("emitting secondary task", [&] { p.root(Secondary{}, 0); });
            // the Ping re-runs the primary provider, which emits nothing: its subtask goes and the watcher takes over
            p.step("removing primary task", [&] { p.emit(Ping{}); });
            p.expect({"emitting primary task",
                      "primary task",
                      "emitting secondary task",
                      "removing primary task",
                      "secondary task"});
        }

        // ---- self_intersection / past_self_intersection / use_after_free --------------------------------------------

        struct Dependency {
            std::string msg;
        };

        class SelfIntersectionReactor : public BehaviourReactor {
        public:
            SelfIntersectionReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<MainTaskT>>().then([this, &events] {
                    events.push_back("emitting task 1");
                    emit<Task>(std::make_unique<Simple<1>>(Simple<1>{"1"}), 0, true);
                    events.push_back("emitting task 2");
                    emit<Task>(std::make_unique<Simple<2>>(Simple<2>{"2"}), 0, true);
                });
                sub<1>(events);
                sub<2>(events);
                on<Provide<Dependency>>().then(
                    [&events](const Dependency& d) { events.push_back("dependency from subtask " + d.msg); });
            }
            struct MainTaskT {};

        private:
            template <int I>
            void sub(Events& events) {
                on<Provide<Simple<I>>, Needs<Dependency>>().then([this, &events](const Simple<I>& t) {
                    events.push_back("subtask " + t.msg + " executed");
                    emit<Task>(std::make_unique<Dependency>(Dependency{t.msg}));
                });
            }
        };

        TEST(DirectorAdapter, self_intersection) {
            Plant p;
            p.install<SelfIntersectionReactor>();
            p.start();
            for (int round = 0; round < 2; ++round) {
                p.step("emitting main task", [&] { p.root(SelfIntersectionReactor::MainTaskT{}); });
                p.step("removing main task", [&] { p.remove<SelfIntersectionReactor::MainTaskT>(); });
            }
            const Events once = {"emitting main task",
                                 "emitting task 1",
                                 "emitting task 2",
                                 "subtask 1 executed",
                                 "dependency from subtask 1",
                                 "removing main task"};
            Events expected   = once;
            expected.insert(expected.end(), once.begin(), once.end());
            p.expect(expected);
        }

        class PastSelfReactor : public BehaviourReactor {
        public:
            PastSelfReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<ParentN>>().then([this, &events](const ParentN& t) {
                    events.push_back("running main task");
                    if (t.subtask == 1) {
                        emit<Task>(std::make_unique<Simple<1>>());
                    } else {
                        emit<Task>(std::make_unique<Simple<2>>());
                    }
                });
                sub<1>(events);
                sub<2>(events);
                on<Provide<Dependency>>().then(
                    [&events](const Dependency& d) { events.push_back("running common dependency from " + d.msg); });
            }

        private:
            template <int I>
            void sub(Events& events) {
                on<Provide<Simple<I>>, Needs<Dependency>>().then([this, &events] {
                    events.push_back("running subtask " + std::to_string(I));
                    emit<Task>(std::make_unique<Dependency>(Dependency{"subtask " + std::to_string(I)}));
                });
            }
        };

        TEST(DirectorAdapter, past_self_intersection) {
            Plant p;
            p.install<PastSelfReactor>();
            p.start();
            p.step("requesting main task with subtask 1", [&] { p.root(ParentN{1}); });
            p.step("requesting main task with subtask 2", [&] { p.root(ParentN{2}); });
            p.expect({"requesting main task with subtask 1",
                      "running main task",
                      "running subtask 1",
                      "running common dependency from subtask 1",
                      "requesting main task with subtask 2",
                      "running main task",
                      "running subtask 2",
                      "running common dependency from subtask 2"});
        }

        class UseAfterFreeReactor : public BehaviourReactor {
        public:
            UseAfterFreeReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<TaskA>>().then([this, &events] {
                    events.push_back("TaskA executed - emitting subtasks");
                    emit<Task>(std::make_unique<TaskB>(), 10);
                    emit<Task>(std::make_unique<SimpleTask>(), 20);
                    emit<Task>(std::make_unique<TaskA>(), 1000, true);  // its own type: can never beat its parent
                });
                on<Provide<TaskB>>().then([this, &events] {
                    events.push_back("TaskB executed");
                    emit<Task>(std::unique_ptr<TaskB>(nullptr));
                    emit<Task>(std::unique_ptr<SimpleTask>(nullptr));
                });
                on<Provide<SimpleTask>>().then([&events] { events.push_back("TaskC executed"); });
            }
        };

        TEST(DirectorAdapter, use_after_free) {
            Plant p;
            p.install<UseAfterFreeReactor>();
            p.start();
            p.step("Step 1: Starting cascade", [&] { p.root(TaskA{}, 50); });
            p.step("Step 2: Force cleanup", [&] { p.remove<TaskA>(); });
            p.expect({"Step 1: Starting cascade",
                      "TaskA executed - emitting subtasks",
                      "TaskC executed",
                      "TaskB executed",
                      "Step 2: Force cleanup"});
            EXPECT_TRUE(p.plant.extension<DirectorService>().snapshot().tasks.empty());
        }

        // ---- done_task / root_done / wait_task_cancel / missing_provider -------------------------------------------

        class DoneReactor : public BehaviourReactor {
        public:
            DoneReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Parent>, Uses<Sub>>().then(
                    [this, &events](const Parent&, RunReason r, const Uses<Sub>& sub) {
                        if (r == RunReason::SUBTASK_DONE) {
                            events.push_back("parent saw subtask done: " + std::to_string(sub.done));
                            emit<Task>(std::make_unique<Continue>());
                        } else {
                            events.push_back("parent emits child");
                            emit<Task>(std::make_unique<Sub>());
                        }
                    });
                on<Provide<Sub>>().then([this, &events] {
                    events.push_back("child done");
                    emit<Task>(std::make_unique<Done>());
                });
                on<Stop<Sub>>().then([&events] { events.push_back("child stopped"); });
                on<Provide<TaskA>>().then([this, &events] {
                    events.push_back("task executed, done");
                    emit<Task>(std::make_unique<Done>());
                });
                on<Stop<TaskA>>().then([&events] { events.push_back("task stopped"); });
            }
        };

        TEST(DirectorAdapter, done_task) {
            Plant p;
            p.install<DoneReactor>();
            p.start();
            p.step("emitting parent", [&] { p.root(Parent{}); });
            p.step("removing parent", [&] { p.remove<Parent>(); });
            p.expect({"emitting parent",
                      "parent emits child",
                      "child done",
                      "parent saw subtask done: 1",
                      "removing parent",
                      "child stopped"});
        }

        // ---- failed_task: a provider that cannot do its task says why, and the parent reads it
        struct FailParent {};
        struct FailSub {};

        class FailReactor : public BehaviourReactor {
        public:
            FailReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<FailParent>, Uses<FailSub>>().then(
                    [this, &events](const FailParent&, RunReason r, const Uses<FailSub>& sub) {
                        if (r == RunReason::SUBTASK_DONE) {
                            events.push_back("parent saw done " + std::to_string(sub.done) + " failed " +
                                             std::to_string(sub.failed) + ": " + sub.failure);
                            emit<Task>(std::make_unique<Failed>(Failed{"the child could not: " + sub.failure}));
                        } else {
                            emit<Task>(std::make_unique<FailSub>());
                        }
                    });
                on<Provide<FailSub>>().then([this] { emit<Task>(std::make_unique<Failed>(Failed{"no script"})); });
                on<Stop<FailParent>>().then([&events] { events.push_back("parent stopped"); });
            }
        };

        TEST(DirectorAdapter, failed_task) {
            Plant p;
            p.install<FailReactor>();
            p.start();
            p.step("emitting parent", [&] { p.root(FailParent{}); });
            // the failure reaches the parent with its reason; the parent's own Failed removes the root task
            p.expect({"emitting parent", "parent saw done 1 failed 1: no script", "parent stopped"});
            EXPECT_TRUE(p.logged("failed its task: no script"));
            EXPECT_TRUE(p.logged("failed its task: the child could not: no script"));
        }

        TEST(DirectorAdapter, root_done) {
            Plant p;
            p.install<DoneReactor>();
            p.start();
            p.step("emitting task", [&] { p.root(TaskA{}); });
            p.step("emitting task again", [&] { p.root(TaskA{}); });
            p.expect({"emitting task",
                      "task executed, done",
                      "task stopped",
                      "emitting task again",
                      "task executed, done",
                      "task stopped"});
        }

        class WaitCancelReactor : public BehaviourReactor {
        public:
            WaitCancelReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>>().then([this, &events](const SimpleTask& t, RunReason r) {
                    events.push_back("task " + t.msg + " " + reason(r));
                    if (t.msg == "wait") {
                        emit<Task>(std::make_unique<Wait>(Wait{powerplant.clock().now() + 100ms}));
                    }
                });
            }
        };

        TEST(DirectorAdapter, wait_task_cancel) {
            Plant p;
            p.install<WaitCancelReactor>();
            p.start();
            p.step("emitting waiting task", [&] { p.root(SimpleTask{"wait"}); });
            p.step("emitting task without wait", [&] { p.root(SimpleTask{"plain"}); });
            p.step("advancing 200 ms", [&] { p.plant.advance_by(200ms); });
            p.expect({"emitting waiting task",
                      "task wait NEW_TASK",
                      "emitting task without wait",
                      "task plain NEW_TASK",
                      "advancing 200 ms"});
        }

        TEST(DirectorAdapter, wait_task) {
            Plant p;
            p.install<WaitCancelReactor>();
            p.start();
            p.step("emitting waiting task", [&] { p.root(SimpleTask{"wait"}); });
            p.step("advancing 50 ms", [&] { p.plant.advance_by(50ms); });
            p.step("advancing 50 ms", [&] { p.plant.advance_by(50ms); });
            // the WAIT run emits a new Wait again (the provider always does for "wait")
            p.expect({"emitting waiting task",
                      "task wait NEW_TASK",
                      "advancing 50 ms",
                      "advancing 50 ms",
                      "task wait WAIT"});
        }

        // ---- simple_task_tree / start_stop / done_reset / uses_state_root / missing_provider -----------------------

        struct TreeA {};
        struct TreeB {};
        struct TreeC {};

        class TreeReactor : public BehaviourReactor {
        public:
            TreeReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Parent>>().then([this, &events] {
                    events.push_back("root");
                    emit<Task>(std::make_unique<TreeA>());
                    emit<Task>(std::make_unique<TreeB>());
                });
                on<Provide<TreeA>>().then([this, &events] {
                    events.push_back("a");
                    emit<Task>(std::make_unique<TreeC>());
                });
                on<Provide<TreeB>>().then([&events] { events.push_back("b"); });
                on<Provide<TreeC>>().then([&events] { events.push_back("c"); });
            }
        };

        TEST(DirectorAdapter, simple_task_tree) {
            Plant p;
            p.install<TreeReactor>();
            p.start();
            p.step("emitting root", [&] { p.root(Parent{}); });
            p.expect({"emitting root", "root", "a", "b", "c"});
        }

        class StartStopReactor : public BehaviourReactor {
        public:
            StartStopReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<ParentN>>().then([this, &events](const ParentN& t) {
                    if (t.subtask == 1) {
                        events.push_back("parent emits child");
                        emit<Task>(std::make_unique<Sub>());
                    } else {
                        events.push_back("parent emits nothing");
                    }
                });
                on<Start<Sub>>().then([&events] { events.push_back("child started"); });
                on<Provide<Sub>>().then([&events] { events.push_back("child executed"); });
                on<Stop<Sub>>().then([&events] { events.push_back("child stopped"); });
            }
        };

        TEST(DirectorAdapter, start_stop) {
            Plant p;
            p.install<StartStopReactor>();
            p.start();
            p.step("emitting parent with child", [&] { p.root(ParentN{1}); });
            p.step("emitting parent without child", [&] { p.root(ParentN{2}); });
            p.expect({"emitting parent with child",
                      "parent emits child",
                      "child started",
                      "child executed",
                      "emitting parent without child",
                      "parent emits nothing",
                      "child stopped"});
        }

        class DoneResetReactor : public BehaviourReactor {
        public:
            DoneResetReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Complex>, Uses<SimpleTask>>().then(
                    [this, &events](const Complex& c, RunReason r, const Uses<SimpleTask>& child) {
                        events.push_back("parent " + reason(r) + " child done: " + std::to_string(child.done));
                        if (r == RunReason::SUBTASK_DONE) {
                            emit<Task>(std::make_unique<Continue>());
                        } else {
                            emit<Task>(std::make_unique<SimpleTask>(SimpleTask{c.msg}));
                        }
                    });
                on<Provide<SimpleTask>>().then([this, &events](const SimpleTask& t) {
                    events.push_back("child " + t.msg);
                    if (t.msg == "finish") {
                        emit<Task>(std::make_unique<Done>());
                    }
                });
            }
        };

        TEST(DirectorAdapter, done_reset) {
            Plant p;
            p.install<DoneResetReactor>();
            p.start();
            p.step("emitting finishing child", [&] { p.root(Complex{"finish"}); });
            p.step("emitting running child", [&] { p.root(Complex{"keep going"}); });
            p.step("emitting parent again", [&] { p.root(Complex{"again"}); });
            p.expect({"emitting finishing child",
                      "parent NEW_TASK child done: 0",
                      "child finish",
                      "parent SUBTASK_DONE child done: 1",
                      "emitting running child",
                      "parent NEW_TASK child done: 1",
                      "child keep going",
                      "emitting parent again",
                      "parent NEW_TASK child done: 0",
                      "child again"});
        }

        class UsesRootReactor : public BehaviourReactor {
        public:
            UsesRootReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<SimpleTask>>().then(
                    [&events](const SimpleTask& t) { events.push_back("task executed " + t.msg); });
                on<Provide<Blocker>>().then(
                    [this] { emit<Task>(std::make_unique<SimpleTask>(SimpleTask{"from blocker"})); });
            }
        };

        TEST(DirectorAdapter, uses_state_root) {
            Plant p;
            p.install<UsesRootReactor>();
            p.start();
            p.step("emitting blocker", [&] { p.root(Blocker{}, 50); });
            p.step("emitting root task", [&] { p.root(SimpleTask{"from root"}, 10); });
            int queued = 0;
            for (const auto& t : p.plant.extension<DirectorService>().snapshot().tasks) {
                if (t.requester == "root" && t.type.find("SimpleTask") != std::string::npos) {
                    EXPECT_EQ(t.status, "queued");
                    ++queued;
                }
            }
            EXPECT_EQ(queued, 1);
            p.step("removing blocker", [&] { p.remove<Blocker>(); });
            p.expect({"emitting blocker",
                      "task executed from blocker",
                      "emitting root task",
                      "removing blocker",
                      "task executed from root"});
        }

        class MissingReactor : public BehaviourReactor {
        public:
            MissingReactor(Environment env, Events& events) : BehaviourReactor(std::move(env)) {
                on<Provide<Parent>>().then([this, &events] {
                    events.push_back("parent emits missing and present");
                    emit<Task>(std::make_unique<Missing>(), 0, true);
                    emit<Task>(std::make_unique<Sub>());
                });
                on<Provide<Sub>>().then([&events] { events.push_back("present executed"); });
                on<Provide<Other>>().then([&events] { events.push_back("other executed"); });
            }
        };

        TEST(DirectorAdapter, missing_provider) {
            Plant p;
            p.install<MissingReactor>();
            p.start();
            p.step("emitting missing root", [&] { p.root(Missing{}); });
            p.step("emitting parent", [&] { p.root(Parent{}); });
            p.step("emitting other", [&] { p.root(Other{}); });
            p.expect({"emitting missing root",
                      "emitting parent",
                      "parent emits missing and present",
                      "present executed",
                      "emitting other",
                      "other executed"});
            EXPECT_TRUE(p.logged("no provider for task type"));
        }

    }  // namespace
}  // namespace kestrel::director
