// SPDX-License-Identifier: MIT
// Property test: random provider graphs driven by random steps (emits, re-emits, removals, priority changes, state
// flips, provider enable/disable, triggers, time); after every step the solver's invariants hold.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "Harness.hpp"
#include "kestrel/director/Solver.hpp"

namespace kestrel::director::test {
    namespace {

        using namespace std::chrono_literals;

        constexpr int TYPES  = 12;  // task types T0..T11; providers of Ti only emit Tj with j > i (no cycles)
        constexpr int STATES = 3;   // state types S0..S2 with values 0..2
        constexpr int ROOTS  = 5;   // root tasks are emitted for T0..T4

        std::string numbered(char prefix, int i) {
            std::string s(1, prefix);
            s += std::to_string(i);
            return s;
        }
        std::string tname(int i) {
            return numbered('T', i);
        }
        std::string sname(int i) {
            return numbered('S', i);
        }

        struct Child {
            int type;
            int priority;
            bool optional;
        };

        struct Graph {
            std::vector<ProviderId> providers;            // Provide providers, for enable/disable and triggers
            std::map<std::string, int> started, stopped;  // Start/Stop runs per group
        };

        // builds a random graph of providers; behaviours are deterministic functions of the run
        void build(Harness& h, Graph& g, std::mt19937& rng) {
            std::uniform_int_distribution<int> coin(0, 99);
            for (int t = 0; t < TYPES; ++t) {
                const int n_providers = 1 + coin(rng) % 3;
                for (int k = 0; k < n_providers; ++k) {
                    std::vector<Child> children;
                    for (int c = t + 1; c < TYPES; ++c) {
                        if (coin(rng) < 18) {
                            children.push_back({c, coin(rng) % 4, coin(rng) < 25});
                        }
                    }
                    std::vector<std::string> needs;
                    for (auto& c : children) {
                        if (!c.optional && coin(rng) < 30) {
                            needs.push_back(tname(c.type));
                        }
                    }
                    std::vector<WhenSpec> whens;
                    int when_state = -1;
                    if (coin(rng) < 30) {
                        when_state = coin(rng) % STATES;
                        whens.push_back(h.when_eq(sname(when_state), coin(rng) % 3));
                    }
                    // a provider never causes a value of the state it is gated on (it would switch itself off)
                    std::vector<CausingSpec> causing;
                    int cause_state = -1, cause_value = 0;
                    if (k > 0 && coin(rng) < 40) {
                        cause_state = coin(rng) % STATES;
                        if (cause_state == when_state) {
                            cause_state = (cause_state + 1) % STATES;
                        }
                        cause_value = coin(rng) % 3;
                        causing.push_back(h.causing(sname(cause_state), cause_value));
                    }
                    const bool leaf_done = children.empty() && coin(rng) < 30;
                    const bool waits     = coin(rng) < 15;
                    ProviderId id        = h.provide(
                        tname(t),
                        [children, cause_state, cause_value, leaf_done, waits](Ctx& c) {
                            if (c.reason == RunReason::OTHER_TRIGGER && c.msg.size() % 2 == 0) {
                                c.keep();
                                return;
                            }
                            if (cause_state >= 0) {
                                c.state(sname(cause_state), cause_value);
                            }
                            if (leaf_done && c.reason != RunReason::SUBTASK_DONE) {
                                c.done();
                                return;
                            }
                            for (auto& ch : children) {
                                c.emit(tname(ch.type), c.msg + "+", ch.priority, ch.optional);
                            }
                            if (waits && c.reason != RunReason::WAIT) {
                                c.wait_for(10ms);
                            }
                        },
                        whens,
                        causing,
                        needs);
                    g.providers.push_back(id);
                }
                const std::string name = tname(t);
                h.start(name, [&g, name](Ctx&) { ++g.started[name]; });
                h.stop(name, [&g, name](Ctx&) { ++g.stopped[name]; });
            }
        }

        // no Start without a later Stop once a group is idle; never two Starts in a row
        void check_start_stop(const Harness& h, const Graph& g, int step) {
            for (const auto& group : h.solver.snapshot().groups) {
                if (group.root) {
                    continue;
                }
                const int starts = g.started.count(group.type) != 0 ? g.started.at(group.type) : 0;
                const int stops  = g.stopped.count(group.type) != 0 ? g.stopped.at(group.type) : 0;
                const int open   = group.active_task != 0 ? 1 : 0;
                EXPECT_EQ(starts - stops, open) << "step " << step << ": group " << group.type << " started " << starts
                                                << " stopped " << stops << (open ? " (active)" : " (idle)");
            }
        }

        int run_random(std::uint32_t seed, int steps) {
            Harness h;
            // a random graph can contain providers that keep undoing each other's conditions (a behaviour bug the
            // Director cannot fix); such steps are cut off and counted, and must stay rare
            h.max_runs          = 5000;
            h.tolerate_livelock = true;
            Graph g;
            std::mt19937 rng(seed);
            build(h, g, rng);
            std::uniform_int_distribution<int> op(0, 99);
            for (int step = 0; step < steps; ++step) {
                SCOPED_TRACE("seed " + std::to_string(seed) + " step " + std::to_string(step));
                const int o = op(rng);
                if (o < 30) {
                    // emit or re-emit a root task, possibly at another priority
                    h.emit_root(tname(op(rng) % ROOTS), std::string(op(rng) % 3, 'x'), op(rng) % 5, op(rng) < 20);
                } else if (o < 45) {
                    h.remove_root(tname(op(rng) % ROOTS));
                } else if (o < 65) {
                    h.set_state(sname(op(rng) % STATES), op(rng) % 3);
                } else if (o < 75) {
                    ProviderId p = g.providers[static_cast<std::size_t>(op(rng)) % g.providers.size()];
                    h.solver.set_enabled(p, op(rng) < 60);
                    h.drain();
                } else if (o < 90) {
                    h.trigger(g.providers[static_cast<std::size_t>(op(rng)) % g.providers.size()]);
                } else {
                    h.advance(std::chrono::milliseconds(op(rng) % 20));
                }
                check_start_stop(h, g, step);
                if (::testing::Test::HasFailure()) {
                    ADD_FAILURE() << "state at failure:\n" << to_string(h.solver.snapshot());
                    return h.livelocks;
                }
            }
            EXPECT_LE(h.livelocks, steps / 100) << "seed " << seed << ": too many steps never settled";
            // everything still works at the end: removing every root leaves every group idle
            for (int r = 0; r < ROOTS; ++r) {
                h.remove_root(tname(r));
            }
            for (const auto& group : h.solver.snapshot().groups) {
                EXPECT_EQ(group.active_task, 0u) << group.type << " still active after all roots were removed";
            }
            check_start_stop(h, g, steps);
            return h.livelocks;
        }

        TEST(DirectorSolverProperty, invariants_hold_over_random_steps) {
            // 10 graphs x 1,000 steps = 10,000 random steps
            const char* only = std::getenv("KESTREL_PROPERTY_SEED");
            for (std::uint32_t seed = 1; seed <= 10; ++seed) {
                if (only != nullptr && std::to_string(seed) != only) {
                    continue;
                }
                const int cut = run_random(seed, 1000);
                std::printf("seed %u: 1000 steps, %d cut off as never settling\n", seed, cut);
                if (HasFailure()) {
                    return;
                }
            }
        }

    }  // namespace
}  // namespace kestrel::director::test
