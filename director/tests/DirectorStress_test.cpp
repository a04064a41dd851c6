// SPDX-License-Identifier: MIT
// Multi-threaded stress test: a threaded plant with four workers runs chains of Needs, optional siblings, When
// gating with pushing and root re-emits from several reactions at once. It must finish, keep the solver's invariants,
// and be clean under ThreadSanitizer (`./b build --preset tsan test_director_stress`).
#include <atomic>
#include <cstdio>
#include <mutex>
#include <random>

#include <gtest/gtest.h>

#include "kestrel/director/Behaviour.hpp"
#include "kestrel/director/Director.hpp"

namespace kestrel::director {
    namespace {

        constexpr int LOOPS = 300;

        struct Next {
            int loop = 0;
        };
        struct MainTask {
            int loop = 0;
        };
        template <int I>
        struct SubTask {
            int loop = 0;
        };
        struct Dependency {
            int loop = 0;
            int from = 0;
        };
        struct Walk {};
        struct Kick {
            int loop = 0;
        };
        struct Stability {
            int value = 0;
            operator int() const {  // NOLINT(google-explicit-constructor): state message
                return value;
            }
        };

        struct Counters {
            std::atomic<int> loops{0};
            std::atomic<int> dependency_runs{0};
            std::atomic<int> kicks{0};
            std::atomic<int> walk_starts{0};
            std::atomic<int> walk_stops{0};
            std::mutex mutex;
            std::vector<std::string> errors;
        };

        class StressReactor : public BehaviourReactor {
        public:
            StressReactor(Environment env, Counters& c) : BehaviourReactor(std::move(env)) {
                // a main task whose two optional subtasks compete for one Needs dependency
                on<Provide<MainTask>>().then([this](const MainTask& t) {
                    emit<Task>(std::make_unique<SubTask<1>>(SubTask<1>{t.loop}), 0, true);
                    emit<Task>(std::make_unique<SubTask<2>>(SubTask<2>{t.loop}), 1, true);
                });
                sub<1>();
                sub<2>();
                on<Provide<Dependency>>().then([this, &c](const Dependency& d) {
                    c.dependency_runs.fetch_add(1);
                    emit(std::make_unique<Next>(Next{d.loop + 1}));
                });

                // a walk that can be pushed to stand so a kick can run (soft transition)
                on<Provide<Walk>>().then([] {});
                on<Provide<Walk>, Causing<Stability, 1>>().then(
                    [this] { emit(std::make_unique<Stability>(Stability{1})); });
                on<Start<Walk>>().then([&c] { c.walk_starts.fetch_add(1); });
                on<Stop<Walk>>().then([&c] { c.walk_stops.fetch_add(1); });
                on<Provide<Kick>, When<Stability, std::equal_to, 1>>().then([&c] { c.kicks.fetch_add(1); });

                // the loop driver: several reactions emit roots and states at once on the worker threads
                on<Trigger<Next>>().then([this, &c](const Next& n) {
                    c.loops.store(n.loop);
                    if (n.loop >= LOOPS) {
                        powerplant.shutdown();
                        return;
                    }
                    emit<Task>(std::make_unique<MainTask>(MainTask{n.loop}), n.loop % 3);
                });
                on<Trigger<Next>>().then([this](const Next& n) {
                    std::mt19937 rng(static_cast<std::uint32_t>(n.loop));
                    emit<Task>(std::make_unique<Walk>(), static_cast<int>(rng() % 5));
                    if (rng() % 2 == 0) {
                        emit<Task>(std::make_unique<Kick>(Kick{n.loop}), static_cast<int>(rng() % 10));
                    } else {
                        emit<Task>(std::unique_ptr<Kick>(nullptr));
                    }
                });
                on<Trigger<Next>>().then([this](const Next& n) {
                    if (n.loop % 4 == 0) {
                        emit(std::make_unique<Stability>(Stability{0}));
                    }
                });
                on<Startup>().then([this] { emit(std::make_unique<Next>(Next{0})); });
            }

        private:
            template <int I>
            void sub() {
                on<Provide<SubTask<I>>, Needs<Dependency>>().then([this](const SubTask<I>& t) {
                    emit<Task>(std::make_unique<Dependency>(Dependency{t.loop, I}));
                });
            }
        };

        // a watchdog that ends a stuck run instead of hanging the test
        class Watchdog : public Reactor {
        public:
            Watchdog(Environment env, std::atomic<bool>& fired) : Reactor(std::move(env)) {
                on<Every<10, std::chrono::seconds>>().then([this, &fired] {
                    fired = true;
                    powerplant.shutdown(true);
                });
            }
        };

        TEST(DirectorStress, concurrent_behaviours_stay_consistent) {
            PlantOptions options;
            options.mode    = PlantMode::THREADED;
            options.threads = 4;
            PowerPlant plant(options);
            Counters c;
            std::atomic<bool> watchdog{false};
            plant.install<Director>();
            plant.install<StressReactor>(c);
            plant.install<Watchdog>(watchdog);
            plant.start();

            EXPECT_FALSE(watchdog) << "the run did not finish within 10 s (loops reached: " << c.loops.load() << ")";
            EXPECT_EQ(c.loops.load(), LOOPS);
            EXPECT_GE(c.dependency_runs.load(), LOOPS);
            EXPECT_GT(c.kicks.load(), 0) << "no kick ever ran: pushing the walk to stand did not work";
            std::printf("loops %d, dependency runs %d, kicks %d, walk starts %d\n",
                        c.loops.load(),
                        c.dependency_runs.load(),
                        c.kicks.load(),
                        c.walk_starts.load());
            // Walk never has two Starts without a Stop in between
            EXPECT_LE(c.walk_starts.load() - c.walk_stops.load(), 1);
            EXPECT_GE(c.walk_starts.load() - c.walk_stops.load(), 0);
            for (const auto& bad : plant.extension<DirectorService>().check_invariants()) {
                ADD_FAILURE() << "invariant: " << bad;
            }
        }

    }  // namespace
}  // namespace kestrel::director
