// SPDX-License-Identifier: MIT
// The Director's solver on a graph of 50 providers with about 200 live tasks: the cost of evaluating a task pack
// (a provider re-emitting its pack), of a root priority change that re-evaluates the competition, and per emitted
// task (items_per_second = emitted tasks per second of CPU). No Debian package offers a behaviour solver to compare
// against, so there is no peer ratio.
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "kestrel/director/Behaviour.hpp"
#include "kestrel/director/Solver.hpp"

namespace {

    using namespace kestrel::director;

    constexpr int ROOTS  = 20;  // root types, one provider each, 7 subtasks per pack
    constexpr int MIDS   = 20;  // mid types, one provider each (10 with a Needs), 4 leaf subtasks per pack
    constexpr int LEAVES = 10;  // leaf types, one provider each

    // a one-thread host that runs every requested provider at once with its fixed pack
    class BenchHost : public Host, public Timer {
    public:
        void run_inline(const RunRequest& /*request*/) override {}
        void submit(const RunRequest& request) override { queue.push_back(request.provider); }
        void log(LogLevel /*level*/, const std::string& /*message*/) override {}
        void schedule(WaitId /*id*/, std::chrono::nanoseconds /*at*/) override {}
        void cancel(WaitId /*id*/) override {}

        std::deque<ProviderId> queue;
    };

    struct World {
        BenchHost host;
        Solver solver{host, host};
        std::vector<TypeId> roots, mids, leaves;
        std::vector<std::vector<TaskSpec>> packs;  // by provider id
        std::shared_ptr<const int> payload = std::make_shared<const int>(0);
        long emitted                       = 0;

        World() {
            for (int i = 0; i < ROOTS; ++i) {
                roots.push_back(solver.register_type("Root" + std::to_string(i)));
            }
            for (int i = 0; i < MIDS; ++i) {
                mids.push_back(solver.register_type("Mid" + std::to_string(i)));
            }
            for (int i = 0; i < LEAVES; ++i) {
                leaves.push_back(solver.register_type("Leaf" + std::to_string(i)));
            }
            packs.resize(1);
            // roots share mid groups, so their requests compete and queue
            for (int i = 0; i < ROOTS; ++i) {
                std::vector<TaskSpec> pack;
                for (int k = 0; k < 7; ++k) {
                    pack.push_back({mids[static_cast<std::size_t>((i * 3 + k) % MIDS)], payload, k, k >= 5, ""});
                }
                add(roots[static_cast<std::size_t>(i)], std::move(pack), {});
            }
            for (int i = 0; i < MIDS; ++i) {
                std::vector<TaskSpec> pack;
                for (int k = 0; k < 4; ++k) {
                    pack.push_back({leaves[static_cast<std::size_t>((i + k) % LEAVES)], payload, k, k >= 2, ""});
                }
                std::vector<TypeId> needs;
                if (i % 2 == 0) {
                    needs.push_back(leaves[static_cast<std::size_t>(i % LEAVES)]);
                }
                add(mids[static_cast<std::size_t>(i)], std::move(pack), needs);
            }
            for (int i = 0; i < LEAVES; ++i) {
                add(leaves[static_cast<std::size_t>(i)], {}, {});
            }
            for (int i = 0; i < ROOTS; ++i) {
                solver.emit_root({roots[static_cast<std::size_t>(i)], payload, i % 7, false, ""});
                drain();
            }
        }

        void add(TypeId type, std::vector<TaskSpec> pack, std::vector<TypeId> needs) {
            ProviderSpec spec;
            spec.type  = type;
            spec.name  = solver.type_name(type);
            spec.needs = std::move(needs);
            solver.add_provider(std::move(spec));
            packs.push_back(std::move(pack));
        }

        void drain() {
            while (!host.queue.empty()) {
                ProviderId p = host.queue.front();
                host.queue.pop_front();
                Pack pack;
                pack.tasks = packs[p];
                emitted += static_cast<long>(pack.tasks.size());
                solver.finish_run(p, std::move(pack));
            }
        }

        std::size_t live_tasks() const { return solver.snapshot().tasks.size(); }
    };

    // one provider re-emits its 4-task pack (the commonest operation: every control tick)
    void BM_pack_reemit(benchmark::State& state) {
        World w;
        state.counters["providers"]  = 50;
        state.counters["live_tasks"] = static_cast<double>(w.live_tasks());
        // a running mid provider
        ProviderId p = 0;
        for (ProviderId id = 1; id <= 50; ++id) {
            if (w.solver.is_active(id) && !w.packs[id].empty() && id > ROOTS) {
                p = id;
                break;
            }
        }
        long tasks = 0;
        for (auto _ : state) {
            Pack pack;
            pack.tasks = w.packs[p];
            tasks += static_cast<long>(pack.tasks.size());
            w.solver.finish_run(p, std::move(pack));
            w.drain();
        }
        state.SetItemsProcessed(tasks);
        state.counters["tasks_per_op"] = static_cast<double>(tasks) / static_cast<double>(state.iterations());
    }
    BENCHMARK(BM_pack_reemit)->Unit(benchmark::kMicrosecond);

    // a root's priority flips, so the shared mid groups change hands and the losers' subtrees stop and restart
    void BM_root_priority_change(benchmark::State& state) {
        World w;
        state.counters["live_tasks"] = static_cast<double>(w.live_tasks());
        int i                        = 0;
        const long before            = w.emitted;
        long roots                   = 0;
        for (auto _ : state) {
            const auto r = static_cast<std::size_t>(i % ROOTS);
            w.solver.emit_root({w.roots[r], w.payload, (i / ROOTS) % 2 == 0 ? 10 : 0, false, ""});
            w.drain();
            ++i;
            ++roots;
        }
        const double tasks             = static_cast<double>(w.emitted - before + roots);
        state.counters["tasks_per_op"] = tasks / static_cast<double>(state.iterations());
        state.SetItemsProcessed(static_cast<std::int64_t>(tasks));
    }
    BENCHMARK(BM_root_priority_change)->Unit(benchmark::kMicrosecond);

    // building the DirectorState snapshot and its text dump (what a viewer pays on every change)
    void BM_state_snapshot(benchmark::State& state) {
        World w;
        state.counters["live_tasks"] = static_cast<double>(w.live_tasks());
        for (auto _ : state) {
            auto s = w.solver.snapshot();
            benchmark::DoNotOptimize(s);
        }
    }
    BENCHMARK(BM_state_snapshot)->Unit(benchmark::kMicrosecond);

    // the same work through the runtime: a root re-emitted on a stepped plant, its provider emitting 4 subtasks to 4
    // leaf providers, everything run (scheduling, hooks, callbacks included)
    template <int I>
    struct BenchLeaf {
        int value = 0;
    };
    struct BenchRoot {
        int value = 0;
    };

    class BenchBehaviour : public kestrel::director::BehaviourReactor {
    public:
        explicit BenchBehaviour(kestrel::Environment env) : BehaviourReactor(std::move(env)) {
            on<Provide<BenchRoot>>().then([this](const BenchRoot& r) {
                emit<Task>(std::make_unique<BenchLeaf<0>>(BenchLeaf<0>{r.value}), 3);
                emit<Task>(std::make_unique<BenchLeaf<1>>(BenchLeaf<1>{r.value}), 2);
                emit<Task>(std::make_unique<BenchLeaf<2>>(BenchLeaf<2>{r.value}), 1, true);
                emit<Task>(std::make_unique<BenchLeaf<3>>(BenchLeaf<3>{r.value}), 0, true);
            });
            leaf<0>();
            leaf<1>();
            leaf<2>();
            leaf<3>();
        }
        long runs = 0;

    private:
        template <int I>
        void leaf() {
            on<Provide<BenchLeaf<I>>>().then([this](const BenchLeaf<I>& l) { runs += l.value >= 0 ? 1 : 0; });
        }
    };

    void BM_adapter_root_reemit(benchmark::State& state) {
        kestrel::PowerPlant plant(kestrel::PowerPlant::stepped());
        plant.install<kestrel::director::Director>();
        auto& b = plant.install<BenchBehaviour>();
        plant.start();
        int i = 0;
        for (auto _ : state) {
            kestrel::director::Task::emit(plant, std::make_unique<BenchRoot>(BenchRoot{i++}));
            plant.run_until_idle();
        }
        benchmark::DoNotOptimize(b.runs);
        // the root and its 4 subtasks
        state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 5);
    }
    BENCHMARK(BM_adapter_root_reemit)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
