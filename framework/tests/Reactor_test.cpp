// SPDX-License-Identifier: MIT
#include "kestrel/framework/Reactor.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

using namespace std::chrono_literals;
using namespace kestrel;

namespace {
    struct A {
        int value = 0;
    };
    struct B {
        int value = 0;
    };

    /// collects LogMessages like a handler reactor would
    class LogCatcher : public Reactor {
    public:
        explicit LogCatcher(Environment env) : Reactor(std::move(env)) {
            on<Trigger<LogMessage>>().then([this](const LogMessage& m) { messages.push_back(m); });
        }
        std::vector<LogMessage> messages;
    };
}  // namespace

// ---- words --------------------------------------------------------------------------------------------------------

namespace {
    class WordUser : public Reactor {
    public:
        explicit WordUser(Environment env) : Reactor(std::move(env)) {
            on<Last<3, Trigger<A>>>().then([this](const std::vector<std::shared_ptr<const A>>& window) {
                std::vector<int> values;
                for (const auto& a : window) {
                    values.push_back(a->value);
                }
                windows.push_back(values);
            });
            on<Trigger<A>, Once>().then([this] { ++once; });
            on<Trigger<A>, Priority::LOW, Priority::HIGH>().then("max priority", [] {});
            on<Trigger<A>, Priority::LOW>().then("low", [] {});
            on<Trigger<A>, With<B>>().then("prefix", [this](const A& a) { prefix.push_back(a.value); });
            on<Trigger<A>>().then("no args", [this] { ++no_args; });
        }
        std::vector<std::vector<int>> windows;
        std::vector<int> prefix;
        int once    = 0;
        int no_args = 0;
    };

    std::shared_ptr<Reaction> find(PowerPlant& plant, TypeKey type, const std::string& label) {
        for (const auto& r : plant.reactions_on(type)) {
            if (r->label() == label) {
                return r;
            }
        }
        return nullptr;
    }
}  // namespace

TEST(Words, LastGivesTheWindowOldestFirst) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<WordUser>();
    plant.start();
    for (int i = 1; i <= 4; ++i) {
        plant.emit(std::make_unique<A>(A{i}));
    }
    plant.run_until_idle();
    EXPECT_EQ(r.windows, (std::vector<std::vector<int>>{{1}, {1, 2}, {1, 2, 3}, {2, 3, 4}}));
}

TEST(Words, OnceUnbindsAfterTheFirstRun) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<WordUser>();
    plant.start();
    plant.emit(std::make_unique<A>(A{1}));
    plant.emit(std::make_unique<A>(A{2}));  // its task was made before the first ran: it is dropped at run time
    plant.run_until_idle();
    plant.emit(std::make_unique<A>(A{3}));
    plant.run_until_idle();
    EXPECT_EQ(r.once, 1);
    EXPECT_EQ(r.no_args, 3);
}

TEST(Words, TheHighestPriorityWordWins) {
    PowerPlant plant(PowerPlant::stepped());
    plant.install<WordUser>();
    EXPECT_EQ(find(plant, type_key<A>(), "max priority")->priority(), priority::HIGH);
    EXPECT_EQ(find(plant, type_key<A>(), "low")->priority(), priority::LOW);
    EXPECT_EQ(find(plant, type_key<A>(), "no args")->priority(), priority::NORMAL);
}

TEST(Words, ACallbackMayTakeAPrefixOfTheData) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<WordUser>();
    plant.start();
    plant.emit(std::make_unique<A>(A{1}));  // no B yet: dropped even though the callback does not take B
    plant.emit(std::make_unique<B>(B{1}));
    plant.emit(std::make_unique<A>(A{2}));
    plant.run_until_idle();
    EXPECT_EQ(r.prefix, std::vector<int>{2});
}

// ---- M9: reaction handles --------------------------------------------------------------------------------------

namespace {
    class Handled : public Reactor {
    public:
        explicit Handled(Environment env) : Reactor(std::move(env)) {
            handle = on<Trigger<A>>().then([this] { ++runs; });
            on<Trigger<B>>().then("self unbind", [this] {
                ++self_runs;
                self.unbind();
                emit<Scope::INLINE>(std::make_unique<A>());  // still safe to use the plant after unbinding
            });
            self = reactions().back();
        }
        ReactionHandle handle;
        ReactionHandle self;
        int runs      = 0;
        int self_runs = 0;
    };
}  // namespace

TEST(ReactionHandle, DisableEnableUnbind) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Handled>();
    plant.start();
    EXPECT_TRUE(r.handle);
    EXPECT_TRUE(r.handle.enabled());
    r.handle.disable();
    plant.emit(std::make_unique<A>());
    plant.run_until_idle();
    EXPECT_EQ(r.runs, 0);
    r.handle.enable();
    plant.emit(std::make_unique<A>());
    plant.run_until_idle();
    EXPECT_EQ(r.runs, 1);
    r.handle.unbind();
    EXPECT_FALSE(r.handle);
    r.handle.enable();  // no effect: unbinding is permanent
    plant.emit(std::make_unique<A>());
    plant.run_until_idle();
    EXPECT_EQ(r.runs, 1);
}

TEST(ReactionHandle, UnbindingFromInsideTheCallbackIsSafe) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Handled>();
    plant.start();
    plant.emit(std::make_unique<B>());
    plant.emit(std::make_unique<B>());
    plant.run_until_idle();
    EXPECT_EQ(r.self_runs, 1);
    EXPECT_EQ(r.runs, 1);
    EXPECT_FALSE(r.self);
}

TEST(ReactionHandle, DestroyingAReactorUnbindsItsReactions) {
    PowerPlant plant(PowerPlant::stepped());
    plant.start();
    ReactionHandle handle;
    {
        Handled standalone(Environment{&plant, "standalone", INFO});
        handle = standalone.handle;
        EXPECT_EQ(plant.reactions_on(type_key<A>()).size(), 1U);
    }
    EXPECT_FALSE(handle);
    EXPECT_TRUE(plant.reactions_on(type_key<A>()).empty());
    plant.emit(std::make_unique<A>());  // nothing left to run, nothing crashes
    plant.run_until_idle();
}

// ---- M10: logging ----------------------------------------------------------------------------------------------

namespace {
    struct Counted {
        int* formatted;
    };
    std::ostream& operator<<(std::ostream& out, const Counted& c) {
        ++*c.formatted;
        return out << "counted";
    }
    class Logger : public Reactor {
    public:
        explicit Logger(Environment env) : Reactor(std::move(env)) {
            on<Trigger<A>>().then("logs", [this](const A& a) {
                log<INFO>("value", a.value, "ok");
                log<DEBUG>("debug", Counted{&formatted}, [this] { return ++evaluated; });
                log<WARN>(Counted{&formatted});
            });
        }
        int formatted = 0;
        int evaluated = 0;
    };
}  // namespace

TEST(Logging, HandlerGetsLevelReactorAndTextBelowThresholdIsNotFormatted) {
    PowerPlant plant(PowerPlant::stepped(Clock::time_point(3s)));
    auto& catcher = plant.install<LogCatcher>();
    auto& logger  = plant.install<Logger>();
    plant.start();
    plant.emit(std::make_unique<A>(A{7}));
    plant.run_until_idle();
    ASSERT_EQ(catcher.messages.size(), 2U);
    const LogMessage& m = catcher.messages[0];
    EXPECT_EQ(m.level, INFO);
    EXPECT_EQ(m.display_level, INFO);
    EXPECT_EQ(m.reactor, "(anonymous namespace)::Logger");
    EXPECT_EQ(m.reaction, "logs");
    EXPECT_NE(m.task_id, 0U);
    EXPECT_EQ(m.time, Clock::time_point(3s));
    EXPECT_EQ(m.text, "value 7 ok");
    EXPECT_EQ(catcher.messages[1].level, WARN);
    EXPECT_EQ(logger.formatted, 1);  // only the WARN line formatted its argument
    EXPECT_EQ(logger.evaluated, 0);  // the DEBUG line's lazy argument never ran

    // per-reactor level
    logger.log_level = DEBUG;
    plant.emit(std::make_unique<A>(A{8}));
    plant.run_until_idle();
    ASSERT_EQ(catcher.messages.size(), 5U);
    EXPECT_EQ(catcher.messages[3].text, "debug counted 1");
    EXPECT_EQ(catcher.messages[3].display_level, DEBUG);
    EXPECT_EQ(logger.evaluated, 1);
}

TEST(Logging, WithoutAHandlerNothingHappens) {
    PowerPlant plant(PowerPlant::stepped());
    auto& logger = plant.install<Logger>();
    plant.start();
    plant.emit(std::make_unique<A>(A{1}));
    plant.run_until_idle();
    EXPECT_EQ(logger.formatted, 1);
    ASSERT_TRUE(plant.get<LogMessage>());  // it was emitted as an ordinary message
    EXPECT_EQ(plant.get<LogMessage>()->level, WARN);
}

// ---- exceptions ---------------------------------------------------------------------------------------------------

namespace {
    class Thrower : public Reactor {
    public:
        explicit Thrower(Environment env) : Reactor(std::move(env)) {
            on<Trigger<A>>().then("throws", [this](const A& a) {
                if (a.value == 1) {
                    throw std::runtime_error("kaboom");
                }
                ++ok;
            });
        }
        int ok = 0;
    };
}  // namespace

TEST(Exceptions, AThrowingReactionIsLoggedWithItsReactorAndThePlantGoesOn) {
    PowerPlant plant(PowerPlant::stepped());
    auto& catcher = plant.install<LogCatcher>();
    auto& thrower = plant.install<Thrower>();
    plant.start();
    plant.emit(std::make_unique<A>(A{1}));
    plant.emit(std::make_unique<A>(A{2}));
    plant.run_until_idle();
    EXPECT_EQ(thrower.ok, 1);
    ASSERT_EQ(catcher.messages.size(), 1U);
    EXPECT_EQ(catcher.messages[0].level, ERROR);
    EXPECT_EQ(catcher.messages[0].reactor, "(anonymous namespace)::Thrower");
    EXPECT_NE(catcher.messages[0].text.find("'throws'"), std::string::npos);
    EXPECT_NE(catcher.messages[0].text.find("kaboom"), std::string::npos);
    EXPECT_EQ(find(plant, type_key<A>(), "throws")->statistics().exceptions.load(), 1U);
}

TEST(Exceptions, ThreadedPlantKeepsRunningAfterAThrow) {
    PowerPlant::Options options;
    options.threads = 2;
    PowerPlant plant(options);
    struct Script : Reactor {
        explicit Script(Environment env) : Reactor(std::move(env)) {
            on<Startup>().then([this] {
                emit(std::make_unique<A>(A{1}));
                emit(std::make_unique<B>());
            });
            on<Trigger<B>>().then([this] { emit(std::make_unique<A>(A{2})); });
        }
    };
    auto& thrower = plant.install<Thrower>();
    plant.install<Script>();
    struct StopOnIdle : Reactor {
        explicit StopOnIdle(Environment env) : Reactor(std::move(env)) {
            on<Idle>().then([this] { powerplant.shutdown(); });
        }
    };
    plant.install<StopOnIdle>();
    plant.start();
    EXPECT_EQ(thrower.ok, 1);
}

// ---- M12: extension hooks -------------------------------------------------------------------------------------------

namespace {
    /// a per-plant service a custom word registers with (like the Director or the configuration watcher)
    struct Registry {
        explicit Registry(PowerPlant& /*plant*/) {}
        void stop() { ++stops; }
        std::vector<std::string> events;
        std::vector<Reaction*> bound;
        int stops = 0;
    };

    /// custom word: registers the reaction, gates it on a flag in its per-reaction state, supplies a value, and
    /// hooks scope/pre_run/post_run/unbind, recording the order
    struct GateState {
        bool open   = true;
        int counter = 0;
    };
    struct Gate {
        static void bind(BindContext& ctx) {
            ctx.trigger_on<A>();
            ctx.make_state<GateState>();
            ctx.plant.extension<Registry>().bound.push_back(&ctx.reaction);
            ctx.plant.extension<Registry>().events.push_back("bind");
        }
        static bool precondition(const TaskContext& ctx) {
            ctx.plant.extension<Registry>().events.push_back("precondition");
            return ctx.reaction.state<GateState>()->open;
        }
        static std::tuple<int, std::shared_ptr<const A>> get(const TaskContext& ctx) {
            ctx.plant.extension<Registry>().events.push_back("get");
            return {++ctx.reaction.state<GateState>()->counter, ctx.emitted<A>()};
        }
        struct Guard {
            Registry* registry;
            explicit Guard(Registry* r) : registry(r) { registry->events.push_back("scope enter"); }
            Guard(const Guard&) = delete;
            Guard(Guard&& o) noexcept : registry(std::exchange(o.registry, nullptr)) {}
            ~Guard() {
                if (registry != nullptr) {
                    registry->events.push_back("scope exit");
                }
            }
        };
        static Guard scope(Task& task) { return Guard(&task.reaction->powerplant().extension<Registry>()); }
        static void pre_run(Task& task) {
            task.reaction->powerplant().extension<Registry>().events.push_back("pre_run");
        }
        static void post_run(Task& task) {
            task.reaction->powerplant().extension<Registry>().events.push_back("post_run");
        }
        static void unbind(Reaction& reaction) {
            reaction.powerplant().extension<Registry>().events.push_back("unbind");
        }
    };

    /// the "LogTiming" word of the checklist: measures each callback through scope alone
    struct Timing {
        std::vector<std::chrono::nanoseconds> durations;
    };
    struct LogTiming {
        static void bind(BindContext& ctx) { ctx.make_state<Timing>(); }
        struct Stopwatch {
            Timing* timing;
            std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
            Stopwatch(const Stopwatch&)                 = delete;
            Stopwatch(Stopwatch&& o) noexcept : timing(std::exchange(o.timing, nullptr)), start(o.start) {}
            explicit Stopwatch(Timing* t) : timing(t) {}
            ~Stopwatch() {
                if (timing != nullptr) {
                    timing->durations.push_back(std::chrono::steady_clock::now() - start);
                }
            }
        };
        static Stopwatch scope(Task& task) { return Stopwatch(task.reaction->state<Timing>()); }
    };

    class Extended : public Reactor {
    public:
        explicit Extended(Environment env) : Reactor(std::move(env)) {
            gate  = on<Gate>().then("gated", [this](int counter, const A& a) {
                powerplant.extension<Registry>().events.push_back("callback " + std::to_string(counter) + " " +
                                                                  std::to_string(a.value));
            });
            timed = on<Trigger<B>, LogTiming>().then("timed", [] { std::this_thread::sleep_for(1ms); });
        }
        ReactionHandle gate;
        ReactionHandle timed;
    };
}  // namespace

TEST(Extensions, EveryHookRunsInOrder) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r        = plant.install<Extended>();
    auto& registry = plant.extension<Registry>();
    EXPECT_EQ(&registry, &plant.extension<Registry>());  // one per plant
    ASSERT_EQ(registry.bound.size(), 1U);
    EXPECT_EQ(registry.bound[0], r.gate.reaction().get());
    plant.start();
    plant.emit(std::make_unique<A>(A{5}));
    plant.run_until_idle();
    r.gate.reaction()->state<GateState>()->open = false;
    plant.emit(std::make_unique<A>(A{6}));
    plant.run_until_idle();
    r.gate.unbind();
    EXPECT_EQ(registry.events,
              (std::vector<std::string>{"bind",
                                        "precondition",
                                        "get",
                                        "scope enter",
                                        "pre_run",
                                        "callback 1 5",
                                        "post_run",
                                        "scope exit",
                                        "precondition",
                                        "unbind"}));
}

namespace {
    /// custom word that records every enable-change hook call of its reaction
    struct EnableLog {
        std::vector<std::string> changes;
    };
    struct WatchEnabled {
        static void bind(BindContext& ctx) {
            ctx.trigger_on<A>();
            ctx.make_state<EnableLog>();
            ctx.on_enable_change([](Reaction& r, bool on) {
                r.state<EnableLog>()->changes.push_back(std::string(on ? "enabled" : "disabled") + " (flag " +
                                                        (r.enabled() ? "on" : "off") + ")");
            });
        }
    };
    class Watched : public Reactor {
    public:
        explicit Watched(Environment env) : Reactor(std::move(env)) {
            handle = on<WatchEnabled>().then("watched", [this] { ++runs; });
        }
        ReactionHandle handle;
        int runs = 0;
    };
}  // namespace

TEST(Extensions, EnableChangeHookSeesEveryChangeOfTheFlag) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Watched>();
    plant.start();
    auto& log = r.handle.reaction()->state<EnableLog>()->changes;
    // a repeated call is no change; the hook runs before disable() returns, with the flag already set
    r.handle.enable();
    EXPECT_TRUE(log.empty());
    r.handle.disable();
    EXPECT_EQ(log, (std::vector<std::string>{"disabled (flag off)"}));
    r.handle.disable();
    plant.emit(std::make_unique<A>(A{1}));
    plant.run_until_idle();
    EXPECT_EQ(r.runs, 0);
    r.handle.enable();
    plant.emit(std::make_unique<A>(A{2}));
    plant.run_until_idle();
    EXPECT_EQ(r.runs, 1);
    // the reaction's own setter reaches the hook too, and an unbound reaction notifies nobody
    r.handle.reaction()->disable();
    auto reaction = r.handle.reaction();
    r.handle.unbind();
    reaction->enable();
    EXPECT_EQ(log, (std::vector<std::string>{"disabled (flag off)", "enabled (flag on)", "disabled (flag off)"}));
}

TEST(Extensions, ALogTimingWordMeasuresCallbacks) {
    PowerPlant plant(PowerPlant::stepped());
    auto& r = plant.install<Extended>();
    plant.start();
    plant.emit(std::make_unique<B>());
    plant.emit(std::make_unique<B>());
    plant.run_until_idle();
    const auto& d = r.timed.reaction()->state<Timing>()->durations;
    ASSERT_EQ(d.size(), 2U);
    EXPECT_GE(d[0], 1ms);
    EXPECT_GE(d[1], 1ms);
}

TEST(Extensions, PlantServicesAreStoppedOnDestructionAndSeparatePerPlant) {
    int stops = 0;
    {
        PowerPlant one(PowerPlant::stepped());
        PowerPlant two(PowerPlant::stepped());
        EXPECT_NE(&one.extension<Registry>(), &two.extension<Registry>());
        struct Watch : Reactor {
            Watch(Environment env, int& s) : Reactor(std::move(env)), stops(s) {}
            ~Watch() override {
                stops += 10 * powerplant.extension<Registry>().stops;
            }  // stop() ran before reactors go
            int& stops;
        };
        one.install<Watch>(stops);
    }
    EXPECT_EQ(stops, 10);
}

TEST(Extensions, ScheduleRunsAReactionWithGivenData) {
    PowerPlant plant(PowerPlant::stepped());
    struct Target : Reactor {
        explicit Target(Environment env) : Reactor(std::move(env)) {
            handle = on<Gate>().then([this](int, const A& a) { got.push_back(a.value); });
        }
        ReactionHandle handle;
        std::vector<int> got;
    };
    auto& r = plant.install<Target>();
    plant.start();
    EXPECT_TRUE(plant.schedule(*r.handle.reaction(), Emission::of<A>(std::make_shared<A>(A{11}))));
    EXPECT_TRUE(r.got.empty());  // queued
    plant.run_until_idle();
    EXPECT_TRUE(plant.schedule(*r.handle.reaction(), Emission::of<A>(std::make_shared<A>(A{12})), true));
    EXPECT_EQ(r.got, (std::vector<int>{11, 12}));
    EXPECT_FALSE(plant.get<A>());  // scheduling is not emitting: the store is untouched
    // without the data its get() supplies, no task
    EXPECT_FALSE(plant.schedule(*r.handle.reaction(), Emission{}));
}

// ---- the running task and its cause ------------------------------------------------------------------------------

TEST(Tasks, TheCurrentTaskAndWhoCausedIt) {
    PowerPlant plant(PowerPlant::stepped());
    struct Chain : Reactor {
        explicit Chain(Environment env) : Reactor(std::move(env)) {
            on<Trigger<A>>().then("first", [this] {
                first_id = Task::current()->id;
                emit(std::make_unique<B>());
            });
            on<Trigger<B>>().then("second", [this] {
                const Task* t = Task::current();
                label         = t->reaction->label();
                cause         = t->cause;
            });
        }
        std::uint64_t first_id = 0;
        std::uint64_t cause    = 0;
        std::string label;
    };
    auto& r = plant.install<Chain>();
    plant.start();
    EXPECT_EQ(Task::current(), nullptr);
    plant.emit(std::make_unique<A>());
    plant.run_until_idle();
    EXPECT_NE(r.first_id, 0U);
    EXPECT_EQ(r.cause, r.first_id);
    EXPECT_EQ(r.label, "second");
}
